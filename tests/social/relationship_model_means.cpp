// RelationshipModel evaluated for other means without a model build (what the personal learner
// does for each means state): the same numbers as with_means(m), bit for bit, and the same errors.
#include <proxemics/social/relationship_model.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace proxemics::social;

namespace {
// The sweep: every mean in {0, 0.1, ..., 1} for one of the three (the others on a coarser grid,
// including means out of order), both genders, distances round the 300 cm inflection and far from
// it, relationship degrees in and outside [0, 1] (where no rule fires and the fallback applies).
template <class T, class Check>
void sweep(const RelationshipModel<T>& base, Check&& check) {
  using M = RelationshipMeans<T>;
  const std::vector<T> coarse{T(0), T(0.3), T(1)};
  const std::vector<T> distances{T(0), T(250), T(300), T(340), T(1200)};
  const std::vector<T> degrees{T(-2), T(0), T(0.5), T(0.77), T(1), T(3)};
  for (int k = 0; k <= 10; ++k) {
    const T fine = T(k) / T(10);
    for (T a : coarse)
      for (T b : coarse)
        for (const RelationshipMeans<T>& m : {M{fine, a, b}, M{a, fine, b}, M{a, b, fine}}) {
          const RelationshipModel<T> rebuilt = base.with_means(m);
          for (Gender g : {Gender::male, Gender::female})
            for (T d : distances)
              for (T r : degrees) check(rebuilt, m, g, d, r);
        }
  }
}
}  // namespace

TEMPLATE_TEST_CASE("sigma_si with other means equals with_means(m).sigma_si bit for bit",
                   "[social][relationship_model]", double, float) {
  using T = TestType;
  using P = RelationshipModelParameters<T>;
  for (const P& parameters : {P{}, P::swapped_fpa_npa()}) {
    const RelationshipModel<T> base(parameters);
    std::size_t checked = 0, fallbacks = 0, differ = 0;
    std::string first;  // the first point that differs, if any
    sweep(base, [&](const RelationshipModel<T>& rebuilt, const RelationshipMeans<T>& m, Gender g,
                    T d, T r) {
      const T sigma = base.sigma_si(g, d, r, m), expected = rebuilt.sigma_si(g, d, r);
      if (sigma != expected || base.rule_strengths(g, d, r, m) != rebuilt.rule_strengths(g, d, r)) {
        if (differ++ == 0)
          first = "means " + std::to_string(m.familiar) + " " + std::to_string(m.acquaintance) +
                  " " + std::to_string(m.stranger) + ", distance " + std::to_string(d) +
                  ", relationship " + std::to_string(r) + ": " + std::to_string(sigma) + " vs " +
                  std::to_string(expected);
      }
      fallbacks += rebuilt.output(g, d, r) == parameters.fallback_output ? 1 : 0;
      ++checked;
    });
    INFO(first);
    CHECK(differ == 0);
    CHECK(checked == 11 * 9 * 3 * 2 * 5 * 6);
    CHECK(fallbacks > 0);  // the sweep reaches the no-rule-fires branch too
  }
}

TEST_CASE("sigma_si with other means: the base model's own means give its own sigma_si",
          "[social][relationship_model]") {
  const RelationshipModeld model(RelationshipModeld::Parameters{});
  const RelationshipModeld truth = model.with_means(paper_ground_truth_means());
  CHECK(model.sigma_si(Gender::female, 450, 0.8, model.means()) ==
        model.sigma_si(Gender::female, 450, 0.8));
  CHECK(truth.sigma_si(Gender::male, 120, 0.3, paper_initial_means()) ==
        model.sigma_si(Gender::male, 120, 0.3));
  // The means do matter (so the equality above is not that of a constant).
  CHECK(model.sigma_si(Gender::male, 500, 0.8, paper_ground_truth_means()) !=
        model.sigma_si(Gender::male, 500, 0.8));
}

