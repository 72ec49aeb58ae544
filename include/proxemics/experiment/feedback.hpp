#pragma once
/// @file
/// @brief The simulated human feedback: interaction degree ID (Eq. 12), unacceptable degree UD (Eq.
/// 13) and the reward R (Eq. 11), in the band reading (docs/reproduction.md) and the paper-literal
/// one.
///
/// Every function here is generic over a callable `f(const Point&) -> double`: one person's
/// ground-truth field f_i^gt. Only `SimulatedHuman` holds those callables, and it hands out
/// nothing but the feedback on an executed tour.

#include <proxemics/experiment/concepts.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/planning/path_cost.hpp>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::experiment {

/// @brief ID and UD accumulated over some path points (Eq. 12, 13).
struct Degrees {
  double interaction_degree = 0.0;   ///< ID, dimensionless (a sum over points)
  double unacceptable_degree = 0.0;  ///< UD, dimensionless

  Degrees& operator+=(const Degrees& o) {
    interaction_degree += o.interaction_degree;
    unacceptable_degree += o.unacceptable_degree;
    return *this;
  }
};

/// @brief Eq. 11: R = k1·ID / (k2·UD + c).
/// @pre c > 0.
inline double reward(const Degrees& d, double k1, double k2, double c) {
  return k1 * d.interaction_degree / (k2 * d.unacceptable_degree + c);
}

/// Where a point lies for the band reading: outside B_i, in the quality band, inside B_p.
enum class BandRegion { outside, band, inside };

/// @brief The band region of a point whose ground-truth field value is `f`: inside the private
/// area when f > e⁻²·(1 + tol) (a goal exactly on B_p is outside it), in the band when e⁻³ < f.
inline BandRegion band_region(double f, const FeedbackParameters& p) {
  if (f > p.private_level() * (1.0 + p.boundary_tolerance)) return BandRegion::inside;
  if (f > p.interaction_level()) return BandRegion::band;
  return BandRegion::outside;
}

/// @brief Band reading of Eq. 12/13 at one point of one person's ground-truth field value `f`:
/// inside the private area the point adds f to UD; in the quality band it adds 1 − f to ID;
/// farther out it adds nothing.
inline Degrees band_point(double f, const FeedbackParameters& p) {
  Degrees d;
  switch (band_region(f, p)) {
    case BandRegion::inside: d.unacceptable_degree = f; break;
    case BandRegion::band: d.interaction_degree = 1.0 - f; break;
    case BandRegion::outside: break;
  }
  return d;
}

namespace detail {
/// Σ band_point over `from` → `to` cut into equal pieces of at most p.spacing, both ends included.
template <class Field>
Degrees band_points(const Field& f_gt, const Point& from, const Point& to,
                    const FeedbackParameters& p) {
  const double len = (to - from).norm();
  const auto steps = static_cast<std::size_t>(std::ceil(len / p.spacing));
  Degrees total;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = steps == 0 ? 1.0 : static_cast<double>(k) / static_cast<double>(steps);
    total += band_point(static_cast<double>(f_gt(Point(from + (to - from) * t))), p);
  }
  return total;
}

/// ∫ band_point ds over [a, b] (arclength along from + u·s), one region throughout: 4-point
/// Gauss–Legendre (a Gaussian field over at most one spacing is a low-degree polynomial to 1e-12).
template <class Field>
Degrees band_gauss(const Field& f_gt, const Point& from, const Point& u, double a, double b,
                   const FeedbackParameters& p) {
  static constexpr double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
  static constexpr double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  Degrees d;
  for (int k = 0; k < 4; ++k) {
    const Degrees q =
        band_point(static_cast<double>(f_gt(Point(from + u * (mid + half * x[k])))), p);
    d.interaction_degree += w[k] * half * q.interaction_degree;
    d.unacceptable_degree += w[k] * half * q.unacceptable_degree;
  }
  return d;
}

/// The band region at arclength s along from + u·s.
template <class Field>
BandRegion region_at(const Field& f_gt, const Point& from, const Point& u, double s,
                     const FeedbackParameters& p) {
  return band_region(static_cast<double>(f_gt(Point(from + u * s))), p);
}

/// ∫ band_point ds over one cell [a, b] whose ends lie in regions `ra` and `rb`: split where the
/// region changes (bisection to 1e-13 m, at most 4 changes per cell — a cell is one spacing, far
/// below the width of the band), then Gauss–Legendre on each piece.
template <class Field>
Degrees band_cell(const Field& f_gt, const Point& from, const Point& u, double a, double b,
                  BandRegion ra, BandRegion rb, const FeedbackParameters& p) {
  Degrees d;
  for (int change = 0; change < 4 && ra != rb; ++change) {
    double lo = a, hi = b;  // region(lo) = ra ≠ region(hi)
    for (int it = 0; it < 64 && hi - lo > 1e-13; ++it) {
      const double m = 0.5 * (lo + hi);
      if (region_at(f_gt, from, u, m, p) == ra)
        lo = m;
      else
        hi = m;
    }
    d += band_gauss(f_gt, from, u, a, lo, p);
    a = hi;
    ra = region_at(f_gt, from, u, a, p);
  }
  d += band_gauss(f_gt, from, u, a, b, p);
  return d;
}

