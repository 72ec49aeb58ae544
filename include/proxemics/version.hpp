#pragma once
/// @file
/// @brief The library version, defined once here and parsed by CMake.

#define PROXEMICS_VERSION_MAJOR 0
#define PROXEMICS_VERSION_MINOR 1
#define PROXEMICS_VERSION_PATCH 0

namespace proxemics {
/// @brief The version as "major.minor.patch".
inline constexpr const char* version_string = "0.1.0";
}  // namespace proxemics
