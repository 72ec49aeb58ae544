// plan_grid: T-RRT (or BiT-RRT) over a cost grid given as CSV, or over a ROS map_server map.
//
//   plan_grid --cost GRID.csv --resolution R --origin X0 Y0 --start XS YS --goal XG YG
//             [--goal-tolerance T] [--step D] [--seed S] [--max-time SEC] [--max-iterations N]
//             [--planner trrt|bitrrt]
//   plan_grid --map MAP.yaml --start XS YS --goal XG YG [...]
//
// CSV: row k holds the cells centred at y = Y0 + (k + 0.5) R, column j those at x = X0 + (j + 0.5) R;
// the cost is bilinear between centres, clamped at the border; the grid's extent bounds the space;
// "nan" cells are obstacles. Map: the YAML keys image, resolution, origin, negate, occupied_thresh,
// free_thresh are read; a pixel v (0..maxval) has occupancy p = (maxval − v)/maxval (v/maxval if
// negate: 1); p > occupied_thresh is an obstacle, every other cell costs p (free cells, p <
// free_thresh, cost little; unknown grey cells cost more). The image's bottom row is y = origin y.
// Output: the path as lines "x y", then
//   summary solved=0|1 time_ms=… iterations=… nodes=… length=… mechanical_work=… integral_cost=… max_cost=…
// Defaults: step = 5 R, goal tolerance = step. Exit status 0 if solved, 1 if not, 2 on bad input.

#include <proxemics/planning.hpp>

#include "common/number.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using proxemics::planning::GridCostField;
using Point = Eigen::Vector2d;

struct Options {
  std::string cost_file;
  std::string map_file;
  std::optional<double> resolution;
  Point origin = Point::Zero();
  bool have_origin = false;
  std::optional<Point> start;
  std::optional<Point> goal;
  std::optional<double> tolerance;
  std::optional<double> step;
  std::uint64_t seed = 0;
  double max_time = 10.0;
  std::size_t max_iterations = 1000000;
  std::string planner = "trrt";
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "plan_grid: " << why << "\n"
            << "usage: plan_grid (--cost GRID.csv --resolution R --origin X0 Y0 | --map MAP.yaml)\n"
            << "                 --start XS YS --goal XG YG [--goal-tolerance T] [--step D] [--seed S]\n"
            << "                 [--max-time SEC] [--max-iterations N] [--planner trrt|bitrrt]\n";
  std::exit(2);
}

double number(const char* text, const std::string& option) {
  if (const auto v = proxemics::examples::whole_number(text)) return *v;
  usage(option + ": '" + text + "' is not a finite number");
}

unsigned long long count(const char* text, const std::string& option) {
  if (const auto v = proxemics::examples::whole_count(text)) return *v;
  usage(option + ": '" + text + "' is not a non-negative integer");
}

Options parse(int argc, char** argv) {
  Options o;
  auto need = [&](int& i, int n, const std::string& option) {
    if (i + n >= argc) usage(option + " needs " + std::to_string(n) + " value(s)");
    int first = i + 1;
    i += n;
    return first;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cost") {
      o.cost_file = argv[need(i, 1, a)];
    } else if (a == "--map") {
      o.map_file = argv[need(i, 1, a)];
    } else if (a == "--resolution") {
      o.resolution = number(argv[need(i, 1, a)], a);
    } else if (a == "--origin") {
      const int k = need(i, 2, a);
      o.origin = Point(number(argv[k], a), number(argv[k + 1], a));
      o.have_origin = true;
    } else if (a == "--start" || a == "--goal") {
      const int k = need(i, 2, a);
      (a == "--start" ? o.start : o.goal) = Point(number(argv[k], a), number(argv[k + 1], a));
    } else if (a == "--goal-tolerance") {
      o.tolerance = number(argv[need(i, 1, a)], a);
    } else if (a == "--step") {
      o.step = number(argv[need(i, 1, a)], a);
    } else if (a == "--seed") {
      o.seed = count(argv[need(i, 1, a)], a);
    } else if (a == "--max-time") {
      o.max_time = number(argv[need(i, 1, a)], a);
    } else if (a == "--max-iterations") {
      o.max_iterations = static_cast<std::size_t>(count(argv[need(i, 1, a)], a));
    } else if (a == "--planner") {
      o.planner = argv[need(i, 1, a)];
      if (o.planner != "trrt" && o.planner != "bitrrt") usage("--planner must be trrt or bitrrt");
    } else {
      usage("unknown argument '" + a + "'");
    }
  }
  if (o.cost_file.empty() == o.map_file.empty()) usage("give exactly one of --cost and --map");
  if (!o.cost_file.empty() && (!o.resolution || !o.have_origin)) usage("--cost needs --resolution and --origin");
  if (!o.start || !o.goal) usage("--start and --goal are required");
  return o;
}

// ---- ROS map_server maps: a YAML file with simple "key: value" lines and a PGM image.
std::map<std::string, std::string> read_simple_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t\r\"'");
      const auto e = s.find_last_not_of(" \t\r\"'");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    out[trim(line.substr(0, colon))] = trim(line.substr(colon + 1));
  }
  return out;
}

