#include <proxemics/personal.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using proxemics::personal::Acceptable;
using proxemics::personal::ApproachChain;
using proxemics::personal::ApproachMove;
using proxemics::personal::MemoryParameters;
using proxemics::personal::Observation;
using proxemics::personal::PersonalMemory;
using proxemics::personal::ReactedAt;
using proxemics::personal::Reward;
using proxemics::social::Gender;

namespace {
Observation ann() {
  Observation o;
  o.id = "ann";
  o.gender = Gender::female;
  o.relationship = 0.58;
  o.position = Eigen::Vector2d(3.0, 3.0);
  o.facing = 0.3;
  return o;
}
const Eigen::Vector2d robot(3.75, 0.5);

// A person whose satisfaction peaks where the robot stops `preferred` metres away: unimodal in
// the approach distance, as the band reward of Eq. 11 is.
double satisfaction(double distance, double preferred) {
  return 1.0 - std::abs(distance - preferred) / 0.1;
}
}  // namespace

TEST_CASE(
    "approach chain: nodes sorted by sigma_si and approach distance, every ordered state once",
    "[personal]") {
  const MemoryParameters p;
  const ApproachChain c(p.geometry, ann(), robot);
  std::size_t states = 0;
  for (std::size_t k = 0; k < c.nodes().size(); ++k) {
    const auto& n = c.nodes()[k];
    states += n.states.size();
    for (std::size_t s : n.states) CHECK(c.node_of(s) == k);
    if (k > 0) {
      CHECK(n.sigma_si > c.nodes()[k - 1].sigma_si);
      CHECK(n.approach_distance > c.nodes()[k - 1].approach_distance);
    }
  }
  CHECK(states == 165);  // C(11, 3) strictly increasing means on the 0.1 grid
  // A state the memory never proposes (not strictly increasing) has no node.
  CHECK(c.node_of(0) == ApproachChain::npos);
  CHECK_THROWS_WITH(c.move(0, ApproachMove::closer, 0.03), Contains("not strictly increasing"));
}

TEST_CASE(
    "approach chain: moves go one node, or about a jump, closer or farther; past the ends they "
    "stay",
    "[personal]") {
  const MemoryParameters p;
  const ApproachChain c(p.geometry, ann(), robot);
  const std::size_t last = c.nodes().size() - 1;
  CHECK(c.target(0, ApproachMove::closer, 0.03) == 0);
  CHECK(c.target(last, ApproachMove::farther, 0.03) == last);
  CHECK(c.target(3, ApproachMove::closer, 0.03) == 2);
  CHECK(c.target(3, ApproachMove::farther, 0.03) == 4);
  const std::size_t far = c.target(0, ApproachMove::much_farther, 0.03);
  CHECK(far >= 1);
  const bool within_jump =
      c.nodes()[far].approach_distance - c.nodes()[0].approach_distance <= 0.03 + 1e-12;
  CHECK((within_jump || far == 1));
  if (far + 1 < c.nodes().size())
    CHECK(c.nodes()[far + 1].approach_distance - c.nodes()[0].approach_distance > 0.03);
  // A move's state lies in the target node.
  const std::size_t s = c.nodes()[3].states.front();
  CHECK(c.node_of(c.move(s, ApproachMove::farther, 0.03)) == 4);
  CHECK(c.move(s, ApproachMove::stay, 0.03) == s);
}

TEST_CASE(
    "memory: the first proposal is the initial means, with sigma_si and approach distance of the "
    "robot's model",
    "[personal]") {
  PersonalMemory m;
  const auto& p = m.propose(ann(), robot);
  CHECK(p.trial == 0);
  CHECK(p.means.familiar == 0.0);
  CHECK(p.means.acquaintance == 0.5);
  CHECK(p.means.stranger == 1.0);
  const proxemics::social::RelationshipModel<double> model;
  CHECK_THAT(p.sigma_si, WithinAbs(model.sigma_si(Gender::female,
                                                  100.0 * (ann().position - robot).norm(), 0.58),
                                   1e-15));
  // B_p at e^-2 along 45°, v = 0 (σ_front = σ_f0 = 0.5): ρ² (k cos² + k_si sin²) = 2.
  const double k = 1.0 / (2 * 0.25), ks = 1.0 / (2 * p.sigma_si * p.sigma_si);
  CHECK_THAT(p.approach_distance, WithinAbs(std::sqrt(2.0 / (0.5 * k + 0.5 * ks)), 1e-12));
  CHECK(m.pending("ann") != nullptr);
  CHECK(m.contains("ann"));
  CHECK(m.size() == 1);
}

