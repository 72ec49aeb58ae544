#pragma once
/// @file
/// @brief Exporting a rasterized social map in the ROS map_server format (a binary PGM image and
/// its YAML description), with costs scaled to 0–254 as costmap_2d expects. Standard library only.
///
/// The mapping (docs/model.md): cost c = round(254 · clamp(F / F_lethal, 0, 1)) with F_lethal
/// the map maximum by default; pixel = 255 − c (dark = costly, negate 0). map_server reads
/// occupancy (255 − pixel)/255 = c/255; the YAML's `mode: scale`, free_thresh 0.002 and
/// occupied_thresh 0.994 make c = 0 free, c = 254 occupied (lethal in costmap_2d) and every c in
/// 1..253 a graded cost 1 + 98 (c/255 − 0.002)/0.992 of 100.

#include <proxemics/social/grid.hpp>

#include <Eigen/Core>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::social {

/// @brief How F is turned into costmap costs and how map_server is told to read them.
template <class T = double>
struct CostmapOptions {
  /// F at or above this value is lethal (cost 254); unset = the map maximum. > 0 if set.
  std::optional<T> lethal_value;
  double free_thresh = 0.002;      ///< map_server free_thresh (below 1/255: only cost 0 is free).
  double occupied_thresh = 0.994;  ///< map_server occupied_thresh (above 253/255: only 254).
};

/// @brief Costs 0–254, row-major in the layout of `values` (row 0 = lowest y):
/// round(254 · clamp(F / lethal_value, 0, 1)).
/// @throws std::invalid_argument if lethal_value ≤ 0 or not finite.
template <class Derived>
std::vector<std::uint8_t> costmap_costs(const Eigen::DenseBase<Derived>& values,
                                        typename Derived::Scalar lethal_value) {
  using T = typename Derived::Scalar;
  if (!(lethal_value > T(0)) || !detail::is_finite_value(lethal_value))
    detail::fail("costmap_costs", "'lethal_value' must be positive and finite", lethal_value);
  std::vector<std::uint8_t> costs;
  costs.reserve(static_cast<std::size_t>(values.size()));
  using std::lround;
  for (Eigen::Index r = 0; r < values.rows(); ++r)
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      const T ratio = values(r, c) / lethal_value;
      const T clamped = ratio > T(1) ? T(1) : (ratio > T(0) ? ratio : T(0));  // NaN → 0
      costs.push_back(static_cast<std::uint8_t>(lround(T(254) * clamped)));
    }
  return costs;
}

/// @brief A binary PGM (P5, maxval 255) of the costs: pixel = 255 − cost, the top image row
/// being the highest grid row (as map_server expects, origin at the lower-left pixel).
/// @param costs row-major, rows × cols, row 0 = lowest y.
/// @throws std::invalid_argument if costs.size() ≠ rows · cols.
inline std::string pgm_image(const std::vector<std::uint8_t>& costs, Eigen::Index rows,
                             Eigen::Index cols) {
  if (rows < 0 || cols < 0 || costs.size() != static_cast<std::size_t>(rows * cols))
    detail::fail("pgm_image",
                 "'costs' must hold rows x cols = " + std::to_string(rows) + " x " +
                     std::to_string(cols) + " values",
                 costs.size());
  std::string out = "P5\n" + std::to_string(cols) + " " + std::to_string(rows) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + costs.size());
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::size_t src = static_cast<std::size_t>((rows - 1 - r) * cols);
    const std::size_t dst = header + static_cast<std::size_t>(r * cols);
    for (Eigen::Index c = 0; c < cols; ++c)
      out[dst + static_cast<std::size_t>(c)] =
          static_cast<char>(255 - costs[src + static_cast<std::size_t>(c)]);
  }
  return out;
}

namespace detail {

// The shortest decimal that reads back as the same double (0.05, not 0.050000000000000003).
inline std::string shortest_decimal(double x) {
  for (int precision = 6; precision < 17; ++precision) {
    std::ostringstream os;
    os.precision(precision);
    os << x;
    if (std::stod(os.str()) == x) return os.str();
  }
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

}  // namespace detail

/// @brief The map_server YAML for an image of this grid: image, mode (scale), resolution,
/// origin [x, y, yaw = 0], negate (0), occupied_thresh, free_thresh.
template <class T>
std::string map_yaml(const std::string& image_file, const Grid<T>& grid,
                     const CostmapOptions<T>& options = {}) {
  using detail::shortest_decimal;
  return "image: " + image_file +
         "\nmode: scale\nresolution: " + shortest_decimal(double(grid.resolution)) + "\norigin: [" +
         shortest_decimal(double(grid.origin.x())) + ", " +
         shortest_decimal(double(grid.origin.y())) +
         ", 0.0]\nnegate: 0\noccupied_thresh: " + shortest_decimal(options.occupied_thresh) +
         "\nfree_thresh: " + shortest_decimal(options.free_thresh) + "\n";
}

/// @brief Writes `basename`.pgm and `basename`.yaml (map_server format) for a rasterized map.
/// @param values rows × cols as produced by rasterize() on `grid`.
/// @throws std::invalid_argument for a shape mismatch or a bad lethal value, std::runtime_error
///   if a file cannot be written.
template <class T>
void write_ros_map(const std::string& basename, const GridArray<T>& values, const Grid<T>& grid,
                   const CostmapOptions<T>& options = {}) {
  if (values.rows() != grid.rows || values.cols() != grid.cols)
    detail::fail("write_ros_map",
                 "'values' must have the grid's shape " + std::to_string(grid.rows) + " x " +
                     std::to_string(grid.cols),
                 std::to_string(values.rows()) + " x " + std::to_string(values.cols()));
  T lethal = T(1);
  if (options.lethal_value) {
    lethal = *options.lethal_value;
  } else if (values.size() > 0 && values.maxCoeff() > T(0)) {
    lethal = values.maxCoeff();
  }
  const std::string image = pgm_image(costmap_costs(values, lethal), grid.rows, grid.cols);
  const std::string pgm_path = basename + ".pgm";
  const std::string::size_type slash = pgm_path.find_last_of('/');
  const std::string image_name = slash == std::string::npos ? pgm_path : pgm_path.substr(slash + 1);
  const auto write = [](const std::string& path, const std::string& bytes) {
    errno = 0;
    std::ofstream file(path, std::ios::binary);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.close();  // a full disk shows only here, when the buffer is written out
    if (!file)
      throw std::runtime_error(proxemics::detail::error_message(
          "social", "write_ros_map",
          "cannot write '" + path + "': " + (errno ? std::strerror(errno) : "write error")));
  };
  write(pgm_path, image);
  write(basename + ".yaml", map_yaml(image_name, grid, options));
}

}  // namespace proxemics::social
