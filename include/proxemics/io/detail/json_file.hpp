#pragma once
/// @file
/// @brief What the JSON readers and writers of proxemics::io share: parsing with duplicate keys
/// refused and typed access with key paths in every error.

#include <proxemics/io/detail/text_file.hpp>
#include <proxemics/io/error.hpp>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace proxemics::io::detail {

using nlohmann::json;

/// "line L, column C" of the 1-based byte offset `byte` (as nlohmann counts) in `text`.
inline std::string position_of(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k + 1 < byte && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return place(line, column);
}

/// nlohmann's message without its "[json.exception.…] " tag and "parse error at …: " position.
inline std::string json_reason(const json::exception& e) {
  std::string what = e.what();
  const auto tag = what.find("] ");
  if (what.rfind("[json.exception.", 0) == 0 && tag != std::string::npos)
    what = what.substr(tag + 2);
  const auto syntax = what.find("syntax error");
  return syntax == std::string::npos ? what : what.substr(syntax);
}

/// Tracks the key path while nlohmann parses, to refuse a key given twice in one object
/// (nlohmann keeps the last silently) naming its whole path, e.g. "people[1].gender".
class DuplicateKeys {
 public:
  explicit DuplicateKeys(std::string& duplicate) : duplicate_(&duplicate) {}
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start: frames_.push_back({false, 0, {}, {}}); break;
      case E::array_start: frames_.push_back({true, 0, {}, {}}); break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.seen.insert(f.key).second && duplicate_->empty()) *duplicate_ = path();
        break;
      }
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        element_done();
        break;
      case E::value: element_done(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
    std::set<std::string> seen;
  };
  void element_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_)
      out += f.array ? "[" + std::to_string(f.index) + "]" : (out.empty() ? "" : ".") + f.key;
    return out;
  }
  std::vector<Frame> frames_;
  std::string* duplicate_;
};

/// Parses JSON text. A syntax error is keyed "line L, column C"; a key given twice in one object
/// is keyed by its path; a number beyond a double is refused (all with reason "not valid JSON: …"
/// or "key given twice in one object").
inline json parse(const std::string& text, const std::string& file) {
  std::string duplicate;
  json j;
  try {
    j = json::parse(text, DuplicateKeys(duplicate));
  } catch (const json::parse_error& e) {
    throw Error(file, position_of(text, e.byte), "not valid JSON: " + json_reason(e));
  } catch (const json::exception& e) {  // a number that overflows a double (out_of_range.406)
    throw Error(file, "", "not valid JSON: " + json_reason(e));
  }
  if (!duplicate.empty()) throw Error(file, duplicate, "key given twice in one object");
  return j;
}

/// Typed access with the key path in every error.
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw Error(file_, key, reason);
  }

  const json& member(const json& object, const std::string& parent, const char* key) const {
    if (!object.is_object()) fail(parent, "must be an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(join(parent, key), "is missing");
    return *it;
  }
  /// The member `key` of `object`, or nullptr if it has none (an optional key).
  const json* find(const json& object, const std::string& parent, const char* key) const {
    if (!object.is_object()) fail(parent, "must be an object");
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  /// Every key of `object` must be among `allowed` (unknown keys are usually typos).
  void only(const json& object, const std::string& parent,
            std::initializer_list<const char*> allowed) const {
    if (!object.is_object()) fail(parent, "must be an object");
    const std::set<std::string> ok(allowed.begin(), allowed.end());
    for (auto it = object.begin(); it != object.end(); ++it) {
      if (ok.count(it.key())) continue;
      std::string names;
      for (const char* name : allowed) names += (names.empty() ? "" : ", ") + std::string(name);
      fail(join(parent, it.key()), "is not a known key (allowed: " + names + ")");
    }
  }
  /// The value `v` (at `key`) as a finite number.
  double finite(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "must be finite");
    return x;
  }
  double number(const json& object, const std::string& parent, const char* key) const {
    return finite(member(object, parent, key), join(parent, key));
  }
  std::uint64_t unsigned_integer(
      const json& object, const std::string& parent, const char* key,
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
      if (x > (std::numeric_limits<unsigned long long>::max() - d) / 10)
        fail(join(parent, key), "is above 2^64 - 1");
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
  const json& array(const json& object, const std::string& parent, const char* key,
                    std::size_t max_size) const {
    const json& v = member(object, parent, key);
    if (!v.is_array()) fail(join(parent, key), "must be an array");
    if (v.size() > max_size)
      fail(join(parent, key), "has more than " + std::to_string(max_size) + " entries");
    return v;
  }

  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

 private:
  std::string file_;
};

}  // namespace proxemics::io::detail