// PGM (P2 text or P5 binary) as a matrix of pixel values, top image row first; maxval in `maxval`.
Eigen::MatrixXd read_pgm(const std::string& path, double& maxval) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  auto next_token = [&]() {
    std::string t;
    while (in >> t) {
      if (t[0] != '#') return t;
      std::string rest;
      std::getline(in, rest);
    }
    throw std::runtime_error(path + ": truncated PGM header");
  };
  // A header or pixel value (a non-negative integer, at most `max`), or a clear error naming
  // the file.
  auto next_count = [&](const char* what, unsigned long long max) {
    const std::string t = next_token();
    if (const auto v = proxemics::examples::whole_count(t, max)) return static_cast<long>(*v);
    throw std::runtime_error(path + ": the PGM " + what + " '" + t + "' is not an integer from 0 to " +
                             std::to_string(max));
  };
  const std::string magic = next_token();
  if (magic != "P5" && magic != "P2") throw std::runtime_error(path + ": not a PGM image (P2/P5)");
  const long width = next_count("width", 100000);
  const long height = next_count("height", 100000);
  const long max_value = next_count("maximum value", 65535);
  if (width < 1 || height < 1 || max_value < 1) throw std::runtime_error(path + ": bad PGM size");
  maxval = static_cast<double>(max_value);
  Eigen::MatrixXd img(height, width);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    const int bytes = maxval > 255 ? 2 : 1;
    for (long r = 0; r < height; ++r)
      for (long c = 0; c < width; ++c) {
        int v = in.get();
        if (bytes == 2) v = (v << 8) | in.get();
        if (!in) throw std::runtime_error(path + ": truncated PGM data");
        img(r, c) = v;
      }
  } else {
    for (long r = 0; r < height; ++r)
      for (long c = 0; c < width; ++c) img(r, c) = static_cast<double>(next_count("pixel", 65535));
  }
  return img;
}

GridCostField load_map(const std::string& yaml_path) {
  const auto keys = read_simple_yaml(yaml_path);
  auto get = [&](const std::string& k, const std::string& fallback) {
    const auto it = keys.find(k);
    if (it != keys.end()) return it->second;
    if (fallback.empty()) throw std::runtime_error(yaml_path + ": missing key '" + k + "'");
    return fallback;
  };
  auto get_number = [&](const std::string& k, const std::string& fallback) {
    const std::string text = get(k, fallback);
    if (const auto v = proxemics::examples::whole_number(text)) return *v;
    throw std::runtime_error(yaml_path + ": '" + k + "' is not a finite number: '" + text + "'");
  };
  std::string image = get("image", "");
  if (image[0] != '/') {
    const auto slash = yaml_path.find_last_of('/');
    if (slash != std::string::npos) image = yaml_path.substr(0, slash + 1) + image;
  }
  const double resolution = get_number("resolution", "");
  std::string origin_text = get("origin", "");
  for (char& ch : origin_text)
    if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
  std::istringstream origin_in(origin_text);
  double ox = 0.0, oy = 0.0, yaw = 0.0;
  if (!(origin_in >> ox >> oy)) throw std::runtime_error(yaml_path + ": origin must be [x, y, yaw]");
  origin_in >> yaw;
  if (yaw != 0.0) std::cerr << "plan_grid: warning: origin yaw " << yaw << " is ignored\n";
  const bool negate = get_number("negate", "0") != 0.0;
  const double occupied = get_number("occupied_thresh", "0.65");
  double maxval = 255.0;
  const Eigen::MatrixXd img = read_pgm(image, maxval);
  Eigen::MatrixXd cost(img.rows(), img.cols());
  for (Eigen::Index k = 0; k < img.rows(); ++k)
    for (Eigen::Index j = 0; j < img.cols(); ++j) {
      const double v = img(img.rows() - 1 - k, j);  // grid row 0 is the image's bottom row
      const double p = negate ? v / maxval : (maxval - v) / maxval;
      cost(k, j) = p > occupied ? std::numeric_limits<double>::quiet_NaN() : p;
    }
  return GridCostField(cost, resolution, Point(ox, oy));
}

GridCostField load_csv(const Options& o) {
  std::ifstream in(o.cost_file);
  if (!in) throw std::runtime_error("cannot open " + o.cost_file);
  return GridCostField(proxemics::planning::read_csv_grid(in), *o.resolution, o.origin);
}

// Cells with a non-finite cost (obstacles) are checked along every edge, not only at nodes.
struct FiniteCost {
  GridCostField field;
  bool is_valid(const Point& p) const { return std::isfinite(field.cost(p)); }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace proxemics::planning;
  const Options o = parse(argc, argv);
  try {
    const GridCostField field = o.map_file.empty() ? load_csv(o) : load_map(o.map_file);
    const double r = field.resolution();
    TrrtSettings s;
    s.step = o.step.value_or(5.0 * r);
    s.goal_tolerance = o.tolerance.value_or(s.step);
    s.seed = o.seed;
    s.max_time = o.max_time;
    s.max_iterations = o.max_iterations;
    s.collision_resolution = r / 4.0;
    const FiniteCost obstacles{field};
    PlanResult<2> result;
    if (o.planner == "bitrrt")
      result = BiTrrt(field, field.bounds(), s, obstacles).solve(*o.start, *o.goal);
    else
      result = Trrt(field, field.bounds(), s, obstacles).solve(*o.start, *o.goal);
    for (const Point& p : result.path) std::cout << p.x() << ' ' << p.y() << '\n';
    const PathCosts c = evaluate_path(field, result.path, PathCostSettings{r / 4.0, 1e-5});
    std::cout << "summary solved=" << (result.solved() ? 1 : 0) << " time_ms=" << result.stats.time_seconds * 1e3
              << " iterations=" << result.stats.iterations << " nodes=" << result.stats.nodes
              << " length=" << c.length << " mechanical_work=" << c.mechanical_work
              << " integral_cost=" << c.integral_cost << " max_cost=" << c.max_cost << '\n';
    if (!result.solved()) std::cerr << "plan_grid: " << to_string(result.status) << ": " << result.reason << '\n';
    return result.solved() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "plan_grid: " << e.what() << '\n';
    return 2;
  }
}
