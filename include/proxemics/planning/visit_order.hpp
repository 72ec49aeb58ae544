#pragma once
/// @file
/// @brief The order in which the robot visits people (paper Sec. 4, Fig. 4): a small travelling
/// salesman problem from the robot's position. A permutation genetic algorithm (OX1 crossover,
/// inversion and swap mutation, tournament selection, elitism), an exact Held–Karp solver and a
/// brute-force one. Node 0 is the start; nodes 1 … n are the people.

#include <proxemics/planning/detail/visit_order_operators.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::planning {

/// @brief True when C is a VisitCost: `cost(from, to)` with node indices (std::size_t) returns a
/// value convertible to double. See docs/concepts.md "VisitCost".
template <class C, class = void>
struct is_visit_cost : std::false_type {};
template <class C>
struct is_visit_cost<C,
                     std::void_t<decltype(std::declval<const C&>()(std::size_t{}, std::size_t{}))>>
    : std::is_convertible<decltype(std::declval<const C&>()(std::size_t{}, std::size_t{})),
                          double> {};
template <class C>
inline constexpr bool is_visit_cost_v = is_visit_cost<C>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// C++20 spelling of is_visit_cost_v.
template <class C>
concept VisitCost = is_visit_cost_v<C>;
#endif

/// An order of visits and its cost.
struct VisitOrderResult {
  std::vector<std::size_t> order;  ///< the people's node indices (1 … n) in visiting order
  double cost = 0.0;  ///< start → order[0] → … → order.back() (→ start if closed)
};

/// @brief Named parameters of the genetic algorithm, with their defaults.
struct VisitOrderParameters {
  std::size_t population = 200;   ///< individuals per generation, ≥ 2
  std::size_t generations = 200;  ///< ≥ 1
  double crossover_rate = 0.9;    ///< probability a child is bred by OX1 (else a copy), in [0, 1]
  double mutation_rate = 0.5;     ///< probability a child is mutated, in [0, 1]
  double inversion_share = 0.8;   ///< probability a mutation is an inversion (else a swap), [0, 1]
  std::size_t tournament_size = 3;  ///< individuals per tournament, in [1, population]
  std::size_t elite_count = 2;      ///< best individuals copied unchanged, < population
  bool closed = false;              ///< return to the start (closed tour) or not (open tour)
  std::uint64_t seed = 1;           ///< seed of the algorithm's std::mt19937_64

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    auto fail = [](const std::string& what) {
      throw std::invalid_argument("proxemics::planning::VisitOrderParameters: " + what);
    };
    auto rate = [&](double v, const char* name) {
      if (!(v >= 0.0 && v <= 1.0)) {
        fail(std::string(name) + " must be in [0, 1], got " + std::to_string(v));
      }
    };
    if (population < 2) {
      fail("population must be at least 2");
    }
    if (generations < 1) {
      fail("generations must be at least 1");
    }
    rate(crossover_rate, "crossover_rate");
    rate(mutation_rate, "mutation_rate");
    rate(inversion_share, "inversion_share");
    if (tournament_size < 1 || tournament_size > population) {
      fail("tournament_size must be in [1, population]");
    }
    if (elite_count >= population) {
      fail("elite_count must be below population");
    }
  }
};

/// The largest number of people the exact solvers accept (Held–Karp needs 2^n · n entries).
inline constexpr std::size_t held_karp_max_people = 16;
/// The largest number of people visit_order_brute_force accepts (n! orders).
inline constexpr std::size_t brute_force_max_people = 10;

