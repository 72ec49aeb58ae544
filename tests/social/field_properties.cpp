// Properties of the social field on random people and points: the Kirby quadratic form, the
// closed-form gradient against finite differences.
#include <proxemics/constants.hpp>
#include <proxemics/social/field.hpp>

#include "random_people.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace proxemics::social;

namespace {

// People at [-3, 3]², speeds up to 0.8, any facing, any relationship, alternating genders.
template <class T>
std::vector<Person<T>> random_people(std::mt19937& rng, int n) {
  test_social::PeopleRanges ranges;
  ranges.position_min = -3.0;
  ranges.position_max = 3.0;
  ranges.speed = 0.8;
  ranges.facing = proxemics::pi;
  ranges.spread_min = 0.2;
  ranges.spread_max = 0.6;
  ranges.relationship = true;
  return test_social::random_people<T>(rng, n, ranges);
}

// Kirby (2010): exp(−(a dx² + 2b dx dy + c dy²)), the spread along the facing chosen by the side
// of the person, computed here from atan2 as the polar form of the paper states it.
double kirby(const Person<double>& p, double sigma_front, double sigma_f0, double amplitude,
             double x, double y) {
  const double dx = x - p.position.x();
  const double dy = y - p.position.y();
  const double theta = std::atan2(dy, dx);
  const double sigma = std::cos(theta - p.facing) > 0 ? sigma_front : sigma_f0;
  const double ss = *p.sigma_si;
  const double c = std::cos(p.facing);
  const double s = std::sin(p.facing);
  const double a = c * c / (2 * sigma * sigma) + s * s / (2 * ss * ss);
  const double b =
      std::sin(2 * p.facing) / (4 * sigma * sigma) - std::sin(2 * p.facing) / (4 * ss * ss);
  const double cc = s * s / (2 * sigma * sigma) + c * c / (2 * ss * ss);
  return amplitude * std::exp(-(a * dx * dx + 2 * b * dx * dy + cc * dy * dy));
}

}  // namespace

TEMPLATE_TEST_CASE("f_i equals Kirby's quadratic-form asymmetric Gaussian", "[social][field]",
                   float, double) {
  using T = TestType;
  using V = Eigen::Matrix<T, 2, 1>;
  std::mt19937 rng(20190101);
  std::uniform_real_distribution<double> pt(-4, 4);
  FieldParameters<T> params;
  params.amplitude = T(1.7);
  params.gamma_f = T(0.8);
  const auto people = random_people<T>(rng, 6);
  for (const bool growing : {false, true}) {
    const SocialField<T> field =
        growing
            ? SocialField<T>(people, params, V(0, 0), FixedLateralSpread<T>{}, GrowingFrontalLaw{})
            : SocialField<T>(people, params, V(0, 0), FixedLateralSpread<T>{});
    for (int k = 0; k < 500; ++k) {
      const double x = pt(rng);
      const double y = pt(rng);
      for (std::size_t i = 0; i < people.size(); ++i) {
        Person<double> pd;
        pd.position = people[i].position.template cast<double>();
        pd.facing = double(people[i].facing);
        pd.sigma_si = double(*people[i].sigma_si);
        const double v = double(people[i].velocity.norm());
        const double f0 = double(params.sigma_f0);
        const double g = double(params.gamma_f);
        const double sigma_front = growing ? f0 * (1 + g * v) : f0 / (1 + g * v);
        const double expected = kirby(pd, sigma_front, f0, double(params.amplitude), x, y);
        const double got = double(field.person_cost(i, V(T(x), T(y))));
        if (std::is_same<T, float>::value)
          CHECK_THAT(got, WithinAbs(expected, 2e-5));
        else
          CHECK_THAT(got, WithinAbs(expected, 1e-13));
      }
    }
  }
}

