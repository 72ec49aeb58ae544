// The composed experiment on a paper-like scene with a small stand-in relationship model:
// determinism of a state's outcome, the referee's map error, tours and visit plans.
#include <proxemics/constants.hpp>
#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/trrt_legs.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace proxemics::experiment;
using proxemics::social::Gender;
using proxemics::social::Person;

namespace {
using Means3 = proxemics::social::RelationshipMeans<double>;
// σ_si grows as the person's relationship degree nears μ_Str (a stand-in MeansModel: with_means,
// sigma_si in metres; docs/concepts.md).
struct StandInModel {
  Means3 m{0.0, 0.5, 1.0};
  StandInModel with_means(const Means3& n) const { return StandInModel{n}; }
  double sigma_si(Gender g, double /*distance_cm*/, double r) const {
    const double d = r - (g == Gender::male ? m.stranger : m.acquaintance);
    return 0.28 + 0.17 * std::exp(-d * d / (2 * 0.15 * 0.15));
  }
};

Scenario ring(int n, bool facing_in) {
  Scenario s;
  s.name = "ring";
  const double kPi = proxemics::pi;
  const double off[] = {0, 0, 0, 0, 45, 36};
  const Gender g[] = {Gender::male, Gender::female, Gender::male, Gender::male, Gender::female};
  const double r[] = {0.8, 0.4, 0.7, 0.9, 0.5};
  for (int k = 0; k < n; ++k) {
    const double a = (-90.0 + off[n] + 360.0 * k / n) * kPi / 180.0;
    Person<double> p;
    p.position = Point(3.75 + 1.6 * std::cos(a), 3.9 + 1.6 * std::sin(a));
    p.facing = facing_in ? a + kPi : a;
    p.gender = g[k];
    p.relationship = r[k];
    s.people.push_back(p);
  }
  return s;
}
// Near misses of MeansModel and LegPlanner (docs/concepts.md).
struct ArrayMeansModel {  // with_means takes an array, not RelationshipMeans
  ArrayMeansModel with_means(const std::array<double, 3>&) const { return *this; }
  double sigma_si(Gender, double, double) const { return 0.4; }
};
struct NoSigmaModel {
  NoSigmaModel with_means(const Means3&) const { return *this; }
};
struct SpreadOnlyModel {  // a LateralSpread is not a model
  SpreadOnlyModel with_means(const Means3&) const { return *this; }
  double operator()(const Person<double>&, const Eigen::Vector2d&) const { return 0.4; }
};
struct MutableLegs {  // not const-callable
  LegResult operator()(const proxemics::social::SocialField<double>&, const Point& a,
                       const Point& b, std::uint64_t) {
    return LegResult{{a, b}, true};
  }
};
}  // namespace

// The library's own pluggable types model the experiment's concepts; near misses do not.
static_assert(is_means_model_v<proxemics::social::RelationshipModel<double>>,
              "RelationshipModel is a MeansModel");
static_assert(is_means_model_v<StandInModel>,
              "a stand-in with with_means and sigma_si is a MeansModel");
static_assert(!is_means_model_v<ArrayMeansModel> && !is_means_model_v<NoSigmaModel> &&
                  !is_means_model_v<SpreadOnlyModel>,
              "near misses are not MeansModels");
static_assert(proxemics::social::is_sigma_si_model_v<StandInModel, double> &&
                  !proxemics::social::is_sigma_si_model_v<SpreadOnlyModel, double>,
              "PaperLateralSpread<double, M> takes a model with sigma_si, not a LateralSpread");
static_assert(is_leg_planner_v<StraightLegs> && is_leg_planner_v<TrrtLegs>,
              "the shipped leg planners");
static_assert(!is_leg_planner_v<MutableLegs> &&
                  !is_leg_planner_v<proxemics::social::SocialField<double>>,
              "near misses are not LegPlanners");
static_assert(is_person_field_v<PersonTerm>, "PersonTerm is a PersonField");

TEST_CASE("a state's outcome is a pure function of (run seed, means)",
          "[experiment][determinism]") {
  const Scenario s = ring(3, false);
  const Experiment<StandInModel> e(s, StandInModel{}, StraightLegs{}, exact_visit_plan_for(s));
  const MeansIndex m{1, 5, 9};
  const Outcome a = e.evaluate(m, 42), b = e.evaluate(m, 42);
  CHECK(a.feedback.band_reward == b.feedback.band_reward);
  CHECK(a.feedback.literal_reward == b.feedback.literal_reward);
  CHECK(a.map_error == b.map_error);
  const Outcome c = e.outcome(m);
  CHECK(c.feedback.band_reward == e.evaluate(m, s.protocol.planner.seed).feedback.band_reward);
  SECTION("two runs with one seed record the same iterations") {
    const RunRecord r1 = e.run(Reading::band, true, 5, 300),
                    r2 = e.run(Reading::band, true, 5, 300);
    REQUIRE(r1.iterations.size() == 300);
    bool same = true;
    for (std::size_t t = 0; t < 300; ++t)
      same = same && r1.iterations[t].state == r2.iterations[t].state &&
             r1.iterations[t].reward == r2.iterations[t].reward;
    CHECK(same);
  }
}