TEST_CASE("sigma_si with other means rejects the means with_means rejects",
          "[social][relationship_model]") {
  const RelationshipModeld model;
  for (const RelationshipMeans<double>& bad :
       {RelationshipMeans<double>{-0.1, 0.5, 1.0}, RelationshipMeans<double>{0.0, 1.5, 1.0},
        RelationshipMeans<double>{0.0, 0.5, std::nan("")}}) {
    CHECK_THROWS_AS(model.with_means(bad), std::invalid_argument);
    CHECK_THROWS_AS(model.sigma_si(Gender::male, 100, 0.5, bad), std::invalid_argument);
    CHECK_THROWS_AS(model.rule_strengths(Gender::male, 100, 0.5, bad), std::invalid_argument);
  }
  CHECK_THROWS_WITH(model.sigma_si(Gender::male, 100, 0.5, {0.0, 0.5, 2.0}),
                    Catch::Contains("means.stranger must be in [0, 1]"));
}

TEST_CASE("sigma_si_for_each equals with_means(m).sigma_si for each m, bit for bit",
          "[social][relationship_model]") {
  const RelationshipModeld base;
  // A learner's grid (strictly increasing means on a 0.1 grid), then means out of order, repeated
  // and off the grid.
  std::vector<RelationshipMeans<double>> means;
  for (int a = 0; a <= 10; ++a)
    for (int b = a + 1; b <= 10; ++b)
      for (int c = b + 1; c <= 10; ++c) means.push_back({0.1 * a, 0.1 * b, 0.1 * c});
  using M = RelationshipMeans<double>;
  for (const M& m : {M{1.0, 0.5, 0.0}, M{0.3, 0.3, 0.3}, M{0.15, 0.55, 0.85}, M{0.0, 0.5, 1.0}})
    means.push_back(m);
  std::vector<RelationshipModeld> rebuilt;
  for (const auto& m : means) rebuilt.push_back(base.with_means(m));
  std::size_t differ = 0;
  for (Gender g : {Gender::male, Gender::female})
    for (double d : {0.0, 150.0, 300.0, 333.3, 700.0})
      for (double r : {-2.0, 0.0, 0.31, 0.5, 0.9, 1.0}) {
        const std::vector<double> sigma = base.sigma_si_for_each(g, d, r, means);
        REQUIRE(sigma.size() == means.size());
        for (std::size_t k = 0; k < means.size(); ++k)
          differ += sigma[k] == rebuilt[k].sigma_si(g, d, r) ? 0 : 1;
      }
  CHECK(differ == 0);
  CHECK(base.sigma_si_for_each(Gender::male, 100, 0.5, {}).empty());
  CHECK_THROWS_WITH(
      base.sigma_si_for_each(Gender::male, 100, 0.5, {{0.0, 0.5, 1.0}, {0.0, -0.5, 1.0}}),
      Catch::Contains("means.acquaintance must be in [0, 1]"));
  CHECK_THROWS_AS(base.sigma_si_for_each(Gender::male, 100, 0.5, {{std::nan(""), 0.5, 1.0}}),
                  std::invalid_argument);
}