TEST_CASE("the closed-form gradient matches central finite differences", "[social][field]") {
  using V = Eigen::Vector2d;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pt(-4, 4);
  const auto people = random_people<double>(rng, 5);
  for (const auto combination : {Combination::sum, Combination::max}) {
    FieldParameters<double> params;
    params.combination = combination;
    params.amplitude = 1.3;
    const SocialField<double> field(people, params, V(0, 0), FixedLateralSpread<double>{});
    const double h = 1e-6;
    for (int k = 0; k < 400; ++k) {
      const V p(pt(rng), pt(rng));
      const V g = field.gradient(p);
      const V fd((field.cost(p + V(h, 0)) - field.cost(p - V(h, 0))) / (2 * h),
                 (field.cost(p + V(0, h)) - field.cost(p - V(0, h))) / (2 * h));
      if (combination == Combination::max) {
        // The max is not differentiable where two terms tie; skip those points.
        std::vector<double> f;
        for (std::size_t i = 0; i < field.size(); ++i) f.push_back(field.person_cost(i, p));
        std::sort(f.begin(), f.end());
        if (f[f.size() - 1] - f[f.size() - 2] < 1e-4) continue;
      }
      CHECK_THAT(g.x(), WithinAbs(fd.x(), 1e-7));
      CHECK_THAT(g.y(), WithinAbs(fd.y(), 1e-7));
      for (std::size_t i = 0; i < field.size() && combination == Combination::sum; ++i) {
        const V gi = field.person_gradient(i, p);
        const V fdi(
            (field.person_cost(i, p + V(h, 0)) - field.person_cost(i, p - V(h, 0))) / (2 * h),
            (field.person_cost(i, p + V(0, h)) - field.person_cost(i, p - V(0, h))) / (2 * h));
        CHECK_THAT(gi.x(), WithinAbs(fdi.x(), 1e-7));
        CHECK_THAT(gi.y(), WithinAbs(fdi.y(), 1e-7));
      }
    }
  }
}

TEST_CASE("the gradient is continuous across the front/behind line", "[social][field]") {
  using V = Eigen::Vector2d;
  Person<double> p;
  p.facing = 0.3;
  p.velocity = {1.0, 0.0};  // σ_front = 0.25 m ≠ σ_f0
  p.sigma_si = 0.4;
  const SocialField<double> field({p}, FieldParameters<double>{}, V(0, 0),
                                  FixedLateralSpread<double>{});
  // A point on the lateral axis (u = 0), approached from the front and from behind.
  const V lateral(-std::sin(0.3) * 0.3, std::cos(0.3) * 0.3);
  const V along(std::cos(0.3), std::sin(0.3));
  const V front = field.gradient(lateral + 1e-9 * along);
  const V behind = field.gradient(lateral - 1e-9 * along);
  CHECK_THAT(front.x(), WithinAbs(behind.x(), 1e-7));
  CHECK_THAT(front.y(), WithinAbs(behind.y(), 1e-7));
  // At the person the gradient vanishes (the maximum).
  CHECK(field.gradient(V(0, 0)).norm() < 1e-15);
}

TEST_CASE("float and double fields agree", "[social][field]") {
  std::mt19937 rng(11);
  const auto pd = random_people<double>(rng, 4);
  std::vector<Person<float>> pf;
  for (const auto& p : pd) {
    Person<float> q;
    q.position = p.position.cast<float>();
    q.velocity = p.velocity.cast<float>();
    q.facing = float(p.facing);
    q.relationship = float(p.relationship);
    q.sigma_si = float(*p.sigma_si);
    pf.push_back(q);
  }
  const SocialField<double> fd(pd, FieldParameters<double>{}, Eigen::Vector2d(0, 0),
                               FixedLateralSpread<double>{});
  const SocialField<float> ff(pf, FieldParameters<float>{}, Eigen::Vector2f(0, 0),
                              FixedLateralSpread<float>{});
  std::uniform_real_distribution<double> pt(-3, 3);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p(pt(rng), pt(rng));
    CHECK_THAT(double(ff.cost(p.cast<float>())), WithinAbs(fd.cost(p), 2e-5));
    const Eigen::Vector2d g = ff.gradient(p.cast<float>()).cast<double>();
    CHECK((g - fd.gradient(p)).norm() < 1e-4);
  }
}
