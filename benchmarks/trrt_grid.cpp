// trrt_grid: our T-RRT against OMPL's TRRT on grid maps read from files — cost grids (CSV) and
// ROS map_server maps (YAML + PGM) with walls, furniture and doorways — in two modes:
//   many queries per process: every map loaded once, every query and seed planned by both
//   planners in turn (seeds outermost of the planners, so load changes hit both alike);
//   one process per query: the program runs itself once per planner, query and seed
//   (`--single`), so that each solve is the first of a fresh process on a freshly read map.
// Both planners get the same GridCostField object (bilinear interpolation), the same validity
// test (a cell is an obstacle when its cost is not finite), the same step (OMPL "range"), goal
// tolerance, goal bias, motion-check spacing and time budget; our time is the planner's own
// PlanStatistics::time_seconds, OMPL's that of SimpleSetup::solve() after setup(). Paths are
// scored by planning/path_cost.hpp on the grid. Prints one table per mode; the maps come from
// scripts/make_grid_maps.py.
//
//   trrt_grid --maps DIR [--seeds N] [--process-seeds N] [--time-budget S] [--frontier T]
//             [--mode many|process|both|first]
//
// --mode first: our planner only, each query's first solve in a fresh process against the same
// solve repeated there, with the minor page faults of each (the first-query profile).
//
// Needs OMPL (PROXEMICS_HAVE_OMPL); without it the program says so and exits 1.

#include "../examples/common/number.hpp"
#include "planner_common.hpp"

#include <proxemics/io/cost_grid.hpp>
#include <proxemics/planning/grid_cost_field.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/trrt.hpp>

#ifdef PROXEMICS_HAVE_OMPL
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <proxemics/ompl.hpp>
#endif

#include <Eigen/Core>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using proxemics::benchmarks::median;
using proxemics::benchmarks::settle_heap;
using P2 = Eigen::Vector2d;
using proxemics::planning::GridCostField;

struct Common {
  double step = 0.25;            // δ = OMPL range [m]
  double goal_tolerance = 0.25;  // [m]
  double goal_bias = 0.05;       // OMPL TRRT's default
  double time_budget = 5.0;      // [s]
  double path_length_weight = 1e-5;
  // Minimum-expansion control's frontier threshold [m], set for both: OMPL's default, 1 % of the
  // space's extent, is above the step on maps with a diagonal over 25 m (0.283 m on the 20 m
  // warehouse), and OMPL's TRRT compares it with the steered motion (at most the step), so that
  // every extension counts as refinement and TRRT never grows (docs/benchmarks.md).
  double frontier_threshold = 0.1;
};

struct MapEntry {
  std::string name, kind, file;
  double resolution = 0.0;
  P2 origin = P2::Zero();
};

struct Query {
  P2 start, goal;
};

std::vector<MapEntry> read_manifest(const std::string& dir) {
  const std::string path = dir + "/maps.txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file (run scripts/make_grid_maps.py " + dir + ")");
  std::vector<MapEntry> maps;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    MapEntry m;
    if (!(fields >> m.name >> m.kind >> m.file)) continue;
    m.file = dir + "/" + m.file;
    if (m.kind == "csv" && !(fields >> m.resolution >> m.origin.x() >> m.origin.y()))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": a csv map needs RESOLUTION X0 Y0");
    if (m.kind != "csv" && m.kind != "map")
      throw std::runtime_error(path + ":" + std::to_string(number) + ": kind must be csv or map, got " + m.kind);
    maps.push_back(m);
  }
  if (maps.empty()) throw std::runtime_error(path + ": no maps");
  return maps;
}

GridCostField load(const MapEntry& m) {
  if (m.kind == "csv") return GridCostField(proxemics::io::read_csv_grid_file(m.file), m.resolution, m.origin);
  return proxemics::io::occupancy_cost_field(proxemics::io::read_occupancy_map(m.file));
}

