#pragma once
/// @file
/// @brief A person's private-area boundary B_p and quality-interaction boundary B_i: level sets
/// of f_i (Eq. 2) at two thresholds, as closed polygons; and the approach pose from which a
/// robot interacts with a person from a given side.
///
/// Along a direction at angle α from the facing θ_i, f_i = A exp(−ρ² (k cos²α + k_si sin²α))
/// (Eq. 2, 4, 9) with k = 1/(2σ_front²) if cos α > 0 else 1/(2σ_f0²), so the level set f_i = τ
/// lies at ρ(α) = √(ln(A/τ) / (k cos²α + k_si sin²α)): exact, no root finding.

#include <proxemics/constants.hpp>
#include <proxemics/social/field.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace proxemics::social {

/// @brief The default exponents of the boundaries (docs/model.md): B_p at f_i = e⁻² (ρ = 2σ along
/// each axis when A = 1), B_i at f_i = e⁻³ (ρ = √6 σ).
inline constexpr double private_area_exponent = 2.0;
inline constexpr double interaction_exponent = 3.0;

/// @brief The level f_i = exp(−exponent) of a boundary given by its exponent: the one definition
/// of the boundary levels (BoundaryThresholds, experiment::FeedbackParameters).
template <class T>
T boundary_level(T exponent) {
  using std::exp;
  return exp(-exponent);
}

/// @brief The thresholds of f_i that define the boundaries (absolute values of f_i): the private
/// area inside B_p, the quality-interaction band between B_p and B_i.
template <class T = double>
struct BoundaryThresholds {
  T private_area = boundary_level(T(private_area_exponent));  ///< e⁻²; must lie in (0, A).
  T interaction = boundary_level(T(interaction_exponent));    ///< e⁻³; must lie in (0, A).
};

/// @brief A side of a person, relative to their facing (left = counter-clockwise).
enum class Side { front, front_left, left, back_left, back, back_right, right, front_right };

/// @brief The angle of a side relative to the facing, radians (front 0, left π/2, …).
template <class T = double>
T side_angle(Side side) {
  const T quarter = pi_v<T> / T(4);
  switch (side) {
    case Side::front: return T(0);
    case Side::front_left: return quarter;
    case Side::left: return T(2) * quarter;
    case Side::back_left: return T(3) * quarter;
    case Side::back: return T(4) * quarter;
    case Side::back_right: return T(-3) * quarter;
    case Side::right: return T(-2) * quarter;
    case Side::front_right: return -quarter;
  }
  detail::fail("side_angle", "unknown side", static_cast<int>(side));
}

/// @brief A planar pose: position (metres) and heading (radians, from the world x axis).
template <class T = double>
struct Pose2 {
  Eigen::Matrix<T, 2, 1> position;
  T heading;
};

namespace detail {

template <class T>
T level_of(const SocialField<T>& field, T threshold, const char* who) {
  const T amplitude = field.parameters().amplitude;
  if (!(threshold > T(0) && threshold < amplitude))
    fail(who, "'threshold' must lie in (0, amplitude = " + format_value(amplitude) + ")",
         threshold);
  using std::log;
  return log(amplitude / threshold);
}

// ρ along the person-frame direction (ca, sa) = (cos α, sin α).
template <class T>
T ray_distance(const PersonTerms<T>& t, T level, T ca, T sa) {
  using std::sqrt;
  const T k = ca > T(0) ? t.k_front : t.k_behind;
  return sqrt(level / (k * ca * ca + t.k_lateral * sa * sa));
}

template <class T>
Eigen::Matrix<T, 2, 1> to_world(const PersonTerms<T>& t, T ca, T sa, T rho) {
  return t.position + rho * Eigen::Matrix<T, 2, 1>(t.cos_facing * ca - t.sin_facing * sa,
                                                   t.sin_facing * ca + t.cos_facing * sa);
}

}  // namespace detail

/// @brief The distance from person i, along the direction at `relative_angle` (radians) from
/// their facing, at which f_i equals `threshold`.
/// @pre i < field.size(); 0 < threshold < A.
/// @throws std::invalid_argument for a bad threshold, std::out_of_range for a bad index.
template <class T>
T level_set_distance(const SocialField<T>& field, std::size_t i, T relative_angle, T threshold) {
  const auto& t = field.terms(i);
  const T level = detail::level_of(field, threshold, "level_set_distance");
  using std::cos;
  using std::sin;
  return detail::ray_distance(t, level, cos(relative_angle), sin(relative_angle));
}

/// @brief level_set_distance of person i as if their lateral spread σ_si were each of
/// `lateral_spreads` in turn (metres): what a learner that varies σ_si alone asks, from one field.
/// @throws std::invalid_argument for a bad threshold or a spread that is not positive and finite.
template <class T>
std::vector<T> level_set_distances(const SocialField<T>& field, std::size_t i, T relative_angle,
                                   T threshold, const std::vector<T>& lateral_spreads) {
  PersonTerms<T> t = field.terms(i);
  const T level = detail::level_of(field, threshold, "level_set_distances");
  using std::cos;
  using std::sin;
  const T ca = cos(relative_angle), sa = sin(relative_angle);
  std::vector<T> d;
  d.reserve(lateral_spreads.size());
  for (const T sigma : lateral_spreads) {
    if (!detail::usable_spread(sigma))
      detail::fail("level_set_distances", "a lateral spread must be positive and finite", sigma);
    t.sigma_si = sigma;
    t.k_lateral = detail::spread_coefficient(sigma);
    d.push_back(detail::ray_distance(t, level, ca, sa));
  }
  return d;
}

