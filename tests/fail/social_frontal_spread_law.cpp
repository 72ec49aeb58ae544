// A frontal-spread law that takes only the speed does not model FrontalSpreadLaw: building a
// field with it is rejected by a static_assert pointing at docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the frontal-spread law must be callable as
#include <proxemics/social/field.hpp>

#include <vector>

namespace {
struct BySpeedOnly {
  double operator()(double speed) const { return 0.5 + speed; }  // Kirby-like, wrong arity
};
struct Kirby {
  double operator()(double /*sigma_f0*/, double /*gamma_f*/, double speed) const {
    return BySpeedOnly{}(speed);
  }
};
}  // namespace

double build();
double build() {
  std::vector<proxemics::social::Person<double>> people(1);
  const proxemics::social::FixedLateralSpread<double> lateral{0.4};
#ifdef PROXEMICS_FAIL_TEST
  const proxemics::social::SocialField<double> field(people, {}, Eigen::Vector2d(0, 0), lateral,
                                                     BySpeedOnly{});
#else
  const proxemics::social::SocialField<double> field(people, {}, Eigen::Vector2d(0, 0), lateral,
                                                     Kirby{});
#endif
  return field.cost(Eigen::Vector2d(1, 0));
}
