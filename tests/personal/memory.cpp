#include <proxemics/personal.hpp>

#include "common.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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
using test_personal::robot;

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

namespace {
// Everything a chain tells, state by state and node by node, the same bit for bit.
void check_same_chain(const ApproachChain& a, const ApproachChain& b) {
  REQUIRE(a.nodes().size() == b.nodes().size());
  for (std::size_t k = 0; k < a.nodes().size(); ++k) {
    const auto &x = a.nodes()[k], &y = b.nodes()[k];
    CHECK(x.sigma_si == y.sigma_si);
    CHECK(x.approach_distance == y.approach_distance);
    CHECK(std::vector<std::size_t>(x.states.begin(), x.states.end()) ==
          std::vector<std::size_t>(y.states.begin(), y.states.end()));
    CHECK(std::vector<std::size_t>(x.indices.begin(), x.indices.end()) ==
          std::vector<std::size_t>(y.indices.begin(), y.indices.end()));
  }
  for (std::size_t s = 0; s < 1331; ++s) {
    CHECK(a.sigma_si(s) == b.sigma_si(s));
    CHECK(a.approach_distance(s) == b.approach_distance(s));
    CHECK(a.node_of(s) == b.node_of(s));
  }
  CHECK(a.node_of_index() == b.node_of_index());
}
}  // namespace

TEST_CASE(
    "approach chain: a person who moves where the distance terms saturate keeps the chain's order, "
    "with their own approach distances",
    "[personal]") {
  const MemoryParameters p;
  const auto& g = p.geometry;
  // 1.2 m and 1.8 m from the robot (Near 1, Far below the firing tolerance), then walking.
  Observation here = ann(), there = ann();
  here.position = robot + Eigen::Vector2d(0.0, 1.2);
  there.position = robot + Eigen::Vector2d(1.8, 0.0);
  there.velocity = Eigen::Vector2d(0.4, 0.1);
  REQUIRE(g.sigma_key(here, robot) == g.sigma_key(there, robot));
  const ApproachChain built(g, there, robot);
  const ApproachChain derived(ApproachChain(g, here, robot), g, there, robot);
  check_same_chain(derived, built);
  // The walker's distances are their own (Eq. 3), not the standing person's.
  CHECK(derived.nodes()[0].approach_distance !=
        ApproachChain(g, here, robot).nodes()[0].approach_distance);
  // 5 m and 7 m: Far 1, Near not firing.
  Observation far = ann(), farther = ann();
  far.position = robot + Eigen::Vector2d(0.0, 5.0);
  farther.position = robot + Eigen::Vector2d(7.0, 0.0);
  CHECK(g.sigma_key(far, robot) == g.sigma_key(farther, robot));
  check_same_chain(ApproachChain(ApproachChain(g, far, robot), g, farther, robot),
                   ApproachChain(g, farther, robot));
  // Between 1.95 and 4.05 m the sigmoids change the rule strengths: other keys, and a chain of
  // another key is refused.
  Observation mid = ann();
  mid.position = robot + Eigen::Vector2d(0.0, 3.0);
  CHECK_FALSE(g.sigma_key(mid, robot) == g.sigma_key(here, robot));
  CHECK_FALSE(g.sigma_key(mid, robot) == g.sigma_key(far, robot));
  Observation other = here;
  other.relationship = 0.2;
  CHECK_FALSE(g.sigma_key(other, robot) == g.sigma_key(here, robot));
  CHECK_THROWS_WITH(ApproachChain(built, g, mid, robot), Contains("differ from the chain's"));
  CHECK_THROWS_AS(ApproachChain().node_of(0), std::logic_error);
}

