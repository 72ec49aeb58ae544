// Membership functions: values against fuzzylite 6 (12 decimals: the rows of
// fl_membership_rows.inc, which scripts/fuzzy_reference.sh regenerates with fuzzylite and
// fuzzylite_reference.cpp checks term by term), fuzzylite's edge cases, and every parameter check.
#include <proxemics/fuzzy/membership.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fz = proxemics::fuzzy;
using Catch::Matchers::Contains;
using Catch::Matchers::Message;
using Catch::Matchers::WithinAbs;

namespace {
template <class T>
T tol() {
  return std::is_same_v<T, float> ? T(2e-6) : T(1e-11);
}
template <class T, class F>
void check_values(const F& f, const std::vector<std::pair<double, double>>& xy) {
  for (const auto& [x, y] : xy) {
    INFO(F::fll_name << " at x = " << x);
    CHECK_THAT(double(f(T(x))), WithinAbs(y, double(tol<T>())));
  }
}
template <class F>
std::string error_of(const std::vector<double>& p, std::string_view name = {}) {
  try {
    (void)F::from_parameters(p, name);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEMPLATE_TEST_CASE("membership functions match fuzzylite 6", "[fuzzy][membership]", float, double) {
  using T = TestType;
  check_values<T>(fz::Triangle<T>(0, 1, 2),
                  {{-1, 0}, {0, 0}, {0.5, 0.5}, {1, 1}, {1.5, 0.5}, {2, 0}, {3, 0}});
  check_values<T>(fz::Triangle<T>(0, 1, 2, T(0.5)), {{0.5, 0.25}, {1, 0.5}});
  check_values<T>(
      fz::Trapezoid<T>(0, 1, 2, 3),
      {{-1, 0}, {0, 0}, {0.5, 0.5}, {1, 1}, {1.5, 1}, {2, 1}, {2.5, 0.5}, {3, 0}, {4, 0}});
  check_values<T>(fz::Rectangle<T>(0, 1), {{-0.1, 0}, {0, 1}, {0.5, 1}, {1, 1}, {1.1, 0}});
  check_values<T>(fz::Rectangle<T>(0, 1, T(0.5)), {{0.5, 0.5}});
  check_values<T>(fz::Gaussian<T>(0, 1), {{0, 1}, {1, 0.606530659713}, {2, 0.135335283237}});
  check_values<T>(fz::Gaussian<T>(0, 1, T(0.5)), {{0, 0.5}, {1, 0.303265329856}});
  check_values<T>(fz::GaussianProduct<T>(0, 1, 2, T(0.5)),
                  {{-1, 0.606530659713}, {0, 1}, {1, 1}, {2, 1}, {3, 0.135335283237}});
  check_values<T>(
      fz::GaussianProduct<T>(2, 1, 0, T(0.5)),
      {{-1, 0.011108996538}, {0, 0.135335283237}, {1, 0.082084998624}, {2, 0.000335462628}});
  check_values<T>(fz::Bell<T>(0, 2, 3),
                  {{0, 1}, {1, 0.984615384615}, {2, 0.5}, {4, 0.015384615385}});
  check_values<T>(fz::Bell<T>(0, 2, 3, T(0.5)), {{0, 0.5}, {1, 0.492307692308}});
  check_values<T>(fz::Cosine<T>(0, 2),
                  {{-1.5, 0}, {-1, 0}, {-0.5, 0.5}, {0, 1}, {0.5, 0.5}, {1, 0}, {1.5, 0}});
  check_values<T>(fz::Spike<T>(0, 2),
                  {{-1, 0.006737946999}, {0, 1}, {0.5, 0.082084998624}, {1, 0.006737946999}});
  check_values<T>(fz::PiShape<T>(0, 1, 2, 4), {{-1, 0},
                                               {0, 0},
                                               {0.25, 0.125},
                                               {0.5, 0.5},
                                               {0.75, 0.875},
                                               {1, 1},
                                               {1.5, 1},
                                               {2, 1},
                                               {2.5, 0.875},
                                               {3, 0.5},
                                               {3.5, 0.125},
                                               {4, 0},
                                               {5, 0}});
  check_values<T>(fz::Sigmoid<T>(1, 2), {{0, 0.119202922022}, {1, 0.5}, {2, 0.880797077978}});
  check_values<T>(fz::SigmoidDifference<T>(0, 2, 3, 4), {{-1, 0.119202616120},
                                                         {0, 0.499993855825},
                                                         {2, 0.979541166881},
                                                         {4, 0.499664649870},
                                                         {6, 0.002466478982}});
  check_values<T>(fz::SigmoidDifference<T>(4, 3, 2, 0),
                  {{-1, 0.119202616120}, {2, 0.979541166881}});
  check_values<T>(fz::SigmoidProduct<T>(0, 2, -3, 4), {{-1, 0.119202885558},
                                                       {0, 0.499996927913},
                                                       {2, 0.979585640001},
                                                       {4, 0.499832324935},
                                                       {6, 0.002472607964}});
  check_values<T>(fz::SShape<T>(0, 2),
                  {{-1, 0}, {0, 0}, {0.5, 0.125}, {1, 0.5}, {1.5, 0.875}, {2, 1}, {3, 1}});
  check_values<T>(fz::ZShape<T>(0, 2),
                  {{-1, 1}, {0, 1}, {0.5, 0.875}, {1, 0.5}, {1.5, 0.125}, {2, 0}, {3, 0}});
  check_values<T>(fz::Ramp<T>(0, 2), {{-1, 0}, {0, 0}, {0.5, 0.25}, {2, 1}, {3, 1}});
  check_values<T>(fz::Ramp<T>(0, 2, T(0.5)), {{1, 0.25}, {3, 0.5}});
  check_values<T>(fz::Concave<T>(0, 2),
                  {{-5, 0.222222222222}, {-1, 0.4}, {0, 0.5}, {1, 0.666666666667}, {2, 1}, {3, 1}});
  check_values<T>(fz::Concave<T>(0, 2, T(0.5)), {{0, 0.25}, {3, 0.5}});
  check_values<T>(fz::Binary<T>(1, 5), {{0, 0}, {1, 1}, {2, 1}});
  check_values<T>(fz::Binary<T>(1, T(0.5)), {{0, 1}, {1, 1}, {2, 0}});
  check_values<T>(fz::Binary<T>(1, T(0.5), T(0.5)), {{0, 0.5}, {2, 0}});
  check_values<T>(fz::Constant<T>(T(0.3)), {{0, 0.3}, {1, 0.3}});
  check_values<T>(fz::Discrete<T>::from_parameters({0, T(0.2), 1, 1, 2, T(0.5)}),
                  {{-1, 0.2}, {0, 0.2}, {0.5, 0.6}, {1, 1}, {1.5, 0.75}, {2, 0.5}, {3, 0.5}});
  check_values<T>(fz::Discrete<T>::from_parameters({0, T(0.2), 1, 1, 2, T(0.5), T(0.5)}),
                  {{-1, 0.1}, {0.5, 0.3}, {1, 0.5}, {1.5, 0.375}, {3, 0.25}});
  check_values<T>(fz::Discrete<T>::from_parameters({0, 1}), {{-1, 1}, {0, 1}, {1, 1}});
}

TEMPLATE_TEST_CASE("fuzzylite edge behaviours", "[fuzzy][membership]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  SECTION("a triangle is the height at its vertex b even when a == b or b == c") {
    check_values<T>(fz::Triangle<T>(1, 1, 2), {{0.5, 0}, {1, 1}, {1.5, 0.5}});
    check_values<T>(fz::Triangle<T>(1, 1, 1), {{0.5, 0}, {1, 1}, {1.5, 0}});
  }
  SECTION("infinite vertices make a side flat") {
    check_values<T>(fz::Triangle<T>(-inf, 1, inf), {{-5, 1}, {1, 1}, {5, 1}});
    check_values<T>(fz::Trapezoid<T>(-inf, -inf, 2, 3), {{-5, 1}, {0, 1}, {2.5, 0.5}});
    check_values<T>(fz::Trapezoid<T>(0, 1, inf, inf), {{-1, 0}, {0.5, 0.5}, {5, 1}});
    check_values<T>(fz::Trapezoid<T>(0, 0, 2, 3), {{-1, 0}, {0, 1}, {0.5, 1}});
  }
  SECTION("ramp direction follows the parameter order; start == end is 0") {
    check_values<T>(fz::Ramp<T>(2, 0), {{-1, 1}, {0, 1}, {0.5, 0.75}, {2, 0}, {3, 0}});
    check_values<T>(fz::Ramp<T>(1, 1), {{0, 0}, {1, 0}, {2, 0}});
  }
  SECTION("concave with inflection > end decreases") {
    check_values<T>(fz::Concave<T>(2, 0),
                    {{-5, 1}, {0, 1}, {1, 0.666666666667}, {2, 0.5}, {3, 0.4}});
  }
  SECTION("binary points to +inf or -inf") {
    check_values<T>(fz::Binary<T>(1, inf), {{0, 0}, {1, 1}, {2, 1}});
    check_values<T>(fz::Binary<T>(1, -inf), {{0, 1}, {1, 1}, {2, 0}});
  }
  SECTION("NaN input gives NaN, except for Constant") {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(std::isnan(fz::Triangle<T>(0, 1, 2)(nan)));
    CHECK(std::isnan(fz::Gaussian<T>(0, 1)(nan)));
    CHECK(std::isnan(fz::Sigmoid<T>(0, 1)(nan)));
    CHECK(std::isnan(fz::Binary<T>(0, 1)(nan)));
    CHECK(std::isnan(fz::Discrete<T>::from_parameters({0, 0, 1, 1})(nan)));
    CHECK(fz::Constant<T>(T(0.25))(nan) == T(0.25));
  }
}

TEST_CASE("from_parameters reads FLL order, an optional trailing height, and round-trips",
          "[fuzzy][membership]") {
  const auto g = fz::Gaussian<double>::from_parameters({0.5, 0.15});
  CHECK(g.mean() == 0.5);
  CHECK(g.standard_deviation() == 0.15);
  CHECK(g.height() == 1.0);
  CHECK(g.parameters() == std::vector<double>{0.5, 0.15});
  const auto t = fz::Trapezoid<double>::from_parameters({0, 1, 2, 3, 0.25});
  CHECK(t.height() == 0.25);
  CHECK(t.parameters() == std::vector<double>{0, 1, 2, 3, 0.25});
  CHECK(fz::Discrete<double>::from_parameters({0, 0.2, 1, 1, 0.5}).parameters() ==
        std::vector<double>{0, 0.2, 1, 1, 0.5});
  CHECK(std::string(fz::SigmoidDifference<double>::fll_name) == "SigmoidDifference");
  CHECK(fz::PiShape<double>::parameter_count == 4);
}

TEST_CASE("bad parameters throw std::invalid_argument naming the term, parameter and value",
          "[fuzzy][membership]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(error_of<fz::Gaussian<>>({0, -1}) ==
        "proxemics::fuzzy::Gaussian: standard deviation must be > 0, got -1");
  CHECK(error_of<fz::Gaussian<>>({0, -1}, "Near") ==
        "proxemics::fuzzy::Gaussian 'Near': standard deviation must be > 0, got -1");
  CHECK(error_of<fz::Gaussian<>>({0, 0}) ==
        "proxemics::fuzzy::Gaussian: standard deviation must be > 0, got 0");
  CHECK(error_of<fz::Gaussian<>>({nan, 1}) ==
        "proxemics::fuzzy::Gaussian: mean must be finite, got nan");
  CHECK(error_of<fz::Gaussian<>>({0, 1, 1.5}) ==
        "proxemics::fuzzy::Gaussian: height must be in [0, 1], got 1.5");
  CHECK(error_of<fz::Gaussian<>>({0, 1, -0.1}) ==
        "proxemics::fuzzy::Gaussian: height must be in [0, 1], got -0.1");
  CHECK(error_of<fz::Gaussian<>>({0}) ==
        "proxemics::fuzzy::Gaussian: expected 2 parameters (+ optional height), got 1");
  CHECK(error_of<fz::Gaussian<>>({0, 1, 1, 1}) ==
        "proxemics::fuzzy::Gaussian: expected 2 parameters (+ optional height), got 4");
  CHECK(error_of<fz::Triangle<>>({1, 0, 2}) ==
        "proxemics::fuzzy::Triangle: vertex a must be <= vertex b (0), got 1");
  CHECK(error_of<fz::Triangle<>>({0, 3, 2}) ==
        "proxemics::fuzzy::Triangle: vertex b must be <= vertex c (2), got 3");
  CHECK(error_of<fz::Triangle<>>({nan, 0, 2}) ==
        "proxemics::fuzzy::Triangle: vertex a must be a number, got nan");
  CHECK(error_of<fz::Trapezoid<>>({0, 2, 1, 3}) ==
        "proxemics::fuzzy::Trapezoid: vertex b must be <= vertex c (1), got 2");
  CHECK(error_of<fz::Trapezoid<>>({0, 1, 4, 3}) ==
        "proxemics::fuzzy::Trapezoid: vertex c must be <= vertex d (3), got 4");
  CHECK(error_of<fz::Trapezoid<>>({0, 1, 2, nan}) ==
        "proxemics::fuzzy::Trapezoid: vertex d must be a number, got nan");
  CHECK(error_of<fz::Rectangle<>>({1, 0}) ==
        "proxemics::fuzzy::Rectangle: start must be <= end (0), got 1");
  CHECK(error_of<fz::GaussianProduct<>>({0, 0, 1, 1}) ==
        "proxemics::fuzzy::GaussianProduct: standard deviation a must be > 0, got 0");
  CHECK(error_of<fz::GaussianProduct<>>({0, 1, 1, -2}) ==
        "proxemics::fuzzy::GaussianProduct: standard deviation b must be > 0, got -2");
  CHECK(error_of<fz::GaussianProduct<>>({0, 1, inf, 1}) ==
        "proxemics::fuzzy::GaussianProduct: mean b must be finite, got inf");
  CHECK(error_of<fz::Bell<>>({0, 0, 1}) == "proxemics::fuzzy::Bell: width must be > 0, got 0");
  CHECK(error_of<fz::Bell<>>({0, 1, nan}) ==
        "proxemics::fuzzy::Bell: slope must be finite, got nan");
  CHECK(error_of<fz::Bell<>>({inf, 1, 1}) ==
        "proxemics::fuzzy::Bell: center must be finite, got inf");
  CHECK(error_of<fz::Cosine<>>({0, -2}) == "proxemics::fuzzy::Cosine: width must be > 0, got -2");
  CHECK(error_of<fz::Cosine<>>({nan, 2}) ==
        "proxemics::fuzzy::Cosine: center must be finite, got nan");
  CHECK(error_of<fz::Spike<>>({0, 0}) == "proxemics::fuzzy::Spike: width must be > 0, got 0");
  CHECK(error_of<fz::Spike<>>({inf, 1}) ==
        "proxemics::fuzzy::Spike: center must be finite, got inf");
  CHECK(error_of<fz::PiShape<>>({1, 0, 2, 3}) ==
        "proxemics::fuzzy::PiShape: bottom left must be <= top left (0), got 1");
  CHECK(error_of<fz::PiShape<>>({0, 2, 1, 3}) ==
        "proxemics::fuzzy::PiShape: top left must be <= top right (1), got 2");
  CHECK(error_of<fz::PiShape<>>({0, 1, 4, 3}) ==
        "proxemics::fuzzy::PiShape: top right must be <= bottom right (3), got 4");
  CHECK(error_of<fz::PiShape<>>({0, 1, 2, inf}) ==
        "proxemics::fuzzy::PiShape: bottom right must be finite, got inf");
  CHECK(error_of<fz::Sigmoid<>>({0, inf}) ==
        "proxemics::fuzzy::Sigmoid: slope must be finite, got inf");
  CHECK(error_of<fz::Sigmoid<>>({nan, 1}) ==
        "proxemics::fuzzy::Sigmoid: inflection must be finite, got nan");
  CHECK(error_of<fz::SigmoidDifference<>>({0, 1, 1, nan}) ==
        "proxemics::fuzzy::SigmoidDifference: right must be finite, got nan");
  CHECK(error_of<fz::SigmoidDifference<>>({0, inf, 1, 1}) ==
        "proxemics::fuzzy::SigmoidDifference: rising must be finite, got inf");
  CHECK(error_of<fz::SigmoidProduct<>>({nan, 1, 1, 1}) ==
        "proxemics::fuzzy::SigmoidProduct: left must be finite, got nan");
  CHECK(error_of<fz::SigmoidProduct<>>({0, 1, -inf, 1}) ==
        "proxemics::fuzzy::SigmoidProduct: falling must be finite, got -inf");
  CHECK(error_of<fz::SShape<>>({2, 1}) ==
        "proxemics::fuzzy::SShape: start must be <= end (1), got 2");
  CHECK(error_of<fz::SShape<>>({0, inf}) ==
        "proxemics::fuzzy::SShape: end must be finite, got inf");
  CHECK(error_of<fz::ZShape<>>({2, 1}) ==
        "proxemics::fuzzy::ZShape: start must be <= end (1), got 2");
  CHECK(error_of<fz::ZShape<>>({nan, 1}) ==
        "proxemics::fuzzy::ZShape: start must be finite, got nan");
  CHECK(error_of<fz::Ramp<>>({0, inf}) == "proxemics::fuzzy::Ramp: end must be finite, got inf");
  CHECK(error_of<fz::Ramp<>>({nan, 1}) == "proxemics::fuzzy::Ramp: start must be finite, got nan");
  CHECK(error_of<fz::Concave<>>({nan, 1}) ==
        "proxemics::fuzzy::Concave: inflection must be finite, got nan");
  CHECK(error_of<fz::Concave<>>({0, inf}) ==
        "proxemics::fuzzy::Concave: end must be finite, got inf");
  CHECK(error_of<fz::Binary<>>({1, 1}) ==
        "proxemics::fuzzy::Binary: direction must differ from start, got 1");
  CHECK(error_of<fz::Binary<>>({1, nan}) ==
        "proxemics::fuzzy::Binary: direction must be a number, got nan");
  CHECK(error_of<fz::Binary<>>({inf, 1}) ==
        "proxemics::fuzzy::Binary: start must be finite, got inf");
  CHECK(error_of<fz::Constant<>>({nan}) ==
        "proxemics::fuzzy::Constant: value must be finite, got nan");
  CHECK(error_of<fz::Constant<>>({1, 0.5}) ==
        "proxemics::fuzzy::Constant: expected 1 parameter, got 2");
  CHECK(error_of<fz::Discrete<>>({0}) ==
        "proxemics::fuzzy::Discrete: expected x y pairs (+ optional height), got 1 parameters");
  CHECK(error_of<fz::Discrete<>>({0, 0, 0, 1}) ==
        "proxemics::fuzzy::Discrete: x of point 1 must be > the previous x (0), got 0");
  CHECK(error_of<fz::Discrete<>>({0, 0, 1, 1.5}) ==
        "proxemics::fuzzy::Discrete: y of point 1 must be in [0, 1], got 1.5");
  CHECK(error_of<fz::Discrete<>>({inf, 0}) ==
        "proxemics::fuzzy::Discrete: x of point 0 must be finite, got inf");
  CHECK(error_of<fz::Discrete<>>({0, 0, 1, 1, 2}) ==
        "proxemics::fuzzy::Discrete: height must be in [0, 1], got 2");
  CHECK_THROWS_WITH(fz::Discrete<double>(std::vector<std::pair<double, double>>{}),
                    "proxemics::fuzzy::Discrete: needs at least one (x, y) point");
  CHECK_THROWS_AS(fz::Gaussian<float>(0, -1), std::invalid_argument);
}

namespace {
struct UserTerm {
  double operator()(double x) const { return x > 0 ? 1.0 : 0.0; }
};
struct NotATerm {
  double value(double x) const { return x; }
};
struct NonConstTerm {
  double operator()(double x) { return x; }
};
}  // namespace

TEST_CASE("the membership-function trait accepts built-in and user terms",
          "[fuzzy][membership][concept]") {
  STATIC_REQUIRE(fz::is_membership_function_v<fz::Gaussian<double>, double>);
  STATIC_REQUIRE(fz::is_membership_function_v<fz::Discrete<float>, float>);
  STATIC_REQUIRE(fz::is_membership_function_v<UserTerm, double>);
  STATIC_REQUIRE_FALSE(fz::is_membership_function_v<NotATerm, double>);
  STATIC_REQUIRE_FALSE(fz::is_membership_function_v<NonConstTerm, double>);
  STATIC_REQUIRE(std::tuple_size_v<fz::BuiltinTerms<double>> == 19);
  CHECK(fz::membership(UserTerm{}, 2.0) == 1.0);
  CHECK(fz::membership(fz::Triangle<double>(0, 1, 2), 0.5) == 0.5);
#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
  STATIC_REQUIRE(fz::MembershipFunction<UserTerm, double>);
#endif
}
