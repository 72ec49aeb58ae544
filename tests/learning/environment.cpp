#include <proxemics/learning/environment.hpp>
#include <proxemics/learning/policies.hpp>
#include <proxemics/learning/q_learning.hpp>
#include <proxemics/learning/r_learning.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <utility>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace pl = proxemics::learning;

namespace {
// Two states. In state 0: action 0 stays (reward 1), action 1 goes to state 1 (reward 0).
// In state 1 (one action): back to state 0 with reward 3. Gains: always stay 1, cycle 1.5.
struct Cycle {
  std::size_t reset() { return 0; }
  std::size_t actions(std::size_t s) const { return s == 0 ? 2 : 1; }
  pl::Transition<double> step(std::size_t s, std::size_t a) {
    if (s == 1) {
      return {3.0, 0};
    }
    return a == 0 ? pl::Transition<double>{1.0, 0} : pl::Transition<double>{0.0, 1};
  }
};

struct PairStep {  // step() may return any type with reward and next_state members
  struct Out {
    float reward;
    int next_state;
  };
  int reset() { return 0; }
  int actions(std::size_t) const { return 1; }
  Out step(std::size_t, std::size_t) { return {1.0f, 0}; }
};

struct NoReset {
  std::size_t actions(std::size_t) const { return 1; }
  pl::Transition<double> step(std::size_t, std::size_t) { return {0.0, 0}; }
};
struct NoActions {
  std::size_t reset() { return 0; }
  pl::Transition<double> step(std::size_t, std::size_t) { return {0.0, 0}; }
};
struct BadStep {
  std::size_t reset() { return 0; }
  std::size_t actions(std::size_t) const { return 1; }
  std::pair<double, std::size_t> step(std::size_t, std::size_t) { return {0.0, 0}; }
};
}  // namespace

static_assert(pl::is_environment_v<Cycle>);
static_assert(pl::is_environment_v<PairStep>);
static_assert(!pl::is_environment_v<NoReset>);
static_assert(!pl::is_environment_v<NoActions>);
static_assert(!pl::is_environment_v<BadStep>);
static_assert(!pl::is_environment_v<int>);
#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
static_assert(pl::Environment<Cycle>);
static_assert(!pl::Environment<BadStep>);
#endif

TEST_CASE("the driver runs the loop and reports every step to the observer") {
  Cycle env;
  pl::RLearner<double> learner(pl::action_counts(env, 2), pl::RLearningParameters<double>{});
  pl::EpsilonGreedyPolicy policy(0.1);
  std::mt19937_64 rng(1);
  std::uint64_t count = 0;
  std::size_t expected_state = 0;
  bool consistent = true;
  const std::size_t last = pl::run(env, learner, policy, 1000, rng, [&](const auto& r) {
    consistent = consistent && r.t == count && r.state == expected_state &&
                 r.reward == (r.state == 1 ? 3.0 : (r.action == 0 ? 1.0 : 0.0));
    expected_state = r.next_state;
    ++count;
  });
  CHECK(count == 1000);
  CHECK(consistent);
  CHECK(last == expected_state);
  CHECK(policy.time() == 1000);
}

namespace {

// A learner with default parameters after 50 000 ε-greedy steps (ε = 0.1) on Cycle.
template <class Learner>
Learner trained_on_cycle(std::uint64_t seed) {
  Cycle env;
  Learner learner(pl::action_counts(env, 2), typename Learner::Parameters{});
  pl::EpsilonGreedyPolicy policy(0.1);
  std::mt19937_64 rng(seed);
  pl::run(env, learner, policy, 50000, rng);
  return learner;
}

}  // namespace

TEST_CASE("R-learning finds the better cycle and its average reward") {
  const auto learner = trained_on_cycle<pl::RLearner<double>>(2);
  CHECK(learner.q().first_greedy_action(0) == 1);
  // With exploration 0.1 in state 0 the behaviour's gain is a little below 1.5.
  CHECK_THAT(learner.rho(), WithinAbs(1.5, 0.1));
}

TEST_CASE("discounted Q-learning runs with the same pieces") {
  const auto learner = trained_on_cycle<pl::QLearner<double>>(3);
  CHECK(learner.q().first_greedy_action(0) == 1);
  // Q*(1) = 3 + 0.9 Q*(0,1), Q*(0,1) = 0.9 Q*(1): Q*(0,1) = 2.7 / 0.19.
  CHECK_THAT(learner.q()(0, 1), WithinRel(2.7 / 0.19, 0.05));
}

TEST_CASE("the driver accepts any step() result with reward and next_state") {
  PairStep env;
  pl::RLearner<float> learner(1, 1);
  pl::GreedyPolicy policy;
  std::mt19937 rng(4);
  CHECK(pl::run(env, learner, policy, 10, rng) == 0);
  CHECK(learner.q()(0, 0) > 0.0f);
}

TEST_CASE("the driver rejects an environment whose action counts differ from the table") {
  Cycle env;
  pl::RLearner<double> learner(2, 3);
  pl::GreedyPolicy policy;
  std::mt19937_64 rng(5);
  CHECK_THROWS_AS(pl::run(env, learner, policy, 10, rng), std::logic_error);
  pl::RLearner<double> small(1, 2);
  CHECK_THROWS_AS(pl::run(env, small, policy, 10, rng), std::logic_error);
}