TEST_CASE(
    "approach chain: the states sorted by (sigma_si, state), each sigma_si the model's own; a memo "
    "of sigma_si changes nothing",
    "[personal]") {
  const MemoryParameters p;
  const auto& g = p.geometry;
  ApproachChain::SigmaMemo memo;
  for (int t = 0; t < 24; ++t) {
    // A walker 1.5-4.5 m from the robot: the distance terms mostly do not saturate.
    Observation o = ann();
    o.gender = t % 2 ? Gender::male : Gender::female;
    o.relationship = 0.05 + 0.04 * t;
    o.position = robot + Eigen::Vector2d(0.3 * std::cos(t), 1.5 + 0.13 * t);
    const ApproachChain plain(g, o, robot), remembered(g, o, robot, &memo);
    check_same_chain(plain, remembered);
    // The reference: every strictly increasing state's sigma_si from the model, sorted.
    std::vector<std::pair<double, std::size_t>> each;
    for (std::size_t c = 2; c < 11; ++c)
      for (std::size_t b = 1; b < c; ++b)
        for (std::size_t a = 0; a < b; ++a)
          each.emplace_back(g.sigma_si({0.1 * static_cast<double>(a), 0.1 * static_cast<double>(b),
                                        0.1 * static_cast<double>(c)},
                                       o, robot),
                            a + 11 * (b + 11 * c));
    std::sort(each.begin(), each.end());
    std::vector<std::size_t> order;
    for (const auto& n : plain.nodes()) order.insert(order.end(), n.states.begin(), n.states.end());
    REQUIRE(order.size() == each.size());
    for (std::size_t k = 0; k < each.size(); ++k) {
      CHECK(order[k] == each[k].second);
      CHECK(plain.sigma_si(each[k].second) == each[k].first);
    }
  }
  CHECK(memo.size() > 0);
}

namespace {
// A walker's proposals over `steps` trials (observation(t), yes(approach distance, t)) equal those
// of a memory restored from the same record before each step (no chain cached, no memo).
template <class Seen, class Yes>
void check_walker_as_fresh(int steps, Seen&& observation, Yes&& yes) {
  PersonalMemory walked;
  for (int t = 0; t < steps; ++t) {
    const Observation o = observation(t);
    PersonalMemory fresh;
    if (walked.contains("ann")) fresh.restore("ann", walked.person("ann"));
    const auto a = walked.propose(o, robot);
    const auto b = fresh.propose(o, robot);
    CHECK(a.state == b.state);
    CHECK(a.sigma_si == b.sigma_si);
    CHECK(a.approach_distance == b.approach_distance);
    walked.feedback("ann", Acceptable{yes(a.approach_distance, t)});
  }
}
// Ann at trial t on an ellipse (radii rx, ry) centred `ahead` metres from the robot along x,
// walking at speed + gain · (t mod 5) m/s.
auto circle_walker(double ahead, double rx, double ry, double speed, double gain) {
  return [=](int t) {
    Observation o = ann();
    const double phase = 0.7 * t;
    o.position = robot + Eigen::Vector2d(ahead + rx * std::cos(phase), ry * std::sin(phase));
    o.velocity = (speed + gain * (t % 5)) * Eigen::Vector2d(-std::sin(phase), std::cos(phase));
    return o;
  };
}
}  // namespace

TEST_CASE(
    "memory: proposals for a person who walks near the robot are those of a fresh memory at each "
    "step",
    "[personal]") {
  // The memory derives the walker's chain from the cached one (same sigma_key).
  check_walker_as_fresh(12, circle_walker(1.2, 0.25, 0.25, 0.3, 0.01),
                        [](double d, int) { return d > 0.45; });
}

TEST_CASE(
    "memory: a crowd larger than the chain cache gets the proposals of memories that cache "
    "nothing",
    "[personal]") {
  // 70 people (the cache keeps 64 chains) met in turn, a few twice in a row and some skipped, so
  // that entries are kept, refreshed and replaced; every proposal to a person met before must be
  // what a memory restored from their record (no chain, no memo) proposes.
  constexpr int people = static_cast<int>(PersonalMemory::chain_cache_size) + 6;
  PersonalMemory crowd;
  for (int round = 0; round < 3; ++round)
    for (int i = 0; i < people; ++i) {
      if (round == 1 && i % 7 == 3) continue;
      for (int again = 0; again < (i % 11 == 0 ? 2 : 1); ++again) {
        Observation o = ann();
        o.id = "p" + std::to_string(i);
        o.time = 100.0 * round + i;
        o.position = robot + Eigen::Vector2d(1.0 + 0.04 * i, 0.3 * std::sin(0.5 * i + round));
        // (A newcomer is not compared: the crowd gives them its population prior.)
        const bool known = crowd.contains(o.id);
        PersonalMemory fresh;
        if (known) fresh.restore(o.id, crowd.person(o.id));
        const auto a = crowd.propose(o, robot);
        const auto b = fresh.propose(o, robot);
        if (known) {
          CHECK(a.state == b.state);
          CHECK(a.approach_distance == b.approach_distance);
        }
        crowd.feedback(o.id, Acceptable{a.approach_distance > 0.6});
      }
    }
  CHECK(crowd.size() == static_cast<std::size_t>(people));
}

