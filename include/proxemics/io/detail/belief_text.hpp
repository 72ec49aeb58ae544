#pragma once
/// @file
/// @brief The band posterior's weight codes (personal/band_posterior.hpp) as text for the memory
/// file (docs/formats.md, "The memory file", version 3): the distinct codes (a palette), then each
/// hypothesis as its number in the palette in as few bits as the palette needs, the bytes in base64
/// (RFC 4648, no padding). A posterior holds tens to a couple of hundred distinct codes, so a
/// person's 1,155 codes take 5 to 8 bits each instead of a number of up to 20 characters.
///
/// Bytes: LEB128 varints P (the palette's size), the smallest code, then P − 1 rises to the next
/// code (each ≥ 1); then the numbers, b = the bits of P − 1 each (0 for P = 1), least significant
/// bit first, in ⌈hypotheses · b / 8⌉ bytes.

#include <proxemics/personal/band_posterior.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace proxemics::io::detail {

/// Appends `bytes` in base64 (RFC 4648's alphabet, no padding).
inline void append_base64(std::string& out, std::string_view bytes) {
  static constexpr char digits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const std::size_t start = out.size();
  out.resize(start + (bytes.size() * 8 + 5) / 6);
  char* to = out.data() + start;
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {  // three bytes, four digits
    const std::uint32_t v = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16 |
                            std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8 |
                            static_cast<unsigned char>(bytes[i + 2]);
    *to++ = digits[v >> 18];
    *to++ = digits[(v >> 12) & 0x3fu];
    *to++ = digits[(v >> 6) & 0x3fu];
    *to++ = digits[v & 0x3fu];
  }
  if (i < bytes.size()) {  // one or two bytes left: two or three digits
    std::uint32_t v = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8;
    *to++ = digits[v >> 18];
    *to++ = digits[(v >> 12) & 0x3fu];
    if (i + 1 < bytes.size()) *to++ = digits[(v >> 6) & 0x3fu];
  }
}

/// Appends `v` as a LEB128 varint.
inline void append_varint(std::string& bytes, std::uint64_t v) {
  do {
    const auto low = static_cast<unsigned char>(v & 0x7fu);
    v >>= 7;
    bytes += static_cast<char>(v ? (low | 0x80u) : low);
  } while (v);
}

/// The bits of a palette number for a palette of `size` codes.
inline unsigned palette_bits(std::size_t size) {
  unsigned b = 0;
  while ((std::size_t{1} << b) < size) ++b;
  return b;
}

/// Appends `codes` as the text above.
inline void append_belief(std::string& out, const std::vector<personal::WeightCode>& codes) {
  // The palette as a bit set over the codes, a code's number its rank in the set (a prefix count
  // per 64-bit word): no sort, no table as large as the codes.
  constexpr std::size_t words = personal::floor_code / 64 + 1;
  std::array<std::uint64_t, words> used{};
  for (const personal::WeightCode q : codes) {
    // Most codes are in the set already: testing first spares a chain of dependent stores.
    const std::uint64_t bit = std::uint64_t{1} << (q & 63u);
    if (!(used[q >> 6] & bit)) used[q >> 6] |= bit;
  }
  std::array<std::uint32_t, words> before{};
  std::size_t size = 0;
  for (std::size_t w = 0; w < words; ++w) {
    before[w] = static_cast<std::uint32_t>(size);
    size += static_cast<std::size_t>(__builtin_popcountll(used[w]));
  }
  std::string bytes;
  bytes.reserve(16 + 3 * size + codes.size() * 2);
  append_varint(bytes, size);
  std::uint64_t last = 0;
  for (std::size_t w = 0; w < words; ++w)
    for (std::uint64_t m = used[w]; m != 0; m &= m - 1) {
      const std::uint64_t q = 64 * w + static_cast<std::uint64_t>(__builtin_ctzll(m));
      append_varint(bytes, q - last);  // the first code itself, then the rises
      last = q;
    }
  const unsigned b = palette_bits(size);
  std::size_t at = bytes.size();
  bytes.resize(at + (codes.size() * b + 7) / 8);
  std::uint64_t acc = 0;
  unsigned held = 0;
  for (const personal::WeightCode q : codes) {
    const std::uint64_t below = used[q >> 6] & ((std::uint64_t{1} << (q & 63u)) - 1);
    const std::uint64_t k =
        before[q >> 6] + static_cast<std::uint64_t>(__builtin_popcountll(below));
    acc |= k << held;
    held += b;
    for (; held >= 8; held -= 8, acc >>= 8) bytes[at++] = static_cast<char>(acc & 0xffu);
  }
  if (held > 0) bytes[at] = static_cast<char>(acc & 0xffu);
  append_base64(out, bytes);
}

