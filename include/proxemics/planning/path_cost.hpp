#pragma once
/// @file
/// @brief The shared path evaluator (docs/model.md, Planner): length, mechanical work, integral
/// cost and maximum cost of a polyline over any CostField, on the path resampled at a fixed
/// spacing.

#include <proxemics/planning/cost_field.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::planning {

/// @brief How paths are evaluated.
struct PathCostSettings {
  /// Resampling spacing (distance units): every segment is cut into pieces no longer than this.
  /// 0.05 sees fields that vary over a few tenths of a unit (the social field's σ is ≈ 0.3–1 m);
  /// use about a quarter of a grid's resolution for grids. > 0.
  double spacing = 0.05;
  /// ε in the mechanical work Σ max(0, Δc) + ε·length (OMPL's pathLengthWeight). ≥ 0.
  double length_weight = 1e-5;

  /// @brief Throws std::invalid_argument naming the setting out of range.
  void validate() const {
    if (!(spacing > 0.0) || !std::isfinite(spacing))
      throw std::invalid_argument(
          "proxemics::planning::PathCostSettings: spacing must be finite and > 0, got " +
          std::to_string(spacing));
    if (!(length_weight >= 0.0) || !std::isfinite(length_weight))
      throw std::invalid_argument(
          "proxemics::planning::PathCostSettings: length_weight must be finite and >= 0, got " +
          std::to_string(length_weight));
  }
};

/// @brief The four path functionals.
enum class PathFunctional { mechanical_work, integral_cost, max_cost, length };

/// @brief The costs of one path. An empty path has all zeros; a single point has length 0 and
/// its cost as max_cost.
struct PathCosts {
  double length = 0.0;           ///< Σ |p_{k+1} − p_k|
  double mechanical_work = 0.0;  ///< Σ max(0, c_{k+1} − c_k) + ε·length, over the resampled path
  double integral_cost = 0.0;    ///< ∫ c ds by the trapezoid rule on the resampled path
  double max_cost = 0.0;         ///< max c over the resampled path
  /// @brief The value of one functional.
  double get(PathFunctional f) const noexcept {
    switch (f) {
      case PathFunctional::mechanical_work: return mechanical_work;
      case PathFunctional::integral_cost: return integral_cost;
      case PathFunctional::max_cost: return max_cost;
      case PathFunctional::length: return length;
    }
    return 0.0;
  }
};

/// @brief The path with every segment cut into equal pieces no longer than `spacing`; the
/// original vertices are kept.
/// @pre spacing > 0.
template <class Point>
std::vector<Point> resample_path(const std::vector<Point>& path, double spacing) {
  if (!(spacing > 0.0))
    throw std::invalid_argument("proxemics::planning::resample_path: spacing must be > 0, got " +
                                std::to_string(spacing));
  std::vector<Point> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / spacing)));
    for (std::size_t k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      out.push_back(Point(path[i - 1] + t * (path[i] - path[i - 1])));
    }
    out.push_back(path[i]);
  }
  return out;
}

/// @brief Evaluates every functional of `path` over `field` (one pass over the resampled path).
/// @tparam Field a CostField over `Point`.
/// @param field the field.
/// @param path the polyline, start first.
/// @param settings the resampling spacing and ε.
template <class Field, class Point>
PathCosts evaluate_path(const Field& field, const std::vector<Point>& path,
                        const PathCostSettings& settings = {}) {
  static_assert(assert_cost_field<Field, Point>(), "see docs/concepts.md");
  settings.validate();
  PathCosts out;
  if (path.empty()) return out;
  const std::vector<Point> fine = resample_path(path, settings.spacing);
  double previous = static_cast<double>(evaluate_cost(field, fine.front()));
  out.max_cost = previous;
  double work = 0.0;
  for (std::size_t k = 1; k < fine.size(); ++k) {
    const double c = static_cast<double>(evaluate_cost(field, fine[k]));
    const double ds = (fine[k] - fine[k - 1]).norm();
    out.length += ds;
    out.integral_cost += 0.5 * (previous + c) * ds;
    work += std::max(0.0, c - previous);
    out.max_cost = std::max(out.max_cost, c);
    previous = c;
  }
  out.mechanical_work = work + settings.length_weight * out.length;
  return out;
}

}  // namespace proxemics::planning
