// field_eval: evaluate the social field of a scenario.
//
//   field_eval SCENARIO.json < points.txt
//       prints, for each input line "x y" (metres), F(x, y) and then each f_i(x, y) in the
//       scenario's person order, space-separated, 17 significant digits.
//   field_eval SCENARIO.json --grid RES [--png out.png] [--pgm out] [--cutoff EPS]
//       rasterizes F on a grid of RES-metre cells (the scenario's "map", or the people and the
//       robot with a 2 m margin) and writes a PNG heat map with each person's boundaries B_p
//       (white) and B_i (cyan), and/or the ROS map_server pair out.pgm + out.yaml.
#include <proxemics/io/scenario_json.hpp>
#include <proxemics/social.hpp>

#include "common/cli.hpp"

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

using Scenario = proxemics::io::Scene;
namespace social = proxemics::social;

namespace cli = proxemics::examples::cli;

struct Options {
  std::string scenario;
  std::optional<double> grid;
  std::string png;
  std::string pgm;
  std::optional<double> cutoff;
};

const cli::Program program{
    "field_eval",
    "usage: field_eval SCENARIO.json < points.txt\n"
    "       field_eval SCENARIO.json --grid RES [--png out.png] [--pgm out] [--cutoff EPS]\n",
    "  SCENARIO.json  field, robot and people (docs/formats.md)\n"
    "  stdin          lines \"x y\" (metres): prints F(x, y) and each f_i(x, y)\n"
    "  --grid RES     rasterize F on cells of RES metres, in (0, 1000]; at most 25000000 cells\n"
    "  --png FILE     write a heat map with each person's B_p (white) and B_i (cyan)\n"
    "  --pgm BASE     write the map_server pair BASE.pgm + BASE.yaml\n"
    "  --cutoff EPS   skip a person's term where it is below EPS, in [0, 1)\n"
    "  --help, -h     this text\n"};

// At most this many raster cells (8 bytes each, plus 3 per PNG pixel).
constexpr double max_cells = 25e6;

Options parse_args(int argc, char** argv) {
  Options o;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--grid"))
      o.grid = args.number_above(0.0, 1000.0);
    else if (args.is("--png"))
      o.png = args.text();
    else if (args.is("--pgm"))
      o.pgm = args.text();
    else if (args.is("--cutoff")) {
      o.cutoff = args.number(0.0, 1.0);
      if (*o.cutoff >= 1.0) throw cli::UsageError("--cutoff", "must be below 1");
    } else if (args.positional() && o.scenario.empty())
      o.scenario = args.current();
    else if (args.positional())
      throw cli::UsageError("", "more than one scenario file ('" + args.current() + "')");
    else
      args.unknown();
  }
  if (o.scenario.empty()) throw cli::UsageError("", "no scenario file given");
  if (!o.grid && (!o.png.empty() || !o.pgm.empty() || o.cutoff))
    throw cli::UsageError("", "--png, --pgm and --cutoff need --grid RES");
  if (o.grid && o.png.empty() && o.pgm.empty())
    throw cli::UsageError("--grid", "needs --png FILE and/or --pgm BASENAME");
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
    if (!(in >> x >> y) || (in >> rest) || !std::isfinite(x) || !std::isfinite(y))
      throw std::invalid_argument("stdin:" + std::to_string(line_number) +
                                  ": expected two finite numbers 'x y' (got '" + line + "')");
    const Eigen::Vector2d p(x, y);
    std::string out;
    const auto put = [&](double v, const char* what) {
      if (!std::isfinite(v))
        throw std::runtime_error(
            "stdin:" + std::to_string(line_number) + ": " + what +
            " is not finite at this point (the scenario's values are too large)");
      std::snprintf(buffer, sizeof buffer, "%.17g", v);
      out += buffer;
    };
    put(field.cost(p), "F");
    for (std::size_t i = 0; i < field.size(); ++i) {
      out += ' ';
      put(field.person_cost(i, p), "f_i");
    }
    std::cout << out << '\n';
  }
  cli::check_stdin();
  return 0;
}

// The box the raster covers: the scenario's "map", or the people and the robot with a 2 m margin;
// refused before anything is allocated if it would take more than max_cells cells of `resolution`.
social::Grid<double> scenario_grid(const Scenario& s, double resolution) {
  Eigen::Vector2d lo = s.robot;
  Eigen::Vector2d hi = s.robot;
  if (s.map) {
    lo = s.map->origin;
    hi = s.map->origin + s.map->size;
  } else {
    for (const auto& p : s.people) {
      lo = lo.cwiseMin(p.position);
      hi = hi.cwiseMax(p.position);
    }
    lo -= Eigen::Vector2d(2.0, 2.0);
    hi += Eigen::Vector2d(2.0, 2.0);
  }
  const Eigen::Vector2d size = hi - lo;
  if (!size.allFinite()) throw std::invalid_argument(s.file + ": the map's extent is not finite");
  const double cells = std::ceil(size.x() / resolution) * std::ceil(size.y() / resolution);
  if (!(cells <= max_cells)) {
    char what[200];
    std::snprintf(what, sizeof what,
                  "'%g' gives %.3g cells over %g m x %g m, more than the limit of %.0f", resolution,
                  cells, size.x(), size.y(), max_cells);
    throw cli::UsageError("--grid", what);
  }
  return social::Grid<double>::covering(lo, hi, resolution);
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
    rgb[std::size_t(c)] =
        static_cast<unsigned char>(std::lround(stops[k][c] + f * (stops[k + 1][c] - stops[k][c])));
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
  // Encoded in memory, then written with every step checked (stbi_write_png ignores fwrite errors).
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (stbi_write_png_to_func(append, &png, w, h, 3, rgb.data(), w * 3) == 0)
    throw std::runtime_error("cannot encode the PNG image for " + path);
  cli::write_file(
      path,
      [&](std::ostream& out) { out.write(png.data(), static_cast<std::streamsize>(png.size())); },
      std::ios::binary);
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
  if (!map.allFinite())
    throw std::runtime_error(s.file +
                             ": F is not finite on the grid (the scenario's values are too large)");
  if (!o.pgm.empty()) social::write_ros_map(o.pgm, map, grid);
  if (!o.png.empty()) {
#ifdef PROXEMICS_HAVE_STB
    write_png(o.png, field, grid, map);
#else
    throw std::runtime_error("--png: this build has no stb_image_write (libstb-dev)");
#endif
  }
  std::printf("grid %ld x %ld cells of %g m, origin (%g, %g); max F %.17g\n", long(grid.rows),
              long(grid.cols), grid.resolution, grid.origin.x(), grid.origin.y(),
              map.size() > 0 ? map.maxCoeff() : 0.0);
  return 0;
}

int evaluate(int argc, char** argv) {
  const Options o = parse_args(argc, argv);
  const Scenario s = proxemics::io::read_scene(o.scenario);
  const social::SocialField<double> field = proxemics::io::social_field(s);
  return o.grid ? rasterize(o, s, field) : evaluate_points(field);
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return evaluate(argc, argv); });
}
