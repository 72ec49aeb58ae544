#pragma once
/// @file
/// @brief Umbrella header: every core area of proxemics (not the optional OMPL adapter).

#include <proxemics/constants.hpp>
#include <proxemics/experiment.hpp>
#include <proxemics/fuzzy.hpp>
#include <proxemics/learning.hpp>
#include <proxemics/planning.hpp>
#include <proxemics/social.hpp>
#include <proxemics/version.hpp>
