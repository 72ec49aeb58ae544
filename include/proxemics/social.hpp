#pragma once
/// @file
/// @brief Umbrella header of the social area: people, the fuzzy social-relationship model
/// (Eq. 5–8), the social force field (Eq. 1–4, 9), grids, boundaries and map export.

#include <proxemics/social/boundary.hpp>
#include <proxemics/social/export.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/gender.hpp>
#include <proxemics/social/grid.hpp>
#include <proxemics/social/person.hpp>
#include <proxemics/social/relationship_model.hpp>
#include <proxemics/social/spreads.hpp>
