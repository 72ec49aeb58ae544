#pragma once
/// @file
/// @brief Gender, one of a person's social factors (paper Eq. 5), on its own so that
/// `person.hpp` needs no fuzzy engine.

namespace proxemics::social {

/// @brief Crisp gender input, Eq. 5: M → 0, Fe → 1.
enum class Gender { male, female };

}  // namespace proxemics::social