TEST_CASE(
    "person_terms: the gender and distance terms as the rules see them; sigma_si is a "
    "function of them",
    "[social][relationship_model]") {
  const RelationshipModeld model;
  // Eq. 6's sigmoids (inflection 300 cm, slopes ∓0.35/cm): in double precision Near is exactly 1
  // below 195 cm and Far below the firing tolerance there, so their terms are equal.
  const auto near = model.person_terms(Gender::female, 40.0);
  CHECK(near == model.person_terms(Gender::female, 120.0));
  CHECK(near == model.person_terms(Gender::female, 194.0));
  const auto far = model.person_terms(Gender::female, 406.0);
  CHECK(far == model.person_terms(Gender::female, 900.0));
  CHECK_FALSE(near == far);
  CHECK_FALSE(model.person_terms(Gender::female, 250.0) ==
              model.person_terms(Gender::female, 260.0));
  CHECK_FALSE(near == model.person_terms(Gender::male, 40.0));
  // The relationship terms are left to the means: 0 here.
  for (std::size_t k = RelationshipModeld::Engine::membership_offset(2); k < near.size(); ++k)
    CHECK(near[k] == 0.0);
  // Equal terms, equal sigma_si for every means, bit for bit; and each is the model's own.
  std::vector<RelationshipMeans<double>> means;
  for (int a = 0; a <= 10; ++a)
    for (int b = a + 1; b <= 10; ++b)
      for (int c = b + 1; c <= 10; ++c) means.push_back({0.1 * a, 0.1 * b, 0.1 * c});
  for (double r : {0.0, 0.5, 0.58, 1.0}) {
    const std::vector<double> at40 = model.sigma_si_for_each(Gender::female, 40.0, r, means);
    CHECK(model.sigma_si_for_each(Gender::female, 190.0, r, means) == at40);
    CHECK(model.sigma_si_for_each(near, r, means) == at40);
    CHECK(model.sigma_si_for_each(Gender::female, 500.0, r, means) ==
          model.sigma_si_for_each(Gender::female, 1000.0, r, means));
    for (std::size_t k = 0; k < means.size(); k += 7)
      CHECK(at40[k] == model.with_means(means[k]).sigma_si(Gender::female, 190.0, r));
  }
}

TEST_CASE("term_degrees then output_of_degrees: outputs_of in two steps, bit for bit",
          "[social][relationship_model]") {
  const RelationshipModeld model;
  const auto& engine = model.engine();
  using Engine = RelationshipModeld::Engine;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int t = 0; t < 2000; ++t) {
    Engine::Strengths s{};
    for (double& v : s) {
      const double u = unit(rng);  // exact zeros, strengths below the firing tolerance, others
      v = u < 0.2 ? 0.0 : u < 0.35 ? 1e-7 * unit(rng) : unit(rng);
    }
    const auto d = engine.term_degrees<0>(s);
    for (std::size_t k = 0; k < d.size(); ++k) CHECK((d[k] == 0.0 || d[k] > 1e-6));
    CHECK(engine.output_of_degrees<0>(d) == engine.outputs_of(s)[0]);
  }
  // No term fired: the output's default (the model's fallback).
  CHECK(engine.output_of_degrees<0>({}) == model.parameters().fallback_output);
}

namespace {
// The learner's 0.1 grid by number: values 0, 0.1, ..., 1 and the 165 strictly increasing means.
struct NumberedGrid {
  std::vector<double> values;
  std::vector<std::array<std::size_t, 3>> index;
  NumberedGrid() {
    for (int i = 0; i <= 10; ++i) values.push_back(0.1 * i);
    for (std::size_t c = 2; c < 11; ++c)
      for (std::size_t b = 1; b < c; ++b)
        for (std::size_t a = 0; a < b; ++a) index.push_back({a, b, c});
  }
  RelationshipMeans<double> means(std::size_t k) const {
    return {values[index[k][0]], values[index[k][1]], values[index[k][2]]};
  }
};
// The paper's model, the grid, a memo and random people (seeded).
struct ClassesCase {
  const RelationshipModeld model;
  const NumberedGrid grid;
  RelationshipModeld::SigmaMemo memo;
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  explicit ClassesCase(std::uint64_t seed) : rng(seed) {}
  double draw() { return unit(rng); }
  // The grid's classes of a person without the memo (into `plain`) and with it (`remembered`).
  struct Classes {
    std::vector<double> sigma;
    std::vector<std::uint32_t> of;
  };
  void both(Gender g, double d, double r, Classes& plain, Classes& remembered) {
    model.sigma_si_classes(model.person_terms(g, d), r, grid.values, grid.index, plain.sigma,
                           plain.of);
    model.sigma_si_classes(model.person_terms(g, d), r, grid.values, grid.index, remembered.sigma,
                           remembered.of, &memo);
  }
};
}  // namespace

