#pragma once
/// @file
/// @brief The social force field: Eq. 1 (F = Σ f_i), Eq. 2 (f_i = A exp(−(β_fr + β_si)), the
/// corrected sign), Eq. 4 (β_fr, front/behind spread) and Eq. 9 (β_si, lateral spread), with the
/// closed-form gradient.
///
/// Units: world coordinates in metres, velocities in m/s, angles in radians, spreads in metres,
/// γ_f in s/m; f_i and F are dimensionless costs (A = 1 gives f_i ∈ (0, 1]).

#include <proxemics/detail/scalar.hpp>
#include <proxemics/social/person.hpp>
#include <proxemics/social/spreads.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::social {

/// @brief How the people's terms combine into F.
enum class Combination {
  sum,  ///< Eq. 1: F = Σ_i f_i (the paper).
  max   ///< F = max_i f_i, as ROS-style cost-map layers combine (never exceeds A).
};

/// @brief The person-independent parameters of the field (Eq. 2 and Eq. 4).
/// @tparam T the scalar type.
template <class T = double>
struct FieldParameters {
  T amplitude = T(1);   ///< A of Eq. 2 (dimensionless cost at a person's position); > 0.
  T sigma_f0 = T(0.5);  ///< σ_f0 of Eq. 4, metres: the spread behind, and the frontal base; > 0.
  T gamma_f = T(1);     ///< γ_f of Eq. 4, s/m (multiplies the speed v_i in m/s).
  Combination combination = Combination::sum;  ///< Eq. 1 (sum) or the max alternative.
};

/// @brief The spreads and frame of one person, resolved when the field is built.
///
/// k_* = 1 / (2 σ_*²) in 1/m², so that β_fr = k u² and β_si = k_lateral w² with
/// u = d cos(θ − θ_i), w = d sin(θ − θ_i) (Eq. 4, Eq. 9).
template <class T = double>
struct PersonTerms {
  Eigen::Matrix<T, 2, 1> position;  ///< (x_i, y_i), metres.
  T cos_facing;                     ///< cos θ_i.
  T sin_facing;                     ///< sin θ_i.
  T sigma_front;   ///< σ in front (cos(θ − θ_i) > 0), metres: the frontal law.
  T sigma_behind;  ///< σ behind (cos(θ − θ_i) ≤ 0), metres: σ_f0.
  T sigma_si;      ///< lateral σ_si of Eq. 9, metres.
  T k_front;       ///< 1 / (2 σ_front²).
  T k_behind;      ///< 1 / (2 σ_behind²).
  T k_lateral;     ///< 1 / (2 σ_si²).
};

namespace detail {

template <class T>
bool is_finite_value(const T& x) {
  using std::isfinite;
  return static_cast<bool>(isfinite(x));
}

using proxemics::detail::format_value;

/// "(x, y)" for an error message.
template <class V>
[[gnu::cold]] std::string format_point(const V& p) {
  return "(" + format_value(p.x()) + ", " + format_value(p.y()) + ")";
}

/// Throws "proxemics::social::<name>: <what>, got <value>" (docs/model.md, "Errors").
template <class T>
[[noreturn]] void fail(std::string_view name, std::string_view what, const T& value) {
  proxemics::detail::fail("social", name, what, value);
}
/// Throws "proxemics::social::<name>: <what>".
[[noreturn]] inline void fail(std::string_view name, std::string_view what) {
  proxemics::detail::fail("social", name, what);
}

/// 1 / (2 σ²): the coefficient of a spread σ in the exponent of Eq. 2 and 4.
template <class T>
T spread_coefficient(T sigma) {
  return T(1) / (T(2) * sigma * sigma);
}

[[gnu::cold]] inline std::string person_label(std::size_t index, const std::string& id) {
  std::string label = "person " + std::to_string(index);
  if (!id.empty()) label += " ('" + id + "')";
  return label;
}

template <class T>
[[gnu::cold]] void check_field_parameters(const FieldParameters<T>& p) {
  if (!(p.amplitude > T(0)) || !is_finite_value(p.amplitude))
    fail("SocialField", "parameter 'amplitude' must be positive and finite", p.amplitude);
  if (!(p.sigma_f0 > T(0)) || !is_finite_value(p.sigma_f0))
    fail("SocialField", "parameter 'sigma_f0' must be positive and finite, in metres", p.sigma_f0);
  if (!is_finite_value(p.gamma_f))
    fail("SocialField", "parameter 'gamma_f' must be finite, in s/m", p.gamma_f);
  if (p.combination != Combination::sum && p.combination != Combination::max)
    fail("SocialField", "parameter 'combination' must be sum or max",
         static_cast<int>(p.combination));
}

// A spread σ is usable if σ > 0, finite, and 1/(2σ²) is finite in T.
template <class T>
bool usable_spread(const T& sigma) {
  return sigma > T(0) && is_finite_value(sigma) && is_finite_value(T(1) / (T(2) * sigma * sigma));
}

}  // namespace detail

