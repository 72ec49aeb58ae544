#pragma once
/// @file
/// @brief Where the robot goes to interact with a person (docs/model.md, Experiment protocol): a
/// goal on the ray θ_i ± side angle at the distance where the robot's ESTIMATED f_i falls to the
/// private level.

#include <proxemics/constants.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/field.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace proxemics::experiment {

/// @brief The angle of the approach ray from `side` relative to the person's facing, radians:
/// ± visit.side_angle_deg (the one place the side's sign and the degrees become an angle).
inline double approach_angle(ApproachSide side, const VisitParameters& v) {
  return side_sign(side) * v.side_angle_deg * pi / 180.0;
}

/// @brief Unit direction of the approach ray from `side` of a person facing `facing` (radians).
inline Point approach_direction(double facing, ApproachSide side, const VisitParameters& v) {
  const double a = facing + approach_angle(side, v);
  return Point(std::cos(a), std::sin(a));
}

/// @brief The approach to person `person` of the estimated field `f_est` from `side`: the
/// pre-approach point on the ray θ_i ± side angle at the visit distance, and the goal where the
/// estimated f_i falls to `private_level` on that ray (closed form, social::level_set_distance),
/// never beyond the pre-approach point.
inline Approach make_approach(const social::SocialField<double>& f_est, std::size_t person,
                              ApproachSide side, const VisitParameters& v, double private_level) {
  const social::Person<double>& p = f_est.people().at(person);
  const Point u = approach_direction(p.facing, side, v);
  Approach a;
  a.person = person;
  a.side = side;
  a.pre_approach = p.position + u * v.pre_approach_distance;
  const double d =
      social::level_set_distance(f_est, person, approach_angle(side, v), private_level);
  a.goal = p.position + u * std::min(d, v.pre_approach_distance);
  return a;
}

}  // namespace proxemics::experiment
