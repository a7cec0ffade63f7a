// A tool's result as rows of (column, text) cells, and the three ways of writing them that
// --format chooses: CSV (the machine contract), JSON (the same cells keyed by column name) and an
// aligned table for a person. Every writer takes the cells' text as it is, so the three carry the
// same digits (round-trip precision, ftk/io/number_format.hpp) and a figure that was not
// computed is empty in all of them (null in JSON, "-" in the table). The column descriptions
// that --help prints (and README.md copies) are written with the same table writer.
//
// A cell is a JSON number when its text is one (RFC 8259 §6), else a JSON string: the tools'
// text columns (task, status, backend, limits) hold names, never numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ftk/io/number_format.hpp"

namespace ftk::app {

/// One row as (column name, value text) pairs, in output order; a tool appends to it.
using CsvRow = std::vector<std::pair<std::string, std::string>>;

/// A number as a cell; one that is not finite (a figure that could not be computed, e.g. the
/// condition number of a manifold that has no regular point) is an empty cell, never inf or nan.
inline std::string number_cell(double value) {
  return std::isfinite(value) ? io::format_double(value) : std::string();
}
inline void add(CsvRow& row, std::string name, double value) {
  row.emplace_back(std::move(name), number_cell(value));
}
/// A figure that may not have been computed: empty when it was not.
inline void add(CsvRow& row, std::string name, const std::optional<double>& value) {
  row.emplace_back(std::move(name), value ? number_cell(*value) : std::string());
}
inline void add(CsvRow& row, std::string name, std::string value) {
  row.emplace_back(std::move(name), std::move(value));
}

/// --format: how the result is written.
enum class OutputFormat { csv, json, table };

/// The --format names, for add_choice.
inline std::vector<std::pair<std::string, OutputFormat>> output_format_choices() {
  return {{"csv", OutputFormat::csv}, {"json", OutputFormat::json}, {"table", OutputFormat::table}};
}

/// Writes the header line and the value line(s) of rows that share the first row's columns.
inline std::string format_csv(const std::vector<CsvRow>& rows) {
  std::string s;
  if (rows.empty()) return s;
  for (std::size_t c = 0; c < rows[0].size(); ++c) s += (c ? "," : "") + rows[0][c].first;
  s += '\n';
  for (const CsvRow& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) s += (c ? "," : "") + row[c].second;
    s += '\n';
  }
  return s;
}

namespace detail {

/// True when `s` is a number in JSON's grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
inline bool is_json_number(const std::string& s) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (i < s.size() && s[i] == '0') {
    ++i;
  } else if (digits() == 0) {
    return false;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (digits() == 0) return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

/// `s` as a JSON string: quoted, with '"', '\\' and control characters escaped.
inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + '"';
}

/// A cell as a JSON value: null when empty, a number when it reads as one, else a string.
inline std::string json_value(const std::string& cell) {
  if (cell.empty()) return "null";
  return is_json_number(cell) ? cell : json_string(cell);
}

inline std::string json_object(const CsvRow& row) {
  std::string s = "{";
  for (std::size_t c = 0; c < row.size(); ++c)
    s += (c ? ", " : "") + json_string(row[c].first) + ": " + json_value(row[c].second);
  return s + "}";
}

/// `text` padded with blanks to `width` characters.
inline std::string pad(const std::string& text, std::size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
}

}  // namespace detail

/// One row as one JSON object, on one line.
inline std::string format_json_object(const CsvRow& row) { return detail::json_object(row) + '\n'; }

/// Rows as a JSON array of objects, one object a line.
inline std::string format_json_array(const std::vector<CsvRow>& rows) {
  std::string s = "[";
  for (std::size_t r = 0; r < rows.size(); ++r)
    s += std::string(r ? ",\n " : "\n ") + detail::json_object(rows[r]);
  return s + (rows.empty() ? "]\n" : "\n]\n");
}

/// Lines of cells as aligned columns: each column as wide as its widest cell, two blanks
/// between columns, no trailing blanks.
inline std::string format_aligned(const std::vector<std::vector<std::string>>& lines) {
  std::vector<std::size_t> width;
  for (const std::vector<std::string>& line : lines) {
    if (width.size() < line.size()) width.resize(line.size(), 0);
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  }
  std::string s;
  for (const std::vector<std::string>& line : lines) {
    std::string text;
    for (std::size_t c = 0; c < line.size(); ++c)
      text += c + 1 < line.size() ? detail::pad(line[c], width[c] + 2) : line[c];
    s += text.substr(0, text.find_last_not_of(' ') + 1) + '\n';
  }
  return s;
}

/// Rows for a person: a single row transposed, one `name  value` line per column; several rows
/// as columns under a header line. An empty cell (a figure not computed) shows as "-".
inline std::string format_table(const std::vector<CsvRow>& rows) {
  const auto cell = [](const std::string& text) { return text.empty() ? std::string("-") : text; };
  std::vector<std::vector<std::string>> lines;
  if (rows.size() == 1) {
    for (const auto& [name, value] : rows[0]) lines.push_back({name, cell(value)});
    return format_aligned(lines);
  }
  if (rows.empty()) return {};
  lines.emplace_back();
  for (const auto& column : rows[0]) lines.back().push_back(column.first);
  for (const CsvRow& row : rows) {
    lines.emplace_back();
    for (const auto& column : row) lines.back().push_back(cell(column.second));
  }
  return format_aligned(lines);
}

/// What a tool writes: `rows` in `format`. JSON: with `one_object` (a tool whose result is one
/// row, ftk_analyze) the row's object, else an array of the rows' objects (ftk_design).
inline std::string format_rows(OutputFormat format, const std::vector<CsvRow>& rows,
                               bool one_object) {
  switch (format) {
    case OutputFormat::json:
      return one_object && rows.size() == 1 ? format_json_object(rows[0]) : format_json_array(rows);
    case OutputFormat::table:
      return format_table(rows);
    case OutputFormat::csv:
      break;
  }
  return format_csv(rows);
}

/// One documented column (or group of columns, e.g. "range_i_rad"): its unit ("-" for none) and
/// what it holds, in a few words.
struct ColumnDoc {
  const char* name;
  const char* unit;
  const char* meaning;
};

/// The column table of --help and README.md: a title line, then `name  unit  meaning` aligned.
inline std::string columns_help(const std::string& title, const std::vector<ColumnDoc>& columns) {
  std::vector<std::vector<std::string>> lines;
  for (const ColumnDoc& c : columns)
    lines.push_back({"  " + std::string(c.name), c.unit, c.meaning});
  return title + '\n' + format_aligned(lines);
}

}  // namespace ftk::app
