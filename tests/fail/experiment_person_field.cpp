// A person's field that takes the distance instead of the point does not model PersonField: the
// simulated people reject it with a static_assert naming docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the person's field must be callable as `double f\(const Point&\) const`
#include <proxemics/experiment/feedback.hpp>

#include <cmath>
#include <cstddef>

namespace {
namespace ex = proxemics::experiment;
struct ByDistance {
  double operator()(double d) const { return std::exp(-d * d); }
};
struct ByPoint {
  double operator()(const ex::Point& p) const { return std::exp(-p.squaredNorm()); }
};
}  // namespace

std::size_t people() {
#ifdef PROXEMICS_FAIL_TEST
  const ex::SimulatedHuman<ByDistance> human({ByDistance{}}, {ex::Point(0, 0)},
                                             ex::FeedbackParameters{});
#else
  (void)ByDistance{}(1.0);
  const ex::SimulatedHuman<ByPoint> human({ByPoint{}}, {ex::Point(0, 0)}, ex::FeedbackParameters{});
#endif
  return human.people();
}
