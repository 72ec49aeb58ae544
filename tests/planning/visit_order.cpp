#include <proxemics/planning/visit_order.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace pp = proxemics::planning;
using Permutation = std::vector<std::size_t>;

namespace {
Eigen::MatrixXd random_points(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 7.5);
  Eigen::MatrixX2d p(static_cast<Eigen::Index>(n), 2);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    p(i, 0) = u(rng);
    p(i, 1) = u(rng);
  }
  return pp::euclidean_cost_matrix(p);
}

// An asymmetric cost matrix (like planner leg costs): Euclidean plus a random detour.
Eigen::MatrixXd random_asymmetric(std::size_t n, std::mt19937_64& rng) {
  Eigen::MatrixXd m = random_points(n, rng);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  for (Eigen::Index a = 0; a < m.rows(); ++a) {
    for (Eigen::Index b = 0; b < m.cols(); ++b) {
      m(a, b) += a == b ? 0.0 : u(rng);
    }
  }
  return m;
}

Permutation people(std::size_t n) {
  Permutation p(n);
  std::iota(p.begin(), p.end(), std::size_t{1});
  return p;
}

bool is_permutation_of_people(const Permutation& p, std::size_t n) {
  return p.size() == n && std::is_permutation(p.begin(), p.end(), people(n).begin());
}
}  // namespace

static_assert(pp::is_visit_cost_v<double (*)(std::size_t, std::size_t)>);
static_assert(!pp::is_visit_cost_v<int>);
static_assert(pp::is_visit_cost_v<Eigen::MatrixXd>);
#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
static_assert(pp::VisitCost<double (*)(std::size_t, std::size_t)>);
static_assert(!pp::VisitCost<int>);
#endif

TEST_CASE("visit order: every GA operator returns a valid permutation") {
  std::mt19937_64 rng(17);
  for (std::size_t n = 1; n <= 12; ++n) {
    for (int trial = 0; trial < 300; ++trial) {
      Permutation a = people(n);
      Permutation b = people(n);
      std::shuffle(a.begin(), a.end(), rng);
      std::shuffle(b.begin(), b.end(), rng);
      REQUIRE(is_permutation_of_people(pp::detail::order_crossover(a, b, rng), n));
      Permutation c = a;
      pp::detail::inversion_mutation(c, rng);
      REQUIRE(is_permutation_of_people(c, n));
      Permutation d = a;
      pp::detail::swap_mutation(d, rng);
      REQUIRE(is_permutation_of_people(d, n));
      if (n >= 2) {  // a swap always changes two positions
        std::size_t changed = 0;
        for (std::size_t k = 0; k < n; ++k) {
          changed += a[k] != d[k] ? 1 : 0;
        }
        REQUIRE(changed == 2);
      }
    }
  }
}

TEST_CASE("visit order: OX1 by hand") {
  // p1 = 1 2 3 4 5 6 7 8, p2 = 8 6 4 2 7 5 3 1, segment 2..4 (3 4 5) kept from p1; the rest in
  // p2's order from position 5 on, wrapping: 5 3 1 8 6 4 2 7 → drop 3, 4, 5 → 1 8 6 2 7,
  // written from position 5 and wrapping: child = 2 7 3 4 5 1 8 6.
  const Permutation p1{1, 2, 3, 4, 5, 6, 7, 8};
  const Permutation p2{8, 6, 4, 2, 7, 5, 3, 1};
  CHECK(pp::detail::order_crossover(p1, p2, 2, 4) == Permutation{2, 7, 3, 4, 5, 1, 8, 6});
  CHECK(pp::detail::order_crossover(p1, p2, 0, 7) == p1);
  CHECK(pp::detail::order_crossover(p1, p2, 3, 3) == Permutation{8, 6, 2, 4, 7, 5, 3, 1});
}

TEST_CASE("visit order: tournament selection prefers the cheap") {
  std::mt19937_64 rng(5);
  const std::vector<double> costs{5.0, 1.0, 3.0, 4.0};
  std::vector<int> wins(4, 0);
  for (int t = 0; t < 20000; ++t) {
    ++wins[pp::detail::tournament_select(costs, 2, rng)];
  }
  // With k = 2 (with replacement) P(i wins) = ((n - r)² - (n - r - 1)²) / n², r = rank of i.
  CHECK_THAT(wins[1] / 20000.0, WithinAbs(7.0 / 16.0, 0.015));
  CHECK_THAT(wins[0] / 20000.0, WithinAbs(1.0 / 16.0, 0.01));
  CHECK(pp::detail::tournament_select(costs, 1000, rng) == 1);
}

TEST_CASE("visit order: Held-Karp equals brute force, open and closed, symmetric or not") {
  std::mt19937_64 rng(2019);
  for (std::size_t n = 0; n <= 8; ++n) {
    for (int trial = 0; trial < 6; ++trial) {
      const Eigen::MatrixXd m =
          trial % 2 == 0 ? random_points(n + 1, rng) : random_asymmetric(n + 1, rng);
      for (bool closed : {false, true}) {
        const auto hk = pp::visit_order_held_karp(m, closed);
        const auto bf = pp::visit_order_brute_force(m, closed);
        REQUIRE(is_permutation_of_people(hk.order, n));
        CHECK_THAT(hk.cost, WithinAbs(bf.cost, 1e-9));
        CHECK_THAT(pp::visit_order_cost(m, hk.order, closed), WithinAbs(hk.cost, 1e-9));
      }
    }
  }
}

