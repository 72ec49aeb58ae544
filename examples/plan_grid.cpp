// plan_grid: T-RRT (or BiT-RRT) over a cost grid given as CSV, or over a ROS map_server map.
//
//   plan_grid --cost GRID.csv --resolution R --origin X0 Y0 (--start XS YS --goal XG YG | --queries -)
//   plan_grid --map MAP.yaml (--start XS YS --goal XG YG | --queries -)
//             [--goal-tolerance T] [--step D] [--seed S] [--max-time SEC] [--max-iterations N]
//             [--planner trrt|bitrrt] [--no-path] [--out FILE]
//
// The map is read once; with --queries - every line of stdin "XS YS XG YG" is one query, planned
// on the same field (blank lines and lines starting with '#' are skipped).
// CSV: row k holds the cells centred at y = Y0 + (k + 0.5) R, column j those at x = X0 + (j + 0.5) R;
// the cost is bilinear between centres, clamped at the border; the grid's extent bounds the space;
// "nan" cells are obstacles. Map: read by proxemics::io::read_occupancy_map (occupancy p of a pixel;
// p > occupied_thresh is an obstacle, every other cell costs p); the image's bottom row is y = origin y.
// Output per query: the path as lines "x y" (unless --no-path), then
//   summary solved=0|1 time_ms=… iterations=… nodes=… goal_distance=… length=… mechanical_work=…
//           integral_cost=… max_cost=…
// goal_distance is the distance from the path's end to the goal (nan without a path).
// Defaults: TrrtSettings' step and goal tolerance, in metres (the map's unit), whatever the
// resolution. Exit status 0 if every query is solved, 1 if one is not, 2 on bad input or a
// failed write.

#include <proxemics/io/cost_grid.hpp>
#include <proxemics/planning.hpp>

#include "common/number.hpp"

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

using proxemics::planning::GridCostField;
using Point = Eigen::Vector2d;

// Caps checked before anything is allocated or planned.
constexpr unsigned long long max_iterations_limit = 100000000;  // the tree reserves nothing beyond 1024 nodes,
                                                                 // but each iteration may add one
constexpr std::size_t max_query_line = 4096;

const char* const usage_text =
    "usage: plan_grid (--cost GRID.csv --resolution R --origin X0 Y0 | --map MAP.yaml)\n"
    "                 (--start XS YS --goal XG YG | --queries -)\n"
    "                 [--goal-tolerance T] [--step D] [--seed S] [--max-time SEC]\n"
    "                 [--max-iterations N] [--planner trrt|bitrrt] [--no-path] [--out FILE]\n"
    "  --cost FILE          cost grid as CSV (one grid row per line; nan cells are obstacles)\n"
    "  --resolution R       cell size of the CSV grid [m], > 0\n"
    "  --origin X0 Y0       lower-left corner of the CSV grid [m]\n"
    "  --map FILE           ROS map_server YAML file (and its PGM image)\n"
    "  --start XS YS        start [m]\n"
    "  --goal XG YG         goal [m]\n"
    "  --queries -          read queries 'XS YS XG YG' from stdin, one per line (the map is read once)\n"
    "  --goal-tolerance T   goal reached within T [m], >= 0 (default 0.5, TrrtSettings)\n"
    "  --step D             steering step [m], > 0 (default 0.5, TrrtSettings)\n"
    "  --seed S             random seed, integer >= 0 (default 0; query k of --queries uses S + k)\n"
    "  --max-time SEC       time budget per query [s], > 0 (default 10)\n"
    "  --max-iterations N   iteration budget per query, 1 to 100000000 (default 1000000)\n"
    "  --planner P          trrt (default) or bitrrt\n"
    "  --no-path            print only the summary lines\n"
    "  --out FILE           write the output to FILE instead of stdout\n"
    "  --help               this text\n";

// A command-line error: the message names the option.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string cost_file;
  std::string map_file;
  std::optional<double> resolution;
  std::optional<Point> origin;
  std::optional<Point> start;
  std::optional<Point> goal;
  bool queries_from_stdin = false;
  std::optional<double> tolerance;
  std::optional<double> step;
  std::uint64_t seed = 0;
  double max_time = 10.0;
  std::size_t max_iterations = 1000000;
  std::string planner = "trrt";
  bool print_path = true;
  std::string out_file;
  bool help = false;
};

