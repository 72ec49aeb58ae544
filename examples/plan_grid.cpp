// plan_grid: T-RRT (or BiT-RRT) over a cost grid given as CSV, or over a ROS map_server map.
//
//   plan_grid --cost GRID.csv --resolution R --origin X0 Y0 (--start XS YS --goal XG YG | --queries
//   FILE) plan_grid --map MAP.yaml (--start XS YS --goal XG YG | --queries FILE)
//             [--goal-tolerance T] [--step D] [--seed S] [--max-time SEC] [--max-iterations N]
//             [--planner trrt|bitrrt] [--no-path] [--out FILE]
//
// The map is read once; with --queries FILE every line of FILE ('-': stdin) "XS YS XG YG" is one
// query, planned on the same field (blank lines and lines starting with '#' are skipped). CSV: row
// k holds the cells centred at y = Y0 + (k + 0.5) R, column j those at x = X0 + (j + 0.5) R; the
// cost is bilinear between centres, clamped at the border; the grid's extent bounds the space;
// "nan" cells are obstacles. Map: read by proxemics::io::read_occupancy_map (occupancy p of a
// pixel; p > occupied_thresh is an obstacle, every other cell costs p); the image's bottom row is y
// = origin y. Output per query: the path as lines "x y" (unless --no-path), then
//   summary solved=0|1 time_ms=… iterations=… nodes=… goal_distance=… length=… mechanical_work=…
//           integral_cost=… max_cost=…
// goal_distance is the distance from the path's end to the goal (nan without a path).
// Defaults: TrrtSettings' step and goal tolerance, in metres (the map's unit), whatever the
// resolution. Exit status 0 if every query is solved, 1 if one is not, 2 on bad input or a
// failed write.

#include <proxemics/detail/number.hpp>
#include <proxemics/io/cost_grid.hpp>
#include <proxemics/planning.hpp>

#include "common/cli.hpp"

#include <Eigen/Core>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace cli = proxemics::examples::cli;
using proxemics::planning::GridCostField;
using Point = Eigen::Vector2d;

// Caps checked before anything is allocated or planned.
constexpr unsigned long long max_iterations_limit =
    100000000;  // the tree reserves nothing beyond 1024 nodes,
                // but each iteration may add one
constexpr std::size_t max_query_line = 4096;

const cli::Program program{
    "plan_grid",
    "usage: plan_grid (--cost GRID.csv --resolution R --origin X0 Y0 | --map MAP.yaml)\n"
    "                 (--start XS YS --goal XG YG | --queries FILE)\n"
    "                 [--goal-tolerance T] [--step D] [--seed S] [--max-time SEC]\n"
    "                 [--max-iterations N] [--planner trrt|bitrrt] [--no-path] [--out FILE]\n",
    "  --cost FILE          cost grid as CSV (one grid row per line; nan cells are obstacles)\n"
    "  --resolution R       cell size of the CSV grid [m], > 0\n"
    "  --origin X0 Y0       lower-left corner of the CSV grid [m]\n"
    "  --map FILE           ROS map_server YAML file (and its PGM image)\n"
    "  --start XS YS        start [m]\n"
    "  --goal XG YG         goal [m]\n"
    "  --queries FILE       read queries 'XS YS XG YG' from FILE, one per line, '-' for stdin\n"
    "                       (the map is read once)\n"
    "  --goal-tolerance T   goal reached within T [m], >= 0 (default 0.5, TrrtSettings)\n"
    "  --step D             steering step [m], > 0 (default 0.5, TrrtSettings)\n"
    "  --seed S             random seed, integer >= 0 (default 0; query k of --queries uses S + "
    "k)\n"
    "  --max-time SEC       time budget per query [s], > 0 (default 10)\n"
    "  --max-iterations N   iteration budget per query, 1 to 100000000 (default 1000000)\n"
    "  --planner P          trrt (default) or bitrrt\n"
    "  --no-path            print only the summary lines\n"
    "  --out FILE           write the output to FILE instead of stdout\n"
    "  --help, -h           this text\n"
    "Exit status: 0 every query solved, 1 one was not, 2 a bad command line, a bad input or a\n"
    "failed write.\n",
    2};