std::vector<Query> read_queries(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name + ".queries";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  std::vector<Query> out;
  double v[4];
  while (in >> v[0] >> v[1] >> v[2] >> v[3]) out.push_back(Query{P2(v[0], v[1]), P2(v[2], v[3])});
  if (out.empty()) throw std::runtime_error(path + ": no queries");
  return out;
}

struct Run {
  bool solved = false;
  double time_s = 0.0;
  double work = std::nan("");  // mechanical work of the solved path
  long page_faults = 0;        // minor page faults during the solve (ours)
};

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

double work_of(const GridCostField& field, const std::vector<P2>& path, const Common& c) {
  return proxemics::planning::evaluate_path(
             field, path, proxemics::planning::PathCostSettings{field.resolution() / 4.0, c.path_length_weight})
      .mechanical_work;
}

Run run_ours(const GridCostField& field, const Query& q, std::uint32_t seed, const Common& c) {
  proxemics::planning::TrrtSettings s;
  s.step = c.step;
  s.goal_tolerance = c.goal_tolerance;
  s.goal_bias = c.goal_bias;
  s.max_time = c.time_budget;
  s.max_iterations = std::size_t(1) << 40;  // the time budget decides
  s.seed = seed;
  s.path_length_weight = c.path_length_weight;
  s.collision_resolution = field.resolution() / 4.0;
  s.append_goal = false;  // end at the node within the tolerance, as OMPL does
  s.frontier_threshold = c.frontier_threshold;
  const proxemics::planning::Trrt planner(field, field.bounds(), s, proxemics::planning::GridObstacles{field});
  const long faults = minor_faults();
  const auto result = planner.solve(q.start, q.goal);
  Run r;
  r.page_faults = minor_faults() - faults;
  r.solved = result.solved();
  r.time_s = result.stats.time_seconds;
  if (r.solved) r.work = work_of(field, result.path, c);
  return r;
}

#ifdef PROXEMICS_HAVE_OMPL
Run run_ompl(const GridCostField& field, const Query& q, std::uint32_t seed, const Common& c) {
  ::ompl::RNG::setSeed(seed + 1);  // OMPL treats 0 as "no seed"
  proxemics::ompl::BoxProblem<2> problem;
  problem.bounds = field.bounds();
  problem.start = q.start;
  problem.goal = q.goal;
  problem.goal_tolerance = c.goal_tolerance;
  problem.motion_check_step = field.resolution() / 4.0;
  problem.path_length_weight = c.path_length_weight;
  auto setup = proxemics::ompl::make_simple_setup(problem, field, proxemics::planning::GridObstacles{field});
  auto planner = proxemics::ompl::make_planner(proxemics::ompl::PlannerKind::trrt, setup->getSpaceInformation(), c.step);
  planner->params().setParam("goal_bias", std::to_string(c.goal_bias));
  planner->params().setParam("frontier_threshold", std::to_string(c.frontier_threshold));
  setup->setPlanner(planner);
  setup->setup();  // untimed, like constructing our planner
  const auto solution =
      proxemics::ompl::solve_points(*setup, ::ompl::base::timedPlannerTerminationCondition(c.time_budget));
  Run r;
  r.solved = solution.exact;
  r.time_s = solution.time_s;
  if (r.solved) r.work = work_of(field, solution.path, c);
  return r;
}
#endif

struct Row {
  std::string map;
  std::size_t cells = 0;
  std::vector<Run> ours, ompl;
};

struct Ratios {
  double time = 0.0, work = 0.0;
};

