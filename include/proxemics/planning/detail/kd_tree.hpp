#pragma once
/// @file
/// @brief Nearest-neighbour structures for the planner's tree: an incremental k-d tree and a
/// linear scan (the reference, and the baseline in the benchmark).

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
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

/// @brief Incremental exact nearest-neighbour search: a bucketed k-d tree kept balanced by
/// partial rebuilds (the scapegoat rule of Galperin & Rivest applied to k-d trees).
///
/// A point goes down to its leaf bucket; a full bucket splits at its median along its widest
/// dimension. An RRT adds points in a spatially coherent order (the frontier keeps growing in the
/// same cells), which would make such a tree deep; so when an insertion lands deeper than
/// 2·⌈log₂(n / bucket_size + 1)⌉ + 4, the highest subtree on its path whose larger child holds
/// more than 3/4 of its points is rebuilt balanced. Queries are one descent with backtracking,
/// pruned by each node's exact bounding box, so a sample far from a small tree costs a few box
/// tests; they allocate nothing. The boxes alone decide pruning, so results equal the linear scan
/// exactly whatever the shape (ties go to the smallest index). Const queries are safe for
/// concurrent readers.
/// @tparam Dim the dimension of the points.
/// @tparam Wide the bucket layout: false (the planner's) scans buckets of 32 points and finds the
/// minimum's slot by an early-exit loop, which suits SSE2; true scans buckets of 64 through a
/// 64-bit comparison mask, which pays off only where the compiler may use AVX2 (compare
/// trrt_growth's BM_NearestKdTree and BM_NearestKdTreeWide). A template parameter, not a macro
/// on the instruction set, so that translation units compiled with different flags agree on
/// every definition.
template <int Dim, bool Wide = false>
class KdTree {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  /// @brief Adds a point; its index is the number of points before it.
  void insert(const Point& p) {
    const std::size_t id = points_.size();
    points_.push_back(p);
    if (root_ == none) {
      scratch_.assign(1, Entry{p, id});
      root_ = build(0, 1, none);
      return;
    }
    path_.clear();
    std::uint32_t n = root_;
    for (;;) {
      path_.push_back(n);
      Node& node = nodes_[n];
      grow(node.lower, node.upper, p);
      ++node.count;
      if (node.leaf != none) break;
      n = p[node.dim] < node.split ? node.left : node.right;
    }
    Leaf& leaf = leaves_[nodes_[n].leaf];
    leaf.set(leaf.size, p, id);
    if (++leaf.size == bucket_size) split_leaf(n);
    if (path_.size() > max_depth()) rebalance();
  }

  /// @brief Index of the point nearest to `q` (Euclidean). @pre size() > 0.
  std::size_t nearest(const Point& q) const {
    std::size_t best_index = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    // Subtrees left for later, with the squared distance to their box. The depth stays below
    // max_depth() or below log_{4/3} n where every node is balanced: under 256 for any n < 2^48.
    struct Pending {
      std::uint32_t node;
      double bound;
    };
    Pending stack[256];
    std::size_t top = 0;
    std::uint32_t n = root_;
    double bound = n == none ? best_d2 : box_distance(nodes_[n], q);
    for (;;) {
      if (n != none && bound <= best_d2) {  // ties included: a smaller index may lie that far
        const Node& node = nodes_[n];
        if (node.leaf != none) {
          scan_leaf(leaves_[node.leaf], q, best_index, best_d2);
        } else {
          // Nearer box first; the other waits.
          const double left = box_distance(nodes_[node.left], q);
          const double right = box_distance(nodes_[node.right], q);
          const bool left_first = left <= right;
          stack[top++] = Pending{left_first ? node.right : node.left, left_first ? right : left};
          n = left_first ? node.left : node.right;
          bound = left_first ? left : right;
          continue;
        }
      }
      if (top == 0) return best_index;
      --top;
      n = stack[top].node;
      bound = stack[top].bound;
    }
  }

  std::size_t size() const noexcept { return points_.size(); }
  const Point& point(std::size_t i) const { return points_[i]; }
  /// @brief Nodes on the longest root-to-leaf path (0 when empty, 1 for a single leaf).
  std::size_t height() const { return root_ == none ? 0 : height(root_); }
  void clear() noexcept {
    points_.clear();
    nodes_.clear();
    leaves_.clear();
    free_nodes_.clear();
    free_leaves_.clear();
    root_ = none;
  }
  /// @brief Reserves room for `n` points (and their nodes), so that growing to that size
  /// allocates nothing.
  void reserve(std::size_t n) {
    points_.reserve(n);
    nodes_.reserve(2 * (n / (bucket_size / 2)) + 1);
    leaves_.reserve(n / (bucket_size / 2) + 1);
  }

