#pragma once
/// @file
/// @brief Personal proxemics: a memory of people that learns, person by person, how close the
/// robot may come (docs/model.md, "Personal proxemics").

#include <proxemics/personal/approach_learner.hpp>
#include <proxemics/personal/band_posterior.hpp>
#include <proxemics/personal/means_lattice.hpp>
#include <proxemics/personal/memory.hpp>
#include <proxemics/personal/signals.hpp>
