#pragma once
/// @file
/// @brief What the robot executed in one iteration: the visits and the whole path.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace proxemics::experiment {

using Point = Eigen::Vector2d;  ///< world coordinates, metres
using Polyline = std::vector<Point>;

/// @brief One visit: the straight final approach from the pre-approach point to the goal.
struct Approach {
  std::size_t person = 0;  ///< index into the scenario's people
  int side = +1;           ///< +1: ray θ_i + side angle, −1: θ_i − side angle
  Point pre_approach = Point::Zero();
  Point goal = Point::Zero();  ///< on the robot's estimated private-area boundary
};

/// @brief A tour: the visits in order and the executed path (legs, approaches and departures).
struct Tour {
  std::vector<Approach> approaches;  ///< in visiting order
  Polyline path;                     ///< start → pre-approach → goal → pre-approach → … (metres)
  bool legs_reached = true;          ///< false if a planned leg ended short of its pre-approach point
};

}  // namespace proxemics::experiment
