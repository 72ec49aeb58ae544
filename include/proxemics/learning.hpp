#pragma once
/// @file
/// @brief The learning area: Q tables, greedy and ε-greedy policies, R-learning and Q-learning,
/// the Environment concept and driver loop, grid state spaces and their action sets, and exact
/// tabular MDP solvers. Knows nothing of people or fuzzy sets.

#include <proxemics/learning/environment.hpp>
#include <proxemics/learning/grid_space.hpp>
#include <proxemics/learning/mdp.hpp>
#include <proxemics/learning/policies.hpp>
#include <proxemics/learning/q_learning.hpp>
#include <proxemics/learning/q_table.hpp>
#include <proxemics/learning/r_learning.hpp>