/// @brief The level set f_i = threshold as a closed polygon (the last vertex joins the first):
/// `vertices` points, counter-clockwise, vertex 0 straight ahead of the person, at equal angle
/// steps; each vertex lies exactly on the level set.
/// @pre i < field.size(); 0 < threshold < A; vertices ≥ 3.
template <class T>
std::vector<Eigen::Matrix<T, 2, 1>> level_set_polygon(const SocialField<T>& field, std::size_t i,
                                                      T threshold, std::size_t vertices = 72) {
  const auto& t = field.terms(i);
  const T level = detail::level_of(field, threshold, "level_set_polygon");
  if (vertices < 3) detail::fail("level_set_polygon", "'vertices' must be at least 3", vertices);
  std::vector<Eigen::Matrix<T, 2, 1>> polygon;
  polygon.reserve(vertices);
  const T step = T(2) * pi_v<T> / T(vertices);
  using std::cos;
  using std::sin;
  for (std::size_t k = 0; k < vertices; ++k) {
    const T alpha = step * T(k);
    const T ca = cos(alpha);
    const T sa = sin(alpha);
    polygon.push_back(detail::to_world(t, ca, sa, detail::ray_distance(t, level, ca, sa)));
  }
  return polygon;
}

/// @brief B_p, the private-area boundary of person i: level_set_polygon at
/// thresholds.private_area.
template <class T>
std::vector<Eigen::Matrix<T, 2, 1>> private_area_boundary(
    const SocialField<T>& field, std::size_t i, std::size_t vertices = 72,
    const BoundaryThresholds<T>& thresholds = {}) {
  return level_set_polygon(field, i, thresholds.private_area, vertices);
}

/// @brief B_i, the quality-interaction boundary of person i: level_set_polygon at
/// thresholds.interaction.
template <class T>
std::vector<Eigen::Matrix<T, 2, 1>> interaction_boundary(
    const SocialField<T>& field, std::size_t i, std::size_t vertices = 72,
    const BoundaryThresholds<T>& thresholds = {}) {
  return level_set_polygon(field, i, thresholds.interaction, vertices);
}

/// @brief Where to stand to interact with person i from the direction at `relative_angle`
/// (radians from their facing, counter-clockwise): the point of the level set f_i = threshold on
/// that ray, heading toward the person.
/// @param threshold the boundary to stand on (default e⁻², B_p: the closest acceptable point).
/// @pre i < field.size(); 0 < threshold < A.
template <class T>
Pose2<T> approach_pose(const SocialField<T>& field, std::size_t i, T relative_angle,
                       T threshold = BoundaryThresholds<T>{}.private_area) {
  const auto& t = field.terms(i);
  const T level = detail::level_of(field, threshold, "approach_pose");
  using std::atan2;
  using std::cos;
  using std::sin;
  const T ca = cos(relative_angle);
  const T sa = sin(relative_angle);
  Pose2<T> pose;
  pose.position = detail::to_world(t, ca, sa, detail::ray_distance(t, level, ca, sa));
  const Eigen::Matrix<T, 2, 1> to_person = t.position - pose.position;
  pose.heading = atan2(to_person.y(), to_person.x());
  return pose;
}

/// @brief approach_pose from a named side of the person.
template <class T>
Pose2<T> approach_pose(const SocialField<T>& field, std::size_t i, Side side,
                       T threshold = BoundaryThresholds<T>{}.private_area) {
  return approach_pose(field, i, side_angle<T>(side), threshold);
}

/// @brief approach_pose on the ray from person i toward the point `from` (metres), e.g. the
/// robot's current position.
/// @throws std::invalid_argument if `from` is the person's position or not finite.
template <class T>
Pose2<T> approach_pose_from(const SocialField<T>& field, std::size_t i,
                            const Eigen::Matrix<T, 2, 1>& from,
                            T threshold = BoundaryThresholds<T>{}.private_area) {
  const auto& t = field.terms(i);
  const Eigen::Matrix<T, 2, 1> d = from - t.position;
  if (!detail::is_finite_value(d.x()) || !detail::is_finite_value(d.y()) || d.isZero(T(0)))
    detail::fail("approach_pose_from",
                 "'from' must be finite and differ from the position of " +
                     detail::person_label(i, field.people()[i].id),
                 detail::format_point(from));
  using std::atan2;
  const T u = t.cos_facing * d.x() + t.sin_facing * d.y();
  const T w = t.cos_facing * d.y() - t.sin_facing * d.x();
  return approach_pose(field, i, atan2(w, u), threshold);
}

}  // namespace proxemics::social
