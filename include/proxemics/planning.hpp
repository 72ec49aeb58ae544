#pragma once
/// @file
/// @brief Umbrella header of the planning area: cost-field concepts, T-RRT, path costs,
/// shortcuts, and the visit-order optimizer.

#include <proxemics/planning/bitrrt.hpp>
#include <proxemics/planning/cost_field.hpp>
#include <proxemics/planning/grid_cost_field.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/shortcut.hpp>
#include <proxemics/planning/trrt.hpp>
#include <proxemics/planning/trrt_settings.hpp>
#include <proxemics/planning/visit_order.hpp>
