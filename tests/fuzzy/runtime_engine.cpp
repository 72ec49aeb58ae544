// The run-time engine built in code: hand-computed values, firing strengths, defaults,
// Takagi-Sugeno, batch evaluation and concurrent const evaluation.
#include <proxemics/fuzzy/fll.hpp>
#include <proxemics/fuzzy/runtime_engine.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <thread>
#include <vector>

using namespace proxemics::fuzzy;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

using Engine = RuntimeEngine<double>;

// x in [0, 1] with lo = Ramp(1, 0), hi = Ramp(0, 1); y in [0, 1] with a = Rectangle(0, 0.5),
// b = Rectangle(0.5, 1), Centroid at resolution 10 (samples 0.05, 0.15, ..., 0.95).
Engine two_rule_engine(double default_value = std::nan("")) {
  Engine e;
  Engine::InputVariable x;
  x.name = "x";
  x.minimum = 0;
  x.maximum = 1;
  x.terms = {{"lo", Ramp<double>(1, 0)}, {"hi", Ramp<double>(0, 1)}};
  e.add_input(x);
  Engine::OutputVariable y;
  y.name = "y";
  y.aggregation = Maximum{};
  y.defuzzifier = {DefuzzifierKind::Centroid, 10};
  y.default_value = default_value;
  y.terms = {{"a", Rectangle<double>(0, 0.5)}, {"b", Rectangle<double>(0.5, 1)}};
  e.add_output(y);
  Engine::RuleBlock b;
  b.name = "r";
  b.conjunction = Minimum{};
  b.disjunction = Maximum{};
  b.implication = Minimum{};
  const std::size_t block = e.add_rule_block(b);
  e.add_rule(block, "if x is lo then y is a");
  e.add_rule(block, "if x is hi then y is b with 0.5");
  return e;
}

}  // namespace

TEST_CASE("runtime engine: hand-computed centroid, firing strengths and weights",
          "[fuzzy][runtime]") {
  const Engine e = two_rule_engine();
  auto ws = e.make_workspace();
  double x = 0.25, y = 0;
  e.evaluate(&x, &y, ws);
  // lo = 0.75 clips a (samples 0.05..0.45); hi = 0.25 x weight 0.5 clips b (0.55..0.95).
  REQUIRE(ws.firing_strengths().size() == 2);
  CHECK_THAT(ws.firing_strengths()[0], WithinAbs(0.75, 1e-15));
  CHECK_THAT(ws.firing_strengths()[1], WithinAbs(0.125, 1e-15));
  const double expected =
      (0.75 * (0.05 + 0.15 + 0.25 + 0.35 + 0.45) + 0.125 * (0.55 + 0.65 + 0.75 + 0.85 + 0.95)) /
      (5 * 0.75 + 5 * 0.125);
  CHECK_THAT(y, WithinAbs(expected, 1e-12));
  CHECK_THAT(e.evaluate(std::vector<double>{0.25})[0], WithinAbs(expected, 1e-12));
}

TEST_CASE("runtime engine: the default applies when no rule fires (NaN unless set)",
          "[fuzzy][runtime]") {
  const double nan = std::nan("");
  CHECK(std::isnan(two_rule_engine().evaluate(std::vector<double>{nan})[0]));
  CHECK(two_rule_engine(0.3).evaluate(std::vector<double>{nan})[0] == 0.3);
  // A strength of at most 1e-6 does not fire (fuzzylite's tolerance): x = 1 leaves lo = 0 and
  // hi x 0.5 = 0.5, so only b fires.
  CHECK_THAT(two_rule_engine(0.3).evaluate(std::vector<double>{1.0})[0], WithinAbs(0.75, 1e-12));
}

TEST_CASE("runtime engine: Takagi-Sugeno with Constant and Linear terms", "[fuzzy][runtime]") {
  const auto e = read_fll<double>(R"(
InputVariable: p
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
InputVariable: q
  range: 0 1
  term: any_q Rectangle 0 1
OutputVariable: avg
  range: -10 10
  defuzzifier: WeightedAverage
  term: c Constant 2
  term: l Linear 3 -1 0.5
OutputVariable: sum
  range: -10 10
  defuzzifier: WeightedSum
  term: c Constant 2
RuleBlock:
  conjunction: Minimum
  rule: if p is low then avg is c and sum is c
  rule: if p is high and q is any_q then avg is l and sum is c
)");
  const auto out = e.evaluate(std::vector<double>{0.2, 0.4});
  // low = 0.8 -> z = 2; high = 0.2 -> z = 3 * 0.2 - 0.4 + 0.5 = 0.7.
  CHECK_THAT(out[0], WithinAbs((0.8 * 2 + 0.2 * 0.7) / (0.8 + 0.2), 1e-12));
  CHECK_THAT(out[1], WithinAbs(0.8 * 2 + 0.2 * 2, 1e-12));
}