TEST_CASE(
    "sigma_si_classes: one inference per class, sigma_si of every means bit for bit, with or "
    "without a memo",
    "[social][relationship_model]") {
  ClassesCase c(11);
  const RelationshipModeld& model = c.model;
  const NumberedGrid& grid = c.grid;
  RelationshipModeld::SigmaMemo& memo = c.memo;
  std::size_t differ = 0, fewer = 0;
  for (int t = 0; t < 300; ++t) {
    const Gender g = c.draw() < 0.5 ? Gender::male : Gender::female;
    // Mostly where Eq. 6's sigmoids do not saturate (195-405 cm), r_i in and outside [0, 1].
    const double d = t % 5 == 0 ? 600.0 * c.draw() : 195.0 + 210.0 * c.draw();
    const double r = t % 7 == 0 ? -0.3 + 1.6 * c.draw() : c.draw();
    ClassesCase::Classes plain, remembered;
    c.both(g, d, r, plain, remembered);
    REQUIRE(plain.of.size() == grid.index.size());
    REQUIRE(remembered.of.size() == grid.index.size());
    fewer += plain.sigma.size() < grid.index.size() ? 1 : 0;
    for (std::size_t k = 0; k < grid.index.size(); ++k) {
      const double each = model.sigma_si(g, d, r, grid.means(k));
      differ += plain.sigma.at(plain.of[k]) == each ? 0 : 1;
      differ += remembered.sigma.at(remembered.of[k]) == each ? 0 : 1;
    }
  }
  CHECK(differ == 0);
  CHECK(fewer == 300);  // every person's 165 means fall into fewer classes
  CHECK(memo.size() > 0);
  CHECK(memo.size() <= RelationshipModeld::SigmaMemo::capacity);
  // Asked again, the memo has every class: it does not grow.
  const std::size_t known = memo.size();
  std::vector<double> sigma;
  std::vector<std::uint32_t> classes;
  model.sigma_si_classes(model.person_terms(Gender::male, 250.0), 0.4, grid.values, grid.index,
                         sigma, classes, &memo);
  const std::size_t after = memo.size();
  model.sigma_si_classes(model.person_terms(Gender::male, 250.0), 0.4, grid.values, grid.index,
                         sigma, classes, &memo);
  CHECK(memo.size() == after);
  CHECK(after >= known);
  // A memo filled by a model of other parameters is cleared before use, so it gives that
  // model's own values.
  RelationshipModeld::Parameters other;
  other.resolution = 40;
  const RelationshipModeld coarse(other);
  coarse.sigma_si_classes(coarse.person_terms(Gender::male, 250.0), 0.4, grid.values, grid.index,
                          sigma, classes, &memo);
  CHECK(memo.size() <= sigma.size());
  for (std::size_t k = 0; k < grid.index.size(); ++k)
    CHECK(sigma[classes[k]] == coarse.sigma_si(Gender::male, 250.0, 0.4, grid.means(k)));
  // A NaN r_i takes the engine's path: still each means' own sigma_si (the fallback).
  model.sigma_si_classes(model.person_terms(Gender::female, 250.0), std::nan(""), grid.values,
                         grid.index, sigma, classes, &memo);
  for (std::size_t k = 0; k < grid.index.size(); k += 20)
    CHECK(sigma[classes[k]] == model.sigma_si(Gender::female, 250.0, std::nan(""), grid.means(k)));
}

