// The factored learner of the paper's protocol: one R-learner per parameter (11 states × 3
// actions), sharing the reward, with the joint move on the constrained grid.
#include <proxemics/learning/grid_space.hpp>
#include <proxemics/learning/policies.hpp>
#include <proxemics/learning/r_learning.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <random>
#include <vector>

namespace pl = proxemics::learning;

namespace {
// A reward peaked at the target point, as the simulated feedback is at the ground truth.
double reward(const pl::GridPoint& p, const pl::GridPoint& target) {
  double d = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    d += std::abs(static_cast<double>(p[i]) - static_cast<double>(target[i]));
  }
  return 10.0 / (1.0 + d);
}
}  // namespace

TEST_CASE("three single-parameter R-learners find the peak of a shared reward") {
  const pl::GridAxis axis{0.0, 0.1, 11};
  const pl::JointMoves moves(pl::GridSpace::uniform(3, axis), pl::non_decreasing);
  const pl::GridPoint target = moves.space().point_of({0.2, 0.5, 0.8});
  int converged = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    pl::GridPoint p = moves.space().point_of({0.0, 0.5, 1.0});
    pl::RLearningParameters<double> params;
    params.alpha = 0.5;
    params.rho0 = reward(p, target);  // rho0 = R(initial means)
    std::vector<pl::RLearner<double>> learners(3, pl::RLearner<double>(axis.count, 3, params));
    std::vector<pl::EpsilonGreedyPolicy> policies(
        3, pl::EpsilonGreedyPolicy(pl::EpsilonSchedule::exponential(0.1, 0.99985, 0.005)));
    std::mt19937_64 rng(seed);
    for (int t = 0; t < 20000; ++t) {
      std::vector<pl::Move> m(3);
      for (std::size_t i = 0; i < 3; ++i) {
        m[i] = static_cast<pl::Move>(policies[i].select(learners[i].q(), p[i], rng));
      }
      const pl::GridPoint next = moves.apply(p, m);
      const double r = reward(next, target);
      for (std::size_t i = 0; i < 3; ++i) {
        learners[i].step(p[i], static_cast<std::size_t>(m[i]), r, next[i]);
      }
      p = next;
    }
    converged += p == target ? 1 : 0;
  }
  CHECK(converged >= 4);
}