/// @brief The social force field F of Eq. 1 over a set of people: a copyable value.
///
/// f_i(p) = A exp(−(β_fr + β_si)) (Eq. 2, sign corrected), with, for d = ‖p − p_i‖ and θ the
/// direction of p seen from person i, u = d cos(θ − θ_i), w = d sin(θ − θ_i):
/// β_fr = u² / (2 σ²), σ = σ_front if u > 0 else σ_f0 (Eq. 4); β_si = w² / (2 σ_si²) (Eq. 9).
/// u and w come from rotating p − p_i into the person's frame (no atan2).
///
/// The spreads are resolved once, at construction: σ_front by the frontal-spread law from
/// (σ_f0, γ_f, v_i), σ_si from the person's override or the lateral-spread callable evaluated at
/// the given robot position. Evaluation is `const`, allocation-free and safe from several
/// threads. Models the CostField concept (`cost(p)`, docs/concepts.md).
/// @tparam T the scalar type (float, double).
template <class T = double>
class SocialField {
 public:
  using Scalar = T;
  using Vector2 = Eigen::Matrix<T, 2, 1>;
  using PersonType = Person<T>;

  /// @brief A field without people: F ≡ 0.
  SocialField() = default;

  /// @brief Builds the field and resolves every person's spreads.
  /// @tparam LateralSpreadFn models LateralSpread: `T f(const Person<T>&, const Vector2& robot)`,
  ///   σ_si in metres; called only for people without a `sigma_si` override.
  /// @tparam FrontalLaw models FrontalSpreadLaw: `T law(sigma_f0, gamma_f, speed)`, metres.
  /// @param people the people, in order (their index names them in errors and in person_cost).
  /// @param parameters A, σ_f0, γ_f and the combination.
  /// @param robot_position the robot position (metres) the lateral spread is measured from.
  /// @param lateral_spread the source of σ_si (default: the paper's fuzzy relationship model,
  ///   PaperLateralSpread, with the relative distance ‖p_i − robot‖ in cm).
  /// @param frontal_law the frontal-spread law (default: the paper's σ_f0 / (1 + γ_f v)).
  /// @throws std::invalid_argument naming the person and the parameter, for a non-finite
  ///   position, velocity or facing, a relationship outside [0, 1], a spread that is not
  ///   positive and finite (e.g. 1 + γ_f v ≤ 0), bad field parameters or a non-finite robot.
  template <class LateralSpreadFn = PaperLateralSpread<T>, class FrontalLaw = PaperFrontalLaw>
  explicit SocialField(std::vector<Person<T>> people, const FieldParameters<T>& parameters = {},
                       const Vector2& robot_position = Vector2::Zero(),
                       const LateralSpreadFn& lateral_spread = LateralSpreadFn{},
                       const FrontalLaw& frontal_law = FrontalLaw{})
      : people_(std::move(people)), parameters_(parameters), robot_position_(robot_position) {
    static_assert(is_lateral_spread_v<LateralSpreadFn, T>,
                  "the lateral spread must be callable as `T f(const Person<T>&, const "
                  "Eigen::Matrix<T, 2, 1>& robot_position) const` (see docs/concepts.md, "
                  "LateralSpread)");
    static_assert(is_frontal_spread_law_v<FrontalLaw, T>,
                  "the frontal-spread law must be callable as `T law(T sigma_f0, T gamma_f, T "
                  "speed) const` (see docs/concepts.md, FrontalSpreadLaw)");
    detail::check_field_parameters(parameters_);
    if (!detail::is_finite_value(robot_position_.x()) ||
        !detail::is_finite_value(robot_position_.y()))
      detail::fail("SocialField", "the robot position must be finite",
                   detail::format_point(robot_position_));
    terms_.reserve(people_.size());
    for (std::size_t i = 0; i < people_.size(); ++i)
      terms_.push_back(resolve(i, people_[i], lateral_spread, frontal_law));
  }

