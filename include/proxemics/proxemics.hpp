#pragma once
/// @file
/// @brief Umbrella header of the library's core areas: fuzzy, social, planning, learning.
///
/// What is built on them has a header of its own, so that a program pays to compile only what it
/// uses: the personal memory (`proxemics/personal.hpp`), the paper's experiment
/// (`proxemics/experiment.hpp`), and the optional components `proxemics/io/…` (nlohmann-json) and
/// `proxemics/ompl.hpp` (OMPL).

#include <proxemics/constants.hpp>
#include <proxemics/fuzzy.hpp>
#include <proxemics/learning.hpp>
#include <proxemics/planning.hpp>
#include <proxemics/social.hpp>
#include <proxemics/version.hpp>