TEST_CASE(
    "sigma_si_classes: a memo's partitions give the classes and sigma_si of a memo-less call, bit "
    "for bit",
    "[social][relationship_model]") {
  // Walkers pacing 2-4 m from the robot (their distance terms change at every step but keep
  // their order among the numbers that decide the classes for several steps), each step with and
  // without the memo: the same classes (numbered alike) and the same sigma_si.
  ClassesCase c(17);
  const RelationshipModeld& model = c.model;
  RelationshipModeld::SigmaMemo& memo = c.memo;
  std::size_t differ = 0, calls = 0;
  for (int person = 0; person < 12; ++person) {
    const Gender g = person % 2 ? Gender::male : Gender::female;
    const double r = person == 0 ? 0.5 : c.draw(), centre = 220.0 + 160.0 * c.draw();
    for (int t = 0; t < 40; ++t, ++calls) {
      // The last steps stand where Eq. 6's two sigmoids are equal (300 cm: M Near = Far).
      const double d = t >= 36 ? 300.0 : centre + 25.0 * std::sin(0.7 * t);
      ClassesCase::Classes plain, remembered;
      c.both(g, d, r, plain, remembered);
      differ += remembered.of == plain.of ? 0 : 1;
      differ += remembered.sigma == plain.sigma ? 0 : 1;
    }
  }
  CHECK(differ == 0);
  CHECK(memo.partitions() > 12);         // several orders per walker
  CHECK(memo.partitions() < calls / 2);  // and most steps found one
  // Other means (a coarser list) are other partitions: the memo starts them again.
  NumberedGrid coarse;
  coarse.index.resize(40);
  std::vector<double> sigma;
  std::vector<std::uint32_t> classes;
  model.sigma_si_classes(model.person_terms(Gender::male, 260.0), 0.4, coarse.values, coarse.index,
                         sigma, classes, &memo);
  CHECK(memo.partitions() == 1);
  REQUIRE(classes.size() == 40);
  for (std::size_t k = 0; k < 40; ++k)
    CHECK(sigma[classes[k]] == model.sigma_si(Gender::male, 260.0, 0.4, coarse.means(k)));
  memo.clear();
  CHECK(memo.partitions() == 0);
}

TEST_CASE("sigma_si_classes: a memo holds at most its capacity and stays exact",
          "[social][relationship_model]") {
  ClassesCase c(13);
  const RelationshipModeld& model = c.model;
  const NumberedGrid& grid = c.grid;
  RelationshipModeld::SigmaMemo& memo = c.memo;
  std::size_t largest = 0, differ = 0, before = 0;
  bool restarted = false;
  for (int t = 0; t < 400; ++t) {  // ~40 new classes a person: past the capacity
    const Gender g = t % 2 ? Gender::male : Gender::female;
    const double d = 195.0 + 210.0 * c.draw(), r = c.draw();
    std::vector<double> sigma;
    std::vector<std::uint32_t> classes;
    model.sigma_si_classes(model.person_terms(g, d), r, grid.values, grid.index, sigma, classes,
                           &memo);
    largest = std::max(largest, memo.size());
    restarted = restarted || memo.size() < before;
    before = memo.size();
    for (std::size_t k = 0; k < grid.index.size(); k += 11)
      differ += sigma[classes[k]] == model.sigma_si(g, d, r, grid.means(k)) ? 0 : 1;
  }
  CHECK(largest <= RelationshipModeld::SigmaMemo::capacity);
  CHECK(largest > RelationshipModeld::SigmaMemo::capacity - 200);
  CHECK(restarted);
  CHECK(differ == 0);
  memo.clear();
  CHECK(memo.size() == 0);
}

TEST_CASE("sigma_si_classes: bad values and numbers are errors naming them",
          "[social][relationship_model]") {
  const RelationshipModeld model;
  const auto terms = model.person_terms(Gender::male, 250.0);
  std::vector<double> sigma;
  std::vector<std::uint32_t> classes;
  CHECK_THROWS_WITH(model.sigma_si_classes(terms, 0.5, {0.0, 1.5}, {{0, 1, 1}}, sigma, classes),
                    Catch::Contains("a means value must be in [0, 1]"));
  CHECK_THROWS_WITH(
      model.sigma_si_classes(terms, 0.5, {0.0, std::nan("")}, {{0, 1, 1}}, sigma, classes),
      Catch::Contains("a means value must be in [0, 1]"));
  CHECK_THROWS_WITH(
      model.sigma_si_classes(terms, 0.5, {0.0, 0.5, 1.0}, {{0, 1, 3}}, sigma, classes),
      Catch::Contains("a means index must be below the number of values (3), got 3"));
  model.sigma_si_classes(terms, 0.5, {0.0, 0.5, 1.0}, {}, sigma, classes);
  CHECK(sigma.empty());
  CHECK(classes.empty());
}
