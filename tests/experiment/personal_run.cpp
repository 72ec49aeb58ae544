// The paper's scenarios and random casts learned person by person with the personal memory: the
// referee, the random-cast generator and the loop (docs/reproduction.md).
#include <proxemics/constants.hpp>
#include <proxemics/experiment/personal_run.hpp>
#include <proxemics/experiment/personal_study.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace proxemics::experiment;
using Catch::Matchers::Contains;
using Model = proxemics::social::RelationshipModel<double>;

namespace {
Scenario paper_like() {
  Scenario s = random_cast(7);  // a room like the paper's; the cast below replaces the random one
  s.people.clear();
  const double pi = proxemics::pi;
  const double r[3] = {0.8, 0.4, 0.7};
  for (int k = 0; k < 3; ++k) {
    proxemics::social::Person<double> p;
    const double a = -pi / 2 + 2 * pi * k / 3;
    p.position = Point(3.75 + 1.6 * std::cos(a), 3.9 + 1.6 * std::sin(a));
    p.facing = a;
    p.gender = k == 1 ? proxemics::social::Gender::female : proxemics::social::Gender::male;
    p.relationship = r[k];
    s.people.push_back(p);
  }
  s.truth.means = {0.2, 0.5, 0.8};
  return s;
}
}  // namespace

TEST_CASE(
    "random casts: seeded, inside the room, apart, spanning the three terms, truth on the grid",
    "[personal]") {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario s = random_cast(seed);
    CHECK(s.people.size() >= 3);
    CHECK(s.people.size() <= 5);
    std::set<int> thirds;
    for (std::size_t i = 0; i < s.people.size(); ++i) {
      const auto& p = s.people[i];
      CHECK(p.position.x() >= 0.8);
      CHECK(p.position.x() <= 6.7);
      CHECK((p.position - s.robot_start).norm() >= 1.0);
      for (std::size_t j = 0; j < i; ++j) CHECK((p.position - s.people[j].position).norm() >= 1.2);
      thirds.insert(static_cast<int>(std::floor(p.relationship * 3)));
    }
    CHECK(thirds.size() == 3);
    CHECK(s.truth.means[0] < s.truth.means[1]);
    CHECK(s.truth.means[1] < s.truth.means[2]);
    for (double m : s.truth.means) CHECK(std::abs(m * 10 - std::round(m * 10)) < 1e-12);
  }
  CHECK(random_cast(3).people[0].position == random_cast(3).people[0].position);
  CHECK(random_cast(3).people[0].position != random_cast(4).people[0].position);
  CastOptions bad;
  bad.min_people = 0;
  CHECK_THROWS_WITH(random_cast(1, bad), Contains("min_people"));
}

TEST_CASE(
    "referee: the ground truth's means earn the best reward; the band lies between B_p and B_i",
    "[personal]") {
  const Scenario s = paper_like();
  const auto mp = memory_parameters_for(s);
  const auto space = mp.geometry.space();
  for (std::size_t i = 0; i < s.people.size(); ++i) {
    Scenario c = s;
    c.people[i].id = "x";
    const PersonReferee r(c, i, mp);
    const std::size_t truth = space.encode(space.point_of({0.2, 0.5, 0.8}));
    CHECK(r.is_best(truth, 0.0));
    CHECK(r.state_reward(truth) == r.best_reward());
    CHECK(r.private_distance() < r.interaction_distance());
    // The ground truth stops the robot exactly on B_p.
    CHECK(std::abs(r.state_distance(truth) - r.private_distance()) < 1e-9);
    CHECK(r.in_band(truth));
    CHECK(r.reward_range() > 0.0);
  }
}

TEST_CASE(
    "personal run: every person of the paper-like cast reaches a best state, the map error its "
    "minimum",
    "[personal]") {
  const Scenario s = paper_like();
  const Experiment<Model> e(s, Model{}, StraightLegs{}, ga_visit_plan_for(s));
  const auto mp = memory_parameters_for(s);
  const auto referees = referees_for(s, mp);
  PersonalRunOptions o;
  o.tours = 200;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RunRecord r = run_personal(e, referees, mp, seed, o);
    CHECK(r.iterations.size() == 200);
    CHECK(r.all_best);
    CHECK(r.people_best == 3);
    REQUIRE(r.first_hit);
    CHECK(*r.first_hit < 200);
    CHECK(r.final_outcome.feedback.band.interaction_degree >
          r.initial.feedback.band.interaction_degree);
    CHECK(r.final_outcome.map_error < 1e-6);
    CHECK(r.initial.map_error > 1e-3);
    // The run's initial outcome is the shared run's (the same initial means for everyone).
    CHECK(std::abs(r.initial.map_error - e.run(Reading::band, false, 1, 1).initial.map_error) <
          1e-15);
  }
  o.tours = 0;
  CHECK_THROWS_WITH(run_personal(e, referees, mp, 1, o), Contains("tours"));
}
