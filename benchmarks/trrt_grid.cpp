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

#include <proxemics/io/cost_grid.hpp>
#include <proxemics/planning/grid_cost_field.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/trrt.hpp>

#include "../examples/common/cli.hpp"
#include "planner_common.hpp"

#ifdef PROXEMICS_HAVE_OMPL
#include <proxemics/ompl.hpp>

#include <ompl/util/Console.h>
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
using Common = proxemics::benchmarks::CommonSettings;
namespace cli = proxemics::examples::cli;
using P2 = Eigen::Vector2d;
using proxemics::planning::GridCostField;

// The minimum-expansion control's frontier threshold [m] is set for both planners (--frontier,
// default 0.1): OMPL's default, 1 % of the space's extent, is above the step on maps with a
// diagonal over 25 m (0.283 m on the 20 m warehouse), and OMPL's TRRT compares it with the steered
// motion (at most the step), so that every extension counts as refinement and TRRT never grows
// (docs/benchmarks.md).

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
  if (!in)
    throw std::runtime_error(path + ": cannot open the file (run scripts/make_grid_maps.py " + dir +
                             ")");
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
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": a csv map needs RESOLUTION X0 Y0");
    if (m.kind != "csv" && m.kind != "map")
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": kind must be csv or map, got " + m.kind);
    maps.push_back(m);
  }
  if (maps.empty()) throw std::runtime_error(path + ": no maps");
  return maps;
}

GridCostField load(const MapEntry& m) {
  if (m.kind == "csv")
    return GridCostField(proxemics::io::read_csv_grid_file(m.file), m.resolution, m.origin);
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
             field, path,
             proxemics::planning::PathCostSettings{field.resolution() / 4.0, c.path_length_weight})
      .mechanical_work;
}

Run run_ours(const GridCostField& field, const Query& q, std::uint32_t seed, const Common& c) {
  const double motion_check_step = field.resolution() / 4.0;
  const proxemics::planning::Trrt planner(
      field, field.bounds(), proxemics::benchmarks::our_settings(c, seed, motion_check_step),
      proxemics::planning::GridObstacles{field});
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
  const auto problem = proxemics::benchmarks::ompl_problem(field.bounds(), q.start, q.goal, c,
                                                           field.resolution() / 4.0);
  const auto solution =
      proxemics::benchmarks::solve_ompl(problem, field, proxemics::ompl::PlannerKind::trrt, seed, c,
                                        proxemics::planning::GridObstacles{field});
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
  std::printf(
      "| map | cells | runs | success ours | success OMPL | median time ours [ms] | median time "
      "OMPL [ms] "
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
    std::printf("| %s | %zu | %zu | %.0f%% | %.0f%% | %.3g | %.3g | %.3f | %.4g | %.4g | %.3f |\n",
                r.map.c_str(), r.cells, r.ours.size(), 100.0 * static_cast<double>(s_ours) / n,
                100.0 * static_cast<double>(s_ompl) / n, 1e3 * median(t_ours), 1e3 * median(t_ompl),
                time_ratio, median(w_ours), median(w_ompl), work_ratio);
  }
  const auto range = [](const std::vector<double>& v) {
    return std::to_string(*std::min_element(v.begin(), v.end())).substr(0, 5) + "–" +
           std::to_string(*std::max_element(v.begin(), v.end())).substr(0, 5);
  };
  std::printf("\nover the maps: time / OMPL median %.3f (%s), work / OMPL median %.3f (%s)\n",
              median(time_ratios), range(time_ratios).c_str(), median(work_ratios),
              range(work_ratios).c_str());
  std::fflush(stdout);
}

const cli::Program program{
    "trrt_grid",
    "usage: trrt_grid --maps DIR [--seeds N] [--process-seeds N] [--time-budget S] [--frontier T]\n"
    "                 [--mode many|process|both|first]\n",
    "  --maps DIR           the maps and queries (made by scripts/make_grid_maps.py DIR)\n"
    "  --seeds N            seeds per query in the many-queries mode, 1 to 100000 (default 10)\n"
    "  --process-seeds N    seeds per query in the process modes, 0 to 100000 (default 2)\n"
    "  --time-budget S      time budget per solve [s], > 0 (default 5)\n"
    "  --frontier T         frontier threshold of both planners [m], >= 0 (default 0.1)\n"
    "  --mode M             many, process, both (default) or first (docs/benchmarks.md)\n"
    "  --single MAP QUERY SEED ours|ompl, --repeat N\n"
    "                       one solve (N times) in this process: the process mode's child\n"
    "  --help, -h           this text\n"};

struct Options {
  std::string maps;
  int seeds = 10;
  int process_seeds = 2;
  double time_budget = 5.0;
  double frontier = 0.1;
  std::string mode = "both";
  // --single MAP QUERY SEED PLANNER: one solve in this process (used by the process mode).
  bool single = false;
  std::string single_map;
  bool single_ours = true;
  std::size_t single_query = 0;
  std::uint32_t single_seed = 0;
  int single_repeat = 1;
};

