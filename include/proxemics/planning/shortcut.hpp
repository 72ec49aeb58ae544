#pragma once
/// @file
/// @brief Random shortcutting that never increases a chosen path functional.

#include <proxemics/planning/cost_field.hpp>
#include <proxemics/planning/path_cost.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::planning {

/// @brief Settings of shortcut().
struct ShortcutSettings {
  /// The functional that must not increase.
  PathFunctional functional = PathFunctional::mechanical_work;
  /// Number of shortcut attempts. ≥ 0.
  std::size_t attempts = 200;
  /// How the functional is evaluated (spacing, ε).
  PathCostSettings evaluation{};
  /// Spacing of validity checks along a new segment. > 0.
  double collision_resolution = 0.01;
  /// Seed of the generator choosing the vertex pairs.
  std::uint64_t seed = 0;

  /// @brief Throws std::invalid_argument naming the setting out of range.
  void validate() const {
    evaluation.validate();
    if (!(collision_resolution > 0.0) || !std::isfinite(collision_resolution))
      throw std::invalid_argument(
          "proxemics::planning::ShortcutSettings: collision_resolution must be finite and > 0, "
          "got " +
          std::to_string(collision_resolution));
  }
};

/// @brief Shortens a path by replacing runs of vertices with straight segments, accepting a
/// shortcut only if the segment is valid and the chosen functional of the whole path does not
/// increase (ties are accepted only if the path gets shorter). The first and last points stay.
/// @tparam Field a CostField over `Point`.
/// @tparam Validity a ValidityChecker over `Point`.
/// @param field the field the functional is measured on.
/// @param path the path to shorten.
/// @param settings see ShortcutSettings.
/// @param validity the obstacles the new segments must avoid.
/// @post evaluate_path(field, result).get(f) <= evaluate_path(field, path).get(f).
template <class Field, class Point, class Validity = AlwaysValid>
std::vector<Point> shortcut(const Field& field, std::vector<Point> path,
                            const ShortcutSettings& settings = {}, const Validity& validity = {}) {
  static_assert(assert_cost_field<Field, Point>(), "see docs/concepts.md");
  static_assert(assert_validity_checker<Validity, Point>(), "see docs/concepts.md");
  settings.validate();
  if (path.size() < 3) return path;
  std::mt19937_64 rng(settings.seed);
  PathCosts current = evaluate_path(field, path, settings.evaluation);
  auto segment_valid = [&](const Point& a, const Point& b) {
    const auto n =
        static_cast<std::size_t>(std::ceil((b - a).norm() / settings.collision_resolution));
    for (std::size_t k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      if (!check_validity(validity, Point(a + t * (b - a)))) return false;
    }
    return true;
  };
  std::vector<Point> candidate;
  for (std::size_t attempt = 0; attempt < settings.attempts && path.size() >= 3; ++attempt) {
    std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
    std::size_t i = pick(rng);
    std::size_t j = pick(rng);
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    if (!segment_valid(path[i], path[j])) continue;
    candidate.assign(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    candidate.insert(candidate.end(), path.begin() + static_cast<std::ptrdiff_t>(j), path.end());
    const PathCosts costs = evaluate_path(field, candidate, settings.evaluation);
    const double before = current.get(settings.functional);
    const double after = costs.get(settings.functional);
    if (after < before || (after == before && costs.length < current.length)) {
      path.swap(candidate);
      current = costs;
    }
  }
  return path;
}

}  // namespace proxemics::planning
