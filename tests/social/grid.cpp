// Rasterizing the field: the grid equals point evaluation, the cut-off error stays within its
// bound, threads change nothing, and the social map error.
#include <proxemics/constants.hpp>
#include <proxemics/social/grid.hpp>

#include "random_people.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using proxemics::social::Combination;
using proxemics::social::FieldParameters;
using proxemics::social::FixedLateralSpread;
using proxemics::social::Grid;
using proxemics::social::GridArray;
using proxemics::social::map_error;
using proxemics::social::Person;
using proxemics::social::rasterize;
using proxemics::social::rasterize_person;
using proxemics::social::RasterOptions;
using proxemics::social::SocialField;

namespace {

template <class T>
SocialField<T> random_field(unsigned seed, int n, Combination combination = Combination::sum) {
  std::mt19937 rng(seed);
  test_social::PeopleRanges ranges;
  ranges.position_min = -1.0;
  ranges.position_max = 4.0;
  ranges.speed = 0.7;
  std::vector<Person<T>> people = test_social::random_people<T>(rng, n, ranges);
  // Axis-aligned facings hit the du = 0 / dw = 0 paths of the row kernel.
  people[0].facing = T(0);
  if (n > 1) people[1].facing = proxemics::pi_v<T> / T(2);
  FieldParameters<T> params;
  params.amplitude = T(1.2);
  params.combination = combination;
  return SocialField<T>(people, params, Eigen::Matrix<T, 2, 1>::Zero(), FixedLateralSpread<T>{});
}

template <class T>
Grid<T> test_grid() {
  Grid<T> g;
  g.origin = {T(-1.5), T(-1.25)};
  g.resolution = T(0.05);
  g.rows = 110;
  g.cols = 123;
  return g;
}

}  // namespace

TEMPLATE_TEST_CASE("every cell equals the field at the cell centre", "[social][grid]", float,
                   double) {
  using T = TestType;
  const T tol = std::is_same<T, float>::value ? T(2e-6) : T(2e-15);
  for (const auto combination : {Combination::sum, Combination::max}) {
    const SocialField<T> field = random_field<T>(3, 6, combination);
    // 123 columns: rows in a scratch buffer; 128: rows of whole packets, accumulated in place.
    for (const Eigen::Index cols : {Eigen::Index(123), Eigen::Index(128)})
      for (const unsigned threads : {1u, 3u}) {
        Grid<T> grid = test_grid<T>();
        grid.cols = cols;
        RasterOptions<T> options;
        options.threads = threads;
        const GridArray<T> map = rasterize(field, grid, options);
        REQUIRE(map.rows() == grid.rows);
        REQUIRE(map.cols() == grid.cols);
        T worst = T(0);
        for (Eigen::Index r = 0; r < grid.rows; ++r)
          for (Eigen::Index c = 0; c < grid.cols; ++c) {
            const T expected = field.cost(grid.cell_center(r, c));
            worst = std::max(worst, std::abs(map(r, c) - expected) / std::max(T(1), expected));
          }
        CHECK(worst <= T(6) * tol);
      }
  }
}

TEST_CASE("cell centres and the grid layout", "[social][grid]") {
  Grid<double> g;
  g.origin = {1.0, 2.0};
  g.resolution = 0.5;
  g.rows = 2;
  g.cols = 3;
  CHECK_THAT(g.cell_center(0, 0).x(), WithinRel(1.25, 1e-15));
  CHECK_THAT(g.cell_center(1, 2).y(), WithinRel(2.75, 1e-15));
  CHECK_THAT(g.cell_center(1, 2).x(), WithinRel(2.25, 1e-15));
  const Grid<double> cover = Grid<double>::covering({0, 0}, {1.0, 0.26}, 0.1);
  CHECK(cover.cols == 10);
  CHECK(cover.rows == 3);
  // A whole number of cells up to rounding: 6 m x 7 m at 0.05 m is exactly 120 x 140.
  const Grid<double> exact = Grid<double>::covering({-2, -5}, {4, 2}, 0.05);
  CHECK(exact.cols == 120);
  CHECK(exact.rows == 140);
  // One person 0.5 m in front of cell (0, 1)'s centre: value e^-0.5 there.
  Person<double> p;
  p.position = {1.75 - 0.5, 2.25};
  p.sigma_si = 0.4;
  const SocialField<double> field({p}, {}, {0, 0}, FixedLateralSpread<double>{});
  const GridArray<double> map = rasterize(field, g);
  CHECK_THAT(map(0, 1), WithinRel(std::exp(-0.5), 1e-14));
}

