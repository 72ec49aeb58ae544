#pragma once
/// @file
/// @brief Gender, one of a person's social factors (paper Eq. 5), on its own so that
/// `person.hpp` needs no fuzzy engine; and the one parser and printer of its spellings.

#include <cstddef>
#include <optional>
#include <string_view>

namespace proxemics::social {

/// @brief Crisp gender input, Eq. 5: M → 0, Fe → 1.
enum class Gender { male, female };

/// @brief The gender a text names, in any of the spellings the project reads, any ASCII case:
/// "male" / "female" (the memory file), "M" / "Fe" (the paper, scenario files), "m" / "f" (ROS
/// people tags). Nothing for anything else (including an empty text).
inline std::optional<Gender> parse_gender(std::string_view text) {
  const auto is = [&](std::string_view word) {
    if (text.size() != word.size()) return false;
    for (std::size_t i = 0; i < word.size(); ++i) {
      const char c =
          text[i] >= 'A' && text[i] <= 'Z' ? static_cast<char>(text[i] - 'A' + 'a') : text[i];
      if (c != word[i]) return false;
    }
    return true;
  };
  if (is("male") || is("m")) return Gender::male;
  if (is("female") || is("f") || is("fe")) return Gender::female;
  return std::nullopt;
}

/// @brief "male" or "female": how files written by the project spell a gender.
inline const char* gender_name(Gender g) { return g == Gender::male ? "male" : "female"; }

}  // namespace proxemics::social
