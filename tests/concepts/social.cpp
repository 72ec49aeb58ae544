// C++20 concept tests (static_assert only; built when CMAKE_CXX_STANDARD >= 20): LateralSpread and
// FrontalSpreadLaw accept the shipped models, reject each kind of misuse, agree with their C++17
// traits, and work as type constraints.
#include <proxemics/social.hpp>

namespace so = proxemics::social;
using Vec = Eigen::Vector2d;

namespace {

struct UserSpread {
  double operator()(const so::Person<double>&, const Vec&) const { return 0.4; }
};
struct SpreadWithoutRobot {  // forgets the robot position
  double operator()(const so::Person<double>&) const { return 0.4; }
};
struct NamedSpread {  // a member named sigma_si is not detected (docs/concepts.md)
  double sigma_si(const so::Person<double>&, const Vec&) const { return 0.4; }
};
struct MutableSpread {
  double operator()(const so::Person<double>&, const Vec&) { return 0.4; }
};
struct UserLaw {
  double operator()(double sigma_f0, double gamma_f, double speed) const {
    return sigma_f0 * (1 + gamma_f * speed);
  }
};
struct TwoArgumentLaw {
  double operator()(double sigma_f0, double speed) const { return sigma_f0 + speed; }
};

template <so::LateralSpread<double> F>
constexpr bool lateral() {
  return true;
}
template <class F>
constexpr bool lateral() {
  return false;
}
template <so::FrontalSpreadLaw<double> L>
constexpr bool frontal() {
  return true;
}
template <class L>
constexpr bool frontal() {
  return false;
}

}  // namespace

static_assert(so::LateralSpread<so::FixedLateralSpread<double>, double>);
static_assert(so::LateralSpread<so::PaperLateralSpread<double>, double>);
static_assert(so::LateralSpread<so::FixedLateralSpread<float>, float>);
static_assert(so::LateralSpread<UserSpread, double>);
static_assert(!so::LateralSpread<SpreadWithoutRobot, double>);
static_assert(!so::LateralSpread<NamedSpread, double>);
static_assert(!so::LateralSpread<MutableSpread, double>);
static_assert(!so::LateralSpread<so::RelationshipModel<double>, double>);  // adapted, not a spread
static_assert(!so::LateralSpread<UserLaw, double>);

static_assert(so::FrontalSpreadLaw<so::PaperFrontalLaw, double>);
static_assert(so::FrontalSpreadLaw<so::GrowingFrontalLaw, double>);
static_assert(so::FrontalSpreadLaw<UserLaw, double>);
static_assert(!so::FrontalSpreadLaw<TwoArgumentLaw, double>);
static_assert(!so::FrontalSpreadLaw<UserSpread, double>);

static_assert(so::LateralSpread<NamedSpread, double> ==
              so::is_lateral_spread_v<NamedSpread, double>);
static_assert(so::LateralSpread<UserSpread, double> == so::is_lateral_spread_v<UserSpread, double>);
static_assert(so::FrontalSpreadLaw<TwoArgumentLaw, double> ==
              so::is_frontal_spread_law_v<TwoArgumentLaw, double>);

// The constrained overload wins over the unconstrained one exactly for the models.
static_assert(lateral<UserSpread>() && lateral<so::PaperLateralSpread<double>>());
static_assert(!lateral<NamedSpread>() && !lateral<MutableSpread>());
static_assert(frontal<so::PaperFrontalLaw>() && frontal<UserLaw>() && !frontal<TwoArgumentLaw>());
