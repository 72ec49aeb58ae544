#include <proxemics/planning/detail/kd_tree.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using proxemics::planning::detail::KdTree;
using proxemics::planning::detail::LinearNearest;

// Every test runs on both bucket layouts (KdTree's Wide parameter).
TEMPLATE_TEST_CASE_SIG("the k-d tree finds the same nearest point as a linear scan", "",
                       ((int D, bool W), D, W), (1, false), (2, false), (3, false), (5, false),
                       (1, true), (2, true), (3, true), (5, true)) {
  using Vec = Eigen::Matrix<double, D, 1>;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KdTree<D, W> tree;
  LinearNearest<D> scan;
  for (int n = 0; n < 3000; ++n) {
    // Clustered, RRT-like insertions: each point near the previous one, plus some jumps.
    Vec p = Vec::NullaryExpr([&](Eigen::Index) { return u(rng); });
    if (n > 0 && n % 7 != 0) p = tree.point(static_cast<std::size_t>(n - 1)) + 0.05 * p;
    tree.insert(p);
    scan.insert(p);
    if (n % 13 == 0) {
      for (int q = 0; q < 5; ++q) {
        const Vec query = Vec::NullaryExpr([&](Eigen::Index) { return 2.0 * u(rng); });
        REQUIRE(tree.nearest(query) == scan.nearest(query));
      }
    }
  }
  CHECK(tree.size() == 3000);
}

TEMPLATE_TEST_CASE_SIG("ties go to the smallest index, as in the linear scan", "", ((bool W), W),
                       false, true) {
  KdTree<2, W> tree;
  LinearNearest<2> scan;
  for (int n = 0; n < 100; ++n) {  // duplicated grid points
    const Eigen::Vector2d p(n % 5, (n / 5) % 4);
    tree.insert(p);
    scan.insert(p);
  }
  for (double x = -0.5; x < 5.0; x += 0.5)
    for (double y = -0.5; y < 4.0; y += 0.5)
      CHECK(tree.nearest(Eigen::Vector2d(x, y)) == scan.nearest(Eigen::Vector2d(x, y)));
}

TEMPLATE_TEST_CASE_SIG("many copies of a point: full buckets of identical points stay exact", "",
                       ((bool W), W), false, true) {
  // A full bucket is split at the middle of its widest dimension; when all its points are the
  // same, nothing lies below the middle and the general rebuild takes over.
  KdTree<2, W> tree;
  LinearNearest<2> scan;
  for (int n = 0; n < 600; ++n) {
    const Eigen::Vector2d p =
        n % 10 == 9 ? Eigen::Vector2d(0.001 * n, 1.0) : Eigen::Vector2d(0.0, 1.0);
    tree.insert(p);
    scan.insert(p);
    if (n % 25 == 0)
      for (const double x : {-1.0, 0.0, 0.0005 * n, 0.3, 1.0})
        REQUIRE(tree.nearest(Eigen::Vector2d(x, 1.0)) == scan.nearest(Eigen::Vector2d(x, 1.0)));
  }
  CHECK(tree.nearest(Eigen::Vector2d(-5.0, 1.0)) == 0);
}

TEMPLATE_TEST_CASE_SIG("the k-d tree stays shallow and exact when points arrive in sorted order",
                       "", ((bool W), W), false, true) {
  // A frontier that keeps growing in one direction (a corridor) and a spiral: without the
  // partial rebuilds the leaves on the growing side would chain.
  KdTree<2, W> line, spiral;
  LinearNearest<2> line_scan, spiral_scan;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-50.0, 150.0);
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector2d a(0.01 * n, 0.001 * (n % 7));
    const double t = 0.01 * n;
    const Eigen::Vector2d b(t * std::cos(t), t * std::sin(t));
    line.insert(a);
    line_scan.insert(a);
    spiral.insert(b);
    spiral_scan.insert(b);
    if (n % 97 == 0) {
      const Eigen::Vector2d q(u(rng), 0.1 * u(rng));
      REQUIRE(line.nearest(q) == line_scan.nearest(q));
      REQUIRE(spiral.nearest(q) == spiral_scan.nearest(q));
    }
  }
  // Balanced (half-full leaves): log2(20000 / 16) ≈ 10.3 levels; the rebuild rule keeps the
  // height within one level of 2·⌈log2(n / bucket_size + 1)⌉ + 4.
  const double bound =
      2.0 * std::ceil(std::log2(20000.0 / static_cast<double>(KdTree<2, W>::bucket_size) + 1.0)) +
      5.0;
  CHECK(static_cast<double>(line.height()) <= bound);
  CHECK(static_cast<double>(spiral.height()) <= bound);
  CHECK(line.height() >= (W ? 8 : 9));  // at least the balanced depth: the tree really splits
}

TEST_CASE("the bucket layouts are two types, whatever the instruction set") {
  STATIC_REQUIRE(KdTree<2>::bucket_size == 32);
  STATIC_REQUIRE(KdTree<2, true>::bucket_size == 64);
}

TEST_CASE("an empty k-d tree has height 0, one point height 1") {
  KdTree<3> tree;
  CHECK(tree.height() == 0);
  tree.insert(Eigen::Vector3d(1, 2, 3));
  CHECK(tree.height() == 1);
  CHECK(tree.nearest(Eigen::Vector3d(0, 0, 0)) == 0);
  tree.clear();
  CHECK(tree.size() == 0);
  CHECK(tree.height() == 0);
}
