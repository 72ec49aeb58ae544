// Configuration errors of the learning area follow the library's style (docs/model.md, "Errors"):
// "proxemics::learning::<Name>: <what is wrong>, got <value>".
#include <proxemics/learning.hpp>

#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

namespace lr = proxemics::learning;

TEST_CASE("learning errors name the type, the parameter and the value", "[learning][errors]") {
  CHECK_THROWS_WITH(lr::QTable<double>(std::vector<std::size_t>{}),
                    "proxemics::learning::QTable: states must be at least 1, got 0");
  CHECK_THROWS_AS(lr::QTable<double>(2, 3).check(2, 0), std::out_of_range);
  CHECK_THROWS_WITH(lr::QTable<double>(2, 3).check(2, 0),
                    "proxemics::learning::QTable: state must be below 2, got 2");
  lr::RLearningParameters<double> p;
  p.alpha = 0;
  CHECK_THROWS_WITH(p.validate(),
                    "proxemics::learning::RLearningParameters: alpha must be in (0, 1], got 0");
  CHECK_THROWS_WITH(
      lr::EpsilonSchedule::exponential(0.1, 0.99, 0.2),
      "proxemics::learning::EpsilonSchedule: epsilon_min must not exceed epsilon0 (0.1), got 0.2");
  const lr::GridAxis axis{0.0, 0.1, 11};
  CHECK_THROWS_WITH(
      axis.index_of(2.0),
      "proxemics::learning::GridAxis: the value must lie on the grid (within half a step), got 2");
}
