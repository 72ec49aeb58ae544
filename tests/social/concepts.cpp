// The LateralSpread and FrontalSpreadLaw detection traits, positive and negative.
#include <proxemics/social/field.hpp>
#include <proxemics/social/spreads.hpp>

#include <catch2/catch.hpp>

namespace {

using proxemics::social::FixedLateralSpread;
using proxemics::social::GrowingFrontalLaw;
using proxemics::social::is_frontal_spread_law_v;
using proxemics::social::is_lateral_spread_v;
using proxemics::social::PaperFrontalLaw;
using proxemics::social::Person;
using proxemics::social::SocialField;

struct TakesDistanceOnly {
  double operator()(double) const { return 0.4; }
};
struct ReturnsString {
  const char* operator()(const Person<double>&, const Eigen::Vector2d&) const { return "x"; }
};
struct TwoArgumentLaw {
  double operator()(double, double) const { return 0.5; }
};
// The form docs/concepts.md warns about: a named member, not the call operator.
struct NamedSigmaSi {
  double sigma_si(const Person<double>&, const Eigen::Vector2d&) const { return 0.4; }
};
struct NonConstLateral {
  double operator()(const Person<double>&, const Eigen::Vector2d&) { return 0.4; }
};

static_assert(is_lateral_spread_v<FixedLateralSpread<double>, double>, "");
static_assert(is_lateral_spread_v<FixedLateralSpread<float>, float>, "");
static_assert(!is_lateral_spread_v<TakesDistanceOnly, double>, "");
static_assert(!is_lateral_spread_v<ReturnsString, double>, "");
static_assert(!is_lateral_spread_v<NonConstLateral, double>, "");
static_assert(!is_lateral_spread_v<NamedSigmaSi, double>, "");
static_assert(is_lateral_spread_v<proxemics::social::PaperLateralSpread<double>, double>, "");
static_assert(is_frontal_spread_law_v<PaperFrontalLaw, double>, "");
static_assert(is_frontal_spread_law_v<GrowingFrontalLaw, float>, "");
static_assert(!is_frontal_spread_law_v<TwoArgumentLaw, double>, "");

// The field provides the CostField member `Scalar cost(const Eigen::Matrix<Scalar, 2, 1>&) const`.
static_assert(std::is_same<decltype(std::declval<const SocialField<double>&>().cost(
                               std::declval<const Eigen::Vector2d&>())),
                           double>::value,
              "");
static_assert(std::is_copy_constructible<SocialField<float>>::value, "");

}  // namespace

TEST_CASE("a lambda of the person and the robot position is a lateral spread",
          "[social][concepts]") {
  const auto by_distance = [](const Person<double>& p, const Eigen::Vector2d& robot) {
    return 0.2 + 0.05 * (p.position - robot).norm();
  };
  STATIC_REQUIRE(is_lateral_spread_v<decltype(by_distance), double>);
  Person<double> p;
  p.position = {2, 0};
  const SocialField<double> field({p}, {}, Eigen::Vector2d(0, 0), by_distance);
  CHECK(field.terms(0).sigma_si == Approx(0.3));
}