/// @brief The codes of a text, or what is wrong with it (to follow a key in an io::Error).
struct BeliefText {
  std::vector<personal::WeightCode> codes;
  std::string error;  ///< empty when the text is good
};

/// @brief The `hypotheses` codes of `text` (append_belief's output).
inline BeliefText parse_belief(std::string_view text, std::size_t hypotheses) {
  BeliefText r;
  // The value of each base64 digit, 64 for any other character.
  static const std::array<unsigned char, 256> value = [] {
    std::array<unsigned char, 256> v{};
    v.fill(64);
    const std::string_view digits =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (std::size_t i = 0; i < digits.size(); ++i)
      v[static_cast<unsigned char>(digits[i])] = static_cast<unsigned char>(i);
    return v;
  }();
  std::string bytes(text.size() * 6 / 8, '\0');
  std::uint32_t acc = 0;
  int bits = 0;
  std::size_t out = 0;
  for (const char ch : text) {
    const unsigned char v = value[static_cast<unsigned char>(ch)];
    if (v == 64) {
      r.error = "is not base64 (character '" + std::string(1, ch) + "')";
      return r;
    }
    acc = ((acc << 6) | v) & 0xffffu;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes[out++] = static_cast<char>((acc >> bits) & 0xffu);
    }
  }
  std::size_t at = 0;
  const auto varint = [&]() -> std::optional<std::uint64_t> {
    std::uint64_t v = 0;
    for (int shift = 0; at < bytes.size() && shift < 63; shift += 7) {
      const auto c = static_cast<unsigned char>(bytes[at++]);
      v |= std::uint64_t{c & 0x7fu} << shift;
      if (!(c & 0x80u)) return v;
    }
    return std::nullopt;
  };
  const char* const early = "ends early (a truncated or corrupt posterior)";
  const auto size = varint();
  if (!size) return r.error = early, r;
  if (*size == 0 || *size > std::min<std::size_t>(hypotheses, personal::floor_code + 1u))
    return r.error = "has a palette of " + std::to_string(*size) + " codes", r;
  std::vector<personal::WeightCode> palette;
  palette.reserve(static_cast<std::size_t>(*size));
  std::uint64_t code = 0;
  for (std::uint64_t i = 0; i < *size; ++i) {
    const auto step = varint();
    if (!step) return r.error = early, r;
    if (i > 0 && *step == 0) return r.error = "has a palette that does not ascend", r;
    code += *step;
    if (code > personal::floor_code)
      return r.error = "holds a weight code above " + std::to_string(personal::floor_code), r;
    palette.push_back(static_cast<personal::WeightCode>(code));
  }
  const unsigned b = palette_bits(palette.size());
  const std::size_t need = (hypotheses * b + 7) / 8;
  if (bytes.size() - at < need) return r.error = early, r;
  if (bytes.size() - at > need)
    return r.error = "holds more than " + std::to_string(hypotheses) + " weight codes", r;
  r.codes.resize(hypotheses);
  std::uint64_t held_bits = 0;
  unsigned held = 0;
  const std::uint64_t mask = (std::uint64_t{1} << b) - 1;
  for (std::size_t h = 0; h < hypotheses; ++h) {
    while (held < b) {
      held_bits |= std::uint64_t{static_cast<unsigned char>(bytes[at++])} << held;
      held += 8;
    }
    const std::uint64_t k = held_bits & mask;
    held_bits >>= b;
    held -= b;
    if (k >= palette.size())
      return r.error = "holds a number beyond its palette of " + std::to_string(palette.size()) +
                       " codes",
             r;
    r.codes[h] = palette[static_cast<std::size_t>(k)];
  }
  return r;
}

}  // namespace proxemics::io::detail
