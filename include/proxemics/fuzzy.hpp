#pragma once
/// @file
/// @brief The fuzzy area: membership functions, norms, hedges, defuzzifiers and the Mamdani engines.

#include <proxemics/fuzzy/defuzzifiers.hpp>
#include <proxemics/fuzzy/hedges.hpp>
#include <proxemics/fuzzy/membership.hpp>
#include <proxemics/fuzzy/norms.hpp>
#include <proxemics/fuzzy/static_engine.hpp>