// One row per map: success, median times (failures at the budget), median work over the runs
// both solved, ratios; then the median and range of the per-map ratios.
void print_table(const std::string& title, const std::vector<Row>& rows, const Common& c) {
  std::printf("\n### %s\n\n", title.c_str());
  std::printf("| map | cells | runs | success ours | success OMPL | median time ours [ms] | median time OMPL [ms] "
              "| time / OMPL | median work ours | median work OMPL | work / OMPL |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> time_ratios, work_ratios;
  for (const Row& r : rows) {
    std::vector<double> t_ours, t_ompl, w_ours, w_ompl;
    std::size_t s_ours = 0, s_ompl = 0;
    for (std::size_t i = 0; i < r.ours.size(); ++i) {
      t_ours.push_back(r.ours[i].solved ? r.ours[i].time_s : c.time_budget);
      t_ompl.push_back(r.ompl[i].solved ? r.ompl[i].time_s : c.time_budget);
      s_ours += r.ours[i].solved ? 1 : 0;
      s_ompl += r.ompl[i].solved ? 1 : 0;
      if (r.ours[i].solved && r.ompl[i].solved) {
        w_ours.push_back(r.ours[i].work);
        w_ompl.push_back(r.ompl[i].work);
      }
    }
    const double n = static_cast<double>(r.ours.size());
    const double time_ratio = median(t_ours) / median(t_ompl);
    const double work_ratio = median(w_ours) / median(w_ompl);
    time_ratios.push_back(time_ratio);
    work_ratios.push_back(work_ratio);
    std::printf("| %s | %zu | %zu | %.0f%% | %.0f%% | %.3g | %.3g | %.3f | %.4g | %.4g | %.3f |\n", r.map.c_str(),
                r.cells, r.ours.size(), 100.0 * static_cast<double>(s_ours) / n,
                100.0 * static_cast<double>(s_ompl) / n, 1e3 * median(t_ours), 1e3 * median(t_ompl), time_ratio,
                median(w_ours), median(w_ompl), work_ratio);
  }
  const auto range = [](const std::vector<double>& v) {
    return std::to_string(*std::min_element(v.begin(), v.end())).substr(0, 5) + "–" +
           std::to_string(*std::max_element(v.begin(), v.end())).substr(0, 5);
  };
  std::printf("\nover the maps: time / OMPL median %.3f (%s), work / OMPL median %.3f (%s)\n", median(time_ratios),
              range(time_ratios).c_str(), median(work_ratios), range(work_ratios).c_str());
  std::fflush(stdout);
}

struct Options {
  std::string maps;
  int seeds = 10;
  int process_seeds = 2;
  double time_budget = 5.0;
  double frontier = 0.1;
  std::string mode = "both";
  // --single MAP QUERY SEED PLANNER: one solve in this process (used by the process mode).
  bool single = false;
  std::string single_map, single_planner;
  std::size_t single_query = 0;
  std::uint32_t single_seed = 0;
  int single_repeat = 1;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + ": a value is missing");
      return argv[++i];
    };
    const auto integer = [&](unsigned long long least, unsigned long long most) {
      const std::string t = value();
      const auto v = proxemics::examples::whole_count(t, most);
      if (!v || *v < least)
        throw std::invalid_argument(arg + ": '" + t + "' is not an integer from " + std::to_string(least) + " to " +
                                    std::to_string(most));
      return *v;
    };
    if (arg == "--maps") {
      o.maps = value();
    } else if (arg == "--seeds") {
      o.seeds = static_cast<int>(integer(1, 100000));
    } else if (arg == "--process-seeds") {
      o.process_seeds = static_cast<int>(integer(0, 100000));
    } else if (arg == "--time-budget") {
      const std::string t = value();
      const auto v = proxemics::examples::whole_number(t);
      if (!v || !(*v > 0.0)) throw std::invalid_argument("--time-budget: '" + t + "' is not a finite number > 0");
      o.time_budget = *v;
    } else if (arg == "--frontier") {
      const std::string t = value();
      const auto v = proxemics::examples::whole_number(t);
      if (!v || !(*v >= 0.0)) throw std::invalid_argument("--frontier: '" + t + "' is not a finite number >= 0");
      o.frontier = *v;
    } else if (arg == "--mode") {
      o.mode = value();
      if (o.mode != "many" && o.mode != "process" && o.mode != "both" && o.mode != "first")
        throw std::invalid_argument("--mode: must be many, process, both or first, got '" + o.mode + "'");
    } else if (arg == "--single") {
      o.single = true;
      o.single_map = value();
      o.single_query = static_cast<std::size_t>(integer(0, 1000000));
      o.single_seed = static_cast<std::uint32_t>(integer(0, 1u << 31));
      o.single_planner = value();
      if (o.single_planner != "ours" && o.single_planner != "ompl")
        throw std::invalid_argument("--single: the planner must be ours or ompl, got '" + o.single_planner + "'");
    } else if (arg == "--repeat") {
      o.single_repeat = static_cast<int>(integer(1, 100));
    } else {
      throw std::invalid_argument("unknown option " + arg +
                                  " (use --maps DIR --seeds N --process-seeds N --time-budget S --frontier T --mode many|process|both|first)");
    }
  }
  if (o.maps.empty()) throw std::invalid_argument("--maps DIR is required (make it with scripts/make_grid_maps.py DIR)");
  return o;
}

