// Reading a whole input file, with the messages every reader of ftk gives for a file it cannot
// read (the file's own errors are the reader's: file:line:column).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "ftk/error.hpp"

namespace ftk::io {

/// The content of the file at `path`. Throws ParseError `path: error: ...` when there is no
/// such file, it is a directory (not `kind`, e.g. "a DH CSV file"), or it cannot be read.
inline std::string read_text_file(const std::string& path, const std::string& kind) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ParseError(path, 0, 0, "is a directory, not " + kind);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ParseError(path, 0, 0,
                     std::filesystem::exists(path, ec) ? "cannot open the file" : "no such file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ParseError(path, 0, 0, "cannot read the file");
  return buffer.str();
}

}  // namespace ftk::io
