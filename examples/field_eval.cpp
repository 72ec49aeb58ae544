// field_eval: evaluate the social field of a scenario.
//
//   field_eval SCENARIO.json < points.txt
//       prints, for each input line "x y" (metres), F(x, y) and then each f_i(x, y) in the
//       scenario's person order, space-separated, 17 significant digits.
//   field_eval SCENARIO.json --grid RES [--png out.png] [--pgm out] [--cutoff EPS]
//       rasterizes F on a grid of RES-metre cells (the scenario's "map", or the people and the
//       robot with a 2 m margin) and writes a PNG heat map with each person's boundaries B_p
//       (white) and B_i (cyan), and/or the ROS map_server pair out.pgm + out.yaml.
#include "common/number.hpp"
#include "common/scenario_json.hpp"

#include <proxemics/social.hpp>

#ifdef PROXEMICS_HAVE_STB
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using proxemics::examples::Scenario;
namespace social = proxemics::social;

// A wrong command line (the usage is printed with it).
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Options {
  std::string scenario;
  std::optional<double> grid;
  std::string png;
  std::string pgm;
  std::optional<double> cutoff;
};

const char* const kUsage =
    "usage: field_eval SCENARIO.json < points.txt\n"
    "       field_eval SCENARIO.json --grid RES [--png out.png] [--pgm out] [--cutoff EPS]\n";

double parse_number(const std::string& flag, const std::string& text) {
  if (const auto value = proxemics::examples::whole_number(text)) return *value;
  throw UsageError(flag + " expects a number (got '" + text + "')");
}

Options parse_args(int argc, char** argv) {
  Options o;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    const auto value = [&]() -> const std::string& {
      if (k + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++k];
    };
    if (a == "--grid")
      o.grid = parse_number(a, value());
    else if (a == "--png")
      o.png = value();
    else if (a == "--pgm")
      o.pgm = value();
    else if (a == "--cutoff")
      o.cutoff = parse_number(a, value());
    else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option '" + a + "'");
    else if (o.scenario.empty())
      o.scenario = a;
    else
      throw UsageError("more than one scenario file ('" + a + "')");
  }
  if (o.scenario.empty()) throw UsageError("no scenario file given");
  if (!o.grid && (!o.png.empty() || !o.pgm.empty() || o.cutoff))
    throw UsageError("--png, --pgm and --cutoff need --grid RES");
  if (o.grid && o.png.empty() && o.pgm.empty())
    throw UsageError("--grid needs --png FILE and/or --pgm BASENAME");
  return o;
}

int evaluate_points(const social::SocialField<double>& field) {
  std::string line;
  std::size_t line_number = 0;
  char buffer[32];
  while (std::getline(std::cin, line)) {
    ++line_number;
    std::istringstream in(line);
    double x = 0;
    double y = 0;
    std::string rest;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!(in >> x >> y) || (in >> rest))
      throw std::invalid_argument("input line " + std::to_string(line_number) +
                                  ": expected two numbers 'x y' (got '" + line + "')");
    const Eigen::Vector2d p(x, y);
    std::snprintf(buffer, sizeof buffer, "%.17g", field.cost(p));
    std::string out = buffer;
    for (std::size_t i = 0; i < field.size(); ++i) {
      std::snprintf(buffer, sizeof buffer, "%.17g", field.person_cost(i, p));
      out += ' ';
      out += buffer;
    }
    std::cout << out << '\n';
  }
  return 0;
}

social::Grid<double> scenario_grid(const Scenario& s, double resolution) {
  if (s.map) return social::Grid<double>::covering(s.map->origin, s.map->origin + s.map->size,
                                                   resolution);
  Eigen::Vector2d lo = s.robot;
  Eigen::Vector2d hi = s.robot;
  for (const auto& p : s.people) {
    lo = lo.cwiseMin(p.position);
    hi = hi.cwiseMax(p.position);
  }
  const Eigen::Vector2d margin(2.0, 2.0);
  return social::Grid<double>::covering(lo - margin, hi + margin, resolution);
}