Options parse(int argc, char** argv) {
  Options o;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--maps"))
      o.maps = args.path();
    else if (args.is("--seeds"))
      o.seeds = static_cast<int>(args.count(1, 100000));
    else if (args.is("--process-seeds"))
      o.process_seeds = static_cast<int>(args.count(0, 100000));
    else if (args.is("--time-budget"))
      o.time_budget = args.number_above(0.0);
    else if (args.is("--frontier"))
      o.frontier = args.number(0.0);
    else if (args.is("--mode")) {
      const char* const modes[] = {"many", "process", "both", "first"};
      o.mode = modes[args.choice({modes[0], modes[1], modes[2], modes[3]})];
    } else if (args.is("--single")) {
      o.single = true;
      o.single_map = args.text();
      o.single_query = static_cast<std::size_t>(args.count(0, 1000000));
      o.single_seed = static_cast<std::uint32_t>(args.count(0, 1u << 31));
      o.single_ours = args.choice({"ours", "ompl"}) == 0;
    } else if (args.is("--repeat"))
      o.single_repeat = static_cast<int>(args.count(1, 100));
    else
      args.unknown();
  }
  if (o.maps.empty())
    throw cli::UsageError("",
                          "--maps DIR is required (make it with scripts/make_grid_maps.py DIR)");
  return o;
}

#ifdef PROXEMICS_HAVE_OMPL
// The process mode's child: load the map, plan one query, print "solved time_s work".
int single(const Options& o, const Common& c) {
  for (const MapEntry& m : read_manifest(o.maps)) {
    if (m.name != o.single_map) continue;
    const std::vector<Query> queries = read_queries(o.maps, m.name);
    if (o.single_query >= queries.size())
      throw cli::UsageError(
          "--single", "no query " + std::to_string(o.single_query) + " in " + m.name + ".queries");
    const GridCostField field = load(m);
    for (int k = 0; k < o.single_repeat;
         ++k) {  // the same solve again: the first against a warm process
      const Run r = o.single_ours ? run_ours(field, queries[o.single_query], o.single_seed, c)
                                  : run_ompl(field, queries[o.single_query], o.single_seed, c);
      std::printf("%d %.9g %.9g %ld\n", r.solved ? 1 : 0, r.time_s, r.work, r.page_faults);
    }
    return 0;
  }
  throw cli::UsageError("--single",
                        "no map named '" + o.single_map + "' in " + o.maps + "/maps.txt");
}

std::string self_path() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return std::string(buffer, static_cast<std::size_t>(n));
}

std::vector<Run> spawn(const std::string& self, const Options& o, const std::string& map,
                       std::size_t query, std::uint32_t seed, const char* planner, int repeat = 1) {
  std::ostringstream cmd;
  cmd << "'" << self << "' --maps '" << o.maps << "' --time-budget " << o.time_budget
      << " --frontier " << o.frontier << " --repeat " << repeat << " --single " << map << ' '
      << query << ' ' << seed << ' ' << planner;
  FILE* pipe = popen(cmd.str().c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + cmd.str());
  std::vector<Run> runs(static_cast<std::size_t>(repeat));
  int got = 4;
  for (Run& r : runs) {
    int solved = 0;
    if (got == 4)
      got = std::fscanf(pipe, "%d %lf %lf %ld", &solved, &r.time_s, &r.work, &r.page_faults);
    r.solved = solved == 1;
  }
  if (pclose(pipe) != 0 || got != 4) throw std::runtime_error("the child failed: " + cmd.str());
  return runs;
}

// The first query of a process against the same query repeated in it: our planner only, each
// map's queries, one process per query.
void first_query_table(const std::string& self, const Options& o,
                       const std::vector<MapEntry>& maps) {
  std::printf(
      "\n### Our first query in a fresh process against the same query repeated (%d seeds)\n\n",
      o.process_seeds);
  std::printf(
      "| map | runs | median first [ms] | median repeat [ms] | first / repeat | median page "
      "faults, first "
      "| median page faults, repeat |\n|---|---|---|---|---|---|---|\n");
  for (const MapEntry& m : maps) {
    std::vector<double> first, again, first_faults, again_faults;
    const std::size_t n = read_queries(o.maps, m.name).size();
    for (int seed = 0; seed < o.process_seeds; ++seed)
      for (std::size_t q = 0; q < n; ++q) {
        const std::vector<Run> runs =
            spawn(self, o, m.name, q, static_cast<std::uint32_t>(seed), "ours", 3);
        first.push_back(runs[0].time_s);
        first_faults.push_back(static_cast<double>(runs[0].page_faults));
        again.push_back(std::min(runs[1].time_s, runs[2].time_s));
        again_faults.push_back(static_cast<double>(runs[2].page_faults));
      }
    std::printf("| %s | %zu | %.3g | %.3g | %.2f | %.0f | %.0f |\n", m.name.c_str(), first.size(),
                1e3 * median(first), 1e3 * median(again), median(first) / median(again),
                median(first_faults), median(again_faults));
  }
  std::fflush(stdout);
}
#endif

int compare(int argc, char** argv) {
  const Options o = parse(argc, argv);
  Common c;
  c.time_budget = o.time_budget;
  c.frontier_threshold = o.frontier;
#ifndef PROXEMICS_HAVE_OMPL
  (void)c;
  throw std::runtime_error("built without OMPL; nothing to compare against");
#else
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);
  if (o.single) return single(o, c);
  const std::vector<MapEntry> maps = read_manifest(o.maps);
  std::printf(
      "trrt_grid: maps from %s, step (range) %g m, goal tolerance %g m, goal bias %g, motion "
      "checks every "
      "resolution/4, frontier threshold %g m, time budget %g s; our time: "
      "PlanStatistics::time_seconds, OMPL's: solve()\n",
      o.maps.c_str(), c.step, c.goal_tolerance, c.goal_bias, o.frontier, c.time_budget);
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
    print_table(
        "Many queries per process (" + std::to_string(o.seeds) + " seeds x each map's queries)",
        rows, c);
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
          const bool ours_first =
              (q + static_cast<std::size_t>(seed)) % 2 == 0;  // alternate the order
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
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return compare(argc, argv); });
}