  /// @brief F(p) (Eq. 1, or the max alternative). @param p a point in metres.
  T cost(const Vector2& p) const {
    T total = T(0);
    for (const auto& t : terms_) {
      const T f = evaluate(t, p);
      if (parameters_.combination == Combination::sum)
        total += f;
      else if (f > total)
        total = f;
    }
    return total;
  }

  /// @brief F(p), the same as cost(p).
  T operator()(const Vector2& p) const { return cost(p); }

  /// @brief f_i(p) (Eq. 2). @pre i < size(). @throws std::out_of_range otherwise.
  T person_cost(std::size_t i, const Vector2& p) const { return evaluate(at(i), p); }

  /// @brief ∇F(p), closed form. For the max combination, the gradient of the largest term
  /// (the first one on ties); zero without people.
  Vector2 gradient(const Vector2& p) const {
    Vector2 g = Vector2::Zero();
    if (parameters_.combination == Combination::sum) {
      for (const auto& t : terms_) g += evaluate_gradient(t, p);
      return g;
    }
    T best = T(0);
    const PersonTerms<T>* arg = nullptr;
    for (const auto& t : terms_) {
      const T f = evaluate(t, p);
      if (arg == nullptr || f > best) {
        best = f;
        arg = &t;
      }
    }
    return arg == nullptr ? g : evaluate_gradient(*arg, p);
  }

  /// @brief ∇f_i(p), closed form: −f_i (2 k u ∇u + 2 k_lateral w ∇w), ∇u = (cos θ_i, sin θ_i),
  /// ∇w = (−sin θ_i, cos θ_i). Continuous across u = 0 because u k → 0 on both sides.
  /// @pre i < size(). @throws std::out_of_range otherwise.
  Vector2 person_gradient(std::size_t i, const Vector2& p) const {
    return evaluate_gradient(at(i), p);
  }

  /// @brief The number of people.
  std::size_t size() const { return people_.size(); }
  /// @brief The people, as given.
  const std::vector<Person<T>>& people() const { return people_; }
  /// @brief The resolved spreads and frame of person i. @pre i < size().
  const PersonTerms<T>& terms(std::size_t i) const { return at(i); }
  /// @brief The resolved spreads and frames of all people, in order.
  const std::vector<PersonTerms<T>>& terms() const { return terms_; }
  /// @brief The field parameters.
  const FieldParameters<T>& parameters() const { return parameters_; }
  /// @brief The robot position the lateral spreads were measured from, metres.
  const Vector2& robot_position() const { return robot_position_; }

  /// @brief f for one person's terms: A exp(−(k u² + k_lateral w²)) (Eq. 2, 4, 9).
  static T evaluate(const PersonTerms<T>& t, T amplitude, const Vector2& p) {
    using std::exp;
    const T dx = p.x() - t.position.x();
    const T dy = p.y() - t.position.y();
    const T u = t.cos_facing * dx + t.sin_facing * dy;  // d cos(θ − θ_i)
    const T w = t.cos_facing * dy - t.sin_facing * dx;  // d sin(θ − θ_i)
    const T k = u > T(0) ? t.k_front : t.k_behind;      // Eq. 4: cos(θ − θ_i) ≤ 0 → behind
    return amplitude * exp(-(k * u * u + t.k_lateral * w * w));
  }

 private:
  const PersonTerms<T>& at(std::size_t i) const {
    if (i >= terms_.size())
      throw std::out_of_range(proxemics::detail::error_message(
          "social", "SocialField", "person index must be below " + std::to_string(terms_.size()),
          i));
    return terms_[i];
  }

