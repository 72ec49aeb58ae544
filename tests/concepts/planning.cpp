// C++20 concept tests (static_assert only; built when CMAKE_CXX_STANDARD >= 20): CostField,
// ValidityChecker and VisitCost accept the shipped models, reject each kind of misuse, agree with
// their C++17 traits, and work as type constraints.
#include <proxemics/planning.hpp>
#include <proxemics/social/field.hpp>

#include <cstddef>
#include <string>

namespace pl = proxemics::planning;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

namespace {

struct MemberField {
  double cost(const Vec2& p) const { return p.squaredNorm(); }
};
struct CallableField {
  float operator()(const Vec2& p) const { return static_cast<float>(p.x()); }
};
struct StringField {  // the cost must be arithmetic
  std::string cost(const Vec2&) const { return "high"; }
};
struct MutableField {
  double cost(const Vec2& p) { return p.x(); }
};
struct Obstacles {
  bool is_valid(const Vec2& p) const { return p.norm() > 1.0; }
};
struct IntValidity {  // convertible to bool is enough
  int operator()(const Vec2& p) const { return p.x() > 0 ? 1 : 0; }
};
struct NamedValidity {  // a member under another name is not detected
  bool free(const Vec2&) const { return true; }
};
struct LegCost {
  double operator()(std::size_t from, std::size_t to) const {
    return static_cast<double>(from + to);
  }
};
struct NamedLegCost {  // a named member cost(from, to) must be wrapped (docs/concepts.md)
  double cost(std::size_t from, std::size_t to) const { return static_cast<double>(from + to); }
};
struct StringLegCost {
  std::string operator()(std::size_t, std::size_t) const { return "far"; }
};

template <pl::CostField<Vec2> F, pl::ValidityChecker<Vec2> V>
constexpr bool plannable() {
  return true;
}
template <class F, class V>
constexpr bool plannable() {
  return false;
}
template <pl::VisitCost C>
constexpr bool orderable() {
  return true;
}
template <class C>
constexpr bool orderable() {
  return false;
}

}  // namespace

static_assert(pl::CostField<proxemics::social::SocialField<double>, Vec2>);
static_assert(pl::CostField<pl::GridCostField, Vec2>);
static_assert(pl::CostField<MemberField, Vec2> && pl::CostField<CallableField, Vec2>);
static_assert(!pl::CostField<StringField, Vec2> && !pl::CostField<MutableField, Vec2>);
static_assert(!pl::CostField<MemberField, double>);  // the point type is part of the concept
static_assert(!pl::CostField<Obstacles, Vec2>);

static_assert(pl::ValidityChecker<pl::AlwaysValid, Vec2> &&
              pl::ValidityChecker<pl::AlwaysValid, Vec3>);
static_assert(pl::ValidityChecker<Obstacles, Vec2> && pl::ValidityChecker<IntValidity, Vec2>);
static_assert(!pl::ValidityChecker<NamedValidity, Vec2> && !pl::ValidityChecker<MemberField, Vec2>);

static_assert(pl::VisitCost<LegCost>);
static_assert(!pl::VisitCost<NamedLegCost> && !pl::VisitCost<StringLegCost>);
static_assert(!pl::VisitCost<MemberField>);

static_assert(pl::CostField<StringField, Vec2> == pl::is_cost_field_v<StringField, Vec2>);
static_assert(pl::CostField<CallableField, Vec2> == pl::is_cost_field_v<CallableField, Vec2>);
static_assert(pl::ValidityChecker<IntValidity, Vec2> ==
              pl::is_validity_checker_v<IntValidity, Vec2>);
static_assert(pl::VisitCost<NamedLegCost> == pl::is_visit_cost_v<NamedLegCost>);

static_assert(plannable<MemberField, Obstacles>() && plannable<CallableField, pl::AlwaysValid>());
static_assert(!plannable<StringField, Obstacles>() && !plannable<MemberField, NamedValidity>());
static_assert(orderable<LegCost>() && !orderable<NamedLegCost>());
