#pragma once
/// @file
/// @brief Readers for ROS map_server occupancy maps: the YAML metadata file and its PGM image
/// (P2 text or P5 binary). Standard library only. Every error is an io::Error naming the file,
/// the place (key "line 3, resolution", or the pixel) and the reason.

#include <proxemics/io/detail/text_file.hpp>
#include <proxemics/io/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace proxemics::io {

/// @brief Sizes checked before anything is allocated, so that a header claiming a huge image
/// gives an error stating the limit instead of std::bad_alloc.
struct MapLimits {
  std::size_t max_side = 100000;     ///< largest width or height, in pixels
  std::size_t max_cells = 25000000;  ///< largest width × height (25 M cells: 200 MB of doubles)
};

/// @brief A PGM image: pixels row by row, the top image row first.
struct PgmImage {
  std::size_t width = 0;
  std::size_t height = 0;
  unsigned maxval = 0;                ///< 1 … 65535; every pixel is ≤ maxval
  std::vector<std::uint16_t> pixels;  ///< width × height values, row-major, top row first
  /// @brief The pixel at image row `row` (0 = top) and column `col`.
  unsigned at(std::size_t row, std::size_t col) const { return pixels[row * width + col]; }
};

/// @brief The keys of a map_server YAML file that the reader understands.
struct MapMetadata {
  std::string image;        ///< the PGM file, as written (relative to the YAML file's folder)
  double resolution = 0.0;  ///< metres per pixel, finite and > 0
  double origin_x = 0.0;    ///< the lower-left pixel's corner [m]
  double origin_y = 0.0;
  double origin_yaw = 0.0;  ///< [rad]; read, checked finite; callers decide whether to accept ≠ 0
  bool negate = false;      ///< white is occupied instead of black
  double occupied_thresh = 0.65;  ///< occupancy above this is an obstacle; in [0, 1]
  double free_thresh = 0.196;     ///< occupancy below this is free; in [0, 1], < occupied_thresh
};

