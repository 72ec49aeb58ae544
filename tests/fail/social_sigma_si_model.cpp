// A model whose sigma_si takes no gender does not model the relationship model PaperLateralSpread
// adapts (is_sigma_si_model_v): a static_assert points at docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the model must have `T sigma_si\(Gender, T distance_cm, T relationship\) const`
#include <proxemics/social/spreads.hpp>

namespace {
struct NoGender {
  double sigma_si(double distance_cm, double /*relationship*/) const { return 0.001 * distance_cm; }
};
struct Good {
  double sigma_si(proxemics::social::Gender, double distance_cm, double) const {
    return 0.001 * distance_cm;
  }
};
}  // namespace

double spread() {
  proxemics::social::Person<double> p;
#ifdef PROXEMICS_FAIL_TEST
  const proxemics::social::PaperLateralSpread<double, NoGender> s{NoGender{}};
#else
  (void)NoGender{}.sigma_si(1.0, 0.5);
  const proxemics::social::PaperLateralSpread<double, Good> s{Good{}};
#endif
  return s(p, Eigen::Vector2d(1, 0));
}
