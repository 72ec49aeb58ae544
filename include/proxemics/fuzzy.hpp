#pragma once
/// @file
/// @brief The fuzzy area: membership functions, norms, hedges, defuzzifiers, the Mamdani engines
/// (compile-time and run-time), the rule-text parser and the FLL reader.

#include <proxemics/fuzzy/defuzzifiers.hpp>
#include <proxemics/fuzzy/fll.hpp>
#include <proxemics/fuzzy/hedges.hpp>
#include <proxemics/fuzzy/membership.hpp>
#include <proxemics/fuzzy/norms.hpp>
#include <proxemics/fuzzy/rule_parser.hpp>
#include <proxemics/fuzzy/runtime_engine.hpp>
#include <proxemics/fuzzy/static_engine.hpp>
