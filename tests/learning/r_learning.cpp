#include <proxemics/learning/q_learning.hpp>
#include <proxemics/learning/r_learning.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using proxemics::learning::QLearner;
using proxemics::learning::QLearningParameters;
using proxemics::learning::QTable;
using proxemics::learning::RhoUpdate;
using proxemics::learning::RLearner;
using proxemics::learning::RLearningParameters;

namespace {
// Q(0, ·) = (2, 1): action 0 greedy; Q(1, ·) = (3, 0): max Q(1, ·) = 3.
QTable<double> hand_table() {
  QTable<double> q(2, 2);
  q(0, 0) = 2.0;
  q(0, 1) = 1.0;
  q(1, 0) = 3.0;
  q(1, 1) = 0.0;
  return q;
}

RLearningParameters<double> hand_parameters(RhoUpdate update = RhoUpdate::greedy_gated) {
  RLearningParameters<double> p;
  p.alpha = 0.5;
  p.beta = 0.1;
  p.rho0 = 1.0;
  p.rho_update = update;
  return p;
}
}  // namespace

TEST_CASE("the defaults are alpha 0.1, beta 0.01, rho0 0, Q0 0, gated rho") {
  const RLearningParameters<double> p;
  CHECK(p.alpha == 0.1);
  CHECK(p.beta == 0.01);
  CHECK(p.rho0 == 0.0);
  CHECK(p.initial_q == 0.0);
  CHECK(p.rho_update == RhoUpdate::greedy_gated);
  const RLearner<double> learner(3, 2);
  CHECK(learner.rho() == 0.0);
  CHECK(learner.q().num_states() == 3);
  CHECK(learner.q()(2, 1) == 0.0);
}

TEST_CASE("R-learning: a greedy step updates Q and rho by hand-computed amounts") {
  RLearner<double> learner(hand_table(), hand_parameters());
  // delta = r - rho + max Q(1,.) - Q(0,0) = 4 - 1 + 3 - 2 = 4
  const double delta = learner.step(0, 0, 4.0, 1);
  CHECK_THAT(delta, WithinAbs(4.0, 1e-15));
  CHECK_THAT(learner.q()(0, 0), WithinAbs(2.0 + 0.5 * 4.0, 1e-15));
  // rho += beta (r - rho + max Q(1,.) - max Q(0,.)) = 1 + 0.1 (4 - 1 + 3 - 2)
  CHECK_THAT(learner.rho(), WithinAbs(1.4, 1e-15));
  // Now Q(0,.) = (4, 1); action 1 is not greedy: Q moves, rho does not.
  const double delta2 = learner.step(0, 1, 2.0, 1);
  CHECK_THAT(delta2, WithinAbs(2.0 - 1.4 + 3.0 - 1.0, 1e-15));
  CHECK_THAT(learner.q()(0, 1), WithinAbs(1.0 + 0.5 * 2.6, 1e-14));
  CHECK_THAT(learner.rho(), WithinAbs(1.4, 1e-15));
  // Only (0, 0) and (0, 1) changed.
  CHECK(learner.q()(1, 0) == 3.0);
  CHECK(learner.q()(1, 1) == 0.0);
}

TEST_CASE("R-learning tests greediness before the Q update") {
  SECTION("a non-greedy action that becomes greedy leaves rho alone") {
    RLearner<double> learner(hand_table(), hand_parameters());
    learner.step(0, 1, 10.0, 1);  // delta = 10 - 1 + 3 - 1 = 11, Q(0,1) = 6.5 > Q(0,0) = 2
    CHECK_THAT(learner.q()(0, 1), WithinAbs(6.5, 1e-15));
    CHECK(learner.rho() == 1.0);
  }
  SECTION("a greedy action that stops being greedy still updates rho, with pre-update values") {
    RLearner<double> learner(hand_table(), hand_parameters());
    learner.step(0, 0, -10.0, 1);  // delta = -10 - 1 + 3 - 2 = -10, Q(0,0) = -3 < Q(0,1) = 1
    CHECK_THAT(learner.q()(0, 0), WithinAbs(-3.0, 1e-15));
    // rho = 1 + 0.1 (-10 - 1 + 3 - 2) = 0, with max Q(0,.) = 2 taken before the update.
    CHECK_THAT(learner.rho(), WithinAbs(0.0, 1e-15));
  }
  SECTION("tied actions are all greedy") {
    QTable<double> q(2, 3, 0.5);
    RLearner<double> learner(q, hand_parameters());
    learner.step(0, 1, 3.0, 1);  // Q(0,1) = 0.5 ties with the others: greedy; delta = 2
    CHECK_THAT(learner.rho(), WithinAbs(1.0 + 0.1 * 2.0, 1e-15));
  }
}

TEST_CASE("the differential variant updates rho by beta delta after every step") {
  RLearner<double> learner(hand_table(), hand_parameters(RhoUpdate::differential));
  learner.step(0, 1, 10.0, 1);  // not greedy, delta = 11
  CHECK_THAT(learner.q()(0, 1), WithinAbs(6.5, 1e-15));
  CHECK_THAT(learner.rho(), WithinAbs(1.0 + 0.1 * 11.0, 1e-14));
  learner.step(1, 1, 0.0, 0);  // delta = 0 - 2.1 + 6.5 - 0 = 4.4
  CHECK_THAT(learner.q()(1, 1), WithinAbs(0.5 * 4.4, 1e-14));
  CHECK_THAT(learner.rho(), WithinAbs(2.1 + 0.1 * 4.4, 1e-14));
}

