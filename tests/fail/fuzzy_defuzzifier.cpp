// A defuzzifier that takes the aggregate as a function, not as samples, does not model
// IntegralDefuzzifier: a Mamdani output rejects it, pointing at docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the defuzzifier needs `T from_samples\(const T\* mu, std::size_t resolution, T minimum, T maximum\) const`
#include <proxemics/fuzzy/defuzzifiers.hpp>
#include <proxemics/fuzzy/membership.hpp>
#include <proxemics/fuzzy/static_engine.hpp>

#include <cstddef>
#include <string>

namespace {
struct Midpoint {  // no from_samples
  double operator()(double minimum, double maximum) const { return 0.5 * (minimum + maximum); }
};
struct SampledMidpoint {
  double from_samples(const double* /*mu*/, std::size_t /*resolution*/, double minimum,
                      double maximum) const {
    return Midpoint{}(minimum, maximum);
  }
};
#ifdef PROXEMICS_FAIL_TEST
using UserDefuzzifier = Midpoint;
#else
using UserDefuzzifier = SampledMidpoint;
#endif
}  // namespace

double midpoint_output();
double midpoint_output() {
  using namespace proxemics::fuzzy;
  const OutputVariable out(std::string("y"), 0.0, 1.0, UserDefuzzifier{},
                           term("B", Triangle<>(0, 0.5, 1)));
  return out.minimum();
}
