#pragma once
/// @file
/// @brief Person: the state (x_i, y_i, ẋ_i, ẏ_i, θ_i) and social factors (gender, r_i) of one
/// person of the social field (paper Sec. 3.1, Eq. 3).

#include <proxemics/social/relationship_model.hpp>

#include <Eigen/Core>

#include <optional>
#include <string>

namespace proxemics::social {

/// @brief One person: pose, velocity and the social factors the fuzzy model reads.
///
/// Units: positions in metres (world frame), velocities in m/s, the facing direction θ_i in
/// radians measured counter-clockwise from the world x axis.
/// @tparam T the scalar type (float, double).
template <class T = double>
struct Person {
  using Scalar = T;
  using Vector2 = Eigen::Matrix<T, 2, 1>;

  Vector2 position = Vector2::Zero();  ///< (x_i, y_i), metres.
  Vector2 velocity = Vector2::Zero();  ///< (ẋ_i, ẏ_i), m/s; its norm is v_i (Eq. 3).
  T facing = T(0);                     ///< θ_i, radians.
  Gender gender = Gender::male;        ///< Eq. 5.
  T relationship = T(0);               ///< r_i ∈ [0, 1], the relationship degree to the robot.
  std::string id;                      ///< Optional name used in error messages (may be empty).
  /// Optional lateral spread σ_si in metres; when set it overrides the lateral-spread callable.
  std::optional<T> sigma_si;

  /// @brief v_i = √(ẋ_i² + ẏ_i²) (Eq. 3), m/s.
  T speed() const { return velocity.norm(); }
};

using Persond = Person<double>;
using Personf = Person<float>;

}  // namespace proxemics::social