#ifdef PROXEMICS_HAVE_OMPL
// The process mode's child: load the map, plan one query, print "solved time_s work".
int single(const Options& o, const Common& c) {
  for (const MapEntry& m : read_manifest(o.maps)) {
    if (m.name != o.single_map) continue;
    const std::vector<Query> queries = read_queries(o.maps, m.name);
    if (o.single_query >= queries.size()) throw std::invalid_argument("--single: no such query");
    const GridCostField field = load(m);
    for (int k = 0; k < o.single_repeat; ++k) {  // the same solve again: the first against a warm process
      const Run r = o.single_planner == "ours" ? run_ours(field, queries[o.single_query], o.single_seed, c)
                                               : run_ompl(field, queries[o.single_query], o.single_seed, c);
      std::printf("%d %.9g %.9g %ld\n", r.solved ? 1 : 0, r.time_s, r.work, r.page_faults);
    }
    return 0;
  }
  throw std::invalid_argument("--single: no map named " + o.single_map);
}

std::string self_path() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return std::string(buffer, static_cast<std::size_t>(n));
}

std::vector<Run> spawn(const std::string& self, const Options& o, const std::string& map, std::size_t query,
                       std::uint32_t seed, const char* planner, int repeat = 1) {
  std::ostringstream cmd;
  cmd << "'" << self << "' --maps '" << o.maps << "' --time-budget " << o.time_budget << " --frontier " << o.frontier
      << " --repeat " << repeat << " --single " << map << ' ' << query << ' ' << seed << ' ' << planner;
  FILE* pipe = popen(cmd.str().c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + cmd.str());
  std::vector<Run> runs(static_cast<std::size_t>(repeat));
  int got = 4;
  for (Run& r : runs) {
    int solved = 0;
    if (got == 4) got = std::fscanf(pipe, "%d %lf %lf %ld", &solved, &r.time_s, &r.work, &r.page_faults);
    r.solved = solved == 1;
  }
  if (pclose(pipe) != 0 || got != 4) throw std::runtime_error("the child failed: " + cmd.str());
  return runs;
}

