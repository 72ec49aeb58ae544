// Boundaries B_p, B_i as level sets of f_i, and approach poses.
#include <proxemics/constants.hpp>
#include <proxemics/social/boundary.hpp>

#include "random_people.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using proxemics::social::approach_pose;
using proxemics::social::approach_pose_from;
using proxemics::social::BoundaryThresholds;
using proxemics::social::FieldParameters;
using proxemics::social::FixedLateralSpread;
using proxemics::social::interaction_boundary;
using proxemics::social::level_set_distance;
using proxemics::social::level_set_polygon;
using proxemics::social::Person;
using proxemics::social::private_area_boundary;
using proxemics::social::Side;
using proxemics::social::SocialField;

namespace {

template <class T>
SocialField<T> walkers(T amplitude) {
  std::mt19937 rng(42);
  const auto people = test_social::random_people<T>(rng, 4, {});
  FieldParameters<T> params;
  params.amplitude = amplitude;
  params.gamma_f = T(0.7);
  return SocialField<T>(people, params, Eigen::Matrix<T, 2, 1>::Zero(), FixedLateralSpread<T>{});
}

template <class T>
T polygon_area(const std::vector<Eigen::Matrix<T, 2, 1>>& poly) {
  T area = T(0);
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const auto& a = poly[k];
    const auto& b = poly[(k + 1) % poly.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area / T(2);
}

}  // namespace

TEMPLATE_TEST_CASE("every polygon vertex lies on the level set of f_i", "[social][boundary]", float,
                   double) {
  using T = TestType;
  const T tol = std::is_same<T, float>::value ? T(2e-5) : T(1e-13);
  for (const T amplitude : {T(1), T(2.5)}) {
    const SocialField<T> field = walkers<T>(amplitude);
    const BoundaryThresholds<T> thresholds;
    for (std::size_t i = 0; i < field.size(); ++i) {
      const auto bp = private_area_boundary(field, i, 90);
      const auto bi = interaction_boundary(field, i, 90);
      REQUIRE(bp.size() == 90);
      for (const auto& v : bp)
        CHECK_THAT(field.person_cost(i, v), WithinRel(thresholds.private_area, tol));
      for (const auto& v : bi)
        CHECK_THAT(field.person_cost(i, v), WithinRel(thresholds.interaction, tol));
      // Counter-clockwise, and B_p inside B_i.
      CHECK(polygon_area(bp) > T(0));
      CHECK(polygon_area(bi) > polygon_area(bp));
      for (std::size_t k = 0; k < bp.size(); ++k)
        CHECK((bp[k] - field.terms(i).position).norm() < (bi[k] - field.terms(i).position).norm());
      const auto custom = level_set_polygon(field, i, T(0.5), 7);
      for (const auto& v : custom) CHECK_THAT(field.person_cost(i, v), WithinRel(T(0.5), tol));
    }
  }
}

TEST_CASE("the level set of a standing person: 2σ along each axis for e^-2 with A = 1",
          "[social][boundary]") {
  Person<double> p;
  p.position = {1, 1};
  p.facing = 0;
  p.sigma_si = 0.4;
  const SocialField<double> field({p}, {}, {0, 0}, FixedLateralSpread<double>{});
  const double e2 = std::exp(-2.0);
  const double e3 = std::exp(-3.0);
  CHECK_THAT(level_set_distance(field, 0, 0.0, e2), WithinRel(1.0, 1e-15));  // 2 σ_f0
  CHECK_THAT(level_set_distance(field, 0, proxemics::pi, e2), WithinRel(1.0, 1e-15));
  CHECK_THAT(level_set_distance(field, 0, proxemics::pi / 2, e2), WithinRel(0.8, 1e-14));  // 2 σ_si
  CHECK_THAT(level_set_distance(field, 0, 0.0, e3), WithinRel(std::sqrt(6.0) * 0.5, 1e-15));
  // Vertex 0 of the polygon is straight ahead.
  const auto poly = private_area_boundary(field, 0, 4);
  CHECK_THAT(poly[0].x(), WithinRel(2.0, 1e-15));
  CHECK_THAT(poly[1].y(), WithinRel(1.8, 1e-14));
}

TEST_CASE("approach poses stand on the boundary and face the person", "[social][boundary]") {
  Person<double> p;
  p.position = {1, 1};
  p.facing = proxemics::pi / 2;  // facing +y
  p.sigma_si = 0.4;
  const SocialField<double> field({p}, {}, {0, 0}, FixedLateralSpread<double>{});
  SECTION("from the front: 1 m ahead, heading −y") {
    const auto pose = approach_pose(field, 0, Side::front);
    CHECK_THAT(pose.position.x(), WithinAbs(1.0, 1e-14));
    CHECK_THAT(pose.position.y(), WithinRel(2.0, 1e-14));
    CHECK_THAT(pose.heading, WithinRel(-proxemics::pi / 2, 1e-14));
  }
  SECTION("from the left of a person facing +y: the −x side at 2 σ_si") {
    const auto pose = approach_pose(field, 0, Side::left);
    CHECK_THAT(pose.position.x(), WithinRel(0.2, 1e-13));
    CHECK_THAT(pose.position.y(), WithinAbs(1.0, 1e-14));
    CHECK_THAT(pose.heading, WithinAbs(0.0, 1e-14));
  }
  SECTION("every side, and the interaction boundary") {
    const double e3 = std::exp(-3.0);
    for (const Side side : {Side::front, Side::front_left, Side::left, Side::back_left, Side::back,
                            Side::back_right, Side::right, Side::front_right}) {
      const auto pose = approach_pose(field, 0, side, e3);
      CHECK_THAT(field.person_cost(0, pose.position), WithinRel(e3, 1e-13));
      const Eigen::Vector2d to_person = (p.position - pose.position).normalized();
      CHECK_THAT(std::cos(pose.heading), WithinAbs(to_person.x(), 1e-14));
      CHECK_THAT(std::sin(pose.heading), WithinAbs(to_person.y(), 1e-14));
    }
  }
  SECTION("from a point: on the ray toward it") {
    const Eigen::Vector2d robot(4, 5);
    const auto pose = approach_pose_from(field, 0, robot);
    CHECK_THAT(field.person_cost(0, pose.position), WithinRel(std::exp(-2.0), 1e-13));
    const Eigen::Vector2d a = (pose.position - p.position).normalized();
    const Eigen::Vector2d b = (robot - p.position).normalized();
    CHECK_THAT(a.dot(b), WithinRel(1.0, 1e-14));
    CHECK_THROWS_WITH(approach_pose_from(field, 0, p.position), Contains("'from'"));
  }
  SECTION("front-right at ±45° as the experiment visits") {
    const auto pose = approach_pose(field, 0, -proxemics::pi / 4);
    const auto named = approach_pose(field, 0, Side::front_right);
    CHECK((pose.position - named.position).norm() < 1e-15);
    CHECK(pose.position.x() > 1.0);  // right of a person facing +y is +x
  }
}

TEST_CASE("bad boundary requests are rejected", "[social][boundary]") {
  const SocialField<double> field = walkers<double>(1.0);
  CHECK_THROWS_WITH(level_set_polygon(field, 0, 1.0), Contains("'threshold'"));
  CHECK_THROWS_WITH(level_set_polygon(field, 0, 0.0), Contains("'threshold'"));
  CHECK_THROWS_WITH(level_set_polygon(field, 0, 0.1, 2), Contains("'vertices'"));
  CHECK_THROWS_WITH(approach_pose(field, 0, 0.0, 1.5), Contains("'threshold'"));
  CHECK_THROWS_AS(private_area_boundary(field, 9), std::out_of_range);
}

TEST_CASE("level_set_distances: each lateral spread as a field of its own gives it, bit for bit",
          "[social][boundary]") {
  const auto field = walkers<double>(1.0);
  const std::vector<double> spreads{0.05, 0.2, 0.35, 1.0, 2.5};
  for (std::size_t i = 0; i < field.size(); ++i)
    for (double angle : {0.0, 0.7, 1.6, 3.0}) {
      const std::vector<double> d =
          proxemics::social::level_set_distances(field, i, angle, 0.2, spreads);
      REQUIRE(d.size() == spreads.size());
      for (std::size_t k = 0; k < spreads.size(); ++k) {
        Person<double> p = field.people()[i];
        p.sigma_si = spreads[k];
        const SocialField<double> alone({p}, field.parameters(), Eigen::Vector2d::Zero(),
                                        FixedLateralSpread<double>{});
        CHECK(d[k] == level_set_distance(alone, 0, angle, 0.2));
      }
    }
  CHECK(proxemics::social::level_set_distances(field, 0, 0.5, 0.2, {}).empty());
  CHECK_THROWS_WITH(proxemics::social::level_set_distances(field, 0, 0.5, 0.2, {0.3, 0.0}),
                    Contains("lateral spread must be positive"));
  CHECK_THROWS_WITH(proxemics::social::level_set_distances(field, 0, 0.5, 1.5, {0.3}),
                    Contains("threshold"));
}
