#pragma once
/// @file
/// @brief Cost grids from files, for planning::GridCostField: a CSV grid of numbers, and the
/// cost grid of a map_server occupancy map (proxemics/io/occupancy_map.hpp).

#include <proxemics/io/detail/text_file.hpp>
#include <proxemics/io/error.hpp>
#include <proxemics/io/occupancy_map.hpp>
#include <proxemics/planning/grid_cost_field.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <istream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::io {

/// @brief Reads a grid of numbers separated by commas (or blanks), one grid row per line; row k
/// of the text is row k of the grid (y grows with k). Empty lines and lines starting with '#'
/// are skipped; "nan" and "inf" are accepted (NaN cells are obstacles to the planner).
/// @param in the text. @param name the file name, for errors.
/// @param limits the largest grid accepted (checked as rows are read, before it is stored).
/// @throws Error with key "line L, column C" (a value that is not a number, too many values in
/// a row), "line L" (rows of unequal length, a grid above the limits, a read error) or none
/// (no values).
inline planning::GridValues read_csv_grid(std::istream& in, const std::string& name = "<csv>",
                                          const MapLimits& limits = {}) {
  std::vector<double> cells;
  std::size_t cols = 0;
  std::size_t rows = 0;
  std::string line;
  std::size_t line_number = 0;
  const auto fail = [&](std::size_t column, const std::string& reason) {
    throw Error(name, detail::place(line_number, column), reason);
  };
  while (std::getline(in, line)) {
    ++line_number;
    std::size_t count = 0;
    std::size_t at = 0;
    for (;;) {
      at = line.find_first_not_of(" \t\r,", at);
      if (at == std::string::npos) break;
      const std::size_t end = std::min(line.find_first_of(" \t\r,", at), line.size());
      const std::string token = line.substr(at, end - at);
      if (count == 0 && token[0] == '#') break;
      char* stop = nullptr;
      errno = 0;
      const double value = std::strtod(token.c_str(), &stop);
      if (stop != token.c_str() + token.size()) fail(at + 1, "'" + token + "' is not a number");
      if (errno == ERANGE) fail(at + 1, "'" + token + "' is out of the range of double");
      if (rows == 0 && count >= limits.max_side)
        fail(at + 1,
             "more than " + std::to_string(limits.max_side) + " values in a row (the limit)");
      cells.push_back(value);
      ++count;
      at = end;
    }
    if (count == 0) continue;
    if (rows == 0) cols = count;
    if (count != cols)
      fail(0, "has " + std::to_string(count) + " values, the first row " + std::to_string(cols));
    ++rows;
    if (rows > limits.max_side || rows * cols > limits.max_cells)
      fail(0, "the grid exceeds the limit of " + std::to_string(limits.max_side) + " rows and " +
                  std::to_string(limits.max_cells) + " cells");
  }
  if (in.bad()) fail(0, "read error");
  if (rows == 0) throw Error(name, "", "no values");
  planning::GridValues out(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  std::copy(cells.begin(), cells.end(), out.data());
  return out;
}

/// @brief Reads a CSV grid file (see read_csv_grid()); the file is read whole, at most the size
/// of `limits.max_cells` values of 24 characters. @throws Error naming the file (and the place).
inline planning::GridValues read_csv_grid_file(const std::string& path,
                                               const MapLimits& limits = {}) {
  std::istringstream in(detail::read_text(path, 24 * limits.max_cells + (std::size_t(1) << 20)));
  return read_csv_grid(in, path, limits);
}

/// @brief The cost field of an occupancy map: each cell costs its occupancy p, obstacles
/// (p > occupied_thresh) are NaN; the grid's origin is the map's (its yaw is not applied).
inline planning::GridCostField occupancy_cost_field(const OccupancyMap& map) {
  planning::GridValues values(static_cast<Eigen::Index>(map.rows()),
                              static_cast<Eigen::Index>(map.cols()));
  map.write_costs(values.data());
  return planning::GridCostField(std::move(values), map.metadata.resolution,
                                 Eigen::Vector2d(map.metadata.origin_x, map.metadata.origin_y));
}

}  // namespace proxemics::io
