// Norms and hedges: hand-computed values, fuzzylite 6's tolerance edges and hedge values (the
// calls of fl_norm_rows.inc and fl_hedge_rows.inc, printed with fuzzylite by
// scripts/fuzzy_reference.sh), and the traits.
#include <proxemics/fuzzy/hedges.hpp>
#include <proxemics/fuzzy/norms.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace fz = proxemics::fuzzy;
using Catch::Matchers::WithinAbs;

namespace {
template <class T>
T norm_tol() {
  return std::is_same_v<T, float> ? T(1e-6) : T(1e-12);
}
template <class N, class T>
void check_norm(T a, T b, double expected) {
  INFO(N::fll_name << "(" << a << ", " << b << ")");
  CHECK_THAT(double(N{}(a, b)), WithinAbs(expected, double(norm_tol<T>())));
  CHECK_THAT(double(N{}(b, a)), WithinAbs(expected, double(norm_tol<T>())));  // commutative
}
template <class H, class T>
void check_hedge(T mu, double expected) {
  INFO(H::fll_name << "(" << mu << ")");
  CHECK_THAT(double(H{}(mu)), WithinAbs(expected, double(norm_tol<T>())));
}
}  // namespace

TEMPLATE_TEST_CASE("t-norms", "[fuzzy][norms]", float, double) {
  using T = TestType;
  const T a = T(0.3), b = T(0.6);
  check_norm<fz::Minimum>(a, b, 0.3);
  check_norm<fz::AlgebraicProduct>(a, b, 0.18);
  check_norm<fz::BoundedDifference>(a, b, 0.0);
  check_norm<fz::BoundedDifference>(T(0.8), T(0.9), 0.7);
  check_norm<fz::DrasticProduct>(a, b, 0.0);
  check_norm<fz::DrasticProduct>(T(1), T(0.4), 0.4);
  check_norm<fz::EinsteinProduct>(a, b, 0.18 / (2 - (0.9 - 0.18)));  // 0.140625
  check_norm<fz::HamacherProduct>(a, b, 0.18 / (0.9 - 0.18));        // 0.25
  check_norm<fz::HamacherProduct>(T(0), T(0), 0.0);
  check_norm<fz::NilpotentMinimum>(a, b, 0.0);
  check_norm<fz::NilpotentMinimum>(T(0.8), T(0.9), 0.8);
  // Every t-norm has 1 as its identity and 0 as its absorbing element.
  check_norm<fz::Minimum>(T(1), b, 0.6);
  check_norm<fz::AlgebraicProduct>(T(1), b, 0.6);
  check_norm<fz::BoundedDifference>(T(1), b, 0.6);
  check_norm<fz::EinsteinProduct>(T(1), b, 0.6);
  check_norm<fz::HamacherProduct>(T(1), b, 0.6);
  check_norm<fz::NilpotentMinimum>(T(1), b, 0.6);
  check_norm<fz::EinsteinProduct>(T(0), b, 0.0);
}