struct Options {
  std::string cost_file;
  std::string map_file;
  std::optional<double> resolution;
  std::optional<Point> origin;
  std::optional<Point> start;
  std::optional<Point> goal;
  std::string queries_file;  // "-": stdin
  std::optional<double> tolerance;
  std::optional<double> step;
  std::uint64_t seed = 0;
  double max_time = 10.0;
  std::size_t max_iterations = 1000000;
  bool bitrrt = false;
  bool print_path = true;
  std::string out_file;
};

Point point(cli::Args& args) {
  const auto v = args.numbers<2>();
  return Point(v[0], v[1]);
}

Options parse(int argc, char** argv) {
  Options o;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--cost"))
      o.cost_file = args.path();
    else if (args.is("--map"))
      o.map_file = args.path();
    else if (args.is("--resolution"))
      o.resolution = args.number_above(0.0);
    else if (args.is("--origin"))
      o.origin = point(args);
    else if (args.is("--start"))
      o.start = point(args);
    else if (args.is("--goal"))
      o.goal = point(args);
    else if (args.is("--queries"))
      o.queries_file = args.path();
    else if (args.is("--goal-tolerance"))
      o.tolerance = args.number(0.0);
    else if (args.is("--step"))
      o.step = args.number_above(0.0);
    else if (args.is("--seed"))
      o.seed = args.count(0, ~0ULL);
    else if (args.is("--max-time"))
      o.max_time = args.number_above(0.0);
    else if (args.is("--max-iterations"))
      o.max_iterations = static_cast<std::size_t>(args.count(1, max_iterations_limit));
    else if (args.is("--planner"))
      o.bitrrt = args.choice({"trrt", "bitrrt"}) == 1;
    else if (args.is("--no-path"))
      o.print_path = false;
    else if (args.is("--out"))
      o.out_file = args.path();
    else
      args.unknown();
  }
  if (o.cost_file.empty() == o.map_file.empty())
    throw cli::UsageError("", "give exactly one of --cost and --map");
  if (!o.cost_file.empty() && (!o.resolution || !o.origin))
    throw cli::UsageError("--cost", "needs --resolution and --origin");
  if (!o.map_file.empty() && (o.resolution || o.origin))
    throw cli::UsageError(
        "", "--resolution and --origin apply to --cost only (the map's YAML file gives them)");
  if (!o.queries_file.empty() == (o.start || o.goal))
    throw cli::UsageError("", "give either --start and --goal, or --queries FILE");
  if (o.queries_file.empty() && (!o.start || !o.goal))
    throw cli::UsageError("", "--start and --goal are both required");
  return o;
}

GridCostField load_field(const Options& o) {
  if (!o.cost_file.empty())
    return GridCostField(proxemics::io::read_csv_grid_file(o.cost_file), *o.resolution, *o.origin);
  const proxemics::io::OccupancyMap map = proxemics::io::read_occupancy_map(o.map_file);
  if (map.metadata.origin_yaw != 0.0)
    throw std::runtime_error(o.map_file + ": origin: a yaw of " +
                             std::to_string(map.metadata.origin_yaw) +
                             " rad is not supported (the grid would be rotated); give 0");
  return proxemics::io::occupancy_cost_field(map);
}

struct Query {
  Point start, goal;
};

// "XS YS XG YG", nothing for a blank or comment line, or an error naming the file and line.
std::optional<Query> parse_query(const std::string& line, const std::string& where) {
  const auto hash = line.find_first_not_of(" \t\r");
  if (hash == std::string::npos || line[hash] == '#') return std::nullopt;
  std::istringstream in(line);
  std::string t;
  double v[4];
  int n = 0;
  while (n >= 0 && in >> t) {
    const auto value = proxemics::detail::whole_number(t);
    if (n < 4 && value)
      v[n++] = *value;
    else
      n = -1;  // a fifth value or not a number
  }
  if (n != 4)
    throw std::runtime_error(where + ": a query is 'XS YS XG YG' (four finite numbers), got '" +
                             line.substr(0, 80) + "'");
  return Query{Point(v[0], v[1]), Point(v[2], v[3])};
}