TEST_CASE(
    "memory: proposals for a person who walks 2-4 m from the robot are those of a fresh memory at "
    "each step",
    "[personal]") {
  // There every step changes the distance terms, so the chain is built anew: from the memory's
  // memo of sigma_si in the walked memory, from nothing in the fresh one.
  check_walker_as_fresh(20, circle_walker(3.0, 0.8, 0.5, 0.3, 0.0),
                        [](double d, int t) { return t % 3 ? d > 0.5 : d > 0.7; });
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

TEST_CASE("memory: a person's tables hold only the strictly increasing states", "[personal]") {
  PersonalMemory m;
  m.propose(ann(), robot);
  CHECK(m.person("ann").tried.empty());   // only tried states take room
  CHECK(m.person("ann").belief.empty());  // the default prior is not stored
  m.feedback("ann", Reward{0.5});
  REQUIRE(m.person("ann").tried.size() == 1);
  CHECK(m.person("ann").tried[0].index == m.lattice().valid_index(m.person("ann").state));
  const std::size_t s = m.person("ann").state;
  CHECK(m.person("ann").answers_at(m.lattice(), s) == 1);
  CHECK(m.person("ann").mean_at(m.lattice(), s) == 0.5);
  CHECK(m.person("ann").answers_at(m.lattice(), 0) == 0);  // (0, 0, 0): not a state of the tables
}

TEST_CASE("memory: ids, contains, size, erase, last_seen and forget_unseen_since", "[personal]") {
  PersonalMemory m;
  Observation o = ann();
  for (const char* id : {"cy", "ann", "bob"}) {
    o.id = id;
    o.time = id[0] == 'a' ? 10.0 : (id[0] == 'b' ? 20.0 : 30.0);
    m.propose(o, robot);
  }
  CHECK(m.ids() == std::vector<std::string>{"ann", "bob", "cy"});
  CHECK(m.size() == 3);
  CHECK(m.last_seen("bob") == 20.0);
  CHECK_FALSE(m.last_seen("zoe").has_value());
  o.id = "ann";
  o.time = 25.0;  // seen again: the latest observation's time
  m.propose(o, robot);
  CHECK(m.last_seen("ann") == 25.0);
  CHECK(m.erase("bob"));
  CHECK_FALSE(m.erase("bob"));
  CHECK_FALSE(m.contains("bob"));
  CHECK(m.pending("bob") == nullptr);
  CHECK(m.forget_unseen_since(25.0) == 0);  // "before": strictly
  CHECK(m.forget_unseen_since(26.0) == 1);  // ann
  CHECK(m.ids() == std::vector<std::string>{"cy"});
  CHECK_THROWS_AS(m.forget_unseen_since(std::nan("")), std::invalid_argument);
  o.time = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(m.propose(o, robot), Contains("time must be finite"));
  // An erased person seen again starts anew: their first trial, the initial means.
  o.id = "bob";
  o.time = 40.0;
  const auto& again = m.propose(o, robot);
  CHECK(again.trial == 0);
  CHECK(again.means.acquaintance == 0.5);
  CHECK(m.person("bob").trials == 0);
}

TEST_CASE("memory: trial numbers strictly increase, withdrawn trials included", "[personal]") {
  using proxemics::personal::FeedbackStatus;
  PersonalMemory m;
  CHECK(m.feedback("ann", 0, Reward{1.0}) == FeedbackStatus::unknown_person);
  CHECK(m.propose(ann(), robot).trial == 0);
  CHECK(m.propose(ann(), robot).trial == 0);  // still pending: the same trial
  m.withdraw("ann");
  CHECK(m.feedback("ann", 0, Reward{1.0}) == FeedbackStatus::no_pending_trial);
  CHECK(m.propose(ann(), robot).trial == 1);
  // A late answer to the withdrawn trial 0 does not match trial 1, and learns nothing.
  CHECK(m.feedback("ann", 0, Acceptable{true}) == FeedbackStatus::other_trial);
  CHECK(m.person("ann").trials == 0);
  CHECK(m.pending("ann") != nullptr);
  // Bad values still throw, whatever the trial.
  CHECK_THROWS_AS(m.feedback("ann", 1, Reward{std::nan("")}), std::invalid_argument);
  CHECK_THROWS_AS(m.feedback("ann", 7, ReactedAt{-1.0}), std::invalid_argument);
  CHECK(m.feedback("ann", 1, ReactedAt{0.5}) == FeedbackStatus::learned);
  CHECK(m.person("ann").trials == 1);
  CHECK(m.pending("ann") == nullptr);
  CHECK(m.feedback("ann", 1, Reward{1.0}) == FeedbackStatus::no_pending_trial);
  CHECK(m.person("ann").trials == 1);
  CHECK(m.propose(ann(), robot).trial == 2);
  m.feedback("ann", Reward{0.25});  // the two-argument form answers the pending trial
  CHECK(m.propose(ann(), robot).trial == 3);
  CHECK(std::string(to_string(FeedbackStatus::learned)) == "learned");
  CHECK(std::string(to_string(FeedbackStatus::unknown_person)) == "unknown person");
  CHECK(std::string(to_string(FeedbackStatus::no_pending_trial)) == "no pending trial");
  CHECK(std::string(to_string(FeedbackStatus::other_trial)) == "other trial");
}

TEST_CASE("memory: the trial-bound and the plain feedback learn the same", "[personal]") {
  PersonalMemory a(MemoryParameters{}, 5), b(MemoryParameters{}, 5);
  for (int t = 0; t < 40; ++t) {
    const auto pa = a.propose(ann(), robot);
    const auto pb = b.propose(ann(), robot);
    REQUIRE(pa.state == pb.state);
    const double r = satisfaction(pa.approach_distance, 0.8);
    a.feedback("ann", Reward{r});
    CHECK(b.feedback("ann", pb.trial, Reward{r}) == proxemics::personal::FeedbackStatus::learned);
  }
  CHECK(a.best_state("ann") == b.best_state("ann"));
}

TEST_CASE("memory: a chain that cannot be built leaves no half-made person", "[personal]") {
  MemoryParameters p;
  p.geometry.field.gamma_f = -1.0;  // σ_front = σ_f0 (1 + γ_f v) < 0 for a walking person
  PersonalMemory m(p);
  Observation walking = ann();
  walking.velocity = Eigen::Vector2d(1.0, 0.0);
  CHECK_THROWS(m.propose(walking, robot));
  CHECK_FALSE(m.contains("ann"));
  CHECK(m.size() == 0);
  CHECK(m.means("ann").acquaintance == 0.5);  // unknown: the initial means
  // Standing still, the chain builds; walking again throws and leaves ann as she was.
  const auto first = m.propose(ann(), robot);
  m.feedback("ann", Reward{1.0});
  const auto before = m.person("ann");
  CHECK_THROWS(m.propose(walking, robot));
  const auto& after = m.person("ann");
  CHECK(after.rng_state == before.rng_state);
  CHECK(after.next_trial == before.next_trial);
  CHECK(after.last_observation.velocity == before.last_observation.velocity);
  CHECK(m.pending("ann") == nullptr);
  CHECK(m.best_state("ann") == first.state);
}

TEST_CASE("memory: the lateral spread never dangles (copies, moves, destruction)", "[personal]") {
  proxemics::social::Person<double> p;
  p.id = "ann";
  p.gender = Gender::female;
  p.relationship = 0.58;
  p.position = ann().position;
  const proxemics::social::RelationshipModel<double> model;
  const double initial = model.sigma_si(Gender::female, 100.0 * (p.position - robot).norm(), 0.58);
  // Ann learned towards other means than the initial ones.
  PersonalMemory trained(MemoryParameters{}, 3);
  for (int t = 0; t < 30; ++t) {
    const auto& q = trained.propose(ann(), robot);
    trained.feedback("ann", Reward{satisfaction(q.approach_distance, 0.5)});
  }
  const double learned = trained.sigma_si(p, robot);
  REQUIRE(learned != initial);

  std::optional<PersonalMemory> m(trained);
  const auto spread = m->lateral_spread();
  CHECK(spread(p, robot) == learned);
  const PersonalMemory copy = *m;  // a copy: the spread still reads m
  m->erase("ann");
  CHECK(spread(p, robot) == initial);
  CHECK(copy.lateral_spread()(p, robot) == learned);
  *m = copy;  // assigned: the spread reads m's new content
  CHECK(spread(p, robot) == learned);
  PersonalMemory moved(std::move(*m));  // moved: the spread follows the people
  CHECK(spread(p, robot) == learned);
  moved.erase("ann");
  CHECK(spread(p, robot) == initial);
  CHECK(m->size() == 0);  // the moved-from memory is empty, and usable
  m->propose(ann(), robot);
  const auto from_m = m->lateral_spread();
  m.reset();  // destroyed: its spread keeps its last state
  CHECK(from_m(p, robot) == initial);
}
