#pragma once
/// @file
/// @brief Person: the state (x_i, y_i, ẋ_i, ẏ_i, θ_i) and social factors (gender, r_i) of one
/// person of the social field (paper Sec. 3.1, Eq. 3).

#include <proxemics/social/gender.hpp>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>

namespace proxemics::social {

/// @brief One person: pose, velocity and the social factors the fuzzy model reads.
///
/// Units: positions in metres (world frame), velocities in m/s, the facing direction θ_i in
/// radians measured counter-clockwise from the world x axis.
///
/// Every member has a value whichever way the person is made: the default constructor gives a
/// person standing at the origin facing +x; the constructors take positions and velocities as
/// Eigen expressions, so an empty `{}` (which would leave a fixed-size Eigen vector
/// uninitialised) does not compile in their place. Members stay public.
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

  /// @brief A person standing at the origin, facing +x: male, r_i = 0.
  Person() = default;

  /// @brief A person standing still (velocity zero).
  /// @param p (x_i, y_i), metres: any 2-vector expression of scalar `T`.
  /// @param theta θ_i, radians. @param g gender, Eq. 5. @param r r_i ∈ [0, 1].
  /// @param name optional name for error messages.
  template <class P>
  explicit Person(const Eigen::MatrixBase<P>& p, T theta = T(0), Gender g = Gender::male,
                  T r = T(0), std::string name = {})
      : position(p), facing(theta), gender(g), relationship(r), id(std::move(name)) {}

  /// @brief A walking person.
  /// @param p (x_i, y_i), metres. @param v (ẋ_i, ẏ_i), m/s.
  /// @param theta θ_i, radians. @param g gender, Eq. 5. @param r r_i ∈ [0, 1].
  /// @param name optional name for error messages.
  template <class P, class V>
  Person(const Eigen::MatrixBase<P>& p, const Eigen::MatrixBase<V>& v, T theta,
         Gender g = Gender::male, T r = T(0), std::string name = {})
      : position(p), velocity(v), facing(theta), gender(g), relationship(r), id(std::move(name)) {}

  /// @brief v_i = √(ẋ_i² + ẏ_i²) (Eq. 3), m/s.
  T speed() const { return velocity.norm(); }
};

using Persond = Person<double>;
using Personf = Person<float>;

}  // namespace proxemics::social
