// Output written whole or not at all (POSIX).
//
// write_file_atomically: the text goes to a new file with an unpredictable name in the target's
// directory, created with O_CREAT | O_EXCL | O_NOFOLLOW (so a file or symlink planted under any
// name is never opened, let alone followed), is fsynced, and only then renamed over the target;
// the directory is fsynced after the rename. A reader sees the old file or the new one.
//
// StagedDirectory: the same for a directory of outputs. Write into path() (a new directory next
// to the target); commit() puts it in the target's place in one step (an existing target
// directory is exchanged with it and then removed); without commit() the destructor removes it,
// so a failed run leaves the target as it was.
//
// check_writable: the same steps up to the first write, undone at once (a probe file created
// and removed beside the target), so that a run can refuse an output it could not write before
// it starts the work whose results it would lose.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <system_error>

#include "ftk/error.hpp"

namespace ftk::io {

namespace detail {

/// Twelve random characters [a-z0-9] for a temporary name.
inline std::string random_name_part() {
  static thread_local std::mt19937_64 rng = [] {
    std::random_device device;
    std::seed_seq seed{
        device(), device(), static_cast<unsigned>(::getpid()),
        static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count())};
    return std::mt19937_64(seed);
  }();
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string s(12, 'x');
  for (char& c : s) c = kChars[rng() % (sizeof kChars - 1)];
  return s;
}

/// `target`'s directory and a hidden name there that starts with `target`'s file name.
inline std::filesystem::path temporary_sibling(const std::filesystem::path& target) {
  const std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
  return dir / ("." + target.filename().string() + "." + random_name_part() + ".tmp");
}

inline std::string errno_text(int error) { return std::strerror(error); }

/// fsync of a directory, so that a rename in it survives a crash; failures are ignored (some
/// file systems cannot sync directories, and the rename itself has happened).
inline void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

inline bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace detail

/// Replaces the file at `path` by `content`, or throws ParseError `path: error: ...` and leaves
/// it as it was.
inline void write_file_atomically(const std::string& path, const std::string& content) {
  std::filesystem::path tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = detail::temporary_sibling(path);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (const int error = errno; fd < 0 && error != EEXIST)
      throw ParseError(path, 0, 0, "cannot create the file (" + detail::errno_text(error) + ")");
  }
  if (fd < 0) throw ParseError(path, 0, 0, "cannot create a temporary file beside it");
  const bool written = detail::write_all(fd, content) && ::fsync(fd) == 0;
  const int write_error = errno;
  if (::close(fd) != 0 || !written) {
    ::unlink(tmp.c_str());
    throw ParseError(
        path, 0, 0,
        "cannot write the file (" + detail::errno_text(written ? errno : write_error) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    throw ParseError(path, 0, 0, "cannot replace the file (" + detail::errno_text(error) + ")");
  }
  detail::sync_directory(std::filesystem::path(path).parent_path());
}

/// Throws ParseError `path: error: ...` unless write_file_atomically(path, ...) (or, with
/// `directory`, a StagedDirectory of `path`) could put its output there now: the parent exists
/// and is a directory, a file can be created in it (a probe, created with O_EXCL like the
/// temporary file and removed at once) and the target, where it exists, is not a directory (for
/// a file) or is one (for a directory).
inline void check_writable(const std::string& path, bool directory = false) {
  namespace fs = std::filesystem;
  std::string target = path;
  while (directory && target.size() > 1 && target.back() == '/') target.pop_back();
  if (target.empty()) throw ParseError(path, 0, 0, "empty path");
  const fs::path parent =
      fs::path(target).parent_path().empty() ? fs::path(".") : fs::path(target).parent_path();
  std::error_code ec;
  const fs::file_status dir = fs::status(parent, ec);
  if (!fs::exists(dir))
    throw ParseError(path, 0, 0,
                     "cannot write there: the directory " + parent.string() + " does not exist");
  if (!fs::is_directory(dir))
    throw ParseError(path, 0, 0, "cannot write there: " + parent.string() + " is not a directory");
  const fs::file_status existing = fs::status(target, ec);
  if (!directory && fs::is_directory(existing))
    throw ParseError(path, 0, 0, "is a directory, not a file");
  if (directory && fs::exists(existing) && !fs::is_directory(existing))
    throw ParseError(path, 0, 0, "exists and is not a directory");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path probe = detail::temporary_sibling(target);
    const int fd =
        ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      ::unlink(probe.c_str());
      return;
    }
    if (const int error = errno; error != EEXIST)
      throw ParseError(
          path, 0, 0,
          "cannot create a file in " + parent.string() + " (" + detail::errno_text(error) + ")");
  }
  throw ParseError(path, 0, 0, "cannot create a temporary file beside it");
}

