// The compile-time Mamdani engine: an engine mirrored from tests/data/fuzzy/static_engine.fll
// agrees with fuzzylite 6 (reference values from scripts/fuzzy_reference.sh), rule strengths,
// default values, batch evaluation and configuration errors.
#include <proxemics/fuzzy/static_engine.hpp>

#include "reference_data.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <thread>

namespace fz = proxemics::fuzzy;
using Catch::Matchers::WithinAbs;

namespace {
// Indices: inputs x (Low, High), y (Neg, Pos); outputs u (Small, Large), v (Left, Right).
enum : std::size_t { x = 0, y = 1 };
enum : std::size_t { Low = 0, High = 1, Neg = 0, Pos = 1 };
enum : std::size_t { u = 0, v = 1 };
enum : std::size_t { Small = 0, Large = 1, Left = 0, Right = 1 };

auto make_test_engine() {
  using namespace fz;
  return make_static_engine<Norms<AlgebraicProduct, BoundedSum, AlgebraicProduct, AlgebraicSum>>(
      inputs(InputVariable(std::string("x"), 0.0, 10.0, term("Low", Triangle<>(0, 2, 6)),
                           term("High", Trapezoid<>(4, 7, 9, 10))),
             InputVariable(std::string("y"), -1.0, 1.0, term("Neg", ZShape<>(-1, 0.5)),
                           term("Pos", Bell<>(0.5, 0.4, 2)))),
      outputs(OutputVariable(std::string("u"), 0.0, 1.0, Bisector{},
                             term("Small", Gaussian<>(0.2, 0.1)), term("Large", Sigmoid<>(0.6, 12)))
                  .with_resolution(50)
                  .with_default(0.25),
              OutputVariable(std::string("v"), -5.0, 5.0, Centroid{},
                             term("Left", Triangle<>(-5, -2, 1)), term("Right", Cosine<>(2, 4)))),
      rules(
          rule(is<x, Low>() && very(is<y, Neg>()), then<u, Small>(), then<v, Left>()),
          rule(is<x, High>() || !is<y, Pos>(), then<u, Large>()).with(0.8),
          rule(somewhat(is<x, High>()) && is<y, Pos>(), then<v, Right>()),
          rule(is<x, Low>() || (extremely(is<x, High>()) && seldom(is<y, Neg>())), then<v, Left>())
              .with(0.5)));
}
}  // namespace

TEST_CASE("a compile-time engine agrees with fuzzylite 6 on the same FLL engine",
          "[fuzzy][static_engine]") {
  const auto engine = make_test_engine();
  const auto ref = proxemics_test::read_reference("static_engine");
  REQUIRE(ref.rows.size() == 64);
  REQUIRE(ref.tolerance.size() == 2);
  std::size_t defaults = 0;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    const auto out = engine.evaluate({ref.rows[r][0], ref.rows[r][1]});
    for (std::size_t o = 0; o < 2; ++o) {
      INFO("row " << r << " (" << ref.rows[r][0] << ", " << ref.rows[r][1] << ") output " << o
                  << ": " << out[o] << " vs fuzzylite " << ref.outputs[r][o]);
      CHECK(proxemics_test::agrees(out[o], ref.outputs[r][o], ref.tolerance[o]));
      defaults += std::isnan(ref.outputs[r][o]) ? 1 : 0;
    }
  }
  CHECK(defaults > 0);  // the data exercise the no-rule-fired default
}

TEST_CASE("rule strengths are weight x antecedent", "[fuzzy][static_engine]") {
  const auto engine = make_test_engine();
  decltype(engine)::Strengths s{};
  const auto out = engine.evaluate({1.0, -1.0}, s);
  // x = 1: Low = 0.5, High = 0; y = -1: Neg = 1, Pos = 1 / (1 + (1.5 / 0.4)^4).
  const double pos = 1.0 / (1.0 + std::pow(1.5 / 0.4, 4));
  CHECK_THAT(s[0], WithinAbs(0.5 * 1.0, 1e-15));
  CHECK_THAT(s[1], WithinAbs(0.8 * std::min(1.0, 0.0 + (1 - pos)), 1e-15));
  CHECK_THAT(s[2], WithinAbs(0.0, 1e-15));
  CHECK_THAT(s[3], WithinAbs(0.5 * std::min(1.0, 0.5 + 0.0), 1e-15));
  CHECK(std::isfinite(out[0]));
  CHECK(std::isfinite(out[1]));
}

