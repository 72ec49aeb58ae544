#pragma once
/// @file
/// @brief The band posterior's weight codes (personal/band_posterior.hpp) as text for the memory
/// file (docs/formats.md, "The memory file", version 3): runs of equal codes, each as two LEB128
/// varints (the run's length, then the code), the bytes in base64 (RFC 4648, no padding). A
/// learned posterior is mostly long runs (hypotheses at the floor, the states of one node), so a
/// person's 1,155 codes take tens to hundreds of characters instead of kilobytes of numbers.

#include <proxemics/personal/band_posterior.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace proxemics::io::detail {

inline constexpr char base64_digits[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Appends `codes` as the text above.
inline void append_belief(std::string& out, const std::vector<personal::WeightCode>& codes) {
  std::string bytes;
  const auto varint = [&bytes](std::uint64_t v) {
    do {
      const auto low = static_cast<unsigned char>(v & 0x7fu);
      v >>= 7;
      bytes += static_cast<char>(v ? (low | 0x80u) : low);
    } while (v);
  };
  for (std::size_t i = 0; i < codes.size();) {
    std::size_t j = i + 1;
    while (j < codes.size() && codes[j] == codes[i]) ++j;
    varint(j - i);
    varint(codes[i]);
    i = j;
  }
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char ch : bytes) {
    acc = (acc << 8) | static_cast<unsigned char>(ch);
    bits += 8;
    while (bits >= 6) {
      bits -= 6;
      out += base64_digits[(acc >> bits) & 0x3fu];
    }
  }
  if (bits > 0) out += base64_digits[(acc << (6 - bits)) & 0x3fu];
}

/// @brief The `hypotheses` codes of `text`, or what is wrong with it (a complete sentence
/// fragment for an io::Error: "is not base64 ...").
struct BeliefText {
  std::vector<personal::WeightCode> codes;
  std::string error;  ///< empty when the text is good
};

inline BeliefText parse_belief(std::string_view text, std::size_t hypotheses) {
  BeliefText r;
  std::string bytes;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char ch : text) {
    int v = -1;
    if (ch >= 'A' && ch <= 'Z') v = ch - 'A';
    if (ch >= 'a' && ch <= 'z') v = ch - 'a' + 26;
    if (ch >= '0' && ch <= '9') v = ch - '0' + 52;
    if (ch == '+') v = 62;
    if (ch == '/') v = 63;
    if (v < 0) {
      r.error = "is not base64 (character '" + std::string(1, ch) + "')";
      return r;
    }
    acc = ((acc << 6) | static_cast<std::uint32_t>(v)) & 0xffffffu;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes += static_cast<char>((acc >> bits) & 0xffu);
    }
  }
  std::size_t at = 0;
  const auto varint = [&]() -> std::optional<std::uint64_t> {
    std::uint64_t v = 0;
    for (int shift = 0; at < bytes.size() && shift < 63; shift += 7) {
      const auto b = static_cast<unsigned char>(bytes[at++]);
      v |= std::uint64_t{b & 0x7fu} << shift;
      if (!(b & 0x80u)) return v;
    }
    return std::nullopt;
  };
  r.codes.reserve(hypotheses);
  while (at < bytes.size()) {
    const auto run = varint();
    const auto code = run ? varint() : std::nullopt;
    if (!code) {
      r.error = "ends inside a run (a truncated or corrupt posterior)";
      return r;
    }
    if (*run == 0 || *run > hypotheses - r.codes.size()) {
      r.error = "holds more than " + std::to_string(hypotheses) + " weight codes";
      return r;
    }
    if (*code > personal::floor_code) {
      r.error = "holds a weight code above " + std::to_string(personal::floor_code);
      return r;
    }
    r.codes.insert(r.codes.end(), static_cast<std::size_t>(*run),
                   static_cast<personal::WeightCode>(*code));
  }
  if (r.codes.size() != hypotheses)
    r.error = "holds " + std::to_string(r.codes.size()) + " weight codes, not " +
              std::to_string(hypotheses);
  return r;
}

}  // namespace proxemics::io::detail
