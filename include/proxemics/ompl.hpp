#pragma once
/// @file
/// @brief Umbrella header of the optional OMPL adapter (target `proxemics::ompl`): proxemics cost
/// fields and validity checkers as OMPL objectives and checkers, and a SimpleSetup helper.
///
/// Not included from proxemics/proxemics.hpp: it needs OMPL. See docs/ompl.md.

#include <proxemics/ompl/objective.hpp>
#include <proxemics/ompl/setup.hpp>
#include <proxemics/ompl/validity.hpp>
