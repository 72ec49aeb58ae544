// The learners over the membership means and the loop: short runs on synthetic rewards, and the
// structural guarantee that a learner is told nothing but rewards.
#include <proxemics/experiment/feedback.hpp>
#include <proxemics/experiment/learners.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/run.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <random>
#include <type_traits>

using namespace proxemics::experiment;

namespace {
template <class L, class Arg, class = void>
struct learns_from : std::false_type {};
template <class L, class Arg>
struct learns_from<L, Arg, std::void_t<decltype(std::declval<L&>().learn(std::declval<Arg>()))>>
    : std::true_type {};

template <class T, class = void>
struct has_ground_truth_member : std::false_type {};
template <class T>
struct has_ground_truth_member<T, std::void_t<decltype(&T::ground_truth)>> : std::true_type {};

using Field = std::function<double(const Point&)>;

// A synthetic "tour outcome" whose reward peaks at the target (2, 5, 8): 10 - L1 distance.
Outcome peaked(const MeansIndex& s) {
  Outcome o;
  const double d = std::abs(static_cast<double>(s[0]) - 2) +
                   std::abs(static_cast<double>(s[1]) - 5) +
                   std::abs(static_cast<double>(s[2]) - 8);
  o.feedback.band_reward = 10.0 - d;
  o.feedback.literal_reward = 10.0 - d;
  o.map_error = d;
  return o;
}
}  // namespace

// The learners are built from parameters and fed rewards; nothing else reaches them.
static_assert(learns_from<FactoredMeansLearner, double>::value, "a learner learns from a reward");
static_assert(!learns_from<FactoredMeansLearner, Feedback>::value,
              "a learner must not see the feedback's parts");
static_assert(!learns_from<FactoredMeansLearner, Outcome>::value,
              "a learner must not see the map error");
static_assert(!learns_from<JointMeansLearner, Outcome>::value,
              "a learner must not see the map error");
static_assert(
    !std::is_constructible_v<FactoredMeansLearner, GroundTruth, LearningParameters, double>,
    "a learner cannot be given the ground truth");
static_assert(
    !std::is_constructible_v<JointMeansLearner, GroundTruth, LiteralLearningParameters, double>,
    "a learner cannot be given the ground truth");
static_assert(!std::is_constructible_v<FactoredMeansLearner, SimulatedHuman<Field>,
                                       LearningParameters, double>,
              "a learner cannot be given the simulated people");
// The shipped learners model MeansLearner; what run evaluates models MeansEvaluator
// (docs/concepts.md).
static_assert(is_means_learner_v<FactoredMeansLearner> && is_means_learner_v<JointMeansLearner>,
              "the shipped learners are MeansLearners");
static_assert(!is_means_learner_v<const FactoredMeansLearner> && !is_means_learner_v<Outcome>,
              "a const learner cannot learn; an Outcome is no learner");
static_assert(is_means_evaluator_v<Outcome (*)(const MeansIndex&)> &&
                  is_means_evaluator_v<std::function<Outcome(const MeansIndex&)>>,
              "evaluators of a state");
static_assert(!is_means_evaluator_v<double (*)(const MeansIndex&)> &&
                  !is_means_evaluator_v<Outcome (*)(double)>,
              "near misses are not MeansEvaluators");
static_assert(is_person_field_v<Field> && !is_person_field_v<double (*)(double)>, "PersonField");
// What the robot side is configured with holds no ground truth at all.
static_assert(!has_ground_truth_member<Protocol>::value &&
                  !has_ground_truth_member<MeansGrid>::value,
              "the protocol (robot side) must not carry the ground truth");

TEST_CASE("the factored learner finds the peak of a reward from rewards alone",
          "[experiment][learning]") {
  MeansGrid grid;  // starts at (0, 5, 10)
  LearningParameters p;
  p.iterations = 4000;
  std::mt19937_64 rng(7);
  FactoredMeansLearner learner(grid, p, 0.0);
  RunOptions opts;
  opts.iterations = p.iterations;
  opts.target = MeansIndex{2, 5, 8};
  const RunRecord rec = run(learner, peaked, opts, 11, rng);
  CHECK(rec.final_greedy == MeansIndex{2, 5, 8});
  REQUIRE(rec.first_hit);
  CHECK(*rec.first_hit < 2000);
  // The reward late in the run beats the reward at the start.
  double late = 0.0;
  for (std::size_t t = 3000; t < 4000; ++t) late += rec.iterations[t].reward / 1000.0;
  CHECK(late > rec.initial.feedback.band_reward + 3.0);
  CHECK(rec.distinct_states <= 165);  // only strictly ordered states (C(11, 3)) are ever visited
  for (const auto& it : rec.iterations)
    CHECK((it.state[0] < it.state[1] && it.state[1] < it.state[2]));
  SECTION("with strict_order off, equal means are allowed but the order still holds") {
    p.strict_order = false;
    FactoredMeansLearner loose(grid, p, 0.0);
    std::mt19937_64 rng2(7);
    const RunRecord r2 = run(loose, peaked, opts, 11, rng2);
    CHECK(r2.distinct_states <= 286);
    bool equal_seen = false;
    for (const auto& it : r2.iterations) {
      CHECK((it.state[0] <= it.state[1] && it.state[1] <= it.state[2]));
      equal_seen = equal_seen || it.state[0] == it.state[1] || it.state[1] == it.state[2];
    }
    CHECK(equal_seen);
  }
}

