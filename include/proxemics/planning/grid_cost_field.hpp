#pragma once
/// @file
/// @brief A cost field sampled on a regular grid, bilinear between cell centres (the readers of
/// CSV grids and occupancy maps are in proxemics/io/cost_grid.hpp).

#include <proxemics/planning/trrt_settings.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::planning {

/// @brief The storage of a grid: row-major, row k along y. The same type as
/// `social::GridArray<double>`, so that a rasterized social field moves into GridCostField
/// without a copy.
using GridValues = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// @brief A CostField over the plane from a grid of values.
///
/// Cell (k, j) (row k, column j) has its centre at (X0 + (j + 0.5)·R, Y0 + (k + 0.5)·R). The cost
/// is bilinear between centres and clamped at the border (constant beyond the outer centres). A
/// non-finite cell value (NaN, ±inf) propagates to the points around it, and the planner treats
/// those as invalid: NaN cells act as obstacles. The grid is shared between copies (immutable),
/// so copies are cheap and const calls are thread-safe.
///
/// A class template of nothing (`GridCostField` is `BasicGridCostField<>`), as GridObstacles, so
/// that a file including this header compiles the members it calls, not all of them
/// (docs/benchmarks.md, "A user's program").
template <class = void>
class BasicGridCostField {
 public:
  using Point = Eigen::Vector2d;

  /// @brief A field from `values` (rows along y, columns along x), taken over without a copy
  /// when moved in (e.g. `std::move` of what `social::rasterize` returns).
  /// @param values the cell values; at least one cell.
  /// @param resolution R, the cell size (distance units). > 0.
  /// @param origin (X0, Y0), the lower-left corner of the grid.
  /// @throws std::invalid_argument naming the argument.
  BasicGridCostField(GridValues values, double resolution, const Point& origin = Point::Zero())
      : values_(std::make_shared<const GridValues>(std::move(values))),
        resolution_(resolution),
        origin_(origin) {
    validate();
  }

  /// @brief A field from any Eigen matrix or array expression (copied into row-major storage).
  template <class Derived>
  BasicGridCostField(const Eigen::DenseBase<Derived>& values, double resolution,
                     const Point& origin = Point::Zero())
      : BasicGridCostField(GridValues(values.derived()), resolution, origin) {}

  /// @brief The bilinearly interpolated cost at `p` (NaN if `p` is not finite).
  double cost(const Point& p) const {
    if (!p.allFinite()) return std::numeric_limits<double>::quiet_NaN();
    const GridValues& v = *values_;
    double wj = 0.0;
    double wk = 0.0;
    const Eigen::Index j = cell_index((p.x() - origin_.x()) / resolution_ - 0.5, v.cols(), wj);
    const Eigen::Index k = cell_index((p.y() - origin_.y()) / resolution_ - 0.5, v.rows(), wk);
    const Eigen::Index j1 = std::min<Eigen::Index>(j + 1, v.cols() - 1);
    const Eigen::Index k1 = std::min<Eigen::Index>(k + 1, v.rows() - 1);
    // Skip zero weights so that a NaN cell does not spread beyond its neighbourhood.
    auto lerp = [](double a, double b, double t) {
      return t == 0.0 ? a : (t == 1.0 ? b : a + t * (b - a));
    };
    return lerp(lerp(v(k, j), v(k, j1), wj), lerp(v(k1, j), v(k1, j1), wj), wk);
  }

  /// @brief The grid's extent: the space the planner may use.
  Box<2> bounds() const {
    return Box<2>{origin_, Point(origin_.x() + static_cast<double>(values_->cols()) * resolution_,
                                 origin_.y() + static_cast<double>(values_->rows()) * resolution_)};
  }
  double resolution() const noexcept { return resolution_; }
  const Point& origin() const noexcept { return origin_; }
  const GridValues& values() const noexcept { return *values_; }

 private:
  void validate() const {
    const auto fail = [](const std::string& what) {
      throw std::invalid_argument("proxemics::planning::GridCostField: " + what);
    };
    if (values_->size() == 0)
      fail("the grid must have at least one cell, got " + std::to_string(values_->rows()) + " x " +
           std::to_string(values_->cols()));
    if (!(resolution_ > 0.0) || !std::isfinite(resolution_))
      fail("resolution must be finite and > 0, got " + std::to_string(resolution_));
    if (!origin_.allFinite())
      fail("origin must be finite, got (" + std::to_string(origin_.x()) + ", " +
           std::to_string(origin_.y()) + ")");
  }