  /// Slots of a leaf bucket; a bucket splits when it is full, and rebuilt subtrees fill buckets
  /// to half. Buckets are scanned in one vectorized pass: with AVX2's wide vectors (and masks) a
  /// 64-point scan costs little and saves tree levels, with SSE2 32 points do better.
  static constexpr std::size_t bucket_size = Wide ? 64 : 32;
  static constexpr std::size_t leaf_capacity = bucket_size;

 private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  struct Node {
    Point lower, upper;       // exact bounding box of the points below
    std::uint32_t count = 0;  // points below
    std::uint32_t left = none, right = none;
    std::uint32_t leaf = none;  // bucket of a leaf node; none for an inner node
    int dim = 0;                // inner node: p[dim] < split goes left
    double split = 0.0;
  };
  // A bucket, coordinates by dimension so that the distance pass vectorizes; the slots past
  // `size` hold +infinity.
  struct Leaf {
    std::array<std::array<double, leaf_capacity>, static_cast<std::size_t>(Dim)> coords;
    std::array<std::size_t, leaf_capacity> ids;
    std::size_t size = 0;
    Leaf() {
      for (auto& c : coords) c.fill(std::numeric_limits<double>::infinity());
    }
    Point point(std::size_t k) const {
      Point p;
      for (int i = 0; i < Dim; ++i) p[i] = coords[static_cast<std::size_t>(i)][k];
      return p;
    }
    void set(std::size_t k, const Point& p, std::size_t id) {
      for (int i = 0; i < Dim; ++i) coords[static_cast<std::size_t>(i)][k] = p[i];
      ids[k] = id;
    }
    void reset() {
      for (auto& c : coords) c.fill(std::numeric_limits<double>::infinity());
      size = 0;
    }
  };
  struct Entry {
    Point point;
    std::size_t id;
  };

  // The smallest entry: Eigen's reduction stays in vector registers (a running minimum is a
  // serial chain; a hand-written halving loop GCC 12 either left unrolled through memory or
  // scalarized, twice as slow).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored \
    "-Wmaybe-uninitialized"  // GCC 12's AVX-512 intrinsics (_mm512_undefined_pd)
#endif
  template <std::size_t N>
  static double smallest(const std::array<double, N>& v) {
    return Eigen::Map<const Eigen::Array<double, static_cast<int>(N), 1>>(v.data()).minCoeff();
  }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

  // Slots [0, N) of a bucket (empty ones sit at infinity) in a branch-free pass, then the first
  // slot at the minimum: slots are in id order, so it holds the smallest index among the
  // bucket's ties; across buckets the smaller index wins a tie.
  static void scan_leaf(const Leaf& leaf, const Point& q, std::size_t& best_index,
                        double& best_d2) {
    constexpr std::size_t N = leaf_capacity;
    std::array<double, N> d2{};
    for (int i = 0; i < Dim; ++i)
      for (std::size_t k = 0; k < N; ++k) {
        const double delta = leaf.coords[static_cast<std::size_t>(i)][k] - q[i];
        d2[k] += delta * delta;
      }
    const double nearest_d2 = smallest(d2);
    if (!(nearest_d2 <= best_d2)) return;  // also for NaN
    const std::size_t k = first_equal(d2, nearest_d2);
    if (k < N && (nearest_d2 < best_d2 || leaf.ids[k] < best_index)) {
      best_index = leaf.ids[k];
      best_d2 = nearest_d2;
    }
  }

  // The first slot holding `value` (N if none). Wide: the comparisons vectorize into a bit
  // mask with AVX2 (an early exit after the vectorized pass stalls on reading back the
  // just-stored distances); without AVX2 the mask is scalar code, slower than an early exit.
  template <std::size_t N>
  static std::size_t first_equal(const std::array<double, N>& v, double value) {
    if constexpr (Wide) {
      static_assert(N <= 64, "the mask is 64 bits");
      std::uint64_t mask = 0;
      for (std::size_t k = 0; k < N; ++k) mask |= static_cast<std::uint64_t>(v[k] == value) << k;
      if (mask == 0) return N;
#if defined(__GNUC__) || defined(__clang__)
      return static_cast<std::size_t>(__builtin_ctzll(mask));
#else
      std::size_t first = 0;  // the lowest set bit
      for (; (mask & 1u) == 0; mask >>= 1) ++first;
      return first;
#endif
    } else {
      std::size_t k = 0;
      while (k < N && v[k] != value) ++k;
      return k;
    }
  }

  std::size_t height(std::uint32_t n) const {
    const Node& node = nodes_[n];
    return node.leaf != none ? 1 : 1 + std::max(height(node.left), height(node.right));
  }

  // Eigen's packet form: a coordinate loop (what grow() and widest() are, for less to
  // instantiate) made the planner's queries some 8 % slower here.
  static double box_distance(const Node& node, const Point& q) {
    return (node.lower - q).cwiseMax(q - node.upper).cwiseMax(0.0).squaredNorm();
  }

