#pragma once
/// @file
/// @brief The permutation operators of the visit-order genetic algorithm: OX1 order crossover,
/// inversion and swap mutation, tournament selection.

#include <algorithm>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

namespace proxemics::planning::detail {

using Permutation = std::vector<std::size_t>;

/// A uniform index in [0, n). @pre n ≥ 1
template <class Rng>
std::size_t uniform_index(Rng& rng, std::size_t n) {
  return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

/// Two cut points i ≤ j, uniform over the pairs (with i = j allowed).
template <class Rng>
std::pair<std::size_t, std::size_t> cut_points(Rng& rng, std::size_t n) {
  std::size_t i = uniform_index(rng, n);
  std::size_t j = uniform_index(rng, n);
  if (i > j) {
    std::swap(i, j);
  }
  return {i, j};
}

/// @brief Order crossover OX1 (Davis 1985): the child keeps p1's genes at positions i … j and
/// takes the rest in the order they appear in p2, starting after j and wrapping around.
/// @pre p1 and p2 are permutations of the same set, of equal size n ≥ 1, and i ≤ j < n.
/// (A template of the permutation type, always Permutation: compiled only where it is called.)
template <class P>
P order_crossover(const P& p1, const P& p2, std::size_t i, std::size_t j) {
  const std::size_t n = p1.size();
  P child(n);
  std::size_t largest = 0;
  for (std::size_t g : p1) {
    largest = std::max(largest, g);
  }
  std::vector<char> taken(largest + 1, 0);
  for (std::size_t k = i; k <= j; ++k) {
    child[k] = p1[k];
    taken[p1[k]] = 1;
  }
  std::size_t write = (j + 1) % n;
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t g = p2[(j + 1 + step) % n];
    if (!taken[g]) {
      child[write] = g;
      taken[g] = 1;
      write = (write + 1) % n;
    }
  }
  return child;
}

/// OX1 with random cut points.
template <class Rng>
Permutation order_crossover(const Permutation& p1, const Permutation& p2, Rng& rng) {
  if (p1.size() < 2) {
    return p1;
  }
  const auto [i, j] = cut_points(rng, p1.size());
  return order_crossover(p1, p2, i, j);
}

/// Inversion mutation: reverses a random segment (a 2-opt move of the open tour).
template <class Rng>
void inversion_mutation(Permutation& p, Rng& rng) {
  if (p.size() < 2) {
    return;
  }
  const auto [i, j] = cut_points(rng, p.size());
  std::reverse(p.begin() + static_cast<std::ptrdiff_t>(i),
               p.begin() + static_cast<std::ptrdiff_t>(j) + 1);
}

/// Swap mutation: exchanges two distinct random positions.
template <class Rng>
void swap_mutation(Permutation& p, Rng& rng) {
  if (p.size() < 2) {
    return;
  }
  const std::size_t i = uniform_index(rng, p.size());
  std::size_t j = uniform_index(rng, p.size() - 1);
  j += j >= i ? 1 : 0;
  std::swap(p[i], p[j]);
}

/// Tournament selection: the index of the cheapest of k uniformly drawn (with replacement)
/// individuals. @pre costs non-empty, k ≥ 1
template <class Rng>
std::size_t tournament_select(const std::vector<double>& costs, std::size_t k, Rng& rng) {
  std::size_t best = uniform_index(rng, costs.size());
  for (std::size_t t = 1; t < k; ++t) {
    const std::size_t c = uniform_index(rng, costs.size());
    if (costs[c] < costs[best]) {
      best = c;
    }
  }
  return best;
}

}  // namespace proxemics::planning::detail
