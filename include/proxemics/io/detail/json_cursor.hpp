#pragma once
/// @file
/// @brief A strict pull reader of JSON text (RFC 8259) for documents too large for a DOM: values
/// are read in place, in document order, with the key path in every type error and "line L,
/// column C" in every syntax error; and the writer's side, JSON strings and shortest round-trip
/// numbers. Strings must be valid UTF-8 (escapes included); nesting is capped.

#include <proxemics/io/detail/json_file.hpp>
#include <proxemics/io/error.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace proxemics::io::detail {

/// @brief The length of the valid UTF-8 sequence at `s[i]` (1–4), 0 if it is not one (overlong
/// forms, surrogates and code points above U+10FFFF are not).
inline std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n;
  unsigned lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

/// The byte offset of the first byte of `s` that is not valid UTF-8, npos if all is.
inline std::size_t invalid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

/// Appends `s` (valid UTF-8) as a JSON string: quotes, backslashes and control characters escaped.
inline void append_string(std::string& out, std::string_view s) {
  static const char* hex = "0123456789abcdef";
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  out += '"';
}

/// Appends a finite double in the shortest form that reads back to the same double.
inline void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
/// Appends an unsigned integer.
inline void append_number(std::string& out, std::uint64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

/// @brief Reads JSON text in place. Every error is an io::Error naming `file`: a syntax error keyed
/// "line L, column C", a type error keyed by the path the caller gives.
class JsonCursor {
 public:
  /// The kinds of value.
  enum class Kind { object, array, string, number, boolean, null };
  /// Nesting deeper than this is refused (skip() recurses).
  static constexpr int max_depth = 64;

  JsonCursor(std::string_view text, std::string file) : t_(text), file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  std::size_t offset() const { return i_; }
  /// Moves the cursor to byte `offset` of the text.
  void seek(std::size_t offset) { i_ = offset; }

  [[noreturn]] void syntax(const std::string& what) const {
    throw Error(file_, position_of(std::string(t_.substr(0, i_ + 1)), i_ + 1),
                "not valid JSON: syntax error: " + what);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw Error(file_, key, reason);
  }
  /// A key path given as text, or as a callable that makes it (only when an error needs it).
  static const std::string& key_of(const std::string& key) { return key; }
  static std::string key_of(const char* key) { return key; }
  template <class F>
  static std::string key_of(const F& make_key) {
    return make_key();
  }

  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '\t'))
      ++i_;
  }
  /// The kind of the next value (after white space).
  Kind kind() {
    ws();
    if (i_ >= t_.size()) syntax("unexpected end of input");
    switch (t_[i_]) {
      case '{': return Kind::object;
      case '[': return Kind::array;
      case '"': return Kind::string;
      case 't':
      case 'f': return Kind::boolean;
      case 'n': return Kind::null;
      default:
        if (t_[i_] == '-' || (t_[i_] >= '0' && t_[i_] <= '9')) return Kind::number;
        syntax(std::string("unexpected character '") + t_[i_] + "'");
    }
  }
  /// The end of the document: nothing but white space may follow.
  void end() {
    ws();
    if (i_ != t_.size()) syntax("unexpected text after the document");
  }

  /// @brief Reads an object, calling `on_key(key)` with the cursor on each value (which it must
  /// read). `path` names the object in a type error.
  template <class Path, class F>
  void object(const Path& path, F&& on_key) {
    if (kind() != Kind::object) fail(key_of(path), "must be an object");
    ++i_;
    if (peek('}')) return;
    for (;;) {
      if (kind() != Kind::string) syntax("expected a key");
      const std::string key = string_token();
      expect(':');
      on_key(key);
      if (peek('}')) return;
      expect(',');
    }
  }
  /// @brief Reads an array, calling `on_element(index)` with the cursor on each element.
  template <class Path, class F>
  void array(const Path& path, F&& on_element) {
    if (kind() != Kind::array) fail(key_of(path), "must be an array");
    ++i_;
    if (peek(']')) return;
    for (std::size_t k = 0;; ++k) {
      on_element(k);
      if (peek(']')) return;
      expect(',');
    }
  }
  template <class Path>
  std::string string(const Path& path) {
    if (kind() != Kind::string) fail(key_of(path), "must be a string");
    return string_token();
  }
  /// A finite number.
  template <class Path>
  double number(const Path& path) {
    const Number n = number_token(path, "must be a number");
    if (!std::isfinite(n.value)) fail(key_of(path), "must be finite");
    return n.value;
  }
  /// An integer in [0, max] written without fraction or exponent.
  template <class Path>
  std::uint64_t unsigned_integer(const Path& path,
                                 std::uint64_t max = std::numeric_limits<std::uint64_t>::max()) {
    const Number n = number_token(path, "must be an integer >= 0");
    if (!n.integer) fail(key_of(path), "must be an integer >= 0");
    if (n.overflow || n.u > max) fail(key_of(path), "must be <= " + std::to_string(max));
    return n.u;
  }
  /// A JSON true or false.
  template <class Path>
  bool boolean(const Path& path) {
    if (kind() != Kind::boolean) fail(key_of(path), "must be true or false");
    const bool value = t_[i_] == 't';
    literal(value ? "true" : "false");
    return value;
  }
  /// True (and the null read) if the next value is null.
  bool null() {
    if (kind() != Kind::null) return false;
    literal("null");
    return true;
  }
  /// Skips one value and returns its text.
  std::string_view skip(int depth = 0) {
    if (depth > max_depth) syntax("nested deeper than " + std::to_string(max_depth));
    const std::size_t from = (ws(), i_);
    switch (kind()) {
      case Kind::object: object(std::string(), [&](const std::string&) { skip(depth + 1); }); break;
      case Kind::array: array(std::string(), [&](std::size_t) { skip(depth + 1); }); break;
      case Kind::string: string_token(); break;
      case Kind::number: number_token(std::string(), ""); break;
      case Kind::boolean: literal(t_[i_] == 't' ? "true" : "false"); break;
      case Kind::null: literal("null"); break;
    }
    return t_.substr(from, i_ - from);
  }

 private:
  struct Number {
    double value = 0.0;
    bool integer = false;
    bool overflow = false;
    std::uint64_t u = 0;
  };

  bool peek(char c) {
    ws();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!peek(c)) {
      if (i_ >= t_.size()) syntax(std::string("unexpected end of input, expected '") + c + "'");
      syntax(std::string("expected '") + c + "'");
    }
  }
  void literal(std::string_view word) {
    if (t_.substr(i_, word.size()) != word)
      syntax("unexpected character '" + std::string(1, t_[i_]) + "'");
    i_ += word.size();
  }
  static int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  unsigned hex4() {
    if (i_ + 4 > t_.size()) syntax("unexpected end of input in a \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const int d = hex_digit(t_[i_++]);
      if (d < 0) syntax("a \\u escape needs four hex digits");
      v = v * 16 + static_cast<unsigned>(d);
    }
    return v;
  }
  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  // The string at the cursor (on its opening quote), unescaped; valid UTF-8.
  std::string string_token() {
    ++i_;
    std::string out;
    for (;;) {
      if (i_ >= t_.size()) syntax("unexpected end of input in a string");
      const char c = t_[i_];
      if (c == '"') {
        ++i_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) syntax("a control character in a string");
      if (c != '\\') {
        // A run of plain ASCII at once (most strings hold nothing else).
        std::size_t j = i_;
        while (j < t_.size()) {
          const auto u = static_cast<unsigned char>(t_[j]);
          if (u < 0x20 || u >= 0x80 || u == '"' || u == '\\') break;
          ++j;
        }
        if (j > i_) {
          out.append(t_.data() + i_, j - i_);
          i_ = j;
          continue;
        }
        const std::size_t n = utf8_sequence(t_, i_);
        if (n == 0) syntax("a string that is not valid UTF-8");
        out.append(t_.data() + i_, n);
        i_ += n;
        continue;
      }
      if (++i_ >= t_.size()) syntax("unexpected end of input in a string");
      const char e = t_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xDC00 && cp <= 0xDFFF) syntax("a lone low surrogate in a \\u escape");
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (t_.substr(i_, 2) != "\\u") syntax("a lone high surrogate in a \\u escape");
            i_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) syntax("a lone high surrogate in a \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          append_utf8(out, cp);
          break;
        }
        default: syntax(std::string("invalid escape '\\") + e + "'");
      }
    }
  }
  // A number by JSON's grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  template <class Path>
  Number number_token(const Path& path, const char* type_error) {
    if (kind() != Kind::number) fail(key_of(path), type_error);
    const std::size_t from = i_;
    const auto digits = [&] {
      const std::size_t s = i_;
      while (i_ < t_.size() && t_[i_] >= '0' && t_[i_] <= '9') ++i_;
      return i_ - s;
    };
    Number n;
    n.integer = true;
    if (t_[i_] == '-') {
      ++i_;
      n.integer = false;  // not an unsigned integer
    }
    if (i_ < t_.size() && t_[i_] == '0')
      ++i_;
    else if (digits() == 0)
      syntax("a number needs digits");
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      n.integer = false;
      if (digits() == 0) syntax("a number needs digits after '.'");
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      n.integer = false;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (digits() == 0) syntax("a number needs digits in its exponent");
    }
    const char* b = t_.data() + from;
    const char* e = t_.data() + i_;
    const auto r = std::from_chars(b, e, n.value);
    if (r.ec == std::errc::result_out_of_range) {
      // Too large is refused (as infinite); too small is 0 by JSON's meaning.
      const std::string_view text(b, static_cast<std::size_t>(e - b));
      const auto ex = text.find_first_of("eE");
      const bool tiny =
          ex != std::string_view::npos && text.find('-', ex) != std::string_view::npos;
      n.value = tiny ? 0.0 : std::numeric_limits<double>::infinity();
    } else if (r.ec != std::errc() || r.ptr != e) {
      syntax("a number that cannot be read");
    }
    if (n.integer) {
      const auto u = std::from_chars(b, e, n.u);
      n.overflow = u.ec == std::errc::result_out_of_range;
    }
    return n;
  }

  std::string_view t_;
  std::string file_;
  std::size_t i_ = 0;
};

}  // namespace proxemics::io::detail