namespace detail {

/// @brief Throws the Error of `file` at `line` (0: none) for `key` (may be empty).
[[noreturn]] inline void map_fail(const std::string& file, std::size_t line, const std::string& key,
                                  const std::string& reason) {
  throw Error(file, place(line, 0, key), reason);
}

/// @brief The whole text as a finite number (std::strtod in the "C" locale's format).
inline bool parse_finite(const std::string& text, double& value) {
  if (text.empty() || text.find_first_of(" \t\r\n") != std::string::npos) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

/// @brief The whole text as a non-negative decimal integer ≤ max.
inline bool parse_count(std::string_view text, unsigned long long max, unsigned long long& value) {
  if (text.empty() || text.size() > 20) return false;
  value = 0;
  for (const char ch : text) {
    if (ch < '0' || ch > '9') return false;
    const auto digit = static_cast<unsigned long long>(ch - '0');
    if (digit > max || value > (max - digit) / 10) return false;  // value·10 + digit > max
    value = value * 10 + digit;
  }
  return true;
}

/// The largest map file read: a P2 image of limits.max_cells pixels of "65535 ", and a header.
inline std::size_t map_file_cap(const MapLimits& limits) {
  return 6 * limits.max_cells + (std::size_t(1) << 20);
}

inline std::string quoted(std::string_view s) {
  constexpr std::size_t shown = 40;
  std::string out = "'";
  out.append(s.substr(0, shown));
  if (s.size() > shown) out += "...";
  return out + "'";
}

/// @brief Whitespace-separated tokens of a PGM header with '#' comments, counting lines.
class PgmTokens {
 public:
  PgmTokens(std::string_view data, const std::string& name) : data_(data), name_(name) {}

  /// @brief The next token; `line` is the line it starts on.
  std::string_view next(const char* key) {
    for (;;) {
      while (pos_ < data_.size() && is_space(data_[pos_])) {
        if (data_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (pos_ >= data_.size()) map_fail(name_, line_, key, "missing: the file ends early");
      if (data_[pos_] != '#') break;
      while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
    }
    const std::size_t begin = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_]) && data_[pos_] != '#') ++pos_;
    return data_.substr(begin, pos_ - begin);
  }

  /// @brief The next token as an integer in [min, max].
  unsigned long long count(const char* key, unsigned long long min, unsigned long long max) {
    const std::string_view t = next(key);
    unsigned long long v = 0;
    if (!parse_count(t, max, v) || v < min)
      map_fail(name_, line_, key,
               "must be an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                   ", got " + quoted(t));
    return v;
  }

  std::size_t line() const noexcept { return line_; }
  std::size_t position() const noexcept { return pos_; }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  std::string_view data_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

inline std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

}  // namespace detail

/// @brief Parses a PGM image (P2 or P5; a 16-bit P5 is big-endian, as the format says).
/// @param data the file's bytes.
/// @param name the file name, for messages.
/// @throws io::Error (key "line L, <key>") for a malformed header, a size
/// above `limits` (checked before allocating), truncated data or a pixel above maxval.
inline PgmImage parse_pgm(std::string_view data, const std::string& name,
                          const MapLimits& limits = {}) {
  detail::PgmTokens tokens(data, name);
  const std::string_view magic = tokens.next("magic number");
  if (magic != "P2" && magic != "P5")
    detail::map_fail(name, tokens.line(), "magic number",
                     "must be P2 or P5 (a PGM image), got " + detail::quoted(magic));
  const bool binary = magic == "P5";
  PgmImage img;
  img.width = static_cast<std::size_t>(tokens.count("width", 1, limits.max_side));
  img.height = static_cast<std::size_t>(tokens.count("height", 1, limits.max_side));
  if (img.width > limits.max_cells / img.height)
    detail::map_fail(name, tokens.line(), "size",
                     std::to_string(img.width) + " x " + std::to_string(img.height) +
                         " pixels exceeds the limit of " + std::to_string(limits.max_cells) +
                         " cells");
  img.maxval = static_cast<unsigned>(tokens.count("maxval", 1, 65535));
  const std::size_t cells = img.width * img.height;
  const auto pixel_key = [&](std::size_t i) {
    return "pixel (row " + std::to_string(i / img.width) + ", column " +
           std::to_string(i % img.width) + ")";
  };
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    const std::size_t start = tokens.position() + 1;
    const std::size_t bytes = img.maxval > 255 ? 2 : 1;
    if (start > data.size() || (data.size() - start) / bytes < cells)
      detail::map_fail(name, tokens.line(), "pixels",
                       "truncated: the header claims " + std::to_string(cells) + " pixels of " +
                           std::to_string(bytes) + " byte(s), the file holds " +
                           std::to_string(start > data.size() ? 0 : data.size() - start) +
                           " bytes after it");
    img.pixels.resize(cells);
    const auto* raster = reinterpret_cast<const unsigned char*>(data.data() + start);
    for (std::size_t i = 0; i < cells; ++i) {
      const unsigned v =
          bytes == 2 ? (unsigned{raster[2 * i]} << 8) | raster[2 * i + 1] : unsigned{raster[i]};
      if (v > img.maxval)
        detail::map_fail(name, 0, pixel_key(i),
                         std::to_string(v) + " is above maxval " + std::to_string(img.maxval));
      img.pixels[i] = static_cast<std::uint16_t>(v);
    }
  } else {
    img.pixels.resize(cells);
    for (std::size_t i = 0; i < cells; ++i) {
      const std::string_view t = tokens.next("pixels");
      unsigned long long v = 0;
      if (!detail::parse_count(t, img.maxval, v))
        detail::map_fail(name, tokens.line(), pixel_key(i),
                         "must be an integer from 0 to maxval " + std::to_string(img.maxval) +
                             ", got " + detail::quoted(t));
      img.pixels[i] = static_cast<std::uint16_t>(v);
    }
  }
  return img;
}

/// @brief Reads a PGM file (see parse_pgm()).
inline PgmImage read_pgm(const std::string& path, const MapLimits& limits = {}) {
  return parse_pgm(detail::read_text(path, detail::map_file_cap(limits)), path, limits);
}

/// @brief Parses a map_server YAML file: one "key: value" per line, '#' comments.
///
/// Keys: image and resolution (required), origin ([x, y, yaw], required), negate (0 or 1),
/// occupied_thresh and free_thresh (in [0, 1], free < occupied), mode (trinary or scale: the
/// cost is the occupancy either way). Duplicate and unknown keys are errors.
/// @throws io::Error (key "line L, <key>").
inline MapMetadata parse_map_yaml(std::string_view text, const std::string& name) {
  MapMetadata m;
  std::set<std::string> seen;
  std::size_t line_number = 0;
  std::size_t thresh_line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    // A comment starts at '#' at the line's start or after a blank (YAML), outside quotes.
    char quote = 0;
    for (std::size_t k = 0; k < line.size(); ++k) {
      if (quote != 0) {
        if (line[k] == quote) quote = 0;
      } else if (line[k] == '"' || line[k] == '\'') {
        quote = line[k];
      } else if (line[k] == '#' && (k == 0 || line[k - 1] == ' ' || line[k - 1] == '\t')) {
        line = line.substr(0, k);
        break;
      }
    }
    if (detail::trim(line).empty()) continue;
    const auto colon = line.find(':');
    if (colon == std::string_view::npos)
      detail::map_fail(name, line_number, "",
                       "expected 'key: value', got " + detail::quoted(detail::trim(line)));
    const std::string key = detail::trim(line.substr(0, colon));
    std::string value = detail::trim(line.substr(colon + 1));
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
        value.back() == value.front())
      value = value.substr(1, value.size() - 2);
    const auto fail = [&](const std::string& reason) {
      detail::map_fail(name, line_number, key, reason);
    };
    if (!seen.insert(key).second) fail("given twice");
    const auto number = [&](const std::string& text_value, const char* what) {
      double v = 0.0;
      if (!detail::parse_finite(text_value, v))
        fail(std::string("must be ") + what + ", got " + detail::quoted(text_value));
      return v;
    };
    if (key == "image") {
      if (value.empty()) fail("must name the PGM file, got an empty value");
      m.image = value;
    } else if (key == "resolution") {
      m.resolution = number(value, "a finite number > 0");
      if (!(m.resolution > 0.0)) fail("must be a finite number > 0, got " + detail::quoted(value));
    } else if (key == "origin") {
      if (value.size() < 2 || value.front() != '[' || value.back() != ']')
        fail("must be [x, y, yaw], got " + detail::quoted(value));
      std::vector<std::string> parts;
      std::string part;
      for (const char ch : value.substr(1, value.size() - 2)) {
        if (ch == ',') {
          parts.push_back(detail::trim(part));
          part.clear();
        } else {
          part += ch;
        }
      }
      parts.push_back(detail::trim(part));
      if (parts.size() != 3)
        fail("must be [x, y, yaw] (three numbers), got " + detail::quoted(value));
      m.origin_x = number(parts[0], "[x, y, yaw] with finite numbers");
      m.origin_y = number(parts[1], "[x, y, yaw] with finite numbers");
      m.origin_yaw = number(parts[2], "[x, y, yaw] with finite numbers");
    } else if (key == "negate") {
      if (value == "0" || value == "false")
        m.negate = false;
      else if (value == "1" || value == "true")
        m.negate = true;
      else
        fail("must be 0 or 1, got " + detail::quoted(value));
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      const double v = number(value, "a number in [0, 1]");
      if (!(v >= 0.0 && v <= 1.0)) fail("must be a number in [0, 1], got " + detail::quoted(value));
      (key == "occupied_thresh" ? m.occupied_thresh : m.free_thresh) = v;
      thresh_line = line_number;
    } else if (key == "mode") {
      if (value != "trinary" && value != "scale")
        fail("must be trinary or scale (raw is not supported), got " + detail::quoted(value));
    } else {
      fail(
          "unknown key (known: image, resolution, origin, negate, occupied_thresh, free_thresh, "
          "mode)");
    }
  }
  for (const char* required : {"image", "resolution", "origin"})
    if (seen.count(required) == 0) detail::map_fail(name, 0, required, "missing (required)");
  if (!(m.free_thresh < m.occupied_thresh))
    detail::map_fail(name, thresh_line, "free_thresh",
                     "must be below occupied_thresh, got free_thresh " +
                         std::to_string(m.free_thresh) + " and occupied_thresh " +
                         std::to_string(m.occupied_thresh));
  return m;
}

