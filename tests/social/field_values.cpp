// Hand-computed values of the social field: Eq. 2 (corrected sign), Eq. 4 (front/behind and
// the frontal laws), Eq. 9 (lateral), Eq. 1 (sum) and the max alternative.
#include <proxemics/constants.hpp>
#include <proxemics/social/field.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace proxemics::social;

namespace {

template <class T>
Person<T> person_at(T x, T y, T facing, T sigma_si) {
  Person<T> p;
  p.position = {x, y};
  p.facing = facing;
  p.relationship = T(0.5);
  p.sigma_si = sigma_si;
  return p;
}

template <class T>
T tolerance() {
  return std::is_same<T, float>::value ? T(1e-6) : T(1e-15);
}

}  // namespace

TEMPLATE_TEST_CASE("f_i at, in front of, behind and beside a standing person", "[social][field]",
                   float, double) {
  using T = TestType;
  using V = Eigen::Matrix<T, 2, 1>;
  // Person at (1, 2) facing +x, standing; σ_f0 = 0.5 m, σ_si = 0.4 m, A = 1.
  const SocialField<T> field({person_at<T>(1, 2, 0, T(0.4))}, FieldParameters<T>{}, V(0, 0),
                             FixedLateralSpread<T>{T(0.3)});
  const T tol = tolerance<T>();
  SECTION("at the person f_i = A") { CHECK_THAT(field.cost(V(1, 2)), WithinRel(T(1), tol)); }
  SECTION("0.5 m in front: β_fr = 0.5² / (2·0.5²) = 0.5") {
    CHECK_THAT(field.cost(V(T(1.5), 2)), WithinRel(T(std::exp(-0.5)), tol));
  }
  SECTION("1 m behind uses σ_f0: β_fr = 1 / (2·0.25) = 2") {
    CHECK_THAT(field.cost(V(0, 2)), WithinRel(T(std::exp(-2.0)), tol));
  }
  SECTION("0.4 m to the left: β_si = 0.16 / (2·0.16) = 0.5 (the override, not the callable)") {
    CHECK_THAT(field.cost(V(1, T(2.4))), WithinRel(T(std::exp(-0.5)), tol));
    CHECK_THAT(field.cost(V(1, T(1.6))), WithinRel(T(std::exp(-0.5)), tol));
  }
  SECTION("diagonal: u = 0.3, w = 0.4 → β = 0.09/0.5 + 0.16/0.32 = 0.68 (the sum, Eq. 2)") {
    CHECK_THAT(field.cost(V(T(1.3), T(2.4))), WithinRel(T(std::exp(-0.68)), tol));
    CHECK(field.cost(V(T(1.3), T(2.4))) < T(1));
  }
  SECTION("far sideways the field vanishes (the printed β_fr − β_si would grow)") {
    CHECK(field.cost(V(1, 12)) < T(1e-30));
  }
}

TEMPLATE_TEST_CASE("the facing rotates the frame", "[social][field]", float, double) {
  using T = TestType;
  using V = Eigen::Matrix<T, 2, 1>;
  const T half_pi = proxemics::pi_v<T> / T(2);
  const SocialField<T> field({person_at<T>(0, 0, half_pi, T(0.4))}, FieldParameters<T>{}, V(0, 0),
                             FixedLateralSpread<T>{});
  const T tol = std::is_same<T, float>::value ? T(1e-6) : T(1e-14);
  // Facing +y: (0, 0.5) is in front, (0, -1) behind, (0.5, 0) on the right (w = -0.5).
  CHECK_THAT(field.cost(V(0, T(0.5))), WithinRel(T(std::exp(-0.5)), tol));
  CHECK_THAT(field.cost(V(0, -1)), WithinRel(T(std::exp(-2.0)), tol));
  CHECK_THAT(field.cost(V(T(0.5), 0)), WithinRel(T(std::exp(-0.78125)), tol));
}

