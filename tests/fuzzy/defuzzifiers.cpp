// Defuzzifiers: hand-computed values, and values of the fuzzylite 6 binary on a Mamdani engine
// (inputs a, b in [0, 1] with Ramp 0 1 terms; output [0, 10] with terms A Triangle 1 3 5,
// B Trapezoid 4 6 7 9, C Rectangle 8.2 8.8; rules "a is R -> A", "b is R -> B", "b is very R -> C";
// implication Minimum, aggregation Maximum), at resolutions 100 and 7.
#include <proxemics/fuzzy/defuzzifiers.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace fz = proxemics::fuzzy;
using Catch::Matchers::WithinAbs;

TEMPLATE_TEST_CASE("integral defuzzifiers on hand-computed memberships", "[fuzzy][defuzzifiers]",
                   float, double) {
  using T = TestType;
  const T eps = std::is_same_v<T, float> ? T(1e-5) : T(1e-12);
  // Resolution 10 on [0, 10]: samples at 0.5, 1.5, ..., 9.5.
  const fz::Rectangle<T> block(2, 4);  // samples 2.5 and 3.5
  CHECK_THAT(double(fz::Centroid{}(block, T(0), T(10), 10)), WithinAbs(3.0, double(eps)));
  CHECK_THAT(double(fz::Bisector{}(block, T(0), T(10), 10)), WithinAbs(3.0, double(eps)));
  CHECK_THAT(double(fz::SmallestOfMaximum{}(block, T(0), T(10), 10)), WithinAbs(2.5, double(eps)));
  CHECK_THAT(double(fz::LargestOfMaximum{}(block, T(0), T(10), 10)), WithinAbs(3.5, double(eps)));
  CHECK_THAT(double(fz::MeanOfMaximum{}(block, T(0), T(10), 10)), WithinAbs(3.0, double(eps)));
  // A right triangle: samples 0.5 .. 9.5 weighted by x / 10, centroid = sum x^2 / sum x.
  const fz::Ramp<T> ramp(0, 10);
  CHECK_THAT(double(fz::Centroid{}(ramp, T(0), T(10), 10)),
             WithinAbs(332.5 / 50.0, double(eps) * 10));
  // The default resolution is fuzzylite's 100.
  CHECK(fz::default_resolution == 100);
  CHECK_THAT(double(fz::Centroid{}(fz::Triangle<T>(2, 5, 8), T(0), T(10))),
             WithinAbs(5.0, double(eps) * 10));
  CHECK_THAT(double(fz::Bisector{}(fz::Triangle<T>(2, 5, 8), T(0), T(10))),
             WithinAbs(5.0, double(eps) * 10));
}

TEST_CASE("MeanOfMaximum takes the first plateau only, as fuzzylite", "[fuzzy][defuzzifiers]") {
  // Two separate plateaus of height 1: [1, 2] (samples 1.5) and [6, 8] (6.5, 7.5).
  const auto two = [](double x) { return (x >= 1 && x <= 2) || (x >= 6 && x <= 8) ? 1.0 : 0.0; };
  CHECK_THAT(fz::MeanOfMaximum{}(two, 0.0, 10.0, 10), WithinAbs(1.5, 1e-12));
  CHECK_THAT(fz::SmallestOfMaximum{}(two, 0.0, 10.0, 10), WithinAbs(1.5, 1e-12));
  CHECK_THAT(fz::LargestOfMaximum{}(two, 0.0, 10.0, 10), WithinAbs(7.5, 1e-12));
}

TEST_CASE("a membership that is 0 everywhere has no centroid", "[fuzzy][defuzzifiers]") {
  const auto zero = [](double) { return 0.0; };
  CHECK(std::isnan(fz::Centroid{}(zero, 0.0, 1.0, 100)));
  CHECK(std::isnan(fz::Bisector{}(zero, 0.0, 1.0, 100)));
}

TEST_CASE("from_samples equals sampling the callable", "[fuzzy][defuzzifiers]") {
  const fz::Gaussian<double> g(0.3, 0.1);
  const std::size_t n = 37;
  std::vector<double> x(n), mu(n);
  fz::sample_points(0.0, 1.0, n, x.data());
  CHECK(x.front() == 0.5 / 37);
  for (std::size_t i = 0; i < n; ++i) mu[i] = g(x[i]);
  CHECK(fz::Centroid{}.from_samples(mu.data(), n, 0.0, 1.0) == fz::Centroid{}(g, 0.0, 1.0, n));
  CHECK(fz::Bisector{}.from_samples(mu.data(), n, 0.0, 1.0) == fz::Bisector{}(g, 0.0, 1.0, n));
  CHECK(fz::MeanOfMaximum{}.from_samples(mu.data(), n, 0.0, 1.0) ==
        fz::MeanOfMaximum{}(g, 0.0, 1.0, n));
  CHECK(fz::SmallestOfMaximum{}.from_samples(mu.data(), n, 0.0, 1.0) ==
        fz::SmallestOfMaximum{}(g, 0.0, 1.0, n));
  CHECK(fz::LargestOfMaximum{}.from_samples(mu.data(), n, 0.0, 1.0) ==
        fz::LargestOfMaximum{}(g, 0.0, 1.0, n));
}