TEST_CASE("runtime engine: batch evaluation equals row-by-row evaluation", "[fuzzy][runtime]") {
  const Engine e = two_rule_engine(0.5);
  Eigen::MatrixXd rows(5, 1);
  rows << 0.0, 0.1, 0.5, 0.9, std::nan("");
  const Eigen::MatrixXd out = e.evaluate_batch(rows);
  REQUIRE(out.rows() == 5);
  REQUIRE(out.cols() == 1);
  for (Eigen::Index r = 0; r < 5; ++r)
    CHECK(out(r, 0) == e.evaluate(std::vector<double>{rows(r, 0)})[0]);
  CHECK_THROWS_WITH(
      e.evaluate_batch(Eigen::MatrixXd(2, 3)),
      Contains("proxemics::fuzzy::RuntimeEngine::evaluate_batch: expected 1 columns, got 3"));
}

TEST_CASE("runtime engine: const evaluation from several threads, one workspace each",
          "[fuzzy][runtime]") {
  const auto e = read_fll_file<double>(std::string(PROXEMICS_SOURCE_DIR) +
                                       "/tests/data/fuzzy/mamdani_terms.fll");
  std::vector<std::vector<double>> expected(200);
  for (std::size_t i = 0; i < expected.size(); ++i)
    expected[i] = e.evaluate(std::vector<double>{0.05 * double(i) - 0.5, 0.06 * double(i) - 6});
  std::vector<int> ok(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      auto ws = e.make_workspace();
      std::vector<double> out(e.outputs().size());
      int good = 0;
      for (int repeat = 0; repeat < 5; ++repeat)
        for (std::size_t i = 0; i < expected.size(); ++i) {
          const double in[2] = {0.05 * double(i) - 0.5, 0.06 * double(i) - 6};
          e.evaluate(in, out.data(), ws);
          bool same = true;
          for (std::size_t o = 0; o < out.size(); ++o)
            same = same &&
                   (out[o] == expected[i][o] || (std::isnan(out[o]) && std::isnan(expected[i][o])));
          good += same ? 1 : 0;
        }
      ok[static_cast<std::size_t>(t)] = good;
    });
  for (auto& th : threads) th.join();
  for (int good : ok) CHECK(good == 5 * 200);
}

TEST_CASE("runtime engine: building errors name the variable, term or token", "[fuzzy][runtime]") {
  Engine e = two_rule_engine();
  CHECK_THROWS_WITH(e.add_rule(0, "if x is lo then z is a"),
                    Contains("unknown output variable 'z'"));
  CHECK_THROWS_WITH(e.add_rule(0, "if x is lo then y is very"), Contains("end of rule"));
  CHECK_THROWS_WITH(
      e.add_rule(5, "if x is lo then y is a"),
      Contains("proxemics::fuzzy::RuntimeEngine::add_rule: block must be below 1, got 5"));
  Engine::InputVariable late;
  late.name = "late";
  CHECK_THROWS_WITH(e.add_input(late), Contains("before the output variables"));
  Engine::OutputVariable dup;
  dup.name = "x";
  CHECK_THROWS_WITH(e.add_output(dup), Contains("duplicate variable name 'x'"));
  CHECK_THROWS_WITH(make_runtime_term<double>("Wiggle", {1.0}, "w", 1),
                    Contains("unknown term type 'Wiggle'"));
  CHECK_THROWS_WITH(make_runtime_term<double>("Linear", {1.0}, "l", 2),
                    Contains("expected 3 coefficients"));
  CHECK_THROWS_WITH(make_runtime_term<double>("Gaussian", {0.0, -1.0}, "g", 0),
                    Contains("proxemics::fuzzy::Gaussian 'g': standard deviation"));
}

TEST_CASE("runtime engine: the engine and its workspace are copyable values", "[fuzzy][runtime]") {
  const Engine a = two_rule_engine(0.2);
  const Engine b = a;  // NOLINT(performance-unnecessary-copy-initialization)
  CHECK(b.evaluate(std::vector<double>{0.3}) == a.evaluate(std::vector<double>{0.3}));
  CHECK(b.rule_count() == 2);
  CHECK(b.rule_text(1) == "if x is hi then y is b with 0.5");
}