// The first query of a process against the same query repeated in it: our planner only, each
// map's queries, one process per query.
void first_query_table(const std::string& self, const Options& o, const std::vector<MapEntry>& maps) {
  std::printf("\n### Our first query in a fresh process against the same query repeated (%d seeds)\n\n",
              o.process_seeds);
  std::printf("| map | runs | median first [ms] | median repeat [ms] | first / repeat | median page faults, first "
              "| median page faults, repeat |\n|---|---|---|---|---|---|---|\n");
  for (const MapEntry& m : maps) {
    std::vector<double> first, again, first_faults, again_faults;
    const std::size_t n = read_queries(o.maps, m.name).size();
    for (int seed = 0; seed < o.process_seeds; ++seed)
      for (std::size_t q = 0; q < n; ++q) {
        const std::vector<Run> runs = spawn(self, o, m.name, q, static_cast<std::uint32_t>(seed), "ours", 3);
        first.push_back(runs[0].time_s);
        first_faults.push_back(static_cast<double>(runs[0].page_faults));
        again.push_back(std::min(runs[1].time_s, runs[2].time_s));
        again_faults.push_back(static_cast<double>(runs[2].page_faults));
      }
    std::printf("| %s | %zu | %.3g | %.3g | %.2f | %.0f | %.0f |\n", m.name.c_str(), first.size(), 1e3 * median(first),
                1e3 * median(again), median(first) / median(again), median(first_faults), median(again_faults));
  }
  std::fflush(stdout);
}
#endif

}  // namespace

int main(int argc, char** argv) try {
  const Options o = parse(argc, argv);
  Common c;
  c.time_budget = o.time_budget;
  c.frontier_threshold = o.frontier;
#ifndef PROXEMICS_HAVE_OMPL
  (void)c;
  std::fprintf(stderr, "trrt_grid: built without OMPL; nothing to compare against\n");
  return 1;
#else
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);
  if (o.single) return single(o, c);
  const std::vector<MapEntry> maps = read_manifest(o.maps);
  std::printf("trrt_grid: maps from %s, step (range) %g m, goal tolerance %g m, goal bias %g, motion checks every "
              "resolution/4, frontier threshold %g m, time budget %g s; our time: PlanStatistics::time_seconds, OMPL's: solve()\n",
              o.maps.c_str(), c.step, c.goal_tolerance, c.goal_bias, c.frontier_threshold, c.time_budget);
  if (o.mode == "first") {
    first_query_table(self_path(), o, maps);
    return 0;
  }
  if (o.mode != "process") {
    std::vector<Row> rows;
    for (const MapEntry& m : maps) {
      const GridCostField field = load(m);
      Row row;
      row.map = m.name;
      row.cells = static_cast<std::size_t>(field.values().size());
      const std::vector<Query> queries = read_queries(o.maps, m.name);
      for (int seed = 0; seed < o.seeds; ++seed)
        for (const Query& q : queries) {
          settle_heap();
          row.ours.push_back(run_ours(field, q, static_cast<std::uint32_t>(seed), c));
          settle_heap();
          row.ompl.push_back(run_ompl(field, q, static_cast<std::uint32_t>(seed), c));
        }
      rows.push_back(std::move(row));
    }
    print_table("Many queries per process (" + std::to_string(o.seeds) + " seeds x each map's queries)", rows, c);
  }
  if (o.mode != "many" && o.process_seeds > 0) {
    const std::string self = self_path();
    std::vector<Row> rows;
    for (const MapEntry& m : maps) {
      Row row;
      row.map = m.name;
      row.cells = static_cast<std::size_t>(load(m).values().size());
      const std::size_t n = read_queries(o.maps, m.name).size();
      for (int seed = 0; seed < o.process_seeds; ++seed)
        for (std::size_t q = 0; q < n; ++q) {
          const auto s = static_cast<std::uint32_t>(seed);
          const bool ours_first = (q + static_cast<std::size_t>(seed)) % 2 == 0;  // alternate the order
          if (ours_first) row.ours.push_back(spawn(self, o, m.name, q, s, "ours").front());
          row.ompl.push_back(spawn(self, o, m.name, q, s, "ompl").front());
          if (!ours_first) row.ours.push_back(spawn(self, o, m.name, q, s, "ours").front());
        }
      rows.push_back(std::move(row));
    }
    print_table("One process per query (" + std::to_string(o.process_seeds) +
                    " seeds x each map's queries; each solve the first in its process)",
                rows, c);
  }
  return 0;
#endif
} catch (const std::exception& e) {
  std::fprintf(stderr, "trrt_grid: %s\n", e.what());
  return 1;
}
