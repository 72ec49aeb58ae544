#include <proxemics/learning/mdp.hpp>

#include "../../examples/common/access_control_mdp.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <vector>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
namespace pl = proxemics::learning;

namespace {
// A random MDP with every transition probability positive (so every policy is unichain).
pl::TabularMdp random_mdp(std::size_t states, std::size_t actions, std::mt19937_64& rng) {
  pl::TabularMdp mdp(std::vector<std::size_t>(states, actions));
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (std::size_t s = 0; s < states; ++s) {
    for (std::size_t a = 0; a < actions; ++a) {
      std::vector<double> w(states);
      double sum = 0.0;
      for (auto& x : w) {
        x = u(rng);
        sum += x;
      }
      for (std::size_t t = 0; t < states; ++t) {
        mdp.add_transition(s, a, t, w[t] / sum, 10.0 * u(rng));
      }
    }
  }
  return mdp;
}

// Every deterministic policy, by counting in base `actions`.
double brute_force_gain(const pl::TabularMdp& mdp, std::size_t actions) {
  const std::size_t n = mdp.num_states();
  std::vector<std::size_t> policy(n, 0);
  double best = -1e300;
  while (true) {
    best = std::max(best, pl::average_reward(mdp, policy));
    std::size_t i = 0;
    while (i < n && ++policy[i] == actions) {
      policy[i++] = 0;
    }
    if (i == n) {
      return best;
    }
  }
}

// The long-run average reward by iterating the state distribution (Cesàro mean).
double simulated_gain(const pl::TabularMdp& mdp, const std::vector<std::size_t>& policy,
                      int steps) {
  const std::size_t n = mdp.num_states();
  std::vector<double> d(n, 0.0);
  d[0] = 1.0;
  double total = 0.0;
  for (int t = 0; t < steps; ++t) {
    std::vector<double> next(n, 0.0);
    for (std::size_t s = 0; s < n; ++s) {
      total += d[s] * mdp.expected_reward(s, policy[s]);
      for (const auto& o : mdp.outcomes(s, policy[s])) {
        next[o.next_state] += d[s] * o.probability;
      }
    }
    d = next;
  }
  return total / steps;
}
}  // namespace

TEST_CASE("relative value iteration equals the best of all policies on random MDPs") {
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t states = 3 + static_cast<std::size_t>(trial % 3);
    const std::size_t actions = trial % 2 == 0 ? 2 : 3;
    const pl::TabularMdp mdp = random_mdp(states, actions, rng);
    const auto rvi = pl::relative_value_iteration(mdp);
    REQUIRE(rvi.converged);
    const double best = brute_force_gain(mdp, actions);
    CHECK_THAT(rvi.rho, WithinAbs(best, 1e-9));
    CHECK_THAT(pl::average_reward(mdp, rvi.policy), WithinAbs(best, 1e-9));
  }
}

TEST_CASE("the bias from RVI satisfies the average-reward optimality equation") {
  std::mt19937_64 rng(7);
  const pl::TabularMdp mdp = random_mdp(5, 3, rng);
  const auto rvi = pl::relative_value_iteration(mdp);
  REQUIRE(rvi.converged);
  CHECK(rvi.bias(0) == 0.0);
  for (std::size_t s = 0; s < 5; ++s) {
    double best = -1e300;
    for (std::size_t a = 0; a < 3; ++a) {
      best = std::max(best, mdp.expected_reward(s, a) + mdp.expectation(s, a, rvi.bias));
    }
    // h(s) + rho = max_a [r(s, a) + sum P h]
    CHECK_THAT(rvi.bias(static_cast<Eigen::Index>(s)) + rvi.rho, WithinAbs(best, 1e-8));
  }
}

TEST_CASE("the aperiodicity transform makes RVI converge on a periodic chain") {
  // Two states that swap deterministically, rewards 1 and 0: gain 0.5.
  pl::TabularMdp mdp(std::vector<std::size_t>{1, 1});
  mdp.add_transition(0, 0, 1, 1.0, 1.0);
  mdp.add_transition(1, 0, 0, 1.0, 0.0);
  pl::RelativeValueIterationParameters plain;
  plain.tau = 1.0;
  plain.max_iterations = 1000;
  CHECK_FALSE(pl::relative_value_iteration(mdp, plain).converged);
  const auto rvi = pl::relative_value_iteration(mdp);
  CHECK(rvi.converged);
  CHECK_THAT(rvi.rho, WithinAbs(0.5, 1e-12));
  CHECK_THAT(pl::average_reward(mdp, {0, 0}), WithinAbs(0.5, 1e-12));
}

