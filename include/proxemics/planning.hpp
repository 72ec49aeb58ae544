#pragma once
/// @file
/// @brief The planning area.

#include <proxemics/planning/visit_order.hpp>