TEMPLATE_TEST_CASE("s-norms", "[fuzzy][norms]", float, double) {
  using T = TestType;
  const T a = T(0.3), b = T(0.6);
  check_norm<fz::Maximum>(a, b, 0.6);
  check_norm<fz::AlgebraicSum>(a, b, 0.72);
  check_norm<fz::BoundedSum>(a, b, 0.9);
  check_norm<fz::BoundedSum>(T(0.8), T(0.9), 1.0);
  check_norm<fz::DrasticSum>(a, b, 1.0);
  check_norm<fz::DrasticSum>(T(0), T(0.4), 0.4);
  check_norm<fz::EinsteinSum>(a, b, 0.9 / 1.18);                 // 0.762711864407
  check_norm<fz::HamacherSum>(a, b, (0.9 - 0.36) / (1 - 0.18));  // 0.658536585366
  check_norm<fz::HamacherSum>(T(1), T(1), 1.0);
  check_norm<fz::NilpotentMaximum>(a, b, 0.6);
  check_norm<fz::NilpotentMaximum>(T(0.5), T(0.5), 1.0);
  check_norm<fz::NormalizedSum>(a, b, 0.9);
  check_norm<fz::NormalizedSum>(T(0.8), T(0.9), 1.0);
  check_norm<fz::UnboundedSum>(T(0.8), T(0.9), 1.7);
  // 0 is the identity of every s-norm.
  check_norm<fz::Maximum>(T(0), b, 0.6);
  check_norm<fz::AlgebraicSum>(T(0), b, 0.6);
  check_norm<fz::BoundedSum>(T(0), b, 0.6);
  check_norm<fz::EinsteinSum>(T(0), b, 0.6);
  check_norm<fz::HamacherSum>(T(0), b, 0.6);
  check_norm<fz::UnboundedSum>(T(0), b, 0.6);
}

TEST_CASE("norms compare with fuzzylite's 1e-6 tolerance where fuzzylite does", "[fuzzy][norms]") {
  // fuzzylite 6's values (scripts/fuzzy_reference/norm_rows.cpp).
#include "fl_norm_rows.inc"
  CHECK(fz::tolerance<double>() == 1e-6);
}

TEST_CASE("Minimum and Maximum ignore a NaN argument, as fuzzylite", "[fuzzy][norms]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(fz::Minimum{}(nan, 0.5) == 0.5);
  CHECK(fz::Minimum{}(0.5, nan) == 0.5);
  CHECK(fz::Maximum{}(nan, 0.5) == 0.5);
  CHECK(std::isnan(fz::Maximum{}(nan, nan)));
  CHECK(std::isnan(fz::AlgebraicProduct{}(nan, 0.5)));
}

TEMPLATE_TEST_CASE("hedges", "[fuzzy][hedges]", float, double) {
  using T = TestType;
  // fuzzylite 6's values for mu = 0, 0.1, 0.3, 0.5, 0.7 (scripts/fuzzy_reference/hedge_rows.cpp).
#include "fl_hedge_rows.inc"
  CHECK(fz::Any{}(T(0)) == T(1));
  CHECK(fz::Any{}(T(0.3)) == T(1));
  CHECK(std::string(fz::Seldom::fll_name) == "seldom");
}

namespace {
struct UserTNorm {
  template <class T>
  T operator()(T a, T b) const {
    return a * b * b;
  }
};
struct UserSNorm {
  static constexpr bool is_snorm = true;
  double operator()(double a, double b) const { return a + b > 1 ? 1 : a + b; }
};
struct Unary {
  double operator()(double a) const { return a; }
};
}  // namespace

TEST_CASE("norm traits", "[fuzzy][norms][concept]") {
  STATIC_REQUIRE(fz::is_tnorm_v<fz::Minimum>);
  STATIC_REQUIRE(fz::is_tnorm_v<fz::HamacherProduct, float>);
  STATIC_REQUIRE_FALSE(fz::is_tnorm_v<fz::Maximum>);
  STATIC_REQUIRE(fz::is_snorm_v<fz::Maximum>);
  STATIC_REQUIRE(fz::is_snorm_v<fz::NormalizedSum, float>);
  STATIC_REQUIRE_FALSE(fz::is_snorm_v<fz::Minimum>);
  STATIC_REQUIRE(fz::is_tnorm_v<UserTNorm>);
  STATIC_REQUIRE(fz::is_snorm_v<UserSNorm>);
  STATIC_REQUIRE_FALSE(fz::is_tnorm_v<UserSNorm>);
  STATIC_REQUIRE_FALSE(fz::is_norm_v<Unary>);
#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
  STATIC_REQUIRE(fz::TNorm<UserTNorm>);
  STATIC_REQUIRE(fz::SNorm<fz::BoundedSum>);
#endif
}