TEST_CASE("the MDP and its solvers reject bad input") {
  pl::TabularMdp mdp(std::vector<std::size_t>{2, 1});
  mdp.add_transition(0, 0, 1, 0.5);
  CHECK_THROWS_WITH(mdp.validate(), Contains("sum"));
  CHECK_THROWS_AS(mdp.add_transition(0, 2, 0, 0.5), std::out_of_range);
  CHECK_THROWS_AS(mdp.add_transition(0, 0, 2, 0.5), std::out_of_range);
  CHECK_THROWS_AS(mdp.add_transition(0, 0, 0, 1.5), std::invalid_argument);
  CHECK_THROWS_AS(pl::TabularMdp(std::vector<std::size_t>{}), std::invalid_argument);
  pl::RelativeValueIterationParameters bad;
  bad.tau = 0.0;
  CHECK_THROWS_WITH(bad.validate(), Contains("tau"));
  bad = {};
  bad.tolerance = -1.0;
  CHECK_THROWS_WITH(bad.validate(), Contains("tolerance"));

  // Two absorbing states: the stationary distribution is not unique.
  pl::TabularMdp two(std::vector<std::size_t>{1, 1});
  two.add_transition(0, 0, 0, 1.0, 1.0);
  two.add_transition(1, 0, 1, 1.0, 0.0);
  CHECK_THROWS_AS(pl::average_reward(two, {0, 0}), std::domain_error);
  CHECK_THROWS_AS(pl::average_reward(two, {0}), std::invalid_argument);
  CHECK_THROWS_AS(pl::average_reward(two, {0, 1}), std::invalid_argument);
}

TEST_CASE("access control: the exact MDP, its optimum and the optimal policy's shape") {
  const proxemics::examples::access_control::Task task{};
  const pl::TabularMdp mdp = proxemics::examples::access_control::make_mdp(task);
  REQUIRE(mdp.num_states() == 44);
  REQUIRE_NOTHROW(mdp.validate());
  CHECK(mdp.num_actions(task.state(0, 3)) == 1);
  CHECK(mdp.num_actions(task.state(1, 0)) == 2);
  CHECK(mdp.expected_reward(task.state(3, 2), 1) == 4.0);
  CHECK(mdp.expected_reward(task.state(3, 2), 0) == 0.0);

  const auto rvi = pl::relative_value_iteration(mdp);
  REQUIRE(rvi.converged);
  // The gain of the RVI policy, evaluated exactly and by iterating the chain.
  CHECK_THAT(pl::average_reward(mdp, rvi.policy), WithinAbs(rvi.rho, 1e-9));
  CHECK_THAT(simulated_gain(mdp, rvi.policy, 20000), WithinAbs(rvi.rho, 1e-3));
  // Policy-iteration optimality: no single-state change of the policy improves the gain.
  for (std::size_t s = 0; s < 44; ++s) {
    for (std::size_t a = 0; a < mdp.num_actions(s); ++a) {
      auto other = rvi.policy;
      other[s] = a;
      REQUIRE(pl::average_reward(mdp, other) <= rvi.rho + 1e-9);
    }
  }
  // Never reject priority 8 with a free server; always-accept and always-reject are worse.
  for (std::size_t free = 1; free <= 10; ++free) {
    CHECK(rvi.policy[task.state(free, 3)] == 1);
  }
  std::vector<std::size_t> accept(44), reject(44, 0);
  for (std::size_t s = 0; s < 44; ++s) {
    accept[s] = task.actions(s) - 1;
  }
  CHECK(pl::average_reward(mdp, accept) < rvi.rho - 0.1);
  CHECK(pl::average_reward(mdp, reject) == 0.0);
  // The accept-everything gain equals its simulation.
  CHECK_THAT(simulated_gain(mdp, accept, 20000), WithinAbs(pl::average_reward(mdp, accept), 1e-3));
}

TEST_CASE("access control: the simulator follows the MDP's transition law") {
  const proxemics::examples::access_control::Task task{};
  const pl::TabularMdp mdp = proxemics::examples::access_control::make_mdp(task);
  proxemics::examples::access_control::Simulator sim(task, 99);
  const std::size_t s = task.state(4, 1);
  std::vector<double> freq(44, 0.0);
  constexpr int n = 200000;
  for (int i = 0; i < n; ++i) {
    const auto t = sim.step(s, 1);
    REQUIRE(t.reward == 2.0);
    freq[t.next_state] += 1.0 / n;
  }
  std::vector<double> exact(44, 0.0);
  for (const auto& o : mdp.outcomes(s, 1)) {
    exact[o.next_state] += o.probability;
  }
  for (std::size_t t = 0; t < 44; ++t) {
    CHECK_THAT(freq[t], WithinAbs(exact[t], 0.005));
  }
}
