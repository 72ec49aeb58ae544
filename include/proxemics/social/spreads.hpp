#pragma once
/// @file
/// @brief Where the spreads of the social field come from: the frontal-spread law of Eq. 4
/// (σ in front of a person as a function of σ_f0, γ_f and the speed v_i) and the lateral spread
/// σ_si of Eq. 9 (any callable of the person and the robot position).
///
/// Concepts: FrontalSpreadLaw and LateralSpread, see docs/concepts.md.

#include <proxemics/social/person.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <Eigen/Core>

#include <type_traits>
#include <utility>

namespace proxemics::social {

/// @brief The paper's frontal law (Eq. 4 as printed): σ_front = σ_f0 / (1 + γ_f v).
///
/// With γ_f > 0 the frontal area shrinks as the person walks faster; see GrowingFrontalLaw.
struct PaperFrontalLaw {
  /// @param sigma_f0 σ_f0, metres. @param gamma_f γ_f, s/m. @param speed v_i, m/s.
  /// @return σ_front in metres (not positive, or infinite, when 1 + γ_f v ≤ 0).
  template <class T>
  T operator()(T sigma_f0, T gamma_f, T speed) const {
    return sigma_f0 / (T(1) + gamma_f * speed);
  }
};

/// @brief The growing frontal law of public models (Kirby 2010, the ROS proxemic layer):
/// σ_front = σ_f0 · (1 + γ_f v).
struct GrowingFrontalLaw {
  /// @param sigma_f0 σ_f0, metres. @param gamma_f γ_f, s/m. @param speed v_i, m/s.
  /// @return σ_front in metres.
  template <class T>
  T operator()(T sigma_f0, T gamma_f, T speed) const {
    return sigma_f0 * (T(1) + gamma_f * speed);
  }
};

/// @brief A lateral spread that is the same for everyone: σ_si = sigma (metres).
template <class T = double>
struct FixedLateralSpread {
  T sigma = T(0.4);  ///< σ_si, metres.
  T operator()(const Person<T>& /*person*/, const Eigen::Matrix<T, 2, 1>& /*robot*/) const {
    return sigma;
  }
};

namespace detail {
template <class M, class T, class = void>
struct is_sigma_si_model : std::false_type {};
template <class M, class T>
struct is_sigma_si_model<M, T,
                         std::void_t<decltype(std::declval<const M&>().sigma_si(
                             std::declval<Gender>(), std::declval<T>(), std::declval<T>()))>>
    : std::is_convertible<decltype(std::declval<const M&>().sigma_si(
                              std::declval<Gender>(), std::declval<T>(), std::declval<T>())),
                          T> {};
}  // namespace detail

/// @brief True if a const `M` has `sigma_si(Gender, distance_cm, relationship)` with two `T`,
/// returning something convertible to `T` (metres): what PaperLateralSpread adapts
/// (docs/concepts.md, LateralSpread).
template <class M, class T>
inline constexpr bool is_sigma_si_model_v = detail::is_sigma_si_model<M, T>::value;

/// @brief The paper's lateral spread: the fuzzy social-relationship model (Sec. 3.2.1, Eq. 5–8)
/// of the person's gender, relative distance to the robot and relationship degree.
///
/// σ_si [m] = model.sigma_si(gender, 100 · ‖position − robot‖ [cm], relationship), i.e. 10 × the
/// fuzzy output over [0, 0.06] with the default model parameters (docs/model.md, "Units").
/// @tparam T the scalar type.
/// @tparam Model any model with `sigma_si(Gender, T distance_cm, T relationship) const`
///   (is_sigma_si_model_v), e.g. a RelationshipModel with learned means.
template <class T = double, class Model = RelationshipModel<T>>
class PaperLateralSpread {
  static_assert(is_sigma_si_model_v<Model, T>,
                "the model must have `T sigma_si(Gender, T distance_cm, T relationship) const` "
                "(see docs/concepts.md, LateralSpread)");

 public:
  /// @brief The model default-constructed (RelationshipModel: the paper's initial means (0, 0.5,
  /// 1)).
  PaperLateralSpread() = default;
  /// @brief A given model, e.g. `RelationshipModel<T>().with_means(learned)`.
  explicit PaperLateralSpread(Model model) : model_(std::move(model)) {}

  /// @return σ_si in metres.
  T operator()(const Person<T>& person, const Eigen::Matrix<T, 2, 1>& robot_position) const {
    const T distance_cm = T(100) * (person.position - robot_position).norm();
    return static_cast<T>(model_.sigma_si(person.gender, distance_cm, person.relationship));
  }

  /// @brief The relationship model.
  const Model& model() const { return model_; }

 private:
  Model model_;
};

namespace detail {

template <class L, class T, class = void>
struct is_frontal_spread_law : std::false_type {};
template <class L, class T>
struct is_frontal_spread_law<L, T,
                             std::void_t<decltype(std::declval<const L&>()(
                                 std::declval<T>(), std::declval<T>(), std::declval<T>()))>>
    : std::is_convertible<decltype(std::declval<const L&>()(std::declval<T>(), std::declval<T>(),
                                                            std::declval<T>())),
                          T> {};

template <class F, class T, class = void>
struct is_lateral_spread : std::false_type {};
template <class F, class T>
struct is_lateral_spread<
    F, T,
    std::void_t<decltype(std::declval<const F&>()(std::declval<const Person<T>&>(),
                                                  std::declval<const Eigen::Matrix<T, 2, 1>&>()))>>
    : std::is_convertible<decltype(std::declval<const F&>()(
                              std::declval<const Person<T>&>(),
                              std::declval<const Eigen::Matrix<T, 2, 1>&>())),
                          T> {};

}  // namespace detail

/// @brief True if a const `L` is callable as `law(sigma_f0, gamma_f, speed)` with three `T`
/// and returns something convertible to `T` (FrontalSpreadLaw, docs/concepts.md).
template <class L, class T>
inline constexpr bool is_frontal_spread_law_v = detail::is_frontal_spread_law<L, T>::value;

/// @brief True if a const `F` is callable as `f(person, robot_position)` with a
/// `const Person<T>&` and a `const Eigen::Matrix<T, 2, 1>&`, returning something convertible to
/// `T` (LateralSpread, docs/concepts.md).
template <class F, class T>
inline constexpr bool is_lateral_spread_v = detail::is_lateral_spread<F, T>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// @brief C++20 spelling of is_frontal_spread_law_v.
template <class L, class T>
concept FrontalSpreadLaw = is_frontal_spread_law_v<L, T>;
/// @brief C++20 spelling of is_lateral_spread_v.
template <class F, class T>
concept LateralSpread = is_lateral_spread_v<F, T>;
#endif

}  // namespace proxemics::social