TEST_CASE("memory: misuse is an exception naming the person, and changes nothing", "[personal]") {
  PersonalMemory m;
  CHECK_THROWS_AS(m.feedback("bob", Reward{1.0}), std::out_of_range);
  CHECK_THROWS_WITH(m.feedback("bob", Reward{1.0}), Contains("unknown person 'bob'"));
  m.propose(ann(), robot);
  m.feedback("ann", Reward{1.0});
  CHECK_THROWS_AS(m.feedback("ann", Reward{1.0}), std::logic_error);
  CHECK_THROWS_WITH(m.feedback("ann", Acceptable{true}), Contains("without a pending proposal"));
  m.propose(ann(), robot);
  CHECK_THROWS_WITH(m.feedback("ann", Reward{std::numeric_limits<double>::quiet_NaN()}),
                    Contains("must be finite"));
  CHECK_THROWS_WITH(m.feedback("ann", Reward{std::numeric_limits<double>::infinity()}),
                    Contains("must be finite"));
  CHECK_THROWS_WITH(m.feedback("ann", ReactedAt{-0.1}), Contains("finite and >= 0"));
  CHECK(m.pending("ann") != nullptr);  // still pending after the refused answers
  CHECK(m.person("ann").trials == 1);
  Observation o = ann();
  o.id = "cy";
  for (double r : {-0.01, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    o.relationship = r;
    CHECK_THROWS_WITH(m.propose(o, robot), Contains("relationship must be in [0, 1]"));
  }
  CHECK_FALSE(m.contains("cy"));
  o.relationship = 0.5;
  o.id = "";
  CHECK_THROWS_WITH(m.propose(o, robot), Contains("empty person id"));
  o.id = "cy";
  o.position.x() = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(m.propose(o, robot), Contains("must be finite"));
  CHECK_THROWS_WITH(m.propose(ann(), Eigen::Vector2d(std::nan(""), 0.0)),
                    Contains("robot position"));
  CHECK_THROWS_AS(m.person("nobody"), std::out_of_range);
}

TEST_CASE("memory: parameters are validated", "[personal]") {
  MemoryParameters p;
  p.initial = {0.5, 0.5, 1.0};
  CHECK_THROWS_WITH(PersonalMemory(p), Contains("strictly increasing"));
  p = MemoryParameters{};
  p.initial = {0.05, 0.5, 1.0};
  CHECK_THROWS_WITH(PersonalMemory(p), Contains("on the grid"));
  p = MemoryParameters{};
  p.learner.optimism = -1.0;
  CHECK_THROWS_WITH(PersonalMemory(p), Contains("optimism"));
  p = MemoryParameters{};
  p.learner.jump = 0.0;
  CHECK_THROWS_WITH(PersonalMemory(p), Contains("jump"));
  p = MemoryParameters{};
  p.reaction_scale = 0.0;
  CHECK_THROWS_WITH(PersonalMemory(p), Contains("reaction_scale"));
  p = MemoryParameters{};
  p.geometry.grid_step = 0.3;
  CHECK_THROWS_WITH(PersonalMemory(p), Contains("grid_step"));
}

TEST_CASE("memory: a proposal pending is re-evaluated, not redrawn, when the person is seen again",
          "[personal]") {
  PersonalMemory m;
  m.propose(ann(), robot);
  m.feedback("ann", Reward{0.0});
  const auto first = m.propose(ann(), robot);
  Observation moved = ann();
  moved.position = Eigen::Vector2d(5.0, 4.0);
  const auto again = m.propose(moved, robot);
  CHECK(again.state == first.state);
  CHECK(again.trial == first.trial);
  CHECK(again.sigma_si != first.sigma_si);  // r_r changed
  m.withdraw("ann");
  CHECK(m.pending("ann") == nullptr);
  CHECK(m.person("ann").trials == 1);
}

TEST_CASE("memory: each person learns their own preferred distance from each kind of feedback",
          "[personal]") {
  const MemoryParameters p;
  const ApproachChain c(p.geometry, ann(), robot);
  // A preferred distance on a node in the middle of the chain, so that the best state is unique.
  const std::size_t k_best = c.nodes().size() / 3;
  const double preferred = c.nodes()[k_best].approach_distance;
  SECTION("reward") {
    PersonalMemory m(p, 7);
    for (int t = 0; t < 150; ++t) {
      const auto& q = m.propose(ann(), robot);
      m.feedback("ann", Reward{satisfaction(q.approach_distance, preferred)});
    }
    CHECK(c.node_of(m.best_state("ann")) == k_best);
    const auto& q = m.propose(ann(), robot);
    CHECK_THAT(q.approach_distance, WithinAbs(preferred, 0.02));
  }
  SECTION("yes/no: ends inside the accepted band") {
    PersonalMemory m(p, 7);
    for (int t = 0; t < 150; ++t) {
      const auto& q = m.propose(ann(), robot);
      m.feedback("ann", Acceptable{std::abs(q.approach_distance - preferred) < 0.02});
    }
    CHECK(std::abs(c.nodes()[c.node_of(m.best_state("ann"))].approach_distance - preferred) < 0.02);
  }
  SECTION("reaction distance when too close, yes/no otherwise") {
    PersonalMemory m(p, 7);
    for (int t = 0; t < 150; ++t) {
      const auto& q = m.propose(ann(), robot);
      if (q.approach_distance < preferred - 1e-12)
        m.feedback("ann", ReactedAt{preferred});
      else
        m.feedback("ann", Acceptable{q.approach_distance < preferred + 0.02});
    }
    const double d = c.nodes()[c.node_of(m.best_state("ann"))].approach_distance;
    CHECK(d >= preferred - 1e-12);
    CHECK(d < preferred + 0.02);
  }
}

TEST_CASE("memory: people are independent, and a seed gives the same proposals", "[personal]") {
  const auto run = [](std::uint64_t seed, bool with_bob) {
    PersonalMemory m(MemoryParameters{}, seed);
    Observation bob = ann();
    bob.id = "bob";
    bob.gender = Gender::male;
    bob.relationship = 0.9;
    std::vector<std::size_t> states;
    for (int t = 0; t < 60; ++t) {
      const auto& q = m.propose(ann(), robot);
      states.push_back(q.state);
      m.feedback("ann", Reward{satisfaction(q.approach_distance, 0.8)});
      if (with_bob) {
        const auto& b = m.propose(bob, robot);
        m.feedback("bob", Reward{satisfaction(b.approach_distance, 0.7)});
      }
    }
    return states;
  };
  CHECK(run(3, false) == run(3, false));
  CHECK(run(3, false) == run(3, true));  // bob's trials do not touch ann's learner or random stream
}

TEST_CASE("memory: the lateral spread reads each person's current means", "[personal]") {
  PersonalMemory m;
  const auto& q = m.propose(ann(), robot);
  proxemics::social::Person<double> p;
  p.id = "ann";
  p.gender = Gender::female;
  p.relationship = 0.58;
  p.position = ann().position;
  CHECK(m.lateral_spread()(p, robot) == q.sigma_si);
  p.id = "stranger";  // unknown: the initial means
  const proxemics::social::RelationshipModel<double> model;
  CHECK(m.sigma_si(p, robot) ==
        model.sigma_si(Gender::female, 100.0 * (p.position - robot).norm(), 0.58));
}