TEST_CASE("an output no rule fires gets its default value (NaN unless set)",
          "[fuzzy][static_engine]") {
  const auto engine = make_test_engine();
  // x = 10: Low = High = 0; y = 0.5: Pos = 1, so only rule 2 (not Pos = 0 ... or High = 0) -> 0 as
  // well, rules 1, 3, 4 do not fire and v has no fired consequent.
  decltype(engine)::Strengths s{};
  const auto out = engine.evaluate({10.0, 0.5}, s);
  CHECK(s[0] == 0.0);
  CHECK(s[2] == 0.0);
  CHECK(s[3] == 0.0);
  CHECK(std::isnan(out[1]));                            // v: default NaN
  const auto none = engine.evaluate({-100.0, 0.5}, s);  // no x term, Pos = 1: nothing fires
  CHECK(none[0] == 0.25);                               // u: default 0.25
  CHECK(std::isnan(none[1]));
}

TEST_CASE("batch evaluation of an Eigen matrix of rows equals row-by-row evaluation",
          "[fuzzy][static_engine]") {
  const auto engine = make_test_engine();
  Eigen::MatrixXd rows(4, 2);
  rows << 1, -1, 5, 0.3, 8, 0.9, 3, 0.0;
  const auto result = engine.evaluate_rows(rows);
  REQUIRE(result.rows() == 4);
  for (Eigen::Index r = 0; r < 4; ++r) {
    const auto y1 = engine.evaluate({rows(r, 0), rows(r, 1)});
    CHECK(result(r, 0) == y1[0]);
    CHECK((result(r, 1) == y1[1] || (std::isnan(result(r, 1)) && std::isnan(y1[1]))));
  }
  CHECK_THROWS_WITH(engine.evaluate_rows(Eigen::MatrixXd(2, 3)),
                    "proxemics::fuzzy::StaticEngine::evaluate_rows: rows must have one column per "
                    "input (2), got 3");
}

TEST_CASE("evaluation is const and may run on several threads at once", "[fuzzy][static_engine]") {
  const auto engine = make_test_engine();
  const auto expected = engine.evaluate({5.0, 0.3});
  std::array<std::array<double, 2>, 2> got{};
  std::thread t1([&] {
    for (int i = 0; i < 1000; ++i) got[0] = engine.evaluate({5.0, 0.3});
  });
  std::thread t2([&] {
    for (int i = 0; i < 1000; ++i) got[1] = engine.evaluate({5.0, 0.3});
  });
  t1.join();
  t2.join();
  CHECK(got[0] == expected);
  CHECK(got[1] == expected);
}

TEMPLATE_TEST_CASE("a float engine gives the double engine's values to float precision",
                   "[fuzzy][static_engine]", float, double) {
  using T = TestType;
  using namespace fz;
  const auto engine =
      StaticEngine(inputs(InputVariable(std::string("a"), T(0), T(1), term("Lo", Ramp<T>(1, 0)),
                                        term("Hi", Ramp<T>(0, 1)))),
                   outputs(OutputVariable(std::string("z"), T(0), T(1), Centroid{},
                                          term("L", Triangle<T>(0, T(0.25), T(0.5))),
                                          term("H", Triangle<T>(T(0.5), T(0.75), 1)))),
                   rules(rule(is<0, 0>(), then<0, 0>()), rule(is<0, 1>(), then<0, 1>())));
  // a = 0.5: both terms clipped at 0.5 -> symmetric aggregate, centroid 0.5.
  CHECK_THAT(double(engine.evaluate({T(0.5)})[0]), WithinAbs(0.5, 1e-6));
  // a = 1: only H -> centroid of the triangle H sampled at 100 midpoints = 0.75.
  CHECK_THAT(double(engine.evaluate({T(1)})[0]), WithinAbs(0.75, 1e-6));
}

