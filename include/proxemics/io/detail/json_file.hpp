#pragma once
/// @file
/// @brief What the JSON readers and writers of proxemics::io share: reading a whole file with a
/// size cap, parsing with duplicate keys refused, typed access with key paths in every error,
/// and writing a file atomically (temporary file, flush, sync, rename).

#include <proxemics/io/error.hpp>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#if defined(__has_include)
#if __has_include(<unistd.h>)
#include <unistd.h>
#define PROXEMICS_IO_HAVE_FSYNC 1
#endif
#endif

namespace proxemics::io::detail {

using nlohmann::json;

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
  if (size > 0 && !in.read(&text[0], size)) throw Error(path, "", "cannot read (is it a directory?)");
  return text;
}

/// Parses JSON text; a syntax error names the line, a key given twice in one object names the key.
inline json parse(const std::string& text, const std::string& file) {
  std::vector<std::set<std::string>> keys;
  std::vector<std::string> path;
  std::string duplicate;
  const json::parser_callback_t cb = [&](int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: keys.emplace_back(); break;
      case json::parse_event_t::object_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case json::parse_event_t::key: {
        const std::string k = parsed.get<std::string>();
        if (!keys.empty() && !keys.back().insert(k).second && duplicate.empty()) duplicate = k;
        break;
      }
      default: break;
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, cb);
  } catch (const json::parse_error& e) {
    std::size_t line = 1;
    for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    throw Error(file, "line " + std::to_string(line), colon == std::string::npos ? what : what.substr(colon));
  }
  if (!duplicate.empty()) throw Error(file, duplicate, "key given twice in one object");
  return j;
}

/// Typed access with the key path in every error.
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const { throw Error(file_, key, reason); }

  const json& member(const json& object, const std::string& parent, const char* key) const {
    if (!object.is_object()) fail(parent, "must be an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(join(parent, key), "is missing");
    return *it;
  }
  /// Every key of `object` must be among `allowed`.
  void only(const json& object, const std::string& parent, std::initializer_list<const char*> allowed) const {
    if (!object.is_object()) fail(parent, "must be an object");
    const std::set<std::string> ok(allowed.begin(), allowed.end());
    for (auto it = object.begin(); it != object.end(); ++it)
      if (!ok.count(it.key())) fail(join(parent, it.key()), "is not a known key");
  }
  double number(const json& object, const std::string& parent, const char* key) const {
    const json& v = member(object, parent, key);
    if (!v.is_number()) fail(join(parent, key), "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(join(parent, key), "must be finite");
    return x;
  }
  std::uint64_t unsigned_integer(const json& object, const std::string& parent, const char* key,
                                 std::uint64_t max = std::numeric_limits<std::uint64_t>::max()) const {
    const json& v = member(object, parent, key);
    if (!v.is_number_unsigned()) fail(join(parent, key), "must be an integer >= 0");
    const auto x = v.get<std::uint64_t>();
    if (x > max) fail(join(parent, key), "must be <= " + std::to_string(max));
    return x;
  }
  /// A 64-bit integer written as a decimal string (exact in every JSON reader).
  std::uint64_t big_integer(const json& object, const std::string& parent, const char* key) const {
    const json& v = member(object, parent, key);
    if (!v.is_string()) fail(join(parent, key), "must be a decimal string");
    const std::string s = v.get<std::string>();
    if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos)
      fail(join(parent, key), "must be a decimal string of an integer in [0, 2^64)");
    unsigned long long x = 0;
    for (char c : s) {
      const unsigned d = static_cast<unsigned>(c - '0');
      if (x > (std::numeric_limits<unsigned long long>::max() - d) / 10) fail(join(parent, key), "is above 2^64 - 1");
      x = x * 10 + d;
    }
    return x;
  }
  bool boolean(const json& object, const std::string& parent, const char* key) const {
    const json& v = member(object, parent, key);
    if (!v.is_boolean()) fail(join(parent, key), "must be true or false");
    return v.get<bool>();
  }
  std::string text(const json& object, const std::string& parent, const char* key) const {
    const json& v = member(object, parent, key);
    if (!v.is_string()) fail(join(parent, key), "must be a string");
    return v.get<std::string>();
  }
  const json& array(const json& object, const std::string& parent, const char* key, std::size_t max_size) const {
    const json& v = member(object, parent, key);
    if (!v.is_array()) fail(join(parent, key), "must be an array");
    if (v.size() > max_size) fail(join(parent, key), "has more than " + std::to_string(max_size) + " entries");
    return v;
  }

  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

 private:
  std::string file_;
};

/// @brief Writes `content` to `path` so that a crash leaves either the old file or the new one:
/// a temporary file beside it, written, flushed, synced to disk, closed, then renamed over it.
/// Every step is checked; on failure the temporary file is removed and `path` is untouched.
inline void write_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error(path, "", "cannot create " + tmp + ": " + std::strerror(errno));
  const auto fail = [&](const char* what) {
    const int e = errno;
    std::fclose(f);
    std::remove(tmp.c_str());
    throw Error(path, "", std::string(what) + " " + tmp + ": " + std::strerror(e));
  };
  if (!content.empty() && std::fwrite(content.data(), 1, content.size(), f) != content.size()) fail("cannot write");
  if (std::fflush(f) != 0) fail("cannot write");
#ifdef PROXEMICS_IO_HAVE_FSYNC
  if (::fsync(fileno(f)) != 0) fail("cannot sync");
#endif
  if (std::fclose(f) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw Error(path, "", "cannot close " + tmp + ": " + std::strerror(e));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw Error(path, "", "cannot rename " + tmp + " over it: " + std::strerror(e));
  }
}

}  // namespace proxemics::io::detail

#undef PROXEMICS_IO_HAVE_FSYNC