  T evaluate(const PersonTerms<T>& t, const Vector2& p) const {
    return evaluate(t, parameters_.amplitude, p);
  }

  Vector2 evaluate_gradient(const PersonTerms<T>& t, const Vector2& p) const {
    using std::exp;
    const T dx = p.x() - t.position.x();
    const T dy = p.y() - t.position.y();
    const T u = t.cos_facing * dx + t.sin_facing * dy;
    const T w = t.cos_facing * dy - t.sin_facing * dx;
    const T k = u > T(0) ? t.k_front : t.k_behind;
    const T f = parameters_.amplitude * exp(-(k * u * u + t.k_lateral * w * w));
    const T gu = T(2) * k * u;            // ∂β/∂u
    const T gw = T(2) * t.k_lateral * w;  // ∂β/∂w
    Vector2 g;
    g.x() = -f * (gu * t.cos_facing - gw * t.sin_facing);
    g.y() = -f * (gu * t.sin_facing + gw * t.cos_facing);
    return g;
  }

  template <class LateralSpreadFn, class FrontalLaw>
  PersonTerms<T> resolve(std::size_t i, const Person<T>& person,
                         const LateralSpreadFn& lateral_spread,
                         const FrontalLaw& frontal_law) const {
    using detail::format_value;
    using detail::is_finite_value;
    // The label is made only for an error (a field of many people is built often).
    auto fail = [&](const std::string& what, const auto& value) {
      detail::fail("SocialField", detail::person_label(i, person.id) + ": " + what, value);
    };
    if (!is_finite_value(person.position.x()) || !is_finite_value(person.position.y()))
      fail("'position' must be finite", detail::format_point(person.position));
    if (!is_finite_value(person.velocity.x()) || !is_finite_value(person.velocity.y()))
      fail("'velocity' must be finite", detail::format_point(person.velocity));
    if (!is_finite_value(person.facing)) fail("'facing' must be finite, in radians", person.facing);
    if (!(person.relationship >= T(0) && person.relationship <= T(1)))
      fail("'relationship' must lie in [0, 1]", person.relationship);

    PersonTerms<T> t;
    using std::cos;
    using std::sin;
    t.position = person.position;
    t.cos_facing = cos(person.facing);
    t.sin_facing = sin(person.facing);

    const T speed = person.speed();
    t.sigma_front = static_cast<T>(frontal_law(parameters_.sigma_f0, parameters_.gamma_f, speed));
    if (!detail::usable_spread(t.sigma_front))
      fail("frontal spread 'sigma_front' must be positive and finite (sigma_f0 = " +
               format_value(parameters_.sigma_f0) + " m, gamma_f = " +
               format_value(parameters_.gamma_f) + " s/m, v = " + format_value(speed) +
               " m/s, 1 + gamma_f * v = " + format_value(T(1) + parameters_.gamma_f * speed) + ")",
           t.sigma_front);
    t.sigma_behind = parameters_.sigma_f0;

    if (person.sigma_si) {
      t.sigma_si = *person.sigma_si;
      if (!detail::usable_spread(t.sigma_si))
        fail("'sigma_si' override must be positive and finite, in metres", t.sigma_si);
    } else {
      t.sigma_si = static_cast<T>(lateral_spread(person, robot_position_));
      if (!detail::usable_spread(t.sigma_si))
        fail(
            "lateral spread 'sigma_si' from the lateral-spread model must be positive and finite, "
            "in metres",
            t.sigma_si);
    }
    t.k_front = detail::spread_coefficient(t.sigma_front);
    t.k_behind = detail::spread_coefficient(t.sigma_behind);
    t.k_lateral = detail::spread_coefficient(t.sigma_si);
    return t;
  }

  std::vector<Person<T>> people_;
  std::vector<PersonTerms<T>> terms_;
  FieldParameters<T> parameters_{};
  Vector2 robot_position_ = Vector2::Zero();
};

using SocialFieldd = SocialField<double>;
using SocialFieldf = SocialField<float>;
using FieldParametersd = FieldParameters<double>;
using FieldParametersf = FieldParameters<float>;

}  // namespace proxemics::social
