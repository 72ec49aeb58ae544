// A type without `is_valid(p)` and without a call operator is rejected as a validity checker
// with a message naming ValidityChecker and docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: does not model ValidityChecker
#include <proxemics/planning/cost_field.hpp>

#include <Eigen/Core>

namespace {
struct NotAChecker {
  bool free(const Eigen::Vector2d& p) const { return p.norm() > 1.0; }  // wrong name
};
struct AChecker {
  bool is_valid(const Eigen::Vector2d& p) const { return p.norm() > 1.0; }
};
}  // namespace

bool use_the_checker();
bool use_the_checker() {
  const Eigen::Vector2d p(1.0, 2.0);
#ifdef PROXEMICS_FAIL_TEST
  return proxemics::planning::check_validity(NotAChecker{}, p);
#else
  return NotAChecker{}.free(p) && proxemics::planning::check_validity(AChecker{}, p);
#endif
}
