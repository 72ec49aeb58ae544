#pragma once
/// @file
/// @brief What every reader of proxemics::io shares (standard library only): reading a whole
/// file with a size cap, and the key of a place in a text file ("line 7, column 3").

#include <proxemics/io/error.hpp>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace proxemics::io::detail {

/// The whole file as text; refuses a missing file, a directory and a file above `cap` bytes.
inline std::string read_text(const std::string& path, std::size_t cap) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path, "", "cannot read (is it a directory?)");
  if (static_cast<unsigned long long>(size) > cap)
    throw Error(path, "", "larger than the limit of " + std::to_string(cap) + " bytes");
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(&text[0], size))
    throw Error(path, "", "cannot read (is it a directory?)");
  return text;
}

/// The key of a place in a text file: "line L" (L > 0), ", column C" (C > 0), then ", <name>"
/// (a key or field read there); line 0 gives just the name.
inline std::string place(std::size_t line, std::size_t column = 0, const std::string& name = "") {
  std::string key = line > 0 ? "line " + std::to_string(line) : std::string();
  if (line > 0 && column > 0) key += ", column " + std::to_string(column);
  if (!name.empty()) key += (key.empty() ? "" : ", ") + name;
  return key;
}

}  // namespace proxemics::io::detail
