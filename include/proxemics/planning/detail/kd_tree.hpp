#pragma once
/// @file
/// @brief Nearest-neighbour structures for the planner's tree: an incremental k-d tree and a
/// linear scan (the reference, and the baseline in the benchmark).

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace proxemics::planning::detail {

/// @brief Exact nearest neighbour by scanning every point. Ties go to the smallest index.
/// @tparam Dim the dimension of the points.
template <int Dim>
class LinearNearest {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  /// @brief Adds a point; its index is the number of points before it.
  void insert(const Point& p) { points_.push_back(p); }
  /// @brief Index of the point nearest to `q` (Euclidean). @pre size() > 0.
  std::size_t nearest(const Point& q) const {
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d2 = (points_[i] - q).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    return best;
  }
  std::size_t size() const noexcept { return points_.size(); }
  const Point& point(std::size_t i) const { return points_[i]; }
  void clear() noexcept { points_.clear(); }
  void reserve(std::size_t n) { points_.reserve(n); }

 private:
  std::vector<Point> points_;
};

/// @brief Incremental exact nearest-neighbour search: the logarithmic method (Bentley & Saxe)
/// over static, balanced k-d trees.
///
/// Points go to a small buffer; when it is full, it is merged with the trees of sizes
/// B, 2B, 4B, … that are occupied into one new balanced tree. An RRT adds points in a spatially
/// coherent order, which degrades a naive incremental k-d tree; rebuilding balanced trees keeps
/// every query O(log² n) and insertion O(log² n) amortized. Results equal the linear scan
/// exactly (ties go to the smallest index). Const queries are safe for concurrent readers.
/// @tparam Dim the dimension of the points.
template <int Dim>
class KdTree {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  /// @brief Adds a point; its index is the number of points before it.
  void insert(const Point& p) {
    points_.push_back(p);
    buffer_.push_back(points_.size() - 1);
    if (buffer_.size() < bucket_size) return;
    // Merge the buffer and the occupied levels below the first empty one.
    std::vector<std::size_t> merged = std::move(buffer_);
    buffer_.clear();
    std::size_t level = 0;
    while (level < levels_.size() && !levels_[level].index.empty()) {
      merged.insert(merged.end(), levels_[level].index.begin(), levels_[level].index.end());
      levels_[level].index.clear();
      levels_[level].split.clear();
      ++level;
    }
    if (level == levels_.size()) levels_.emplace_back();
    build(levels_[level], std::move(merged));
  }

  /// @brief Index of the point nearest to `q` (Euclidean). @pre size() > 0.
  std::size_t nearest(const Point& q) const {
    Best best;
    for (std::size_t i : buffer_) consider(best, i, q);
    for (const Level& level : levels_) {
      if (!level.index.empty()) search(level, 0, level.index.size(), q, best);
    }
    return best.index;
  }

  std::size_t size() const noexcept { return points_.size(); }
  const Point& point(std::size_t i) const { return points_[i]; }
  void clear() noexcept {
    points_.clear();
    buffer_.clear();
    levels_.clear();
  }
  void reserve(std::size_t n) { points_.reserve(n); }

  /// Points kept in the unsorted buffer before a rebuild; ranges this small are scanned.
  static constexpr std::size_t bucket_size = 16;

 private:
  struct Level {
    std::vector<std::size_t> index;  // implicit tree: node of [lo, hi) at (lo + hi) / 2
    std::vector<int> split;          // split dimension of the node at that position
  };
  struct Best {
    std::size_t index = 0;
    double d2 = std::numeric_limits<double>::infinity();
  };

  void consider(Best& best, std::size_t i, const Point& q) const {
    const double d2 = (points_[i] - q).squaredNorm();
    if (d2 < best.d2 || (d2 == best.d2 && i < best.index)) {
      best.d2 = d2;
      best.index = i;
    }
  }

  void build(Level& level, std::vector<std::size_t> index) {
    level.index = std::move(index);
    level.split.assign(level.index.size(), 0);
    build_range(level, 0, level.index.size());
  }

  void build_range(Level& level, std::size_t lo, std::size_t hi) {
    if (hi - lo <= bucket_size) return;
    // Split on the dimension of largest spread, at the median.
    Point lower = points_[level.index[lo]];
    Point upper = lower;
    for (std::size_t k = lo + 1; k < hi; ++k) {
      lower = lower.cwiseMin(points_[level.index[k]]);
      upper = upper.cwiseMax(points_[level.index[k]]);
    }
    int dim = 0;
    (upper - lower).maxCoeff(&dim);
    const std::size_t mid = lo + (hi - lo) / 2;
    const auto first = level.index.begin();
    std::nth_element(first + static_cast<std::ptrdiff_t>(lo), first + static_cast<std::ptrdiff_t>(mid),
                     first + static_cast<std::ptrdiff_t>(hi), [&](std::size_t a, std::size_t b) {
                       return points_[a][dim] < points_[b][dim];
                     });
    level.split[mid] = dim;
    build_range(level, lo, mid);
    build_range(level, mid + 1, hi);
  }

  void search(const Level& level, std::size_t lo, std::size_t hi, const Point& q, Best& best) const {
    if (hi - lo <= bucket_size) {
      for (std::size_t k = lo; k < hi; ++k) consider(best, level.index[k], q);
      return;
    }
    const std::size_t mid = lo + (hi - lo) / 2;
    const std::size_t node = level.index[mid];
    const int dim = level.split[mid];
    consider(best, node, q);
    const double delta = q[dim] - points_[node][dim];
    // Left holds coordinates <= the split value, right >= it.
    if (delta < 0.0) {
      search(level, lo, mid, q, best);
      if (delta * delta <= best.d2) search(level, mid + 1, hi, q, best);
    } else {
      search(level, mid + 1, hi, q, best);
      if (delta * delta <= best.d2) search(level, lo, mid, q, best);
    }
  }

  std::vector<Point> points_;
  std::vector<std::size_t> buffer_;
  std::vector<Level> levels_;
};

}  // namespace proxemics::planning::detail