  // Extends the box [lower, upper] to hold p: a loop over the coordinates, the same values as
  // Eigen's cwiseMin/cwiseMax with less for the compiler to instantiate in every program.
  static void grow(Point& lower, Point& upper, const Point& p) {
    for (int i = 0; i < Dim; ++i) {
      lower[i] = std::min(lower[i], p[i]);
      upper[i] = std::max(upper[i], p[i]);
    }
  }

  // The dimension of the box's largest extent (the first of equal ones).
  static int widest(const Point& lower, const Point& upper) {
    int dim = 0;
    for (int i = 1; i < Dim; ++i)
      if (upper[i] - lower[i] > upper[dim] - lower[dim]) dim = i;
    return dim;
  }

  // 2·⌈log₂(n / bucket_size + 1)⌉ + 4, in integers (every insertion asks).
  std::size_t max_depth() const {
    std::size_t bits = 0;
    for (std::size_t m = points_.size() / bucket_size; m > 0; m >>= 1) ++bits;
    return 2 * bits + 4;
  }

  // The insertion went too deep: rebuild the highest unbalanced subtree on its path.
  void rebalance() {
    for (const std::uint32_t n : path_) {
      const Node& node = nodes_[n];
      if (node.leaf != none) return;
      const std::uint32_t larger = std::max(nodes_[node.left].count, nodes_[node.right].count);
      if (4 * static_cast<std::uint64_t>(larger) > 3 * static_cast<std::uint64_t>(node.count)) {
        rebuild(n);
        return;
      }
    }
  }

  // Splits the full leaf `n` in two at the middle of its widest dimension, each half keeping
  // the slots' id order (so no sort, unlike rebuild(), which a split would otherwise be). A
  // bucket of identical points (left half empty) takes the general rebuild.
  void split_leaf(std::uint32_t n) {
    const std::uint32_t old_leaf = nodes_[n].leaf;
    const int dim = widest(nodes_[n].lower, nodes_[n].upper);
    const auto& axis = leaves_[old_leaf].coords[static_cast<std::size_t>(dim)];
    // The middle of the box, not the median: no selection, and both halves are non-empty
    // unless every point has the same coordinate; the scapegoat rebuilds bound the depth.
    const double split = 0.5 * nodes_[n].lower[dim] + 0.5 * nodes_[n].upper[dim];  // no overflow
    std::size_t left_count = 0;
    const std::size_t full_size = leaves_[old_leaf].size;
    for (std::size_t k = 0; k < full_size; ++k) left_count += axis[k] < split ? 1 : 0;
    if (left_count == 0) {
      rebuild(n);
      return;
    }
    const Leaf full = leaves_[old_leaf];
    free_leaves_.push_back(old_leaf);
    std::uint32_t children[2], buckets[2];
    for (std::size_t side = 0; side < 2; ++side) {
      children[side] = allocate(nodes_, free_nodes_);
      buckets[side] = allocate(leaves_, free_leaves_);
    }
    Leaf& left = leaves_[buckets[0]];  // after the allocations, which may move leaves_
    Leaf& right = leaves_[buckets[1]];
    // Branch-free partition (the side of each point is a coin toss to the branch predictor):
    // every point is written to both buckets, and only its own bucket's count advances.
    std::size_t counts[2] = {0, 0};
    for (std::size_t k = 0; k < full.size; ++k) {
      const Point q = full.point(k);
      left.set(counts[0], q, full.ids[k]);
      right.set(counts[1], q, full.ids[k]);
      const std::size_t to_left = full.coords[static_cast<std::size_t>(dim)][k] < split ? 1 : 0;
      counts[0] += to_left;
      counts[1] += 1 - to_left;
    }
    for (std::size_t side = 0; side < 2; ++side) {
      Leaf& leaf = side == 0 ? left : right;
      leaf.size = counts[side];
      Node child;
      child.lower = leaf.point(0);
      child.upper = child.lower;
      for (std::size_t k = 1; k < leaf.size; ++k) grow(child.lower, child.upper, leaf.point(k));
      for (std::size_t k = leaf.size; k < leaf_capacity; ++k)  // empty slots sit at infinity
        for (auto& c : leaf.coords) c[k] = std::numeric_limits<double>::infinity();
      child.count = static_cast<std::uint32_t>(leaf.size);
      child.leaf = buckets[side];
      nodes_[children[side]] = child;
    }
    Node& node = nodes_[n];  // after the allocations, which may move nodes_
    node.leaf = none;
    node.dim = dim;
    node.split = split;
    node.left = children[0];
    node.right = children[1];
  }

