// A leg cost offered as a named member `cost(from, to)` is not a VisitCost: the solvers call
// `cost(from, to)` as a function object, and say so, pointing at docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: VisitCost: missing `double operator\(\)\(std::size_t from, std::size_t to\) const`
#include <proxemics/planning/visit_order.hpp>

#include <cstddef>

namespace {
struct MemberCost {
  double cost(std::size_t from, std::size_t to) const {
    return from < to ? double(to - from) : double(from - to);
  }
};
struct CallableCost {
  double operator()(std::size_t from, std::size_t to) const { return MemberCost{}.cost(from, to); }
};
}  // namespace

double order_cost();
double order_cost() {
#ifdef PROXEMICS_FAIL_TEST
  return proxemics::planning::visit_order_held_karp(MemberCost{}, 4).cost;
#else
  return proxemics::planning::visit_order_held_karp(CallableCost{}, 4).cost;
#endif
}
