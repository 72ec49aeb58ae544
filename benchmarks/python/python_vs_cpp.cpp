// The C++ side of benchmarks/python_vs_cpp.py: the social field's cost on 160,000 points and its
// rasterization on a 400 x 400 grid, on the scenario the script builds in Python (five people in
// a 10 m room, the paper's lateral spread). Compiled with the Python module's flags (no
// -march=native): the ratio measures the binding. Checks go to stderr, stdout is Google
// Benchmark's.

#include <proxemics/social/field.hpp>
#include <proxemics/social/grid.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

namespace {

using namespace proxemics;
using Eigen::Vector2d;

// The same people, robot and grid as scenario() in benchmarks/python_vs_cpp.py.
social::SocialField<double> field() {
  std::vector<social::Person<double>> people{
      social::Person<double>(Vector2d(2.0, 3.0), 0.0, social::Gender::female, 0.2, "a"),
      social::Person<double>(Vector2d(5.0, 5.0), 1.5, social::Gender::male, 0.5, "b"),
      social::Person<double>(Vector2d(7.5, 2.5), 3.0, social::Gender::female, 0.8, "c"),
      social::Person<double>(Vector2d(3.0, 8.0), -1.0, social::Gender::male, 0.3, "d"),
      social::Person<double>(Vector2d(8.0, 7.5), 2.2, social::Gender::male, 0.9, "e")};
  people[1].velocity = Vector2d(0.3, 0.4);
  return social::SocialField<double>(people, {}, Vector2d(0.5, 0.5));
}

social::Grid<double> grid() {
  social::Grid<double> g;
  g.origin = Vector2d(0.0, 0.0);
  g.resolution = 0.025;
  g.rows = 400;
  g.cols = 400;
  return g;
}

// The 160,000 cell centres, row-major, as the script's (N, 2) array.
std::vector<double> points() {
  const social::Grid<double> g = grid();
  std::vector<double> p;
  p.reserve(static_cast<std::size_t>(2 * g.rows * g.cols));
  for (Eigen::Index r = 0; r < g.rows; ++r)
    for (Eigen::Index c = 0; c < g.cols; ++c) {
      p.push_back(g.x(c));
      p.push_back(g.y(r));
    }
  return p;
}

void BM_cost_160k(benchmark::State& state) {
  const auto f = field();
  const std::vector<double> p = points();
  const std::size_t n = p.size() / 2;
  std::vector<double> out(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = f.cost(Vector2d(p[2 * i], p[2 * i + 1]));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  double sum = 0.0;
  for (double v : out) sum += v;
  std::fprintf(stderr, "cost_160k: sum %.17g\n", sum);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(n));
}
BENCHMARK(BM_cost_160k)->Unit(benchmark::kMillisecond);

void BM_rasterize_400(benchmark::State& state) {
  const auto f = field();
  const social::Grid<double> g = grid();
  for (auto _ : state) {
    social::GridArray<double> values = social::rasterize(f, g);  // a new array, as in Python
    benchmark::DoNotOptimize(values.data());
  }
  std::fprintf(stderr, "rasterize_400: sum %.17g\n", social::rasterize(f, g).sum());
}
BENCHMARK(BM_rasterize_400)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
