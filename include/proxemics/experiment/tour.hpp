#pragma once
/// @file
/// @brief What the robot executed in one iteration: the visits and the whole path.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace proxemics::experiment {

using Point = Eigen::Vector2d;  ///< world coordinates, metres
using Polyline = std::vector<Point>;

/// @brief Which of a person's two pre-approach rays θ_i ± side angle (docs/model.md, Experiment
/// protocol): `left` is counter-clockwise from the facing (θ_i + side angle, the sense of
/// social::Side::left), `right` clockwise (θ_i − side angle). The only representation of a side in
/// experiment/: social::Side names fixed compass sides, this one follows visit.side_angle_deg.
/// Its angle sign is side_sign, its slot in SideCandidates side_index.
enum class ApproachSide : std::uint8_t { left = 0, right = 1 };

/// @brief The sign of the side angle: +1 for left, −1 for right.
constexpr double side_sign(ApproachSide side) noexcept {
  return side == ApproachSide::left ? 1.0 : -1.0;
}
/// @brief The slot of a side in a pair indexed by side (left 0, right 1).
constexpr std::size_t side_index(ApproachSide side) noexcept {
  return static_cast<std::size_t>(side);
}

/// @brief One visit: the straight final approach from the pre-approach point to the goal.
struct Approach {
  std::size_t person = 0;                  ///< index into the scenario's people
  ApproachSide side = ApproachSide::left;  ///< the ray the robot comes in on
  Point pre_approach = Point::Zero();
  Point goal = Point::Zero();  ///< on the robot's estimated private-area boundary
};

/// @brief A leg planned between two pre-approach points (what a LegPlanner returns).
struct LegResult {
  Polyline path;        ///< from → … → to (or as far as the planner came)
  bool reached = true;  ///< the path ends at `to`
};

/// @brief A tour: the visits in order and the executed path (legs, approaches and departures).
struct Tour {
  std::vector<Approach> approaches;  ///< in visiting order
  Polyline path;             ///< start → pre-approach → goal → pre-approach → … (metres)
  bool legs_reached = true;  ///< false if a planned leg ended short of its pre-approach point
};

}  // namespace proxemics::experiment
