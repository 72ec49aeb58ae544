#include <proxemics/learning/policies.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using proxemics::learning::EpsilonGreedyPolicy;
using proxemics::learning::EpsilonSchedule;
using proxemics::learning::GreedyPolicy;
using proxemics::learning::QTable;

TEST_CASE("the greedy policy picks the best action, and among ties each with equal frequency") {
  QTable<double> q(2, 4);
  q(0, 0) = 1.0;
  q(0, 1) = 3.0;
  q(0, 2) = 2.0;
  q(0, 3) = 0.0;
  q(1, 0) = 5.0;
  q(1, 1) = 1.0;
  q(1, 2) = 5.0;
  q(1, 3) = 5.0;
  std::mt19937_64 rng(42);
  const GreedyPolicy greedy;
  for (int i = 0; i < 100; ++i) {
    CHECK(greedy.select(q, 0, rng) == 1);
  }
  constexpr int n = 60000;
  std::array<int, 4> counts{};
  for (int i = 0; i < n; ++i) {
    ++counts[greedy.select(q, 1, rng)];
  }
  CHECK(counts[1] == 0);
  for (int a : {0, 2, 3}) {
    // sd of a frequency ~ sqrt(p(1-p)/n) = 0.0019; 0.01 is > 5 sd.
    CHECK_THAT(counts[static_cast<std::size_t>(a)] / double(n), WithinAbs(1.0 / 3.0, 0.01));
  }
}

TEST_CASE("the greedy policy respects per-state action counts") {
  QTable<double> q(std::vector<std::size_t>{2, 4}, 0.0);
  q(0, 1) = -1.0;
  std::mt19937_64 rng(1);
  const GreedyPolicy greedy;
  for (int i = 0; i < 200; ++i) {
    CHECK(greedy.select(q, 0, rng) == 0);  // action 1 worse, actions 2, 3 do not exist
    CHECK(greedy.select(q, 1, rng) < 4);
  }
}

TEST_CASE("epsilon-greedy: exploring with probability epsilon, uniformly over all actions") {
  QTable<double> q(1, 4);
  q(0, 2) = 1.0;
  std::mt19937_64 rng(7);
  EpsilonGreedyPolicy policy(0.2);
  constexpr int n = 100000;
  std::array<int, 4> counts{};
  for (int i = 0; i < n; ++i) {
    ++counts[policy.select(q, 0, rng)];
  }
  CHECK(policy.time() == n);
  // P(greedy) = 1 - eps + eps/4 = 0.85, others eps/4 = 0.05 (sd 0.0011 and 0.0007).
  CHECK_THAT(counts[2] / double(n), WithinAbs(0.85, 0.006));
  for (std::size_t a : {0u, 1u, 3u}) {
    CHECK_THAT(counts[a] / double(n), WithinAbs(0.05, 0.004));
  }
}

TEST_CASE("epsilon-greedy with epsilon 0 is greedy, with epsilon 1 uniform") {
  QTable<double> q(1, 3);
  q(0, 1) = 1.0;
  std::mt19937_64 rng(3);
  EpsilonGreedyPolicy greedy(0.0);
  for (int i = 0; i < 1000; ++i) {
    CHECK(greedy.select(q, 0, rng) == 1);
  }
  EpsilonGreedyPolicy uniform(1.0);
  std::array<int, 3> counts{};
  for (int i = 0; i < 30000; ++i) {
    ++counts[uniform.select(q, 0, rng)];
  }
  for (int c : counts) {
    CHECK_THAT(c / 30000.0, WithinAbs(1.0 / 3.0, 0.015));
  }
}

TEST_CASE("the same seed gives the same choices") {
  QTable<double> q(1, 5);
  std::mt19937_64 a(11);
  std::mt19937_64 b(11);
  EpsilonGreedyPolicy pa(0.3);
  EpsilonGreedyPolicy pb(0.3);
  for (int i = 0; i < 500; ++i) {
    REQUIRE(pa.select(q, 0, a) == pb.select(q, 0, b));
  }
}

TEST_CASE("epsilon schedules: constant and max(eps_min, eps0 decay^t)") {
  const auto c = EpsilonSchedule::constant(0.1);
  CHECK(c.at(0) == 0.1);
  CHECK(c.at(1000000) == 0.1);
  const auto e = EpsilonSchedule::exponential(0.1, 0.99985, 0.005);
  CHECK(e.at(0) == 0.1);
  CHECK_THAT(e.at(1000), WithinAbs(0.1 * std::pow(0.99985, 1000.0), 1e-15));
  CHECK(e.at(100000) == 0.005);  // 0.1 * 0.99985^1e5 = 3e-8 < floor

  EpsilonGreedyPolicy policy(e);
  QTable<double> q(1, 2);
  std::mt19937_64 rng(5);
  CHECK(policy.epsilon() == 0.1);
  for (int i = 0; i < 1000; ++i) {
    policy.select(q, 0, rng);
  }
  CHECK(policy.epsilon() == e.at(1000));
  policy.set_time(0);
  CHECK(policy.epsilon() == 0.1);
}

TEST_CASE("epsilon schedules reject bad parameters, naming them") {
  CHECK_THROWS_WITH(EpsilonSchedule::constant(-0.1), Contains("epsilon0"));
  CHECK_THROWS_WITH(EpsilonSchedule::constant(1.5), Contains("epsilon0"));
  CHECK_THROWS_WITH(EpsilonSchedule::exponential(0.1, 0.0, 0.0), Contains("decay"));
  CHECK_THROWS_WITH(EpsilonSchedule::exponential(0.1, 1.1, 0.0), Contains("decay"));
  CHECK_THROWS_WITH(EpsilonSchedule::exponential(0.1, 0.9, 0.2), Contains("epsilon_min"));
  CHECK_THROWS_WITH(EpsilonGreedyPolicy(std::nan("")), Contains("epsilon0"));
}