TEMPLATE_TEST_CASE("the cut-off error is below n·ε and it does skip cells", "[social][grid]", float,
                   double) {
  using T = TestType;
  for (const auto combination : {Combination::sum, Combination::max}) {
    const int n = 7;
    const SocialField<T> field = random_field<T>(5, n, combination);
    const Grid<T> grid = test_grid<T>();
    const GridArray<T> full = rasterize(field, grid);
    for (const T eps : {T(1e-2), T(1e-4), T(1e-6)}) {
      RasterOptions<T> options;
      options.cutoff = true;
      options.cutoff_epsilon = eps;
      const GridArray<T> cut = rasterize(field, grid, options);
      const auto error = map_error(full, cut);
      const T bound = combination == Combination::sum ? T(n) * eps : eps;
      const T rounding = std::is_same<T, float>::value ? T(1e-6) : T(1e-14);
      CHECK(error.max <= bound + rounding);
      // Cells are really skipped: some cell differs, and many are exactly zero.
      CHECK(error.max > T(0));
      CHECK((cut == T(0)).count() > 0);
      CHECK((cut - full).maxCoeff() <= rounding);
      // Person by person, a skipped cell (exactly 0) had f_i < ε.
      for (std::size_t i = 0; i < field.size(); ++i) {
        const GridArray<T> fi = rasterize_person(field, i, grid);
        const GridArray<T> ci = rasterize_person(field, i, grid, options);
        CHECK(((ci == T(0)) && (fi >= eps)).count() == 0);
        CHECK((ci == T(0)).count() > 0);
      }
    }
  }
}

TEST_CASE("cut-off radius: beyond it f_i < ε", "[social][grid]") {
  const SocialField<double> field = random_field<double>(9, 4);
  const double eps = 1e-5;
  for (std::size_t i = 0; i < field.size(); ++i) {
    const double radius =
        proxemics::social::cutoff_radius(field.terms(i), field.parameters().amplitude, eps);
    for (int k = 0; k < 64; ++k) {
      const double a = 2 * proxemics::pi * k / 64;
      const Eigen::Vector2d p =
          field.terms(i).position + (radius * 1.0001) * Eigen::Vector2d(std::cos(a), std::sin(a));
      CHECK(field.person_cost(i, p) < eps);
    }
  }
  CHECK(proxemics::social::cutoff_radius(field.terms(0), 1e-6, 1e-5) == 0.0);
  CHECK_THROWS_WITH(proxemics::social::cutoff_radius(field.terms(0), 1.0, 0.0),
                    Contains("'epsilon'"));
}

TEST_CASE("one person's map is f_i", "[social][grid]") {
  const SocialField<double> field = random_field<double>(4, 3);
  const Grid<double> grid = test_grid<double>();
  const GridArray<double> total = rasterize(field, grid);
  GridArray<double> sum = GridArray<double>::Zero(grid.rows, grid.cols);
  for (std::size_t i = 0; i < field.size(); ++i) sum += rasterize_person(field, i, grid);
  CHECK(map_error(total, sum).max < 1e-14);
  CHECK_THROWS_AS(rasterize_person(field, 3, grid), std::out_of_range);
}

TEST_CASE("social map error: mean and max |ΔF|", "[social][grid]") {
  GridArray<double> a(2, 2), b(2, 2);
  a << 0.1, 0.2, 0.3, 0.4;
  b << 0.1, 0.0, 0.6, 0.4;
  const auto e = map_error(a, b);
  CHECK_THAT(e.mean, WithinRel((0.2 + 0.3) / 4, 1e-14));
  CHECK_THAT(e.max, WithinRel(0.3, 1e-14));
  CHECK(map_error(a, a).max == 0.0);
  GridArray<double> c(2, 3);
  c.setZero();
  CHECK_THROWS_WITH(map_error(a, c), Contains("shape"));
  CHECK_THROWS_AS(map_error(GridArray<double>(0, 0), GridArray<double>(0, 0)),
                  std::invalid_argument);
}

TEST_CASE("bad grids and options are rejected", "[social][grid]") {
  const SocialField<double> field = random_field<double>(1, 2);
  Grid<double> g = test_grid<double>();
  g.resolution = 0;
  CHECK_THROWS_WITH(rasterize(field, g), Contains("'resolution'"));
  g = test_grid<double>();
  g.rows = -1;
  CHECK_THROWS_WITH(rasterize(field, g), Contains("'rows'"));
  g = test_grid<double>();
  g.origin.x() = std::nan("");
  CHECK_THROWS_WITH(rasterize(field, g), Contains("'origin'"));
  RasterOptions<double> options;
  options.cutoff = true;
  options.cutoff_epsilon = -1;
  CHECK_THROWS_WITH(rasterize(field, test_grid<double>(), options), Contains("'cutoff_epsilon'"));
  CHECK_THROWS_AS(Grid<double>::covering({0, 0}, {0, 1}, 0.1), std::invalid_argument);
  // An empty grid is fine.
  g = test_grid<double>();
  g.rows = 0;
  CHECK(rasterize(field, g).size() == 0);
}
