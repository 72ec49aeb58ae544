#pragma once
/// @file
/// @brief Gender, the crisp first input of the relationship model (Eq. 5).
///
/// Temporary home: the relationship model header declares this enum; this file goes away when
/// that header is available.

namespace proxemics::social {

/// @brief A person's gender as the relationship model reads it (Eq. 5: M → 0, Fe → 1).
enum class Gender { male, female };

}  // namespace proxemics::social
