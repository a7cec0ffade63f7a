// Exceptions for bad input. Expected numerical outcomes (no convergence, budget reached,
// unreachable target) are statuses in result structs, never exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace ftk {

/// A caller passed a value that can never be valid (wrong size, NaN, negative length, ...).
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A file could not be read or is malformed. what() reads like a compiler diagnostic:
/// `arm.csv:12:3: error: expected a number in column 'a_m', got 'abc'`.
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string file, int line, int column, const std::string& reason)
      : std::runtime_error(format(file, line, column, reason)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        reason_(reason) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }      ///< 1-based; 0 when the whole file is at fault
  int column() const noexcept { return column_; }  ///< 1-based; 0 when unknown
  const std::string& reason() const noexcept { return reason_; }

 private:
  static std::string format(const std::string& file, int line, int column,
                            const std::string& reason) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (line > 0 && column > 0) s += ":" + std::to_string(column);
    return s + ": error: " + reason;
  }
  std::string file_;
  int line_;
  int column_;
  std::string reason_;
};

}  // namespace ftk
