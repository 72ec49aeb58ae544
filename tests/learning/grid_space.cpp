#include <proxemics/learning/grid_space.hpp>

#include <catch2/catch.hpp>

#include <set>

using Catch::Matchers::Contains;
using proxemics::learning::ConstraintMode;
using proxemics::learning::GridAxis;
using proxemics::learning::GridPoint;
using proxemics::learning::GridSpace;
using proxemics::learning::increasing;
using proxemics::learning::JointMoves;
using proxemics::learning::Move;
using proxemics::learning::non_decreasing;
using proxemics::learning::SingleParameterMoves;

namespace {
// The paper's state space: three membership means on a 0.1 grid in [0, 1].
GridSpace means() { return GridSpace::uniform(3, GridAxis{0.0, 0.1, 11}); }
}  // namespace

TEST_CASE("grid: encode and decode are inverse over all 11^3 states") {
  const GridSpace space = means();
  REQUIRE(space.num_states() == 1331);
  std::set<std::size_t> seen;
  for (std::size_t s = 0; s < space.num_states(); ++s) {
    const GridPoint p = space.decode(s);
    REQUIRE(space.encode(p) == s);
    for (std::size_t i = 0; i < 3; ++i) {
      REQUIRE(space.index(s, i) == p[i]);
    }
    seen.insert(s);
  }
  CHECK(seen.size() == 1331);
  CHECK(space.encode({1, 2, 3}) == 1 + 2 * 11 + 3 * 121);  // parameter 0 varies fastest
  CHECK(space.decode(0) == GridPoint{0, 0, 0});
  CHECK(space.decode(1330) == GridPoint{10, 10, 10});
}

TEST_CASE("grid: values come from integer indices, not accumulated steps") {
  const GridSpace space = means();
  const auto v = space.values({2, 5, 8});
  CHECK(v[0] == 2 * 0.1);
  CHECK(v[1] == 5 * 0.1);
  CHECK(v[2] == 8 * 0.1);
  CHECK(space.axis(0).value(10) == 1.0);
  CHECK(space.point_of({0.2, 0.5, 0.8}) == GridPoint{2, 5, 8});
  CHECK(space.point_of({0.0, 0.5, 1.0}) == GridPoint{0, 5, 10});
  CHECK_THROWS_AS(space.point_of({0.0, 0.5, 1.2}), std::invalid_argument);
  CHECK_THROWS_AS(space.point_of({0.0, 0.5}), std::invalid_argument);
}

TEST_CASE("grid: bad points, states and axes are rejected") {
  const GridSpace space = means();
  CHECK_THROWS_AS(space.encode({0, 0, 11}), std::out_of_range);
  CHECK_THROWS_AS(space.encode({0, 0}), std::out_of_range);
  CHECK_THROWS_AS(space.decode(1331), std::out_of_range);
  CHECK_THROWS_WITH(GridSpace({}), Contains("axes"));
  CHECK_THROWS_WITH(GridSpace({GridAxis{0.0, 0.1, 0}}), Contains("count"));
  CHECK_THROWS_WITH(GridSpace({GridAxis{0.0, 0.0, 3}}), Contains("step"));
  CHECK_THROWS_WITH(GridSpace({GridAxis{std::nan(""), 0.1, 3}}), Contains("lower"));
}

TEST_CASE("joint moves: 3^k actions, compose and decompose are inverse") {
  const JointMoves moves(means());
  REQUIRE(moves.num_actions() == 27);
  for (std::size_t a = 0; a < 27; ++a) {
    REQUIRE(moves.compose(moves.decompose(a)) == a);
  }
  CHECK(moves.decompose(0) == std::vector<Move>{Move::stay, Move::stay, Move::stay});
  CHECK(moves.compose({Move::up, Move::stay, Move::down}) == 1 + 0 * 3 + 2 * 9);
  CHECK_THROWS_AS(moves.decompose(27), std::out_of_range);
  CHECK_THROWS_AS(moves.compose({Move::up}), std::invalid_argument);
}