  // Reorders scratch_[lo, hi) so that scratch_[k] holds the entry of the k-th smallest coordinate
  // `dim`, with none larger before it and none smaller after it (what std::nth_element does): a
  // quickselect with Hoare's partition around the median of three, which it first moves to the
  // start of the range, so that every partition ends inside the range.
  void select(std::size_t lo, std::size_t k, std::size_t hi, int dim) {
    const auto at = [&](std::size_t i) { return scratch_[i].point[dim]; };
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2, last = hi - 1;
      if (at(mid) < at(lo)) std::swap(scratch_[mid], scratch_[lo]);
      if (at(last) < at(lo)) std::swap(scratch_[last], scratch_[lo]);
      if (at(last) < at(mid)) std::swap(scratch_[last], scratch_[mid]);
      std::swap(scratch_[lo], scratch_[mid]);
      const double pivot = at(lo);
      std::size_t i = lo, j = hi;  // [lo, i) <= pivot, [j, hi) >= pivot
      for (;;) {
        while (at(i) < pivot) ++i;
        do --j;
        while (pivot < at(j));
        if (i >= j) break;
        std::swap(scratch_[i], scratch_[j]);
        ++i;
      }
      // [lo, j] <= pivot <= [j + 1, hi), lo <= j < last.
      if (k <= j)
        hi = j + 1;
      else
        lo = j + 1;
    }
  }

  // Rebuilds the subtree at `n` balanced, in place (the node keeps its index).
  void rebuild(std::uint32_t n) {
    scratch_.clear();
    collect(n, false);
    build(0, scratch_.size(), n);
  }

  // Moves the subtree's points to scratch_ and frees its nodes (the root of it stays allocated).
  void collect(std::uint32_t n, bool free_node) {
    Node& node = nodes_[n];
    if (node.leaf != none) {
      const Leaf& leaf = leaves_[node.leaf];
      for (std::size_t k = 0; k < leaf.size; ++k)
        scratch_.push_back(Entry{leaf.point(k), leaf.ids[k]});
      free_leaves_.push_back(node.leaf);
    } else {
      const std::uint32_t left = node.left, right = node.right;
      collect(left, true);
      collect(right, true);
    }
    if (free_node) free_nodes_.push_back(n);
  }

  // A free slot of `pool` (recycled from `free` first).
  template <class T>
  static std::uint32_t allocate(std::vector<T>& pool, std::vector<std::uint32_t>& free) {
    if (free.empty()) {
      pool.emplace_back();
      return static_cast<std::uint32_t>(pool.size() - 1);
    }
    const std::uint32_t slot = free.back();
    free.pop_back();
    return slot;
  }

  // A balanced subtree over scratch_[lo, hi), at node `slot` (none: a new node). Returns it.
  std::uint32_t build(std::size_t lo, std::size_t hi, std::uint32_t slot) {
    const std::uint32_t n = slot == none ? allocate(nodes_, free_nodes_) : slot;
    Point lower = scratch_[lo].point;
    Point upper = lower;
    for (std::size_t k = lo + 1; k < hi; ++k) grow(lower, upper, scratch_[k].point);
    Node node;
    node.lower = lower;
    node.upper = upper;
    node.count = static_cast<std::uint32_t>(hi - lo);
    if (hi - lo <= bucket_size / 2) {
      node.leaf = allocate(leaves_, free_leaves_);
      Leaf& leaf = leaves_[node.leaf];
      leaf.reset();  // a recycled bucket
      leaf.size = hi - lo;
      // Slots in id order (insert() appends ever larger ids), which nearest() relies on for ties:
      // an insertion sort, as the bucket holds at most bucket_size / 2 entries.
      for (std::size_t k = lo + 1; k < hi; ++k)
        for (std::size_t j = k; j > lo && scratch_[j].id < scratch_[j - 1].id; --j)
          std::swap(scratch_[j], scratch_[j - 1]);
      for (std::size_t k = lo; k < hi; ++k) leaf.set(k - lo, scratch_[k].point, scratch_[k].id);
    } else {
      // Split on the dimension of largest spread, at the median.
      node.dim = widest(lower, upper);
      const int dim = node.dim;
      const std::size_t mid = lo + (hi - lo) / 2;
      select(lo, mid, hi, dim);
      node.split = scratch_[mid].point[dim];
      node.left = build(lo, mid, none);
      node.right = build(mid, hi, none);
    }
    nodes_[n] = node;  // by index: building the children may have moved nodes_
    return n;
  }

  std::vector<Point> points_;  // by insertion index
  std::vector<Node> nodes_;
  std::vector<Leaf> leaves_;
  std::vector<std::uint32_t> free_nodes_, free_leaves_;
  std::uint32_t root_ = none;
  std::vector<std::uint32_t> path_;  // reused by insert()
  std::vector<Entry> scratch_;       // reused by rebuild()
};

}  // namespace proxemics::planning::detail
