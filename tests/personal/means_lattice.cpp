#include <proxemics/experiment/protocol.hpp>
#include <proxemics/personal.hpp>

#include <catch2/catch.hpp>

#include <limits>
#include <stdexcept>

using proxemics::personal::MeansLattice;

TEST_CASE("the means lattice: the paper's 0.1 grid has 11 values per mean and 11³ states",
          "[personal][lattice]") {
  const MeansLattice l{};
  CHECK(l.size() == 11);
  CHECK(l.space().num_states() == 1331);
  const auto m = l.means_of({2, 5, 8});
  CHECK(m.familiar == 0.1 * 2);
  CHECK(m.acquaintance == 0.1 * 5);
  CHECK(m.stranger == 0.1 * 8);
  CHECK(MeansLattice{0.25}.size() == 5);
  CHECK(MeansLattice{0.25}.value_of(4) == 1.0);
}

TEST_CASE("the means lattice decodes a flat state as its space does", "[personal][lattice]") {
  for (const double step : {0.1, 0.25, 0.05}) {
    const MeansLattice l{step};
    const auto space = l.space();
    for (std::size_t s = 0; s < space.num_states(); ++s) {
      const auto a = l.means_of_state(s), b = l.means_of(space.decode(s));
      CHECK(a.familiar == b.familiar);
      CHECK(a.acquaintance == b.acquaintance);
      CHECK(a.stranger == b.stranger);
    }
    CHECK_THROWS_AS(l.means_of_state(space.num_states()), std::out_of_range);
  }
}

TEST_CASE("the memory's and the experiment's grids are the same lattice", "[personal][lattice]") {
  for (const double step : {0.1, 0.2, 0.25, 0.5}) {
    proxemics::personal::ApproachGeometry g;
    g.grid_step = step;
    proxemics::experiment::MeansGrid e;
    e.grid_step = step;
    CHECK(g.grid_size() == static_cast<std::size_t>(e.grid_size()));
    CHECK(g.space().num_states() == e.space().num_states());
    const std::size_t last = g.grid_size() - 1;
    const auto a = g.means_of({0, last / 2, last});
    const auto b = e.means_of({0, last / 2, last});
    CHECK(a.familiar == b.familiar);
    CHECK(a.acquaintance == b.acquaintance);
    CHECK(a.stranger == b.stranger);
    CHECK(a.stranger == 1.0);
  }
}

TEST_CASE("the means lattice numbers its strictly increasing states densely",
          "[personal][lattice]") {
  for (const double step : {0.5, 0.25, 0.1, 0.05, 0.02}) {
    const MeansLattice l{step};
    const std::size_t n = l.size();
    std::size_t count = 0, last = 0;
    for (std::size_t flat = 0; flat < n * n * n; ++flat) {
      const auto p = l.space().decode(flat);
      const std::size_t k = l.valid_index(flat);
      if (!(p[0] < p[1] && p[1] < p[2])) {
        CHECK(k == MeansLattice::npos);
        continue;
      }
      // Numbers are dense and follow the flat order.
      CHECK(k == count);
      CHECK((count == 0 || k > last));
      CHECK(l.valid_state(k) == flat);
      last = k;
      ++count;
    }
    CHECK(count == l.valid_states());
    CHECK(l.valid_index(n * n * n) == MeansLattice::npos);
    CHECK_THROWS_AS(l.valid_state(count), std::out_of_range);
  }
  CHECK(MeansLattice{0.1}.valid_states() == 165);
}

TEST_CASE("the means lattice owns the rule of a grid step, for the memory and the experiment",
          "[personal][lattice]") {
  for (const double ok : {0.5, 0.25, 0.2, 0.1, 1.0 / 3.0, 0.05, 0.02}) {
    CHECK(MeansLattice::valid_step(ok));
    proxemics::personal::ApproachGeometry g;
    g.grid_step = ok;
    CHECK_NOTHROW(g.validate());
    proxemics::experiment::MeansGrid e;
    e.grid_step = ok;
    e.initial = {0.0, 0.5, 1.0};
    if (MeansLattice{ok}.index_of(0.5) == MeansLattice::npos) continue;
    CHECK_NOTHROW(e.validate());
  }
  // Off the rule: not dividing 1, one step, below the lower bound (1/0.002 = 500 steps: 501³
  // states), not finite, not positive.
  for (const double bad :
       {0.3, 1.0, 0.015, 0.01, 0.002, 0.0, -0.1, std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity()}) {
    CHECK_FALSE(MeansLattice::valid_step(bad));
    CHECK_THROWS_WITH(MeansLattice{bad}.validate("grid_step"),
                      Catch::Matchers::Contains("grid_step must divide 1"));
    proxemics::personal::ApproachGeometry g;
    g.grid_step = bad;
    CHECK_THROWS_WITH(g.validate(), Catch::Matchers::Contains("grid_step"));
    proxemics::experiment::MeansGrid e;
    e.grid_step = bad;
    CHECK_THROWS_WITH(e.validate(), Catch::Matchers::Contains("means.grid_step"));
  }
  const MeansLattice l{0.1};
  CHECK(l.index_of(0.3) == 3);
  CHECK(l.index_of(1.0) == 10);
  CHECK(l.index_of(0.35) == MeansLattice::npos);
  CHECK(l.index_of(1.1) == MeansLattice::npos);
  CHECK(l.index_of(-0.1) == MeansLattice::npos);
}