// The one parser of option values: the whole text, checked, or an error naming the option.
class Arguments {
 public:
  Arguments(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool done() const { return i_ >= argc_; }
  std::string option() { return argv_[i_++]; }
  std::string text(const std::string& option) {
    if (i_ >= argc_) throw UsageError(option + ": a value is missing");
    return argv_[i_++];
  }
  double number(const std::string& option, double min, bool min_inclusive) {
    const std::string t = text(option);
    const auto v = proxemics::examples::whole_number(t);
    if (!v || (min_inclusive ? !(*v >= min) : !(*v > min)))
      throw UsageError(option + ": '" + t + "' is not a finite number " + (min_inclusive ? ">= " : "> ") + format(min));
    return *v;
  }
  double coordinate(const std::string& option) {
    const std::string t = text(option);
    if (const auto v = proxemics::examples::whole_number(t)) return *v;
    throw UsageError(option + ": '" + t + "' is not a finite number");
  }
  Point point(const std::string& option) {
    const double x = coordinate(option);
    return Point(x, coordinate(option));
  }
  unsigned long long count(const std::string& option, unsigned long long min, unsigned long long max) {
    const std::string t = text(option);
    const auto v = proxemics::examples::whole_count(t, max);
    if (!v || *v < min)
      throw UsageError(option + ": '" + t + "' is not an integer from " + std::to_string(min) + " to " +
                       std::to_string(max));
    return *v;
  }

 private:
  static std::string format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  int argc_;
  char** argv_;
  int i_ = 1;
};

Options parse(int argc, char** argv) {
  Options o;
  Arguments args(argc, argv);
  while (!args.done()) {
    const std::string a = args.option();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--cost") {
      o.cost_file = args.text(a);
    } else if (a == "--map") {
      o.map_file = args.text(a);
    } else if (a == "--resolution") {
      o.resolution = args.number(a, 0.0, false);
    } else if (a == "--origin") {
      o.origin = args.point(a);
    } else if (a == "--start") {
      o.start = args.point(a);
    } else if (a == "--goal") {
      o.goal = args.point(a);
    } else if (a == "--queries") {
      if (args.text(a) != "-") throw UsageError("--queries: only '-' (stdin) is supported");
      o.queries_from_stdin = true;
    } else if (a == "--goal-tolerance") {
      o.tolerance = args.number(a, 0.0, true);
    } else if (a == "--step") {
      o.step = args.number(a, 0.0, false);
    } else if (a == "--seed") {
      o.seed = args.count(a, 0, ~0ULL);
    } else if (a == "--max-time") {
      o.max_time = args.number(a, 0.0, false);
    } else if (a == "--max-iterations") {
      o.max_iterations = static_cast<std::size_t>(args.count(a, 1, max_iterations_limit));
    } else if (a == "--planner") {
      o.planner = args.text(a);
      if (o.planner != "trrt" && o.planner != "bitrrt")
        throw UsageError("--planner: must be trrt or bitrrt, got '" + o.planner + "'");
    } else if (a == "--no-path") {
      o.print_path = false;
    } else if (a == "--out") {
      o.out_file = args.text(a);
    } else {
      throw UsageError("unknown argument '" + a + "'");
    }
  }
  if (o.cost_file.empty() == o.map_file.empty()) throw UsageError("give exactly one of --cost and --map");
  if (!o.cost_file.empty() && (!o.resolution || !o.origin)) throw UsageError("--cost needs --resolution and --origin");
  if (!o.map_file.empty() && (o.resolution || o.origin))
    throw UsageError("--resolution and --origin apply to --cost only (the map's YAML file gives them)");
  if (o.queries_from_stdin == (o.start || o.goal))
    throw UsageError("give either --start and --goal, or --queries -");
  if (!o.queries_from_stdin && (!o.start || !o.goal)) throw UsageError("--start and --goal are both required");
  return o;
}

GridCostField load_field(const Options& o) {
  if (!o.cost_file.empty())
    return GridCostField(proxemics::io::read_csv_grid_file(o.cost_file), *o.resolution, *o.origin);
  const proxemics::io::OccupancyMap map = proxemics::io::read_occupancy_map(o.map_file);
  if (map.metadata.origin_yaw != 0.0)
    throw std::runtime_error(o.map_file + ": origin: a yaw of " + std::to_string(map.metadata.origin_yaw) +
                             " rad is not supported (the grid would be rotated); give 0");
  return proxemics::io::occupancy_cost_field(map);
}

