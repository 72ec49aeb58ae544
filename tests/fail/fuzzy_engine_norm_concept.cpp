// A type that is not a t-norm is rejected as the conjunction of a compile-time engine.
// PROXEMICS_FAIL_EXPECT: the conjunction must be a t-norm `T operator\(\)\(T a, T b\) const`
#include <proxemics/fuzzy/static_engine.hpp>

namespace {
struct NotANorm {
  double operator()(double a) const { return a; }  // one argument: not a norm
};
#ifdef PROXEMICS_FAIL_TEST
using Conjunction = NotANorm;
#else
using Conjunction = proxemics::fuzzy::AlgebraicProduct;
#endif
}  // namespace

int main() {
  using namespace proxemics::fuzzy;
  const auto engine = make_static_engine<Norms<Conjunction, Maximum, Minimum, Maximum>>(
      inputs(InputVariable(std::string("x"), 0.0, 1.0, term("A", Ramp<>(0, 1)))),
      outputs(
          OutputVariable(std::string("y"), 0.0, 1.0, Centroid{}, term("B", Triangle<>(0, 0.5, 1)))),
      rules(rule(is<0, 0>() && is<0, 0>(), then<0, 0>())));
  (void)NotANorm{}(0.0);
  return engine.evaluate({0.5})[0] > 0 ? 0 : 1;
}
