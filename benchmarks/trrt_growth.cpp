// How T-RRT's time and tree size grow with the iteration budget (1e3 … 1e5), and the k-d tree
// against a linear scan on the same RRT-like workload (insert a point, query the nearest).
//
//   build/benchmarks/trrt_growth --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <proxemics/planning/detail/kd_tree.hpp>
#include <proxemics/planning/trrt.hpp>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {
using namespace proxemics::planning;
using Point = Eigen::Vector2d;

// Twenty Gaussian bumps in a 100 × 100 box.
struct Bumps {
  std::vector<Point> centres;
  Bumps() {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    for (int i = 0; i < 20; ++i) centres.emplace_back(u(rng), u(rng));
  }
  double cost(const Point& p) const {
    double c = 0.0;
    for (const Point& q : centres) c += std::exp(-(p - q).squaredNorm() / 50.0);
    return c;
  }
};

void BM_TrrtGrowth(benchmark::State& state) {
  TrrtSettings s;
  s.step = 1.0;
  s.goal_tolerance = 0.0;  // never reached: the tree grows for the whole budget
  s.goal_bias = 0.0;
  s.max_iterations = static_cast<std::size_t>(state.range(0));
  const TransitionTest tests[] = {TransitionTest::devaurs, TransitionTest::jaillet,
                                  TransitionTest::none};
  const char* labels[] = {"T-RRT (Devaurs, default)", "T-RRT (Jaillet)", "RRT"};
  const auto variant = static_cast<std::size_t>(state.range(1));
  s.transition = tests[variant];
  const Trrt planner(Bumps{}, Box<2>{Point(0, 0), Point(100, 100)}, s);
  std::size_t nodes = 0;
  for (auto _ : state) {
    const auto r = planner.solve(Point(1, 1), Point(99, 99));
    nodes = r.stats.nodes;
    benchmark::DoNotOptimize(nodes);
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.SetLabel(labels[variant]);
}
BENCHMARK(BM_TrrtGrowth)
    ->ArgsProduct({{1000, 10000, 100000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

// RRT-like points: each new point one step from a random earlier one.
template <class NN>
void nn_workload(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    NN nn;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    nn.insert(Point(50, 50));
    for (std::size_t i = 1; i < n; ++i) {
      const Point q(u(rng), u(rng));
      const Point& near = nn.point(nn.nearest(q));
      const double d = (q - near).norm();
      nn.insert(d > 1.0 ? Point(near + (q - near) / d) : q);
    }
    benchmark::DoNotOptimize(nn.size());
  }
  state.SetComplexityN(state.range(0));
}
void BM_NearestKdTree(benchmark::State& state) { nn_workload<detail::KdTree<2>>(state); }
// The wide bucket layout (64 points, comparison masks), for AVX2 builds
// (-DPROXEMICS_BENCH_NATIVE=ON).
void BM_NearestKdTreeWide(benchmark::State& state) { nn_workload<detail::KdTree<2, true>>(state); }
void BM_NearestLinear(benchmark::State& state) { nn_workload<detail::LinearNearest<2>>(state); }
BENCHMARK(BM_NearestKdTree)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearestKdTreeWide)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearestLinear)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
