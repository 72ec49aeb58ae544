#include <proxemics/experiment/protocol.hpp>
#include <proxemics/personal.hpp>

#include <catch2/catch.hpp>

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