TEST_CASE("joint moves: a component that would leave the grid stays, the others move") {
  const JointMoves moves(means());
  const GridSpace& space = moves.space();
  CHECK(moves.apply(GridPoint{0, 10, 5}, {Move::down, Move::up, Move::up}) == GridPoint{0, 10, 6});
  CHECK(moves.apply(GridPoint{0, 10, 5}, {Move::up, Move::down, Move::stay}) == GridPoint{1, 9, 5});
  const std::size_t s = space.encode({10, 0, 3});
  CHECK(moves.apply(s, moves.compose({Move::up, Move::down, Move::down})) ==
        space.encode({10, 0, 2}));
  // Every action from every state stays on the grid and changes each index by at most 1.
  for (std::size_t st = 0; st < space.num_states(); st += 7) {
    const GridPoint p = space.decode(st);
    for (std::size_t a = 0; a < moves.num_actions(); ++a) {
      const GridPoint q = space.decode(moves.apply(st, a));
      for (std::size_t i = 0; i < 3; ++i) {
        REQUIRE((q[i] + 1 >= p[i] && q[i] <= p[i] + 1));
      }
    }
  }
}

TEST_CASE("order predicates: non-decreasing and strictly increasing") {
  CHECK(non_decreasing(GridPoint{2, 5, 5}));
  CHECK_FALSE(increasing(GridPoint{2, 5, 5}));
  CHECK(increasing(GridPoint{2, 5, 8}));
  CHECK_FALSE(non_decreasing(GridPoint{3, 2, 8}));
  CHECK_FALSE(increasing(GridPoint{3, 2, 8}));
  CHECK(increasing(GridPoint{4}));
  CHECK(increasing(GridPoint{}));
}

TEST_CASE("joint moves under a constraint: violating moves are no-ops") {
  const GridPoint p{2, 5, 5};
  SECTION("whole move") {
    const JointMoves moves(means(), non_decreasing);
    // Acq down to 4 keeps Fam 2 <= 4 <= Str 6: allowed.
    CHECK(moves.apply(p, {Move::stay, Move::down, Move::up}) == GridPoint{2, 4, 6});
    // Acq up to 6 > Str 5: the whole move, including Fam's step, is a no-op.
    CHECK(moves.apply(p, {Move::up, Move::up, Move::stay}) == p);
  }
  SECTION("per parameter, in order") {
    const JointMoves moves(means(), non_decreasing, ConstraintMode::per_parameter);
    // Fam up (3 <= 5) is kept, Acq up (6 > 5) is dropped.
    CHECK(moves.apply(p, {Move::up, Move::up, Move::stay}) == GridPoint{3, 5, 5});
    // Acq up is dropped before Str moves up, as parameters move in order.
    CHECK(moves.apply(p, {Move::stay, Move::up, Move::up}) == GridPoint{2, 5, 6});
  }
  SECTION("every reachable point satisfies the constraint") {
    const JointMoves moves(means(), non_decreasing);
    const GridSpace& space = moves.space();
    for (std::size_t st = 0; st < space.num_states(); ++st) {
      if (!non_decreasing(space.decode(st))) {
        continue;
      }
      for (std::size_t a = 0; a < moves.num_actions(); ++a) {
        REQUIRE(non_decreasing(space.decode(moves.apply(st, a))));
      }
    }
  }
}

TEST_CASE("single-parameter moves: 2k + 1 actions, clamped, constrained") {
  const SingleParameterMoves moves(means(), non_decreasing);
  REQUIRE(moves.num_actions() == 7);
  CHECK(moves.decompose(0).second == Move::stay);
  CHECK(moves.decompose(1) == std::pair<std::size_t, Move>{0, Move::up});
  CHECK(moves.decompose(6) == std::pair<std::size_t, Move>{2, Move::down});
  const GridPoint p{2, 5, 10};
  CHECK(moves.apply(p, 0) == p);
  CHECK(moves.apply(p, 1) == GridPoint{3, 5, 10});
  CHECK(moves.apply(p, 5) == p);  // Str up: off the grid, stays
  CHECK(moves.apply(p, 6) == GridPoint{2, 5, 9});
  CHECK(moves.apply(GridPoint{5, 5, 7}, 1) == GridPoint{5, 5, 7});  // Fam 6 > Acq 5: no-op
  CHECK(moves.apply(GridPoint{0, 0, 0}, 2) == GridPoint{0, 0, 0});  // clamped at 0
  CHECK_THROWS_AS(moves.apply(p, 7), std::out_of_range);
}

TEST_CASE("a single-parameter learner's space: one axis, 3 actions") {
  const JointMoves moves(GridSpace({GridAxis{0.0, 0.1, 11}}));
  CHECK(moves.space().num_states() == 11);
  CHECK(moves.num_actions() == 3);
  CHECK(moves.apply(std::size_t{4}, std::size_t{1}) == 5);
  CHECK(moves.apply(std::size_t{4}, std::size_t{2}) == 3);
  CHECK(moves.apply(std::size_t{10}, std::size_t{1}) == 10);
  CHECK(moves.apply(std::size_t{0}, std::size_t{2}) == 0);
}
