// A type that does not model Environment (no reset, actions or step) is rejected by the driver
// with a message naming the missing member.
// PROXEMICS_FAIL_EXPECT: Environment: missing `std::size_t reset\(\)`
#include <proxemics/learning/environment.hpp>
#include <proxemics/learning/policies.hpp>
#include <proxemics/learning/r_learning.hpp>

#include <random>

namespace {
struct NotAnEnvironment {
  int value = 0;
};
}  // namespace

void drive() {
  proxemics::learning::RLearner<double> learner(2, 2);
  proxemics::learning::GreedyPolicy policy;
  std::mt19937_64 rng(1);
#ifdef PROXEMICS_FAIL_TEST
  NotAnEnvironment env;
  proxemics::learning::run(env, learner, policy, 10, rng);
#else
  (void)learner;
  (void)policy;
  (void)rng;
#endif
}
