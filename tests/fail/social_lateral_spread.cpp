// A lateral spread that takes only a distance does not model LateralSpread: building a field
// with it is rejected by a static_assert pointing at docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the lateral spread must be callable as
#include <proxemics/social/field.hpp>

namespace {
struct ByDistance {
  double operator()(double distance) const { return 0.2 + 0.01 * distance; }
};
struct Good {
  double operator()(const proxemics::social::Person<double>&, const Eigen::Vector2d&) const {
    return 0.4;
  }
};
}  // namespace

double build() {
  std::vector<proxemics::social::Person<double>> people(1);
#ifdef PROXEMICS_FAIL_TEST
  const proxemics::social::SocialField<double> field(people, {}, Eigen::Vector2d(0, 0),
                                                     ByDistance{});
#else
  (void)ByDistance{}(1.0);
  const proxemics::social::SocialField<double> field(people, {}, Eigen::Vector2d(0, 0), Good{});
#endif
  return field.cost(Eigen::Vector2d(0, 0));
}