/// A directory of outputs that appears at its target all at once, or not at all.
class StagedDirectory {
 public:
  /// Creates the staging directory next to `target` (which need not exist yet).
  explicit StagedDirectory(std::string target) : target_(std::move(target)) {
    while (target_.size() > 1 && target_.back() == '/') target_.pop_back();
    for (int attempt = 0; attempt < 100 && path_.empty(); ++attempt) {
      const std::filesystem::path p = detail::temporary_sibling(target_);
      if (::mkdir(p.c_str(), 0777) == 0) {
        path_ = p.string();
      } else if (const int error = errno; error != EEXIST) {
        throw ParseError(target_, 0, 0,
                         "cannot create a directory beside it (" + detail::errno_text(error) + ")");
      }
    }
    if (path_.empty()) throw ParseError(target_, 0, 0, "cannot create a directory beside it");
  }
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  ~StagedDirectory() {
    std::error_code ec;
    if (!committed_) std::filesystem::remove_all(path_, ec);
  }

  /// Where to write the outputs.
  const std::string& path() const { return path_; }
  const std::string& target() const { return target_; }
  bool committed() const { return committed_; }

  /// Syncs everything in path() and moves it to the target; a target directory that exists is
  /// replaced (exchanged in one step, then removed). Throws ParseError and leaves the target as
  /// it was when that cannot be done, or when the target exists and is not a directory.
  void commit() {
    namespace fs = std::filesystem;
    if (committed_) return;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(path_, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file(ec)) sync_file(it->path());
    detail::sync_directory(path_);
    const fs::file_status existing = fs::symlink_status(target_, ec);
    if (fs::exists(existing) && !fs::is_directory(existing))
      throw ParseError(target_, 0, 0, "exists and is not a directory");
    if (!fs::exists(existing)) {
      if (std::rename(path_.c_str(), target_.c_str()) != 0)
        throw ParseError(target_, 0, 0,
                         "cannot create the directory (" + detail::errno_text(errno) + ")");
    } else {
      exchange_with_target();
    }
    committed_ = true;
    detail::sync_directory(fs::path(target_).parent_path());
  }

 private:
  static void sync_file(const std::filesystem::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
  }

  /// path() takes the target's place; the old target ends at path() and is removed.
  void exchange_with_target() {
#ifdef RENAME_EXCHANGE
    if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      std::error_code ec;
      std::filesystem::remove_all(path_, ec);
      return;
    }
    if (errno != EINVAL && errno != ENOSYS)
      throw ParseError(target_, 0, 0,
                       "cannot replace the directory (" + detail::errno_text(errno) + ")");
#endif
    // No atomic exchange here: move the old directory aside, then the new one in.
    const std::filesystem::path old = detail::temporary_sibling(target_);
    if (std::rename(target_.c_str(), old.c_str()) != 0)
      throw ParseError(target_, 0, 0,
                       "cannot replace the directory (" + detail::errno_text(errno) + ")");
    if (std::rename(path_.c_str(), target_.c_str()) != 0) {
      const int error = errno;
      std::rename(old.c_str(), target_.c_str());
      throw ParseError(target_, 0, 0,
                       "cannot replace the directory (" + detail::errno_text(error) + ")");
    }
    std::error_code ec;
    std::filesystem::remove_all(old, ec);
  }

  std::string target_;
  std::string path_;
  bool committed_ = false;
};

}  // namespace ftk::io