TEST_CASE("configuration errors name the variable and the parameter", "[fuzzy][static_engine]") {
  using namespace fz;
  CHECK_THROWS_WITH(InputVariable(std::string("d"), 1.0, 0.0, term("A", Triangle<>(0, 1, 2))),
                    "proxemics::fuzzy::InputVariable 'd': range minimum must be < maximum (0), "
                    "both finite, got 1");
  CHECK_THROWS_WITH(InputVariable(std::string("d"), 0.0, 1.0, term("A", Triangle<>(0, 1, 2)),
                                  term("A", Ramp<>(0, 1))),
                    "proxemics::fuzzy::InputVariable 'd': duplicate term name 'A'");
  CHECK_THROWS_WITH(InputVariable(std::string(""), 0.0, 1.0, term("A", Triangle<>(0, 1, 2))),
                    "proxemics::fuzzy::InputVariable: the name must not be empty");
  const OutputVariable out(std::string("o"), 0.0, 1.0, Centroid{}, term("A", Triangle<>(0, 1, 2)));
  CHECK_THROWS_WITH(out.with_resolution(0),
                    "proxemics::fuzzy::OutputVariable 'o': resolution must be in [1, 1024], got 0");
  CHECK_THROWS_WITH(
      out.with_resolution(5000),
      "proxemics::fuzzy::OutputVariable 'o': resolution must be in [1, 1024], got 5000");
  // A copy with the new resolution and default: the variable stays as it was, and a temporary
  // gives the same samples and default.
  const auto fine = out.with_resolution(7).with_default(0.5);
  CHECK(out.resolution() == fz::default_resolution);
  CHECK(std::isnan(out.default_value()));
  CHECK(fine.resolution() == 7);
  CHECK(fine.default_value() == 0.5);
  const auto moved =
      OutputVariable(std::string("o"), 0.0, 1.0, Centroid{}, term("A", Triangle<>(0, 1, 2)))
          .with_resolution(7)
          .with_default(0.5);
  CHECK(moved.resolution() == 7);
  CHECK(moved.default_value() == 0.5);
  for (std::size_t i = 0; i < 7; ++i) {
    CHECK(fine.samples(0)[i] == Triangle<>(0, 1, 2)(fz::sample_point(0.0, 1.0, 7, i)));
    CHECK(moved.samples(0)[i] == fine.samples(0)[i]);
  }
  CHECK_THROWS_WITH(rule(is<0, 0>(), then<0, 0>()).with(1.5),
                    "proxemics::fuzzy::Rule: weight must be in [0, 1], got 1.5");
  CHECK_THROWS_WITH(
      StaticEngine(inputs(InputVariable(std::string("o"), 0.0, 1.0, term("A", Ramp<>(0, 1)))),
                   outputs(out), rules(rule(is<0, 0>(), then<0, 0>()))),
      "proxemics::fuzzy::StaticEngine: duplicate variable name 'o'");
}

TEST_CASE("'is any' holds for every input value; hedges and not apply to propositions",
          "[fuzzy][static_engine]") {
  using namespace fz;
  const auto engine =
      StaticEngine(inputs(InputVariable(std::string("a"), 0.0, 1.0, term("Hi", Ramp<>(0, 1)))),
                   outputs(OutputVariable(std::string("z"), 0.0, 1.0, Centroid{},
                                          term("L", Triangle<>(0, 0.25, 0.5)),
                                          term("H", Triangle<>(0.5, 0.75, 1)))),
                   rules(rule(is_any<0>(), then<0, 0>()), rule(very(is<0, 0>()), then<0, 1>()),
                         rule(!is<0, 0>() || seldom(is<0, 0>()), then<0, 1>()),
                         rule(somewhat(is<0, 0>()) && extremely(is<0, 0>()), then<0, 1>())));
  std::array<double, 4> s{};
  (void)engine.evaluate({0.3}, s);
  CHECK(s[0] == 1.0);
  CHECK_THAT(s[1], WithinAbs(0.09, 1e-15));
  CHECK_THAT(s[2], WithinAbs(std::max(0.7, std::sqrt(0.15)), 1e-15));
  CHECK_THAT(s[3], WithinAbs(std::min(std::sqrt(0.3), 2 * 0.09), 1e-15));
  (void)engine.evaluate({-5.0}, s);  // Hi = 0: only 'any' and 'not' hold
  CHECK(s[0] == 1.0);
  CHECK(s[1] == 0.0);
  CHECK(s[2] == 1.0);
}
