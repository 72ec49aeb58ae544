#include <proxemics/planning/cost_field.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <string>

namespace {
using Point = Eigen::Vector2d;
struct MemberField {
  double cost(const Point& p) const { return p.x() + 2.0 * p.y(); }
};
struct BothField {
  double cost(const Point& /*p*/) const { return 1.0; }
  double operator()(const Point& /*p*/) const { return 2.0; }
};
struct StringField {
  std::string cost(const Point& /*p*/) const { return "high"; }
};
struct NonConstField {
  double cost(const Point& p) { return p.x(); }
};
struct MemberChecker {
  bool is_valid(const Point& p) const { return p.x() > 0.0; }
};
}  // namespace

using namespace proxemics::planning;

TEST_CASE("is_cost_field_v accepts a cost member and a callable, rejects the rest") {
  auto lambda = [](const Point& p) { return static_cast<float>(p.norm()); };
  STATIC_REQUIRE(is_cost_field_v<MemberField, Point>);
  STATIC_REQUIRE(is_cost_field_v<decltype(lambda), Point>);
  STATIC_REQUIRE(is_cost_field_v<double (*)(const Point&), Point>);
  STATIC_REQUIRE_FALSE(is_cost_field_v<StringField, Point>);
  STATIC_REQUIRE_FALSE(is_cost_field_v<NonConstField, Point>);
  STATIC_REQUIRE_FALSE(is_cost_field_v<int, Point>);
  STATIC_REQUIRE(std::is_same_v<cost_result_t<decltype(lambda), Point>, float>);
#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
  STATIC_REQUIRE(CostField<MemberField, Point>);
  STATIC_REQUIRE_FALSE(CostField<StringField, Point>);
#endif
}

TEST_CASE("evaluate_cost dispatches to the member first, then to the call operator") {
  const Point p(1.0, 3.0);
  CHECK(evaluate_cost(MemberField{}, p) == 7.0);
  CHECK(evaluate_cost(BothField{}, p) == 1.0);
  CHECK(evaluate_cost([](const Point& q) { return q.y(); }, p) == 3.0);
}

TEST_CASE("validity checkers: is_valid member, callable, and AlwaysValid") {
  auto lambda = [](const Point& p) { return p.y() < 0.0; };
  STATIC_REQUIRE(is_validity_checker_v<MemberChecker, Point>);
  STATIC_REQUIRE(is_validity_checker_v<decltype(lambda), Point>);
  STATIC_REQUIRE(is_validity_checker_v<AlwaysValid, Point>);
  STATIC_REQUIRE_FALSE(is_validity_checker_v<MemberField*, Point>);
  CHECK(check_validity(MemberChecker{}, Point(1.0, 0.0)));
  CHECK_FALSE(check_validity(MemberChecker{}, Point(-1.0, 0.0)));
  CHECK(check_validity(lambda, Point(0.0, -1.0)));
  CHECK(check_validity(AlwaysValid{}, Point(5.0, 5.0)));
}
