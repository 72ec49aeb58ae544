#pragma once
/// @file
/// @brief A cost field sampled on a regular grid, bilinear between cell centres, and a CSV reader.

#include <proxemics/planning/trrt_settings.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <istream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::planning {

/// @brief A CostField over the plane from a grid of values.
///
/// Cell (k, j) (row k, column j) has its centre at (X0 + (j + 0.5)·R, Y0 + (k + 0.5)·R). The cost
/// is bilinear between centres and clamped at the border (constant beyond the outer centres). A
/// non-finite cell value (NaN, ±inf) propagates to the points around it, and the planner treats
/// those as invalid: NaN cells act as obstacles. The grid is shared between copies (immutable),
/// so copies are cheap and const calls are thread-safe.
class GridCostField {
 public:
  using Point = Eigen::Vector2d;

  /// @brief A field from `values` (rows along y, columns along x).
  /// @param values the cell values; at least one cell.
  /// @param resolution R, the cell size (distance units). > 0.
  /// @param origin (X0, Y0), the lower-left corner of the grid.
  GridCostField(Eigen::MatrixXd values, double resolution, const Point& origin = Point::Zero())
      : values_(std::make_shared<const Eigen::MatrixXd>(std::move(values))), resolution_(resolution), origin_(origin) {
    if (values_->size() == 0) throw std::invalid_argument("GridCostField: the grid has no cells");
    if (!(resolution_ > 0.0) || !std::isfinite(resolution_))
      throw std::invalid_argument("GridCostField: resolution must be finite and > 0");
    if (!origin_.allFinite()) throw std::invalid_argument("GridCostField: origin must be finite");
  }

  /// @brief The bilinearly interpolated cost at `p` (NaN if `p` is not finite).
  double cost(const Point& p) const {
    if (!p.allFinite()) return std::numeric_limits<double>::quiet_NaN();
    const Eigen::MatrixXd& v = *values_;
    double wj = 0.0;
    double wk = 0.0;
    const Eigen::Index j = cell_index((p.x() - origin_.x()) / resolution_ - 0.5, v.cols(), wj);
    const Eigen::Index k = cell_index((p.y() - origin_.y()) / resolution_ - 0.5, v.rows(), wk);
    const Eigen::Index j1 = std::min<Eigen::Index>(j + 1, v.cols() - 1);
    const Eigen::Index k1 = std::min<Eigen::Index>(k + 1, v.rows() - 1);
    // Skip zero weights so that a NaN cell does not spread beyond its neighbourhood.
    auto lerp = [](double a, double b, double t) { return t == 0.0 ? a : (t == 1.0 ? b : a + t * (b - a)); };
    return lerp(lerp(v(k, j), v(k, j1), wj), lerp(v(k1, j), v(k1, j1), wj), wk);
  }

  /// @brief The grid's extent: the space the planner may use.
  Box<2> bounds() const {
    return Box<2>{origin_, Point(origin_.x() + static_cast<double>(values_->cols()) * resolution_,
                                 origin_.y() + static_cast<double>(values_->rows()) * resolution_)};
  }
  double resolution() const noexcept { return resolution_; }
  const Point& origin() const noexcept { return origin_; }
  const Eigen::MatrixXd& values() const noexcept { return *values_; }

 private:
  // Lower cell index and weight of the upper neighbour for the continuous index u, clamped.
  static Eigen::Index cell_index(double u, Eigen::Index n, double& weight) {
    const double hi = static_cast<double>(n - 1);
    u = std::clamp(u, 0.0, hi);
    auto i = static_cast<Eigen::Index>(std::floor(u));
    if (i >= n - 1) i = std::max<Eigen::Index>(n - 2, 0);
    weight = n > 1 ? u - static_cast<double>(i) : 0.0;
    return i;
  }

  std::shared_ptr<const Eigen::MatrixXd> values_;
  double resolution_;
  Point origin_;
};

/// @brief Reads a grid of numbers separated by commas (or blanks), one grid row per line; row k
/// of the text is row k of the matrix (y grows with k). Empty lines and lines starting with '#'
/// are skipped; "nan" and "inf" are accepted.
/// @throws std::invalid_argument on a malformed number or rows of unequal length, naming the line.
inline Eigen::MatrixXd read_csv_grid(std::istream& in) {
  std::vector<std::vector<double>> rows;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::vector<double> row;
    std::string token;
    while (fields >> token) {
      if (row.empty() && token[0] == '#') break;
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size())
        throw std::invalid_argument("read_csv_grid: line " + std::to_string(line_number) + ": '" + token +
                                    "' is not a number");
      row.push_back(value);
    }
    if (row.empty()) continue;
    if (!rows.empty() && row.size() != rows.front().size())
      throw std::invalid_argument("read_csv_grid: line " + std::to_string(line_number) + " has " +
                                  std::to_string(row.size()) + " values, the first row " +
                                  std::to_string(rows.front().size()));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw std::invalid_argument("read_csv_grid: no values");
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.front().size()));
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (std::size_t j = 0; j < rows[k].size(); ++j)
      out(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = rows[k][j];
  return out;
}

}  // namespace proxemics::planning
