#include <proxemics/planning/detail/kd_tree.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <random>

using proxemics::planning::detail::KdTree;
using proxemics::planning::detail::LinearNearest;

TEMPLATE_TEST_CASE_SIG("the k-d tree finds the same nearest point as a linear scan", "", ((int D), D), 1, 2,
                       3, 5) {
  using Point = Eigen::Matrix<double, D, 1>;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KdTree<D> tree;
  LinearNearest<D> scan;
  for (int n = 0; n < 3000; ++n) {
    // Clustered, RRT-like insertions: each point near the previous one, plus some jumps.
    Point p = Point::NullaryExpr([&](Eigen::Index) { return u(rng); });
    if (n > 0 && n % 7 != 0) p = tree.point(static_cast<std::size_t>(n - 1)) + 0.05 * p;
    tree.insert(p);
    scan.insert(p);
    if (n % 13 == 0) {
      for (int q = 0; q < 5; ++q) {
        const Point query = Point::NullaryExpr([&](Eigen::Index) { return 2.0 * u(rng); });
        REQUIRE(tree.nearest(query) == scan.nearest(query));
      }
    }
  }
  CHECK(tree.size() == 3000);
}

TEST_CASE("ties go to the smallest index, as in the linear scan") {
  KdTree<2> tree;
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