namespace {
struct FlRow {
  const char* defuzzifier;
  std::size_t resolution;
  double a, b, expected;
};
const FlRow fl_rows[] = {
#include "fl_defuzzifier_rows.inc"
};
}  // namespace

TEST_CASE("integral defuzzifiers match fuzzylite 6 on a Mamdani aggregate",
          "[fuzzy][defuzzifiers]") {
  const fz::Triangle<double> A(1, 3, 5);
  const fz::Trapezoid<double> B(4, 6, 7, 9);
  const fz::Rectangle<double> C(8.2, 8.8);
  for (const FlRow& r : fl_rows) {
    // fuzzylite fires a rule only when its degree exceeds 0 by its 1e-6 tolerance.
    const double wa = r.a >= 1e-6 ? r.a : 0, wb = r.b >= 1e-6 ? r.b : 0,
                 wc = r.b * r.b >= 1e-6 ? r.b * r.b : 0;
    const auto aggregate = [&](double x) {
      return std::max({std::min(wa, A(x)), std::min(wb, B(x)), std::min(wc, C(x))});
    };
    const std::string d = r.defuzzifier;
    double value = std::nan("");
    if (d == "Centroid") value = fz::Centroid{}(aggregate, 0.0, 10.0, r.resolution);
    if (d == "Bisector") value = fz::Bisector{}(aggregate, 0.0, 10.0, r.resolution);
    if (d == "MeanOfMaximum") value = fz::MeanOfMaximum{}(aggregate, 0.0, 10.0, r.resolution);
    if (d == "SmallestOfMaximum")
      value = fz::SmallestOfMaximum{}(aggregate, 0.0, 10.0, r.resolution);
    if (d == "LargestOfMaximum") value = fz::LargestOfMaximum{}(aggregate, 0.0, 10.0, r.resolution);
    INFO(d << " resolution " << r.resolution << " a = " << r.a << " b = " << r.b);
    CHECK_THAT(value, WithinAbs(r.expected, 1e-11));
  }
}

TEST_CASE("Takagi-Sugeno weighted defuzzifiers, without grouping terms (as fuzzylite)",
          "[fuzzy][defuzzifiers]") {
  // fuzzylite 6: rules a -> A (2), b -> A (2), very b -> B (6) at a = b = 0.5: 2.8 and 3.5;
  // at a = 0.2, b = 0.9: 3.696335078534 and 7.06.
  const double w1[] = {0.5, 0.5, 0.25}, z[] = {2, 2, 6};
  CHECK_THAT(fz::WeightedAverage{}.from_weights(w1, z, 3), WithinAbs(2.8, 1e-12));
  CHECK_THAT(fz::WeightedSum{}.from_weights(w1, z, 3), WithinAbs(3.5, 1e-12));
  const double w2[] = {0.2, 0.9, 0.81};
  CHECK_THAT(fz::WeightedAverage{}.from_weights(w2, z, 3), WithinAbs(3.696335078534, 1e-11));
  CHECK_THAT(fz::WeightedSum{}.from_weights(w2, z, 3), WithinAbs(7.06, 1e-12));
  CHECK(std::isnan(fz::WeightedAverage{}.from_weights<double>(nullptr, nullptr, 0)));
  CHECK(std::isnan(fz::WeightedSum{}.from_weights<double>(nullptr, nullptr, 0)));
}

namespace {
struct UserDefuzzifier {
  double from_samples(const double* mu, std::size_t n, double lo, double) const {
    return lo + mu[n - 1];
  }
};
}  // namespace

TEST_CASE("defuzzifier traits", "[fuzzy][defuzzifiers][concept]") {
  STATIC_REQUIRE(fz::is_integral_defuzzifier_v<fz::Centroid>);
  STATIC_REQUIRE(fz::is_integral_defuzzifier_v<fz::Bisector, float>);
  STATIC_REQUIRE(fz::is_integral_defuzzifier_v<UserDefuzzifier>);
  STATIC_REQUIRE_FALSE(fz::is_integral_defuzzifier_v<fz::WeightedAverage>);
  STATIC_REQUIRE(fz::is_weighted_defuzzifier_v<fz::WeightedSum>);
  STATIC_REQUIRE_FALSE(fz::is_weighted_defuzzifier_v<fz::Centroid>);
  STATIC_REQUIRE(fz::is_defuzzifier_v<fz::MeanOfMaximum>);
  STATIC_REQUIRE_FALSE(fz::is_defuzzifier_v<int>);
#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
  STATIC_REQUIRE(fz::Defuzzifier<fz::Centroid>);
#endif
}