#ifdef PROXEMICS_HAVE_STB
// A dark-to-bright heat colour for v in [0, 1] (black, purple, orange, pale yellow).
std::array<unsigned char, 3> heat(double v) {
  static const double stops[4][3] = {{0, 0, 4}, {120, 28, 109}, {237, 105, 37}, {252, 255, 164}};
  const double t = std::clamp(v, 0.0, 1.0) * 3.0;
  const int k = std::min(2, int(t));
  const double f = t - k;
  std::array<unsigned char, 3> rgb{};
  for (int c = 0; c < 3; ++c)
    rgb[std::size_t(c)] = static_cast<unsigned char>(
        std::lround(stops[k][c] + f * (stops[k + 1][c] - stops[k][c])));
  return rgb;
}

void write_png(const std::string& path, const social::SocialField<double>& field,
               const social::Grid<double>& grid, const social::GridArray<double>& map) {
  const int w = int(grid.cols);
  const int h = int(grid.rows);
  std::vector<unsigned char> rgb(std::size_t(w) * std::size_t(h) * 3);
  const double top = map.size() > 0 && map.maxCoeff() > 0 ? map.maxCoeff() : 1.0;
  const auto put = [&](int col, int row, std::array<unsigned char, 3> c) {
    if (col < 0 || row < 0 || col >= w || row >= h) return;
    const std::size_t k = (std::size_t(h - 1 - row) * std::size_t(w) + std::size_t(col)) * 3;
    std::copy(c.begin(), c.end(), rgb.begin() + std::ptrdiff_t(k));
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) put(c, r, heat(map(r, c) / top));
  const auto draw = [&](const std::vector<Eigen::Vector2d>& polygon,
                        std::array<unsigned char, 3> colour) {
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector2d a = (polygon[k] - grid.origin) / grid.resolution;
      const Eigen::Vector2d b = (polygon[(k + 1) % polygon.size()] - grid.origin) / grid.resolution;
      const int steps = std::max(1, int(std::ceil((b - a).lpNorm<Eigen::Infinity>())));
      for (int s = 0; s <= steps; ++s) {
        const Eigen::Vector2d q = a + (b - a) * (double(s) / steps);
        put(int(std::floor(q.x())), int(std::floor(q.y())), colour);
      }
    }
  };
  for (std::size_t i = 0; i < field.size(); ++i) {
    draw(social::private_area_boundary(field, i, 180), {255, 255, 255});
    draw(social::interaction_boundary(field, i, 180), {0, 220, 255});
  }
  if (stbi_write_png(path.c_str(), w, h, 3, rgb.data(), w * 3) == 0)
    throw std::runtime_error("cannot write '" + path + "'");
}
#endif

int rasterize(const Options& o, const Scenario& s, const social::SocialField<double>& field) {
  const social::Grid<double> grid = scenario_grid(s, *o.grid);
  social::RasterOptions<double> options;
  options.threads = 0;
  if (o.cutoff) {
    options.cutoff = true;
    options.cutoff_epsilon = *o.cutoff;
  }
  const social::GridArray<double> map = social::rasterize(field, grid, options);
  if (!o.pgm.empty()) social::write_ros_map(o.pgm, map, grid);
  if (!o.png.empty()) {
#ifdef PROXEMICS_HAVE_STB
    write_png(o.png, field, grid, map);
#else
    throw std::runtime_error("--png: this build has no stb_image_write (libstb-dev)");
#endif
  }
  std::printf("grid %ld x %ld cells of %g m, origin (%g, %g); max F %.17g\n",
              long(grid.rows), long(grid.cols), grid.resolution, grid.origin.x(),
              grid.origin.y(), map.size() > 0 ? map.maxCoeff() : 0.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_args(argc, argv);
    const Scenario s = proxemics::examples::load_scenario(o.scenario);
    const social::SocialField<double> field = proxemics::examples::make_field(s);
    return o.grid ? rasterize(o, s, field) : evaluate_points(field);
  } catch (const UsageError& e) {
    std::cerr << "field_eval: " << e.what() << '\n' << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "field_eval: " << e.what() << '\n';
    return 1;
  }
}
