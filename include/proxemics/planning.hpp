#pragma once
/// @file
/// @brief Umbrella header of the planning area: cost-field concepts, T-RRT, path costs, shortcuts.

#include <proxemics/planning/cost_field.hpp>