class Planner {
 public:
  Planner(const Options& o, const GridCostField& field) : o_(o), field_(field), obstacles_{field} {
    const double r = field.resolution();
    const proxemics::planning::TrrtSettings defaults;
    s_.step = o.step.value_or(defaults.step);
    s_.goal_tolerance = o.tolerance.value_or(defaults.goal_tolerance);
    s_.max_time = o.max_time;
    s_.max_iterations = o.max_iterations;
    // Obstacles are cells: a check every quarter cell sees each one.
    s_.collision_resolution = r / 4.0;
  }

  // Plans one query and writes its lines; true if solved.
  bool run(const Query& q, std::uint64_t seed, std::ostream& out) {
    using namespace proxemics::planning;
    s_.seed = seed;
    PlanResult<2> result;
    if (o_.bitrrt)
      result = BiTrrt(field_, field_.bounds(), s_, obstacles_).solve(q.start, q.goal);
    else
      result = Trrt(field_, field_.bounds(), s_, obstacles_).solve(q.start, q.goal);
    if (o_.print_path)
      for (const Point& p : result.path) out << p.x() << ' ' << p.y() << '\n';
    const PathCosts c =
        evaluate_path(field_, result.path, PathCostSettings{field_.resolution() / 4.0, 1e-5});
    out << "summary solved=" << (result.solved() ? 1 : 0)
        << " time_ms=" << result.stats.time_seconds * 1e3
        << " iterations=" << result.stats.iterations << " nodes=" << result.stats.nodes
        << " goal_distance=" << result.goal_distance << " length=" << c.length
        << " mechanical_work=" << c.mechanical_work << " integral_cost=" << c.integral_cost
        << " max_cost=" << c.max_cost << '\n';
    if (!result.solved())
      std::cerr << "plan_grid: " << to_string(result.status) << ": " << result.reason << '\n';
    return result.solved();
  }

 private:
  const Options& o_;
  const GridCostField& field_;
  proxemics::planning::GridObstacles obstacles_;
  proxemics::planning::TrrtSettings s_;
};

// Throws unless everything written so far reached the stream's target.
void check_written(std::ostream& out, const std::string& target) {
  errno = 0;
  out.flush();
  if (!out) throw cli::OutputError(target, errno);
}

// Plans the query of the command line, or each query of the queries file; 0 if all are solved.
int plan(const Options& o, const GridCostField& field, std::ostream& out,
         const std::string& target) {
  Planner planner(o, field);
  if (o.queries_file.empty()) return planner.run(Query{*o.start, *o.goal}, o.seed, out) ? 0 : 1;
  const bool from_stdin = o.queries_file == "-";
  const std::string name = from_stdin ? "stdin" : o.queries_file;
  std::ifstream file;
  if (!from_stdin) {
    errno = 0;
    file.open(o.queries_file);
    if (!file) throw std::runtime_error(name + ": cannot open the file: " + std::strerror(errno));
  }
  std::istream& in = from_stdin ? std::cin : file;
  bool all_solved = true;
  std::string line;
  std::size_t number = 0;
  std::uint64_t k = 0;
  while (std::getline(in, line)) {
    const std::string where = name + ":" + std::to_string(++number);
    if (line.size() > max_query_line)
      throw std::runtime_error(where + ": a query line is longer than " +
                               std::to_string(max_query_line) + " characters");
    if (const auto q = parse_query(line, where)) {
      all_solved = planner.run(*q, o.seed + k++, out) && all_solved;
      check_written(out, target);  // each answer reaches a reader waiting for it
    }
  }
  if (from_stdin)
    cli::check_stdin();
  else if (in.bad())
    throw std::runtime_error(name + ": read error");
  return all_solved ? 0 : 1;
}

int plan_grid(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const GridCostField field = load_field(o);
  if (o.out_file.empty())
    return plan(o, field, std::cout, "standard output");  // cli::run checks stdout
  int status = 1;
  cli::write_file(o.out_file, [&](std::ostream& out) { status = plan(o, field, out, o.out_file); });
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return plan_grid(argc, argv); });
}