TEMPLATE_TEST_CASE("the frontal-spread law with a walking person (Eq. 3, Eq. 4)", "[social][field]",
                   float, double) {
  using T = TestType;
  using V = Eigen::Matrix<T, 2, 1>;
  Person<T> walker = person_at<T>(0, 0, 0, T(0.4));
  walker.velocity = {T(0.6), T(0.8)};  // v = 1 m/s
  FieldParameters<T> params;           // γ_f = 1 s/m
  const T tol = tolerance<T>();
  SECTION("paper law: σ_front = 0.5 / (1 + 1) = 0.25 m, behind stays σ_f0") {
    const SocialField<T> field({walker}, params, V(0, 0), FixedLateralSpread<T>{});
    CHECK_THAT(field.terms(0).sigma_front, WithinRel(T(0.25), tol));
    CHECK_THAT(field.terms(0).sigma_behind, WithinRel(T(0.5), tol));
    CHECK_THAT(field.cost(V(T(0.5), 0)), WithinRel(T(std::exp(-2.0)), tol));
    CHECK_THAT(field.cost(V(T(-0.5), 0)), WithinRel(T(std::exp(-0.5)), tol));
  }
  SECTION("growing law: σ_front = 0.5 · (1 + 1) = 1 m") {
    const SocialField<T> field({walker}, params, V(0, 0), FixedLateralSpread<T>{},
                               GrowingFrontalLaw{});
    CHECK_THAT(field.terms(0).sigma_front, WithinRel(T(1), tol));
    CHECK_THAT(field.cost(V(T(0.5), 0)), WithinRel(T(std::exp(-0.125)), tol));
  }
  SECTION("a custom law, here Kirby's max(2v, 0.5)") {
    const auto kirby = [](T, T, T v) { return std::max(T(2) * v, T(0.5)); };
    const SocialField<T> field({walker}, params, V(0, 0), FixedLateralSpread<T>{}, kirby);
    CHECK_THAT(field.terms(0).sigma_front, WithinRel(T(2), tol));
  }
  SECTION("γ_f = 0 makes the speed irrelevant") {
    params.gamma_f = T(0);
    const SocialField<T> field({walker}, params, V(0, 0), FixedLateralSpread<T>{});
    CHECK_THAT(field.terms(0).sigma_front, WithinRel(T(0.5), tol));
  }
}

TEMPLATE_TEST_CASE("amplitude, sum (Eq. 1) and max combination", "[social][field]", float, double) {
  using T = TestType;
  using V = Eigen::Matrix<T, 2, 1>;
  const std::vector<Person<T>> two{person_at<T>(0, 0, 0, T(0.4)), person_at<T>(1, 0, 0, T(0.4))};
  FieldParameters<T> params;
  params.amplitude = T(2);
  const T tol = tolerance<T>();
  // At (0.5, 0): person 0 sees u = 0.5 in front (β 0.5), person 1 sees u = −0.5 behind (β 0.5).
  const T each = T(2) * T(std::exp(-0.5));
  const SocialField<T> sum(two, params, V(0, 0), FixedLateralSpread<T>{});
  CHECK_THAT(sum.person_cost(0, V(T(0.5), 0)), WithinRel(each, tol));
  CHECK_THAT(sum.person_cost(1, V(T(0.5), 0)), WithinRel(each, tol));
  CHECK_THAT(sum.cost(V(T(0.5), 0)), WithinRel(T(2) * each, tol));
  CHECK_THAT(sum(V(T(0.5), 0)), WithinRel(T(2) * each, tol));
  params.combination = Combination::max;
  const SocialField<T> max(two, params, V(0, 0), FixedLateralSpread<T>{});
  CHECK_THAT(max.cost(V(T(0.5), 0)), WithinRel(each, tol));
  CHECK_THAT(max.cost(V(0, 0)), WithinRel(T(2), tol));
  // Without people F ≡ 0.
  const SocialField<T> empty;
  CHECK(empty.cost(V(1, 1)) == T(0));
  CHECK(empty.gradient(V(1, 1)).isZero());
}

