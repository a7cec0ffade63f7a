// Campaigns past one process (docs/theory.md §5, "Shards, resume, merge"): what ftk_design and
// ftk_map share for --shard K/N and --resume, and what ftk_merge reads.
//
// A CSV written with --out starts with '#' metadata lines: the tool and its version, then
// "# key: value" for every option that determines the rows (never --threads, --shard, --out,
// --quiet). A campaign file (--out with --shard or --resume) is then written as it goes: the
// metadata and the header first, then every batch of finished rows in one write(2) of whole
// lines, fsynced, so that a process killed at any point leaves whole rows (and at worst one cut
// line at the end); at the end the file is rewritten atomically with its rows sorted by index.
// --resume reads such a file (metadata and header must equal this run's), drops a cut last line,
// keeps its rows and runs only the indices it lacks.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "ftk/error.hpp"
#include "ftk/io/atomic_file.hpp"
#include "ftk/version.hpp"

namespace ftk::app {

/// ftk_merge: an index missing or duplicated across the shards (documented in its --help).
constexpr int kExitIncomplete = 7;

/// --shard K/N: shard K (1-based) of N.
struct Shard {
  long k = 1, n = 1;
  bool given = false;

  /// Whether `unit` (a restart index from 0, or a chunk of ftk_map's locations) is this shard's:
  /// unit mod N = K - 1.
  bool owns(long unit) const { return unit % n == k - 1; }
};

/// Parses "K/N" with 1 <= K <= N <= 1000000. Throws UsageError naming the option and the text.
inline Shard parse_shard(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return UsageError("--shard '" + text + "': " + why +
                      " (give K/N with 1 <= K <= N, e.g. 3/8 for the third of eight shards)");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad("no '/'");
  const auto number = [&](const std::string& s) -> long {
    if (s.empty() || s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos)
      throw bad("'" + s + "' is not a whole number from 1 to 1000000");
    return std::stol(s);
  };
  Shard shard;
  shard.k = number(text.substr(0, slash));
  shard.n = number(text.substr(slash + 1));
  shard.given = true;
  if (shard.n < 1 || shard.n > 1000000) throw bad("N must be from 1 to 1000000");
  if (shard.k < 1 || shard.k > shard.n) throw bad("K must be from 1 to N");
  return shard;
}

/// The metadata lines of a tool's --out CSV: "# TOOL VERSION" and "# key: value" for each pair.
inline std::string metadata_text(const std::string& tool,
                                 const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::string s = "# " + tool + " " + FTK_VERSION_STRING + "\n";
  for (const auto& [key, value] : pairs)
    s += "# " + key + ":" + (value.empty() ? "" : " " + value) + "\n";
  return s;
}

/// A CSV file as a campaign sees it: its '#' lines, header and rows (each line without its
/// newline; a row with its 1-based line number and its index, the first cell).
struct CampaignFile {
  std::string path;
  std::vector<std::string> metadata;
  std::string header;
  int header_line = 0;
  struct Row {
    long index = 0;
    int line = 0;
    std::string text;
  };
  std::vector<Row> rows;
  bool cut_last_line = false;  ///< the file ended inside a line (a killed write): dropped

  /// The value of "# key: value" (empty when absent).
  std::optional<std::string> value(const std::string& key) const {
    const std::string prefix = "# " + key + ": ";
    for (const std::string& m : metadata) {
      if (m == "# " + key + ":") return std::string();
      if (m.rfind(prefix, 0) == 0) return m.substr(prefix.size());
    }
    return std::nullopt;
  }
  std::string metadata_text() const {
    std::string s;
    for (const std::string& m : metadata) s += m + "\n";
    return s;
  }
};

/// Reads `path` (ParseError naming the file and line: unreadable, no header, a row whose first
/// cell is not a whole number).
inline CampaignFile read_campaign_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, 0, std::string("cannot read: ") + std::strerror(errno));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CampaignFile f;
  f.path = path;
  std::size_t at = 0;
  int line = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) {
      f.cut_last_line = true;
      break;
    }
    std::string s = text.substr(at, end - at);
    at = end + 1;
    ++line;
    if (f.header.empty() && !s.empty() && s[0] == '#') {
      f.metadata.push_back(s);
      continue;
    }
    if (f.header.empty()) {
      if (s.empty()) throw ParseError(path, line, 0, "an empty line where the header should be");
      f.header = s;
      f.header_line = line;
      continue;
    }
    const std::string cell = s.substr(0, s.find(','));
    if (cell.empty() || cell.size() > 12 ||
        cell.find_first_not_of("0123456789") != std::string::npos)
      throw ParseError(path, line, 1, "the first cell '" + cell + "' is not an index");
    f.rows.push_back({std::stol(cell), line, std::move(s)});
  }
  if (f.header.empty() && !f.cut_last_line) throw ParseError(path, 0, 0, "no header line");
  return f;
}