TEST_CASE("visit order: hand-checked instances") {
  // People on a line at x = 3, 1, 2 from a start at 0: visit 2, 3, 1 for cost 3 (open);
  // closed, any order that goes out and back costs 6.
  const auto cost = [](std::size_t a, std::size_t b) {
    const double x[] = {0.0, 3.0, 1.0, 2.0};
    return std::abs(x[a] - x[b]);
  };
  const auto hk = pp::visit_order_held_karp(cost, 4);
  CHECK(hk.order == Permutation{2, 3, 1});
  CHECK(hk.cost == 3.0);
  CHECK(pp::visit_order_held_karp(cost, 4, true).cost == 6.0);
  CHECK(pp::visit_order_genetic(cost, 4).order == Permutation{2, 3, 1});
  CHECK(pp::visit_order_held_karp(cost, 1).order.empty());
  CHECK(pp::visit_order_genetic(cost, 2).order == Permutation{1});
  CHECK(pp::visit_order_genetic(cost, 2).cost == 3.0);
}

TEST_CASE("visit order: the GA finds the Held-Karp optimum on most small instances") {
  // 100 random instances (Euclidean and asymmetric, open and closed) with 5 … 10 people and the
  // default parameters; the GA must be optimal on at least 95 % of them (measured: 98 %) and
  // never more than 10 % above the optimum (measured: at most 5.3 %).
  std::mt19937_64 rng(4);
  int optimal = 0;
  constexpr int instances = 100;
  for (int i = 0; i < instances; ++i) {
    const std::size_t n = 5 + static_cast<std::size_t>(i % 6);
    const Eigen::MatrixXd m =
        i % 3 == 0 ? random_asymmetric(n + 1, rng) : random_points(n + 1, rng);
    pp::VisitOrderParameters p;
    p.seed = static_cast<std::uint64_t>(i) + 1;
    p.closed = i % 4 == 0;
    const auto ga = pp::visit_order_genetic(m, p);
    const auto hk = pp::visit_order_held_karp(m, p.closed);
    REQUIRE(is_permutation_of_people(ga.order, n));
    CHECK_THAT(pp::visit_order_cost(m, ga.order, p.closed), WithinAbs(ga.cost, 1e-9));
    CHECK(ga.cost <= 1.10 * hk.cost + 1e-9);
    optimal += ga.cost <= hk.cost + 1e-9 ? 1 : 0;
  }
  INFO("GA optimal on " << optimal << " of " << instances);
  CHECK(optimal >= 95);
}

TEST_CASE("visit order: the GA is deterministic for a seed") {
  std::mt19937_64 rng(8);
  const Eigen::MatrixXd m = random_points(12, rng);
  pp::VisitOrderParameters p;
  p.seed = 99;
  p.generations = 50;
  const auto a = pp::visit_order_genetic(m, p);
  const auto b = pp::visit_order_genetic(m, p);
  CHECK(a.order == b.order);
  CHECK(a.cost == b.cost);
  // Elitism: more generations never give a worse best individual for the same seed.
  p.generations = 200;
  CHECK(pp::visit_order_genetic(m, p).cost <= a.cost);
}

TEST_CASE("visit order: bad parameters and inputs are rejected, naming them") {
  const Eigen::MatrixXd m = Eigen::MatrixXd::Ones(4, 4);
  auto with = [&](auto change) {
    pp::VisitOrderParameters p;
    change(p);
    return p;
  };
  CHECK_THROWS_WITH(pp::visit_order_genetic(m, with([](auto& p) { p.population = 1; })),
                    Contains("population"));
  CHECK_THROWS_WITH(pp::visit_order_genetic(m, with([](auto& p) { p.generations = 0; })),
                    Contains("generations"));
  CHECK_THROWS_WITH(pp::visit_order_genetic(m, with([](auto& p) { p.crossover_rate = 1.1; })),
                    Contains("crossover_rate"));
  CHECK_THROWS_WITH(pp::visit_order_genetic(m, with([](auto& p) { p.mutation_rate = -0.1; })),
                    Contains("mutation_rate"));
  CHECK_THROWS_WITH(pp::visit_order_genetic(m, with([](auto& p) { p.inversion_share = 2.0; })),
                    Contains("inversion_share"));
  CHECK_THROWS_WITH(pp::visit_order_genetic(m, with([](auto& p) { p.tournament_size = 0; })),
                    Contains("tournament_size"));
  CHECK_THROWS_WITH(pp::visit_order_genetic(m, with([](auto& p) { p.elite_count = 200; })),
                    Contains("elite_count"));
  CHECK_THROWS_AS(pp::visit_order_genetic(Eigen::MatrixXd::Ones(3, 4)), std::invalid_argument);
  Eigen::MatrixXd bad = m;
  bad(1, 2) = std::nan("");
  CHECK_THROWS_WITH(pp::visit_order_held_karp(bad), Contains("finite"));
  const auto inf_cost = [](std::size_t, std::size_t) { return HUGE_VAL; };
  CHECK_THROWS_WITH(pp::visit_order_genetic(inf_cost, 3), Contains("finite"));
  const auto unit = [](std::size_t, std::size_t) { return 1.0; };
  CHECK_THROWS_WITH(pp::visit_order_held_karp(unit, 18),
                    "proxemics::planning::visit_order_held_karp: at most 16 people (use "
                    "visit_order_genetic), got 17");
  CHECK_NOTHROW(pp::visit_order_held_karp(unit, 13));
  CHECK_THROWS_WITH(pp::visit_order_brute_force(unit, 12), Contains("at most 10"));
  CHECK_THROWS_AS(pp::visit_order_genetic(unit, 0), std::invalid_argument);
  CHECK_THROWS_AS(pp::visit_order_cost(m, {1, 4}), std::out_of_range);
  CHECK(pp::visit_order_cost(m, {1, 3}) == 2.0);
  CHECK(pp::visit_order_cost(m, {1, 3}, true) == 3.0);
  CHECK(pp::visit_order_cost(m, {}, true) == 0.0);
}