TEST_CASE("the lateral-spread callable sees the person and the robot position", "[social][field]") {
  using V = Eigen::Vector2d;
  Person<double> near = person_at<double>(3, 4, 0, 0.4);
  near.sigma_si.reset();
  near.relationship = 0.25;
  std::vector<double> seen_distance;
  const auto spread = [&](const Person<double>& p, const V& robot) {
    seen_distance.push_back((p.position - robot).norm());
    return 0.1 + p.relationship;  // 0.35 m
  };
  const SocialField<double> field({near}, FieldParameters<double>{}, V(0, 0), spread);
  REQUIRE(seen_distance.size() == 1);
  CHECK_THAT(seen_distance[0], WithinRel(5.0, 1e-15));
  CHECK_THAT(field.terms(0).sigma_si, WithinRel(0.35, 1e-15));
  CHECK_THAT(field.robot_position().x(), WithinAbs(0.0, 0.0));
  // σ_si = 0.35: 0.35 m to the side β_si = 0.5.
  CHECK_THAT(field.cost(V(3, 4.35)), WithinRel(std::exp(-0.5), 1e-14));
}

TEST_CASE("the field is a copyable value and reports its people", "[social][field]") {
  using V = Eigen::Vector2d;
  Person<double> p = person_at<double>(0, 0, 0, 0.4);
  p.id = "alice";
  const SocialField<double> a({p}, FieldParameters<double>{}, V(0, 0),
                              FixedLateralSpread<double>{});
  SocialField<double> b = a;
  CHECK(b.size() == 1);
  CHECK(b.people()[0].id == "alice");
  CHECK(b.cost(V(0.3, 0.1)) == a.cost(V(0.3, 0.1)));
  CHECK_THROWS_AS(a.person_cost(1, V(0, 0)), std::out_of_range);
}

TEST_CASE("by default σ_si is the paper's fuzzy model at the robot distance, in cm",
          "[social][field]") {
  using V = Eigen::Vector2d;
  using proxemics::social::Gender;
  using proxemics::social::PaperLateralSpread;
  using proxemics::social::RelationshipModel;
  std::vector<Person<double>> people(2);
  people[0].position = {3, 4};  // 5 m = 500 cm from the robot at the origin
  people[0].gender = Gender::male;
  people[0].relationship = 0.8;
  people[1].position = {1, 0};  // 100 cm
  people[1].gender = Gender::female;
  people[1].relationship = 0.4;
  const RelationshipModel<double> model;
  const SocialField<double> field(people, FieldParameters<double>{}, V(0, 0));
  CHECK_THAT(field.terms(0).sigma_si,
             WithinRel(10 * model.output(Gender::male, 500.0, 0.8), 1e-15));
  CHECK_THAT(field.terms(1).sigma_si,
             WithinRel(10 * model.output(Gender::female, 100.0, 0.4), 1e-15));
  // The spreads are the paper's 0.28–0.45 m range (docs/model.md, Units).
  CHECK(field.terms(0).sigma_si > 0.25);
  CHECK(field.terms(0).sigma_si < 0.5);
  // A learned model changes σ_si; the robot position matters through the distance.
  const RelationshipModel<double> learned =
      model.with_means(proxemics::social::paper_ground_truth_means<double>());
  const SocialField<double> moved(people, FieldParameters<double>{}, V(0, 0),
                                  PaperLateralSpread<double>(learned));
  CHECK_THAT(moved.terms(0).sigma_si, WithinRel(learned.sigma_si(Gender::male, 500.0, 0.8), 1e-15));
  const SocialField<double> far_robot(people, FieldParameters<double>{}, V(-10, 0));
  CHECK_THAT(far_robot.terms(1).sigma_si,
             WithinRel(model.sigma_si(Gender::female, 1100.0, 0.4), 1e-15));
}