TEST_CASE("greedy ties: stay, or a random action", "[experiment][learning]") {
  MeansGrid grid;
  LearningParameters p;
  p.epsilon_start = 0.0;  // greedy only, on an untrained table: every action ties
  p.epsilon_min = 0.0;
  const auto flat = [](const MeansIndex&) {
    Outcome o;
    o.feedback.band_reward = 1.0;
    return o;
  };
  RunOptions opts;
  opts.iterations = 200;
  SECTION("ties stay: the learner does not move without evidence") {
    std::mt19937_64 rng(5);
    FactoredMeansLearner learner(grid, p, 0.0);
    const RunRecord rec = run(learner, flat, opts, 11, rng);
    CHECK(rec.distinct_states == 1);
  }
  SECTION("ties random: the untrained learner walks") {
    p.ties_stay = false;
    std::mt19937_64 rng(5);
    FactoredMeansLearner learner(grid, p, 0.0);
    const RunRecord rec = run(learner, flat, opts, 11, rng);
    CHECK(rec.distinct_states > 5);
  }
}

TEST_CASE("the fixed-parameter model is the same loop with learning off",
          "[experiment][learning]") {
  MeansGrid grid;
  LearningParameters p;
  std::mt19937_64 rng(1);
  FactoredMeansLearner learner(grid, p, 0.0);
  RunOptions opts;
  opts.learn = false;
  opts.iterations = 50;
  const RunRecord rec = run(learner, peaked, opts, 11, rng);
  CHECK(rec.distinct_states == 1);
  CHECK(rec.final_greedy == MeansIndex{0, 5, 10});
  for (const auto& it : rec.iterations) CHECK(it.reward == rec.initial.feedback.band_reward);
}

TEST_CASE("the joint learner moves all means at once and clamps at the grid's edge",
          "[experiment][learning]") {
  MeansGrid grid;
  LiteralLearningParameters p;
  p.epsilon = 1.0;  // pure exploration
  std::mt19937_64 rng(3);
  JointMeansLearner learner(grid, p);
  bool saw_joint_move = false;
  for (int t = 0; t < 200; ++t) {
    const MeansIndex before = learner.state();
    const MeansIndex next = learner.propose(rng);
    int moved = 0;
    for (int k = 0; k < 3; ++k) {
      CHECK(next[static_cast<std::size_t>(k)] <= 10);
      moved += next[static_cast<std::size_t>(k)] != before[static_cast<std::size_t>(k)] ? 1 : 0;
    }
    saw_joint_move = saw_joint_move || moved >= 2;
    learner.learn(1.0);
  }
  CHECK(saw_joint_move);
}

TEST_CASE("bad learner parameters are rejected by name", "[experiment][learning]") {
  MeansGrid grid;
  LearningParameters p;
  p.alpha = 0.0;
  CHECK_THROWS_WITH(FactoredMeansLearner(grid, p, 0.0), Catch::Contains("alpha"));
  LiteralLearningParameters lp;
  lp.epsilon = 1.5;
  CHECK_THROWS_WITH(JointMeansLearner(grid, lp), Catch::Contains("epsilon"));
}

TEST_CASE("the initial means must respect the order constraint", "[experiment][learning]") {
  Protocol proto;
  proto.means.initial = {0.5, 0.5, 1.0};
  CHECK_THROWS_WITH(proto.validate(), Catch::Contains("means.initial must be strictly increasing"));
  proto.learning.strict_order = false;
  CHECK_NOTHROW(proto.validate());
  proto.means.initial = {0.6, 0.5, 1.0};
  CHECK_THROWS_WITH(proto.validate(), Catch::Contains("means.initial must be non-decreasing"));
  proto.learning.order_constraint = false;
  CHECK_NOTHROW(proto.validate());
}

TEST_CASE("learners: learn or follow before propose is a clear error, not undefined behaviour",
          "[learners]") {
  const MeansGrid g;
  FactoredMeansLearner f(g, LearningParameters{}, 0.0);
  CHECK_THROWS_AS(f.learn(1.0), std::logic_error);
  CHECK_THROWS_WITH(f.follow(), Catch::Matchers::Contains("without a pending proposal"));
  std::mt19937_64 rng(1);
  f.propose(rng);
  f.learn(1.0);
  CHECK_THROWS_AS(f.learn(1.0), std::logic_error);  // one answer per proposal
  JointMeansLearner j(g, LiteralLearningParameters{});
  CHECK_THROWS_WITH(j.learn(1.0), Catch::Matchers::Contains("JointMeansLearner"));
  j.propose(rng);
  j.follow();
  CHECK_THROWS_AS(j.follow(), std::logic_error);
}

TEST_CASE("the means grid: one conversion from indices to values and one back",
          "[experiment][means]") {
  const MeansGrid g;  // step 0.1
  const proxemics::social::RelationshipMeans<double> m = g.means_of({2, 5, 8});
  CHECK(m.familiar == Approx(0.2));
  CHECK(m.acquaintance == Approx(0.5));
  CHECK(m.stranger == Approx(0.8));
  CHECK(g.index_of(m) == MeansIndex{2, 5, 8});
  CHECK(g.index_of(g.initial_means()) == g.initial_index());
  CHECK_FALSE(g.index_of({0.15, 0.5, 0.8}));  // the paper's literal μ_Fam lies between two values
  CHECK_FALSE(g.index_of({0.2, 0.5, 1.1}));   // beyond the grid
  CHECK_FALSE(g.index_of({-0.1, 0.5, 0.8}));
}