  // Lower cell index and weight of the upper neighbour for the continuous index u, clamped.
  static Eigen::Index cell_index(double u, Eigen::Index n, double& weight) {
    const double hi = static_cast<double>(n - 1);
    u = std::clamp(u, 0.0, hi);
    auto i = static_cast<Eigen::Index>(std::floor(u));
    if (i >= n - 1) i = std::max<Eigen::Index>(n - 2, 0);
    weight = n > 1 ? u - static_cast<double>(i) : 0.0;
    return i;
  }

  std::shared_ptr<const GridValues> values_;
  double resolution_;
  Point origin_;
};

using GridCostField = BasicGridCostField<>;

/// @brief The obstacles of a GridCostField, as a ValidityChecker: a point is valid where the
/// field's cost is finite, so that non-finite (NaN) cells are obstacles along every edge, not
/// only at nodes.
///
/// The answer is exactly `std::isfinite(field.cost(p))` for finite grids of finite-range values
/// (a sum of finite values that overflows is not treated as an obstacle here). The construction
/// marks, once, every square between four cell centres that touches a non-finite cell, so that a
/// point inside a square costs one byte lookup instead of an interpolation; a grid without
/// non-finite cells answers true at once. Points on a centre line (a zero weight) or in the
/// clamped border band take the exact test. Copies share the marks. (`GridObstacles` is
/// `BasicGridObstacles<>`, a class template for the reason BasicGridCostField is.)
template <class Unused = void>
class BasicGridObstacles {
 public:
  using Field = BasicGridCostField<Unused>;
  /// @brief The obstacles of `field` (O(cells) once).
  explicit BasicGridObstacles(Field field) : field_(std::move(field)) {
    const GridValues& v = field_.values();
    const Eigen::Index rows = v.rows(), cols = v.cols();
    if (v.allFinite() || rows < 2 || cols < 2) {
      any_ = !v.allFinite();
      return;
    }
    any_ = true;
    auto blocked = std::make_shared<std::vector<unsigned char>>(
        static_cast<std::size_t>((rows - 1) * (cols - 1)));
    for (Eigen::Index k = 0; k + 1 < rows; ++k)
      for (Eigen::Index j = 0; j + 1 < cols; ++j)
        (*blocked)[static_cast<std::size_t>(k * (cols - 1) + j)] =
            std::isfinite(v(k, j)) && std::isfinite(v(k, j + 1)) && std::isfinite(v(k + 1, j)) &&
                    std::isfinite(v(k + 1, j + 1))
                ? 0
                : 1;
    blocked_ = std::move(blocked);
  }

  /// @brief True where the cost at `p` is finite.
  bool is_valid(const Eigen::Vector2d& p) const {
    if (!any_) return p.allFinite();
    if (blocked_) {
      // Continuous cell-centre coordinates, computed as cost() does; strictly inside a square
      // (both weights in (0, 1)), the interpolation reads its four cells: its mark decides.
      const double u = (p.x() - field_.origin().x()) / field_.resolution() - 0.5;
      const double w = (p.y() - field_.origin().y()) / field_.resolution() - 0.5;
      const auto cols = static_cast<double>(field_.values().cols() - 1);
      const auto rows = static_cast<double>(field_.values().rows() - 1);
      if (u > 0.0 && u < cols && w > 0.0 && w < rows) {
        const double fu = std::floor(u), fw = std::floor(w);
        if (fu != u && fw != w) return (*blocked_)[static_cast<std::size_t>(fw * cols + fu)] == 0;
      }
    }
    return std::isfinite(field_.cost(p));
  }

  const Field& field() const noexcept { return field_; }

 private:
  Field field_;
  bool any_ = false;                                           // some cell is not finite
  std::shared_ptr<const std::vector<unsigned char>> blocked_;  // per square, row-major
};

using GridObstacles = BasicGridObstacles<>;

}  // namespace proxemics::planning