struct Query {
  Point start, goal;
};

// "XS YS XG YG" or an error naming the line.
std::optional<Query> parse_query(const std::string& line, std::size_t number) {
  const auto hash = line.find_first_not_of(" \t\r");
  if (hash == std::string::npos || line[hash] == '#') return std::nullopt;
  std::istringstream in(line);
  std::string t;
  double v[4];
  int n = 0;
  while (in >> t) {
    const auto value = proxemics::examples::whole_number(t);
    if (n == 4 || !value)
      throw std::runtime_error("stdin:" + std::to_string(number) + ": a query is 'XS YS XG YG' (four finite numbers), got '" +
                               line.substr(0, 80) + "'");
    v[n++] = *value;
  }
  if (n != 4)
    throw std::runtime_error("stdin:" + std::to_string(number) + ": a query is 'XS YS XG YG' (four finite numbers), got '" +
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
    if (o_.planner == "bitrrt")
      result = BiTrrt(field_, field_.bounds(), s_, obstacles_).solve(q.start, q.goal);
    else
      result = Trrt(field_, field_.bounds(), s_, obstacles_).solve(q.start, q.goal);
    if (o_.print_path)
      for (const Point& p : result.path) out << p.x() << ' ' << p.y() << '\n';
    const PathCosts c = evaluate_path(field_, result.path, PathCostSettings{field_.resolution() / 4.0, 1e-5});
    out << "summary solved=" << (result.solved() ? 1 : 0) << " time_ms=" << result.stats.time_seconds * 1e3
        << " iterations=" << result.stats.iterations << " nodes=" << result.stats.nodes
        << " goal_distance=" << result.goal_distance << " length=" << c.length
        << " mechanical_work=" << c.mechanical_work << " integral_cost=" << c.integral_cost
        << " max_cost=" << c.max_cost << '\n';
    if (!result.solved()) std::cerr << "plan_grid: " << to_string(result.status) << ": " << result.reason << '\n';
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
  out.flush();
  if (!out) throw std::runtime_error("cannot write to " + target + ": " + std::strerror(errno));
}

int run(const Options& o) {
  const GridCostField field = load_field(o);
  std::ofstream file;
  if (!o.out_file.empty()) {
    file.open(o.out_file);
    if (!file) throw std::runtime_error("--out: cannot open " + o.out_file + ": " + std::strerror(errno));
  }
  std::ostream& out = o.out_file.empty() ? std::cout : file;
  const std::string target = o.out_file.empty() ? "stdout" : o.out_file;
  Planner planner(o, field);
  bool all_solved = true;
  if (!o.queries_from_stdin) {
    all_solved = planner.run(Query{*o.start, *o.goal}, o.seed, out);
  } else {
    std::string line;
    std::size_t number = 0;
    std::uint64_t k = 0;
    while (std::getline(std::cin, line)) {
      ++number;
      if (line.size() > max_query_line)
        throw std::runtime_error("stdin:" + std::to_string(number) + ": a query line is longer than " +
                                 std::to_string(max_query_line) + " characters");
      if (const auto q = parse_query(line, number)) {
        all_solved = planner.run(*q, o.seed + k++, out) && all_solved;
        check_written(out, target);  // each answer reaches a reader waiting for it
      }
    }
    if (std::cin.bad()) throw std::runtime_error("stdin: read error");
  }
  check_written(out, target);
  if (file.is_open()) {
    file.close();
    if (!file) throw std::runtime_error("cannot close " + target + ": " + std::strerror(errno));
  }
  return all_solved ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    if (o.help) {
      std::cout << usage_text;
      check_written(std::cout, "stdout");
      return 0;
    }
    const int status = run(o);
    // std::cout is flushed at exit unchecked: flush (and check) it here, and close stdout so that
    // a failure reported only on close (e.g. NFS) is seen too.
    if (o.out_file.empty() && std::fclose(stdout) != 0)
      throw std::runtime_error(std::string("cannot close stdout: ") + std::strerror(errno));
    return status;
  } catch (const UsageError& e) {
    std::cerr << "plan_grid: " << e.what() << '\n' << usage_text;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "plan_grid: " << e.what() << '\n';
    return 2;
  } catch (...) {
    std::cerr << "plan_grid: unknown error\n";
    return 2;
  }
}