TEST_CASE("R-learning rejects bad parameters, naming them") {
  auto with = [](auto change) {
    RLearningParameters<double> p;
    change(p);
    return p;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(RLearner<double>(2, 2, with([](auto& p) { p.alpha = 0.0; })),
                    Contains("alpha"));
  CHECK_THROWS_WITH(RLearner<double>(2, 2, with([](auto& p) { p.alpha = 1.5; })),
                    Contains("alpha"));
  CHECK_THROWS_WITH(RLearner<double>(2, 2, with([&](auto& p) { p.alpha = nan; })),
                    Contains("alpha"));
  CHECK_THROWS_WITH(RLearner<double>(2, 2, with([](auto& p) { p.beta = -0.1; })), Contains("beta"));
  CHECK_THROWS_WITH(RLearner<double>(2, 2, with([&](auto& p) { p.rho0 = inf; })), Contains("rho0"));
  CHECK_THROWS_WITH(RLearner<double>(2, 2, with([&](auto& p) { p.initial_q = nan; })),
                    Contains("initial_q"));
  CHECK_NOTHROW(RLearner<double>(2, 2, with([](auto& p) {
                                   p.alpha = 1.0;
                                   p.beta = 1.0;
                                 })));
  CHECK_THROWS_AS(RLearner<double>(0, 2), std::invalid_argument);
  CHECK_THROWS_AS(RLearner<double>(2, 0), std::invalid_argument);
}

TEST_CASE("R-learning rejects transitions outside the table and leaves the learner unchanged") {
  RLearner<double> learner(hand_table(), hand_parameters());
  CHECK_THROWS_AS(learner.step(2, 0, 1.0, 0), std::out_of_range);
  CHECK_THROWS_AS(learner.step(0, 2, 1.0, 0), std::out_of_range);
  CHECK_THROWS_AS(learner.step(0, 0, 1.0, 5), std::out_of_range);
  CHECK_THROWS_WITH(learner.step(0, 0, std::numeric_limits<double>::quiet_NaN(), 1),
                    Contains("reward"));
  CHECK(learner.q()(0, 0) == 2.0);
  CHECK(learner.rho() == 1.0);
  CHECK_THROWS_WITH(learner.set_rho(std::numeric_limits<double>::infinity()), Contains("rho"));
}

TEST_CASE("R-learning with per-state action counts") {
  RLearningParameters<double> p;
  p.initial_q = 1.0;
  RLearner<double> learner(std::vector<std::size_t>{1, 3}, p);
  CHECK(learner.q().num_actions(0) == 1);
  CHECK(learner.q().num_actions(1) == 3);
  CHECK_THROWS_AS(learner.step(0, 1, 0.0, 1), std::out_of_range);
  learner.step(0, 0, 2.0, 1);  // greedy (only action): delta = 2 - 0 + 1 - 1 = 2
  CHECK_THAT(learner.q()(0, 0), WithinAbs(1.2, 1e-15));
  CHECK_THAT(learner.rho(), WithinAbs(0.02, 1e-15));
}

TEST_CASE("R-learning in float") {
  RLearningParameters<float> p;
  p.alpha = 0.5f;
  RLearner<float> learner(2, 2, p);
  CHECK(learner.step(0, 0, 1.0f, 1) == 1.0f);
  CHECK(learner.q()(0, 0) == 0.5f);
}

TEST_CASE("Q-learning: hand-computed steps and validation") {
  QLearningParameters<double> p;
  p.alpha = 0.5;
  p.gamma = 0.9;
  QLearner<double> learner(hand_table(), p);
  // delta = r + gamma max Q(1,.) - Q(0,0) = 1 + 2.7 - 2
  CHECK_THAT(learner.step(0, 0, 1.0, 1), WithinAbs(1.7, 1e-15));
  CHECK_THAT(learner.q()(0, 0), WithinAbs(2.85, 1e-15));
  // Terminal: delta = r - Q(0,1) = 3 - 1
  CHECK_THAT(learner.step_terminal(0, 1, 3.0), WithinAbs(2.0, 1e-15));
  CHECK_THAT(learner.q()(0, 1), WithinAbs(2.0, 1e-15));

  const QLearningParameters<double> defaults;
  CHECK(defaults.alpha == 0.1);
  CHECK(defaults.gamma == 0.9);
  auto bad_gamma = defaults;
  bad_gamma.gamma = 1.0;
  CHECK_THROWS_WITH(QLearner<double>(2, 2, bad_gamma), Contains("gamma"));
  auto bad_alpha = defaults;
  bad_alpha.alpha = 2.0;
  CHECK_THROWS_WITH(QLearner<double>(2, 2, bad_alpha), Contains("alpha"));
  CHECK_THROWS_AS(learner.step(0, 0, 1.0, 9), std::out_of_range);
}