/// (1 / p.spacing) ∫ band_point ds from `from` to `to`, over cells of at most p.spacing.
template <class Field>
Degrees band_integral(const Field& f_gt, const Point& from, const Point& to,
                      const FeedbackParameters& p) {
  const double len = (to - from).norm();
  Degrees total;
  if (len == 0.0) return total;
  const Point u = (to - from) / len;
  const auto cells = static_cast<std::size_t>(std::ceil(len / p.spacing));
  BandRegion ra = region_at(f_gt, from, u, 0.0,
                            p);  // each cell's far end is the next cell's near end: evaluated once
  for (std::size_t k = 0; k < cells; ++k) {
    const double a = len * static_cast<double>(k) / static_cast<double>(cells);
    const double b = len * static_cast<double>(k + 1) / static_cast<double>(cells);
    const BandRegion rb = region_at(f_gt, from, u, b, p);
    total += band_cell(f_gt, from, u, a, b, ra, rb, p);
    ra = rb;
  }
  total.interaction_degree /= p.spacing;
  total.unacceptable_degree /= p.spacing;
  return total;
}
}  // namespace detail

/// @brief Band reading (docs/model.md, Experiment protocol) on one straight approach from `from` to
/// `to` against one person's ground-truth field, by `p.band_quadrature`:
/// - `integral` (default): ID = (1/spacing) ∫ (1 − f) ds over the band, UD = (1/spacing) ∫ f ds
///   inside the private area — what a sample every `spacing` metres tends to as the samples get
///   finer. Continuous and monotone in the goal's position along the approach, so the reward does
///   not jump between means states whose goals lie within one spacing of each other.
/// - `points`: the sum over the approach resampled every `spacing` (both ends included). The
///   samples move with the goal, so the reward jitters by about one sample.
/// @tparam Field a PersonField (docs/concepts.md): f_i^gt.
template <class Field>
Degrees band_degrees(const Field& f_gt, const Point& from, const Point& to,
                     const FeedbackParameters& p) {
  if (p.band_quadrature == BandQuadrature::points) return detail::band_points(f_gt, from, to, p);
  return detail::band_integral(f_gt, from, to, p);
}

/// @brief Paper-literal Eq. 12/13 for one person: ID = Σ (1 − f_i(p)), UD = Σ f_i(p) over the
/// points p of `points` (an already resampled path) within `p.literal_distance_limit` of the
/// person.
template <class Field>
Degrees literal_degrees(const Field& f_gt, const Point& person_position, const Polyline& points,
                        const FeedbackParameters& p) {
  Degrees total;
  const double limit2 = p.literal_distance_limit * p.literal_distance_limit;
  for (const Point& q : points) {
    if ((q - person_position).squaredNorm() > limit2) continue;
    const double f = static_cast<double>(f_gt(q));
    total.interaction_degree += 1.0 - f;
    total.unacceptable_degree += f;
  }
  return total;
}

/// @brief What the simulated people answer about one tour, in both readings.
struct Feedback {
  Degrees band;                 ///< band reading (docs/reproduction.md), summed over people
  Degrees literal;              ///< paper-literal reading, summed over people
  double band_reward = 0.0;     ///< Eq. 11 on `band`, c = c_per_person · n
  double literal_reward = 0.0;  ///< Eq. 11 on `literal`, c = c_per_person · n
};

/// @brief The simulated people: they alone know their ground-truth fields.
///
/// The ground truth enters through the constructor and stays private: the only query is
/// `feedback(tour)`. The robot-side types (the estimator, the learners) are never given this
/// object's internals, so learning from rewards alone is a property of the types, not a promise.
/// @tparam Field a PersonField: callable `double(const Point&) const` (docs/concepts.md), copyable,
///   const-callable from several threads.
template <class Field>
class SimulatedHuman {
  static_assert(is_person_field_v<Field>,
                "the person's field must be callable as `double f(const Point&) const` (see "
                "docs/concepts.md, PersonField)");

 public:
  /// @param fields one ground-truth field f_i^gt per person (in the scenario's order)
  /// @param positions the people's positions (metres), same order
  /// @param parameters the feedback parameters (validated here)
  SimulatedHuman(std::vector<Field> fields, std::vector<Point> positions,
                 FeedbackParameters parameters)
      : fields_(std::move(fields)), positions_(std::move(positions)), parameters_(parameters) {
    parameters_.validate();
    if (fields_.empty())
      throw std::invalid_argument("proxemics::experiment::SimulatedHuman: no people");
    if (fields_.size() != positions_.size())
      throw std::invalid_argument(
          "proxemics::experiment::SimulatedHuman: fields and positions differ in size");
  }

  std::size_t people() const { return fields_.size(); }

  /// @brief The feedback on one executed tour. Band reading: each visited person judges their own
  /// straight final approach. Literal reading: every person judges every path point within the
  /// distance limit. A person the tour does not visit contributes nothing to the band reading.
  Feedback feedback(const Tour& tour) const {
    Feedback out;
    for (const Approach& a : tour.approaches) {
      if (a.person >= fields_.size())
        throw std::invalid_argument("proxemics::experiment::SimulatedHuman: approach to person " +
                                    std::to_string(a.person) + " out of range");
      out.band += band_degrees(fields_[a.person], a.pre_approach, a.goal, parameters_);
    }
    // Every segment cut into equal pieces of at most literal_spacing, vertices kept.
    const Polyline points = planning::resample_path(tour.path, parameters_.literal_spacing);
    for (std::size_t i = 0; i < fields_.size(); ++i)
      out.literal += literal_degrees(fields_[i], positions_[i], points, parameters_);
    const double c = parameters_.c_per_person * static_cast<double>(fields_.size());
    out.band_reward = reward(out.band, parameters_.k1, parameters_.k2, c);
    out.literal_reward = reward(out.literal, parameters_.k1, parameters_.k2, c);
    return out;
  }

 private:
  std::vector<Field> fields_;
  std::vector<Point> positions_;
  FeedbackParameters parameters_;
};

}  // namespace proxemics::experiment
