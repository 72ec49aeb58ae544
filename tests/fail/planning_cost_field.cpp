// A type without `cost(p)` and without a call operator is rejected with a readable message.
// PROXEMICS_FAIL_EXPECT: does not model CostField
#include <proxemics/planning/cost_field.hpp>

#include <Eigen/Core>

namespace {
struct NotAField {
  double value(const Eigen::Vector2d& p) const { return p.x(); }
};
struct AField {
  double cost(const Eigen::Vector2d& p) const { return p.x(); }
};
}  // namespace

double use_the_field();
double use_the_field() {
  const Eigen::Vector2d p(1.0, 2.0);
#ifdef PROXEMICS_FAIL_TEST
  return proxemics::planning::evaluate_cost(NotAField{}, p);
#else
  return NotAField{}.value(p) + proxemics::planning::evaluate_cost(AField{}, p);
#endif
}