namespace detail {

/// The cost matrix of `nodes` nodes from a VisitCost; throws for a non-finite entry.
template <class Cost>
Eigen::MatrixXd cost_matrix(const Cost& cost, std::size_t nodes) {
  static_assert(is_visit_cost_v<Cost>,
                "VisitCost: missing `double operator()(std::size_t from, std::size_t to) const` "
                "(see docs/concepts.md \"VisitCost\")");
  if (nodes == 0) {
    throw std::invalid_argument(
        "proxemics::planning::visit_order: nodes must be at least 1 (the start), got 0");
  }
  const auto n = static_cast<Eigen::Index>(nodes);
  Eigen::MatrixXd m(n, n);
  for (std::size_t a = 0; a < nodes; ++a) {
    for (std::size_t b = 0; b < nodes; ++b) {
      const double c = a == b ? 0.0 : static_cast<double>(cost(a, b));
      if (!std::isfinite(c)) {
        throw std::invalid_argument("proxemics::planning::visit_order: cost(" + std::to_string(a) +
                                    ", " + std::to_string(b) + ") must be finite, got " +
                                    std::to_string(c));
      }
      m(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = c;
    }
  }
  return m;
}

// The solvers on a cost matrix are templates (of the matrix type, always Eigen::MatrixXd), as are
// the public overloads on a matrix (of nothing): only a file that calls them compiles them
// (docs/benchmarks.md, "A user's program").
template <class Matrix>
void check_square(const Matrix& m) {
  if (m.rows() != m.cols() || m.rows() == 0) {
    throw std::invalid_argument(
        "proxemics::planning::visit_order: the cost matrix must be square and non-empty, got " +
        std::to_string(m.rows()) + " x " + std::to_string(m.cols()));
  }
  if (!m.allFinite()) {
    throw std::invalid_argument(
        "proxemics::planning::visit_order: the cost matrix must be finite, got a non-finite entry");
  }
}

/// Throws std::invalid_argument when an exact solver is asked for too many people.
inline void check_people(std::size_t people, std::size_t most, const char* who) {
  if (people > most) {
    throw std::invalid_argument("proxemics::planning::" + std::string(who) + ": at most " +
                                std::to_string(most) + " people (use visit_order_genetic), got " +
                                std::to_string(people));
  }
}

template <class Matrix>
double at(const Matrix& m, std::size_t a, std::size_t b) {
  return m(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
}

template <class Matrix>
double tour_cost(const Matrix& m, const Permutation& order, bool closed) {
  double c = 0.0;
  std::size_t here = 0;
  for (std::size_t next : order) {
    c += at(m, here, next);
    here = next;
  }
  if (closed && !order.empty()) {
    c += at(m, here, 0);
  }
  return c;
}

template <class Matrix>
VisitOrderResult genetic(const Matrix& m, const VisitOrderParameters& p) {
  p.validate();
  check_square(m);
  const std::size_t people = static_cast<std::size_t>(m.rows()) - 1;
  Permutation identity(people);
  std::iota(identity.begin(), identity.end(), std::size_t{1});
  if (people < 2) {
    return {identity, tour_cost(m, identity, p.closed)};
  }
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Permutation> pop(p.population, identity);
  std::vector<double> costs(p.population);
  for (std::size_t k = 0; k < p.population; ++k) {
    std::shuffle(pop[k].begin(), pop[k].end(), rng);
    costs[k] = tour_cost(m, pop[k], p.closed);
  }
  std::vector<std::size_t> rank(p.population);
  std::vector<Permutation> next(p.population);
  std::vector<double> next_costs(p.population);
  for (std::size_t g = 0; g < p.generations; ++g) {
    std::iota(rank.begin(), rank.end(), std::size_t{0});
    std::stable_sort(rank.begin(), rank.end(),
                     [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
    for (std::size_t e = 0; e < p.elite_count; ++e) {
      next[e] = pop[rank[e]];
      next_costs[e] = costs[rank[e]];
    }
    for (std::size_t k = p.elite_count; k < p.population; ++k) {
      const Permutation& p1 = pop[tournament_select(costs, p.tournament_size, rng)];
      const Permutation& p2 = pop[tournament_select(costs, p.tournament_size, rng)];
      next[k] = unit(rng) < p.crossover_rate ? order_crossover(p1, p2, rng) : p1;
      if (unit(rng) < p.mutation_rate) {
        if (unit(rng) < p.inversion_share) {
          inversion_mutation(next[k], rng);
        } else {
          swap_mutation(next[k], rng);
        }
      }
      next_costs[k] = tour_cost(m, next[k], p.closed);
    }
    std::swap(pop, next);
    std::swap(costs, next_costs);
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(costs.begin(), costs.end()) - costs.begin());
  return {pop[best], costs[best]};
}

template <class Matrix>
VisitOrderResult held_karp(const Matrix& m, bool closed) {
  check_square(m);
  const std::size_t n = static_cast<std::size_t>(m.rows()) - 1;
  check_people(n, held_karp_max_people, "visit_order_held_karp");
  if (n == 0) {
    return {{}, 0.0};
  }
  // best[mask · n + j]: cheapest path from the start through the people in mask, ending at
  // person j + 1 (j in mask).
  const std::size_t masks = std::size_t{1} << n;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best(masks * n, inf);
  std::vector<std::uint8_t> parent(masks * n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    best[(std::size_t{1} << j) * n + j] = at(m, 0, j + 1);
  }
  for (std::size_t mask = 1; mask < masks; ++mask) {
    for (std::size_t j = 0; j < n; ++j) {
      const double here = best[mask * n + j];
      if (!(mask >> j & 1U) || here == inf) {
        continue;
      }
      for (std::size_t k = 0; k < n; ++k) {
        if (mask >> k & 1U) {
          continue;
        }
        const std::size_t to = (mask | std::size_t{1} << k) * n + k;
        const double c = here + at(m, j + 1, k + 1);
        if (c < best[to]) {
          best[to] = c;
          parent[to] = static_cast<std::uint8_t>(j);
        }
      }
    }
  }
  const std::size_t full = masks - 1;
  std::size_t last = 0;
  double cost = inf;
  for (std::size_t j = 0; j < n; ++j) {
    const double c = best[full * n + j] + (closed ? at(m, j + 1, 0) : 0.0);
    if (c < cost) {
      cost = c;
      last = j;
    }
  }
  Permutation order(n);
  std::size_t mask = full;
  for (std::size_t pos = n; pos-- > 0;) {
    order[pos] = last + 1;
    const std::size_t prev = parent[mask * n + last];
    mask &= ~(std::size_t{1} << last);
    last = prev;
  }
  return {order, cost};
}

template <class Matrix>
VisitOrderResult brute_force(const Matrix& m, bool closed) {
  check_square(m);
  const std::size_t n = static_cast<std::size_t>(m.rows()) - 1;
  check_people(n, brute_force_max_people, "visit_order_brute_force");
  Permutation order(n);
  std::iota(order.begin(), order.end(), std::size_t{1});
  VisitOrderResult res{order, tour_cost(m, order, closed)};
  while (std::next_permutation(order.begin(), order.end())) {
    const double c = tour_cost(m, order, closed);
    if (c < res.cost) {
      res = {order, c};
    }
  }
  return res;
}

}  // namespace detail

/// @brief The cost of visiting `order` from node 0 (open, or closed back to node 0).
/// @param cost a VisitCost or an Eigen cost matrix; @param order node indices
template <class Cost>
double visit_order_cost(const Cost& cost, const std::vector<std::size_t>& order,
                        bool closed = false) {
  static_assert(is_visit_cost_v<Cost>,
                "VisitCost: missing `double operator()(std::size_t from, std::size_t to) const` "
                "(see docs/concepts.md \"VisitCost\")");
  double c = 0.0;
  std::size_t here = 0;
  for (std::size_t next : order) {
    c += static_cast<double>(cost(here, next));
    here = next;
  }
  return closed && !order.empty() ? c + static_cast<double>(cost(here, 0)) : c;
}

/// The cost of visiting `order` on a square cost matrix; throws std::out_of_range for a node
/// outside the matrix.
template <class Unused = void>
double visit_order_cost(const Eigen::MatrixXd& cost, const std::vector<std::size_t>& order,
                        bool closed = false) {
  detail::check_square(cost);
  for (std::size_t node : order) {
    if (node >= static_cast<std::size_t>(cost.rows())) {
      throw std::out_of_range("proxemics::planning::visit_order_cost: node " +
                              std::to_string(node) + " is not in the cost matrix");
    }
  }
  return detail::tour_cost(cost, order, closed);
}

/// @brief The genetic algorithm over `nodes` nodes (node 0 the start, nodes − 1 people) with
/// costs from a VisitCost. Deterministic for a given seed. Throws std::invalid_argument for bad
/// parameters or a non-finite cost.
template <class Cost>
VisitOrderResult visit_order_genetic(const Cost& cost, std::size_t nodes,
                                     const VisitOrderParameters& params = {}) {
  params.validate();
  return detail::genetic(detail::cost_matrix(cost, nodes), params);
}

/// The genetic algorithm on a square cost matrix (row = from, column = to; node 0 the start).
template <class Unused = void>
VisitOrderResult visit_order_genetic(const Eigen::MatrixXd& cost,
                                     const VisitOrderParameters& params = {}) {
  return detail::genetic(cost, params);
}

/// @brief The optimal order by Held–Karp dynamic programming, O(2^n n²) time, O(2^n n) memory.
/// Throws std::invalid_argument for more than held_karp_max_people people.
template <class Cost>
VisitOrderResult visit_order_held_karp(const Cost& cost, std::size_t nodes, bool closed = false) {
  detail::check_people(nodes - (nodes > 0 ? 1 : 0), held_karp_max_people, "visit_order_held_karp");
  return detail::held_karp(detail::cost_matrix(cost, nodes), closed);
}

/// Held–Karp on a square cost matrix.
template <class Unused = void>
VisitOrderResult visit_order_held_karp(const Eigen::MatrixXd& cost, bool closed = false) {
  return detail::held_karp(cost, closed);
}

/// @brief The optimal order by trying all n! orders (for tests). Throws std::invalid_argument for
/// more than brute_force_max_people people.
template <class Cost>
VisitOrderResult visit_order_brute_force(const Cost& cost, std::size_t nodes, bool closed = false) {
  detail::check_people(nodes - (nodes > 0 ? 1 : 0), brute_force_max_people,
                       "visit_order_brute_force");
  return detail::brute_force(detail::cost_matrix(cost, nodes), closed);
}

/// Brute force on a square cost matrix.
template <class Unused = void>
VisitOrderResult visit_order_brute_force(const Eigen::MatrixXd& cost, bool closed = false) {
  return detail::brute_force(cost, closed);
}

/// @brief The Euclidean cost matrix of points (one per row: x, y; row 0 the start).
template <class Unused = void>
Eigen::MatrixXd euclidean_cost_matrix(const Eigen::Ref<const Eigen::MatrixX2d>& points) {
  const Eigen::Index n = points.rows();
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) {
      m(a, b) = (points.row(a) - points.row(b)).norm();
    }
  }
  return m;
}

}  // namespace proxemics::planning
