#include <proxemics/planning/detail/transition.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using Catch::Matchers::WithinRel;
using proxemics::planning::TransitionTest;
using proxemics::planning::TrrtSettings;
using proxemics::planning::detail::TransitionControl;

namespace {
TrrtSettings devaurs_settings() {
  TrrtSettings s;
  s.transition = TransitionTest::devaurs;
  s.initial_temperature_devaurs = 100.0;
  s.temp_change_factor = 0.1;
  s.path_length_weight = 0.0;
  return s;
}
}  // namespace

TEST_CASE("devaurs test: cost range over the tree's nodes only, cheapest to costliest") {
  TransitionControl control(devaurs_settings(), 10.0);
  std::mt19937_64 rng(1);
  CHECK(control.cost_range() == 0.0);
  control.record_node_cost(1.0);  // the root
  control.observe_cost(50.0);     // an evaluated state that never became a node: no effect
  CHECK(control.cost_range() == 0.0);
  CHECK(control.accept(1.0, 1.0, 0.5, rng));  // work 0 < 1e-4: accepted, T unchanged
  CHECK(control.temperature() == 100.0);
  control.record_node_cost(3.0);
  CHECK(control.cost_range() == 2.0);
  control.record_node_cost(0.5);  // cheaper than the root: the range widens down to it
  CHECK(control.cost_range() == 2.5);
  // w = 0.1 < T·ln 2: accepted, T /= exp(w / (0.1 · range)) = exp(0.4).
  CHECK(control.accept(0.0, 0.1, 0.5, rng));
  CHECK_THAT(control.temperature(), WithinRel(100.0 / std::exp(0.4), 1e-12));
  // w = 80 > 67.03·ln 2 = 46.46: refused, T *= exp(0.1).
  CHECK_FALSE(control.accept(0.0, 80.0, 0.5, rng));
  CHECK_THAT(control.temperature(), WithinRel(100.0 / std::exp(0.4) * std::exp(0.1), 1e-12));
  // Downhill moves cost only their length: with ε = 0 they always pass.
  CHECK(control.accept(5.0, 1.0, 0.5, rng));
}

TEST_CASE("default frontier threshold: the step for jaillet, 1% of the box diagonal for devaurs") {
  TrrtSettings s;
  s.step = 0.5;
  s.transition = TransitionTest::jaillet;
  CHECK(TransitionControl::default_frontier_threshold(s, 10.0) == 0.5);
  s.transition = TransitionTest::devaurs;
  CHECK_THAT(TransitionControl::default_frontier_threshold(s, 10.0), WithinRel(0.1, 1e-12));
  CHECK_THAT(TransitionControl(s, 20.0).frontier_threshold(), WithinRel(0.2, 1e-12));
  s.frontier_threshold = 0.3;  // an explicit threshold wins for both
  CHECK(TransitionControl::default_frontier_threshold(s, 10.0) == 0.3);
  s.transition = TransitionTest::jaillet;
  CHECK(TransitionControl::default_frontier_threshold(s, 10.0) == 0.3);
}

TEST_CASE("minimum-expansion control: OMPL's attempt counts (devaurs), node counts (jaillet)") {
  SECTION("devaurs: refinement / frontier attempts <= rho, both counts starting at 1") {
    TrrtSettings s = devaurs_settings();
    s.refinement_ratio = 0.5;
    TransitionControl control(s, 10.0);               // threshold 0.1
    CHECK_FALSE(control.expansion_allowed(0.05, 1));  // 1/1 > 0.5
    CHECK(control.expansion_allowed(0.2, 1));         // frontier: always; frontier count 2
    CHECK(control.expansion_allowed(0.05, 1));        // 1/2 <= 0.5; refinement count 2
    CHECK_FALSE(control.expansion_allowed(0.05, 1));  // 2/2 > 0.5
    // Adding nodes does not change the counts: OMPL counts attempts, not nodes.
    control.record_node(0.05, 1.0);
    control.record_node(0.05, 1.0);
    CHECK(control.expansion_allowed(0.2, 1));         // frontier count 3
    CHECK_FALSE(control.expansion_allowed(0.05, 1));  // 2/3 > 0.5
    CHECK(control.expansion_allowed(0.2, 1));         // frontier count 4
    CHECK(control.expansion_allowed(0.05, 1));        // 2/4 <= 0.5; refinement count 3
  }
  SECTION("jaillet: refinement nodes at most rho of the tree, counted when added") {
    TrrtSettings s;
    s.transition = TransitionTest::jaillet;
    s.step = 0.5;  // the threshold
    s.refinement_ratio = 0.5;
    TransitionControl control(s, 10.0);
    CHECK(control.expansion_allowed(0.2, 1));  // (0 + 1) / (1 + 1) = 0.5
    CHECK(control.expansion_allowed(0.2, 1));  // not counted until added
    control.record_node(0.2, 1.0);
    CHECK_FALSE(control.expansion_allowed(0.2, 2));  // (1 + 1) / (2 + 1) > 0.5
    CHECK(control.expansion_allowed(0.2, 3));        // (1 + 1) / (3 + 1) = 0.5
    CHECK(control.expansion_allowed(0.6, 2));        // frontier samples always pass
  }
  SECTION("none: no control") {
    TrrtSettings s;
    s.transition = TransitionTest::none;
    s.refinement_ratio = 0.0;
    TransitionControl control(s, 10.0);
    CHECK(control.expansion_allowed(0.0, 100));
  }
}