/// @brief Reads a map_server YAML file (see parse_map_yaml()).
inline MapMetadata read_map_yaml(const std::string& path) {
  return parse_map_yaml(detail::read_text(path, std::size_t(1) << 20), path);
}

/// @brief A map_server map: its metadata and image.
///
/// A pixel v has occupancy p = (maxval − v) / maxval (v / maxval with negate). Cells with
/// p > occupied_thresh are obstacles; every other cell costs p. Grid row 0 is the image's
/// bottom row, at y = origin_y (map_server's convention).
struct OccupancyMap {
  MapMetadata metadata;
  std::string image_path;  ///< the PGM file as opened
  PgmImage image;

  std::size_t rows() const noexcept { return image.height; }
  std::size_t cols() const noexcept { return image.width; }
  /// @brief The occupancy p of grid cell (row k from the bottom, column j).
  double occupancy(std::size_t k, std::size_t j) const {
    const double v = image.at(image.height - 1 - k, j);
    const double maxval = image.maxval;
    return metadata.negate ? v / maxval : (maxval - v) / maxval;
  }
  /// @brief Writes the cost of every cell, row-major from the bottom row, to out[0 … rows·cols):
  /// p, or NaN for an obstacle.
  void write_costs(double* out) const {
    for (std::size_t k = 0; k < rows(); ++k)
      for (std::size_t j = 0; j < cols(); ++j) {
        const double p = occupancy(k, j);
        *out++ = p > metadata.occupied_thresh ? std::numeric_limits<double>::quiet_NaN() : p;
      }
  }
};

/// @brief Reads a map_server map: the YAML file, then its image (a relative image path is taken
/// from the YAML file's folder).
/// @throws io::Error naming the file, the line and the key.
inline OccupancyMap read_occupancy_map(const std::string& yaml_path, const MapLimits& limits = {}) {
  OccupancyMap map;
  map.metadata = read_map_yaml(yaml_path);
  map.image_path = map.metadata.image;
  if (map.image_path.front() != '/') {
    const auto slash = yaml_path.find_last_of('/');
    if (slash != std::string::npos)
      map.image_path = yaml_path.substr(0, slash + 1) + map.image_path;
  }
  map.image = read_pgm(map.image_path, limits);
  return map;
}

}  // namespace proxemics::io
