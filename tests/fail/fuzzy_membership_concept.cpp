// A user type without `T operator()(T x) const` is rejected where a membership function is
// required.
// PROXEMICS_FAIL_EXPECT: the type is not a membership function: it needs `T operator\(\)\(T x\) const`
#include <proxemics/fuzzy/membership.hpp>

namespace {
struct Step {  // a user term: models the concept
  double operator()(double x) const { return x < 0 ? 0.0 : 1.0; }
};
struct NotAMembership {  // names its member `degree`, not operator()
  double degree(double x) const { return x; }
};
}  // namespace

int main() {
  double mu = proxemics::fuzzy::membership(Step{}, 0.5);
#ifdef PROXEMICS_FAIL_TEST
  mu += proxemics::fuzzy::membership(NotAMembership{}, 0.5);
#endif
  return mu > 0 ? 0 : 1;
}
