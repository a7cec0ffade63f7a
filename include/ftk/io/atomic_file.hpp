// Output files are written whole or not at all: the text goes to a temporary file beside the
// target, which is renamed over it only once everything is on disk.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <system_error>

#include "ftk/error.hpp"

namespace ftk::io {

inline void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp~";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ParseError(path, 0, 0, "cannot create the file");
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw ParseError(path, 0, 0, "cannot write the file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw ParseError(path, 0, 0, "cannot replace the file");
  }
}

}  // namespace ftk::io