TEST_CASE("the referee's map error is zero at the ground truth only", "[experiment][map]") {
  const Scenario s = ring(4, true);
  const Experiment<StandInModel> e(s, StandInModel{}, StraightLegs{}, exact_visit_plan_for(s));
  REQUIRE(e.target());
  CHECK(e.evaluate(*e.target(), 1).map_error == 0.0);
  CHECK(e.evaluate(e.initial_state(), 1).map_error > 0.0);
}

TEST_CASE("a tour visits everyone once, each goal on the estimated private boundary",
          "[experiment][tour]") {
  const Scenario s = ring(5, false);
  const Experiment<StandInModel> e(s, StandInModel{}, StraightLegs{}, exact_visit_plan_for(s));
  const Tour t = e.tour(e.initial_state());
  REQUIRE(t.approaches.size() == 5);
  std::vector<int> seen(5, 0);
  const auto est = e.robot().estimate(e.initial_state());
  for (const Approach& a : t.approaches) {
    ++seen[a.person];
    CHECK_THAT(est.person_cost(a.person, a.goal), Catch::Matchers::WithinRel(std::exp(-2.0), 1e-6));
    CHECK_THAT((a.pre_approach - s.people[a.person].position).norm(),
               Catch::Matchers::WithinAbs(1.45, 1e-12));
  }
  CHECK(seen == std::vector<int>(5, 1));
  CHECK(t.path.front() == s.robot_start);
}

TEST_CASE("the sides chosen for an order are the best of all 2^n choices", "[experiment][visit]") {
  const Scenario s = ring(4, false);
  std::vector<Point> pos;
  std::vector<double> facing;
  for (const auto& p : s.people) {
    pos.push_back(p.position);
    facing.push_back(p.facing);
  }
  const SideCandidates c = side_candidates(pos, facing, VisitParameters{});
  const std::vector<std::size_t> order{2, 0, 3, 1};
  const VisitPlan best = best_sides(s.robot_start, c, order);
  for (unsigned mask = 0; mask < 16; ++mask) {
    double len = 0.0;
    Point at = s.robot_start;
    for (std::size_t k = 0; k < 4; ++k) {
      const Point q = c[order[k]][(mask >> k) & 1u];  // bit k: the side slot of visit k
      len += (q - at).norm();
      at = q;
    }
    CHECK(best.cost <= len + 1e-12);
  }
  const VisitPlan exact = exact_visit_plan(s.robot_start, c);
  CHECK(exact.cost <= best.cost + 1e-12);
  SECTION(
      "the GA's plan (mid-point proxy, exact sides) against the exact one on the paper's scenes") {
    CHECK_THAT(ga_visit_plan_for(ring(3, false)).cost,
               Catch::Matchers::WithinRel(exact_visit_plan_for(ring(3, false)).cost, 1e-9));
    CHECK_THAT(ga_visit_plan_for(ring(5, false)).cost,
               Catch::Matchers::WithinRel(exact_visit_plan_for(ring(5, false)).cost, 1e-9));
    // Facing in, the mid-points lie inside the ring and the proxy's order is 11.5 % longer.
    const double ga4 = ga_visit_plan_for(ring(4, true)).cost,
                 exact4 = exact_visit_plan_for(ring(4, true)).cost;
    CHECK(ga4 >= exact4);
    CHECK(ga4 <= 1.12 * exact4);
  }
}

TEST_CASE("a scenario out of range is rejected naming the part", "[experiment][scenario]") {
  Scenario s = ring(3, false);
  SECTION("a person outside the room") {
    s.people[1].position = Point(9.0, 1.0);
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("people[1].position"));
  }
  SECTION("no people") {
    s.people.clear();
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("people"));
  }
  SECTION("a fixed sigma_si") {
    s.people[0].sigma_si = 0.3;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("sigma_si"));
  }
  SECTION("an initial mean off the grid") {
    s.protocol.means.initial[1] = 0.55;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("means.initial"));
  }
}