/// Checks that `file` was written by a run with this metadata and header; throws ParseError
/// naming the first line that differs.
inline void check_same_run(const CampaignFile& file, const std::string& metadata,
                           const std::string& header, const std::string& what) {
  std::vector<std::string> expected;
  for (std::size_t at = 0; at < metadata.size();) {
    const std::size_t end = metadata.find('\n', at);
    expected.push_back(metadata.substr(at, end - at));
    at = end + 1;
  }
  for (std::size_t i = 0; i < std::max(expected.size(), file.metadata.size()); ++i) {
    const std::string mine = i < expected.size() ? expected[i] : "(none)";
    const std::string theirs = i < file.metadata.size() ? file.metadata[i] : "(none)";
    if (mine != theirs)
      throw ParseError(file.path, static_cast<int>(i) + 1, 0,
                       "'" + theirs + "' differs from " + what + "'s '" + mine +
                           "': the rows were computed with other parameters");
  }
  if (file.header != header)
    throw ParseError(file.path, file.header_line, 0,
                     "the header differs from " + what + "'s: " + header);
}

/// Appends `text` (whole lines) to `path` in one write(2) and fsyncs it. Throws OutputError.
inline void append_durably(const std::string& path, const std::string& text) {
  if (text.empty()) return;
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw OutputError(path + ": cannot append: " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) {
      const int e = errno;
      ::close(fd);
      throw OutputError(path + ": cannot append: " + std::strerror(e));
    }
    done += static_cast<std::size_t>(w);
  }
  const bool synced = ::fsync(fd) == 0;
  const int e = errno;
  ::close(fd);
  if (!synced) throw OutputError(path + ": cannot sync: " + std::strerror(e));
}

/// The rows of a campaign file (index → line), written atomically in order of index after the
/// metadata and the header.
inline void write_sorted(const std::string& path, const std::string& metadata,
                         const std::string& header, const std::map<long, std::string>& rows) {
  std::string text = metadata + header + "\n";
  for (const auto& [index, line] : rows) text += line + "\n";
  write_output(path, text);
}

/// A campaign file being written: opened fresh (or, with `resume`, from what `path` holds),
/// then append() batches of rows and finish() to sort.
class CampaignWriter {
 public:
  /// `keep(index)`: whether a row found in the file is this run's (an index of its shard);
  /// `complete(rows)` may drop rows the run must redo (ftk_map: a chunk not written whole).
  template <typename Keep, typename Complete>
  CampaignWriter(std::string path, std::string metadata, std::string header, bool resume, Keep keep,
                 Complete complete)
      : path_(std::move(path)), metadata_(std::move(metadata)), header_(std::move(header)) {
    std::error_code ec;
    if (resume && std::filesystem::exists(path_, ec) && std::filesystem::file_size(path_, ec) > 0) {
      const CampaignFile file = read_campaign_file(path_);
      if (!file.header.empty()) check_same_run(file, metadata_, header_, "this run");
      for (const CampaignFile::Row& row : file.rows) {
        if (!keep(row.index))
          throw ParseError(path_, row.line, 1,
                           "index " + std::to_string(row.index) +
                               " is not one of this run's (another --shard's file?)");
        if (!rows_.emplace(row.index, row.text).second)
          throw ParseError(path_, row.line, 1,
                           "index " + std::to_string(row.index) + " appears twice");
      }
      complete(rows_);
      found_ = rows_.size();
    }
    // The file as kept (a cut last line and rows to redo dropped), from which rows are appended.
    write_sorted(path_, metadata_, header_, rows_);
  }

  bool has(long index) const { return rows_.count(index) > 0; }
  std::size_t found() const { return found_; }

  /// Appends whole rows: (index, line without newline).
  void append(const std::vector<std::pair<long, std::string>>& rows) {
    std::string text;
    for (const auto& [index, line] : rows) {
      text += line + "\n";
      rows_[index] = line;
    }
    append_durably(path_, text);
  }

  void finish() const { write_sorted(path_, metadata_, header_, rows_); }

 private:
  std::string path_, metadata_, header_;
  std::map<long, std::string> rows_;
  std::size_t found_ = 0;
};

/// The header line of `row`'s columns.
inline std::string header_of(const CsvRow& row) {
  std::string s;
  for (std::size_t c = 0; c < row.size(); ++c) s += (c ? "," : "") + row[c].first;
  return s;
}

/// The cells of `row` as one CSV line (no newline).
inline std::string line_of(const CsvRow& row) {
  std::string s;
  for (std::size_t c = 0; c < row.size(); ++c) s += (c ? "," : "") + row[c].second;
  return s;
}

}  // namespace ftk::app
