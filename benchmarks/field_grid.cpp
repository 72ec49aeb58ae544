// Rasterizing the social field on a 1000 x 1000 grid of 1 cm cells, with 5 and 50 people:
// proxemics (vectorized, with and without the cut-off) against the plain per-cell loop that
// ROS cost-map layers use, and against the machine's limit, Eigen's array exp over the same
// number of values (one exp per cell and person is the irreducible work of Eq. 2). The ratios
// go to stderr after the run; stdout is Google Benchmark's (`--benchmark_format=json` gives JSON).
// GCC 12.2 reports a false -Wmaybe-uninitialized inside its own AVX-512 intrinsics
// (_mm512_undefined_pd, GCC bug 105593, fixed in 12.3) when Eigen's packet exp is inlined
// with -march=native.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <proxemics/constants.hpp>
#include <proxemics/social/grid.hpp>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

using proxemics::social::FieldParameters;
using proxemics::social::FixedLateralSpread;
using proxemics::social::Grid;
using proxemics::social::GridArray;
using proxemics::social::Person;
using proxemics::social::RasterOptions;
using proxemics::social::SocialField;

constexpr Eigen::Index kCells = 1000;  // per side
constexpr double kResolution = 0.01;   // m: a 10 m x 10 m room

std::vector<Person<double>> bench_people(int n) {
  std::mt19937 rng(2019);
  std::uniform_real_distribution<double> pos(0.5, 9.5), angle(-proxemics::pi, proxemics::pi),
      speed(0, 1), spread(0.28, 0.45), unit(0, 1);
  std::vector<Person<double>> people;
  for (int i = 0; i < n; ++i) {
    Person<double> p;
    p.position = {pos(rng), pos(rng)};
    const double heading = angle(rng);
    const double v = speed(rng);
    p.velocity = {v * std::cos(heading), v * std::sin(heading)};
    p.facing = heading;
    p.relationship = unit(rng);
    p.sigma_si = spread(rng);
    people.push_back(p);
  }
  return people;
}

SocialField<double> bench_field(int n) {
  return SocialField<double>(bench_people(n), FieldParameters<double>{}, Eigen::Vector2d(0, 0),
                             FixedLateralSpread<double>{});
}

Grid<double> bench_grid() {
  Grid<double> g;
  g.resolution = kResolution;
  g.rows = kCells;
  g.cols = kCells;
  return g;
}

void set_counters(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * kCells * kCells * state.range(0));
}

void BM_FieldGrid_Proxemics(benchmark::State& state) {
  const auto field = bench_field(int(state.range(0)));
  const auto grid = bench_grid();
  GridArray<double> map;
  for (auto _ : state) {
    proxemics::social::rasterize_into(field, grid, map);
    benchmark::DoNotOptimize(map.data());
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

void BM_FieldGrid_ProxemicsCutoff(benchmark::State& state) {
  const auto field = bench_field(int(state.range(0)));
  const auto grid = bench_grid();
  RasterOptions<double> options;
  options.cutoff = true;  // default ε = 1e-6
  GridArray<double> map;
  for (auto _ : state) {
    proxemics::social::rasterize_into(field, grid, map, options);
    benchmark::DoNotOptimize(map.data());
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

// The per-cell loop of ROS cost-map layers: distance, atan2, cos, sin and exp per cell and person.
void BM_FieldGrid_NaiveLoop(benchmark::State& state) {
  const auto people = bench_people(int(state.range(0)));
  const FieldParameters<double> params;
  std::vector<double> sigma_front;
  for (const auto& p : people)
    sigma_front.push_back(params.sigma_f0 / (1 + params.gamma_f * p.velocity.norm()));
  std::vector<double> map(std::size_t(kCells * kCells));
  for (auto _ : state) {
    for (Eigen::Index r = 0; r < kCells; ++r) {
      const double y = (double(r) + 0.5) * kResolution;
      for (Eigen::Index c = 0; c < kCells; ++c) {
        const double x = (double(c) + 0.5) * kResolution;
        double total = 0;
        for (std::size_t i = 0; i < people.size(); ++i) {
          const double dx = x - people[i].position.x();
          const double dy = y - people[i].position.y();
          const double d = std::sqrt(dx * dx + dy * dy);
          const double alpha = std::atan2(dy, dx) - people[i].facing;
          const double u = d * std::cos(alpha);
          const double w = d * std::sin(alpha);
          const double s = u > 0 ? sigma_front[i] : params.sigma_f0;
          const double ss = *people[i].sigma_si;
          total += params.amplitude * std::exp(-(u * u / (2 * s * s) + w * w / (2 * ss * ss)));
        }
        map[std::size_t(r * kCells + c)] = total;
      }
    }
    benchmark::DoNotOptimize(map.data());
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

// The limit: Eigen's array exp over 1e6 x people doubles, in row-sized (cache-resident) blocks.
void BM_ExpLimit(benchmark::State& state) {
  const Eigen::ArrayXd in = -Eigen::ArrayXd::LinSpaced(kCells, 0.0, 20.0);
  Eigen::ArrayXd out(kCells);
  const Eigen::Index blocks = kCells * state.range(0);
  for (auto _ : state) {
    for (Eigen::Index b = 0; b < blocks; ++b) {
      out = in.exp();
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  set_counters(state);
}

BENCHMARK(BM_FieldGrid_Proxemics)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FieldGrid_ProxemicsCutoff)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FieldGrid_NaiveLoop)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExpLimit)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond);

// Records the CPU and real time of each benchmark (the median when repeated) to print the
// ratios, and passes every report on to the reporter Google Benchmark's flags chose
// (`--benchmark_format`). CPU time is the primary measure: every benchmark is single-threaded,
// and on a shared machine the real time also counts the time other processes held the core.
class RatioReporter : public benchmark::BenchmarkReporter {
 public:
  explicit RatioReporter(benchmark::BenchmarkReporter* display) : display_(display) {}
  bool ReportContext(const Context& context) override { return display_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      times_[run.run_name.str()] = {run.GetAdjustedCPUTime(), run.GetAdjustedRealTime()};
    }
    display_->ReportRuns(runs);
  }
  void Finalize() override { display_->Finalize(); }
  void print_ratios() const {
    std::fprintf(stderr,
                 "\nratios of CPU time (of real time in parentheses), medians when repeated:\n");
    for (const char* n : {"5", "50"}) {
      const std::string s(n);
      ratio("BM_FieldGrid_Proxemics/" + s, "BM_ExpLimit/" + s, "<= 1/0.6 = 1.667");
      ratio("BM_FieldGrid_ProxemicsCutoff/" + s, "BM_ExpLimit/" + s, "");
      ratio("BM_FieldGrid_NaiveLoop/" + s, "BM_FieldGrid_Proxemics/" + s, "");
      ratio("BM_FieldGrid_NaiveLoop/" + s, "BM_FieldGrid_ProxemicsCutoff/" + s,
            s == "50" ? ">= 10" : "");
    }
  }

 private:
  void ratio(const std::string& a, const std::string& b, const char* target) const {
    const auto ia = times_.find(a);
    const auto ib = times_.find(b);
    if (ia == times_.end() || ib == times_.end()) return;
    std::fprintf(stderr, "  %-34s / %-30s = %7.3f (%7.3f) %s\n", a.c_str(), b.c_str(),
                 ia->second.first / ib->second.first, ia->second.second / ib->second.second,
                 target);
  }
  benchmark::BenchmarkReporter* display_;                   // Google Benchmark's, not owned
  std::map<std::string, std::pair<double, double>> times_;  // CPU, real
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter(benchmark::CreateDefaultDisplayReporter());
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
