#pragma once
/// @file
/// @brief Where the robot goes to interact with a person (docs/reproduction.md, The protocol): a goal on the ray
/// θ_i ± side angle at the distance where the robot's ESTIMATED f_i falls to the private level.

#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/tour.hpp>

#include <cmath>

namespace proxemics::experiment {

/// @brief Unit direction of the approach ray of a person facing `facing` (radians), `side` = ±1.
inline Point approach_direction(double facing, int side, const VisitParameters& v) {
  const double kPi = 3.14159265358979323846;
  const double a = facing + side * v.side_angle_deg * kPi / 180.0;
  return Point(std::cos(a), std::sin(a));
}

/// @brief Distance along `direction` from `origin` at which `f_est` falls to `level`, by bisection
/// on [0, max_distance] (f_est decreasing along the ray, as every Gaussian private area is).
/// Returns max_distance when f_est is still above the level there, 0 when already below at the origin.
/// @tparam PersonField callable `double(const Point&)`.
template <class PersonField>
double level_distance(const PersonField& f_est, const Point& origin, const Point& direction, double level,
                      double max_distance) {
  if (static_cast<double>(f_est(Point(origin + direction * max_distance))) > level) return max_distance;
  if (static_cast<double>(f_est(origin)) <= level) return 0.0;
  double lo = 0.0, hi = max_distance;  // f(lo) > level ≥ f(hi)
  for (int it = 0; it < 80 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (static_cast<double>(f_est(Point(origin + direction * mid))) > level) lo = mid; else hi = mid;
  }
  return hi;  // on or just outside the level set: never an intrusion by construction
}

/// @brief The approach to person `person` at `position` facing `facing` from side `side`:
/// pre-approach point on the ray at the visit distance, goal on the estimated private boundary.
template <class PersonField>
Approach make_approach(const PersonField& f_est, std::size_t person, const Point& position, double facing,
                       int side, const VisitParameters& v, double private_level) {
  const Point u = approach_direction(facing, side, v);
  Approach a;
  a.person = person;
  a.side = side;
  a.pre_approach = position + u * v.pre_approach_distance;
  a.goal = position + u * level_distance(f_est, position, u, private_level, v.pre_approach_distance);
  return a;
}

}  // namespace proxemics::experiment
