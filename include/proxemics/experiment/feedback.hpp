#pragma once
/// @file
/// @brief The simulated human feedback: interaction degree ID (Eq. 12), unacceptable degree UD
/// (Eq. 13) and the reward R (Eq. 11), in the band reading of SPEC §8 and the paper-literal one.
///
/// Every function here is generic over a callable `f(const Point&) -> double`: one person's
/// ground-truth field f_i^gt. Only `SimulatedHuman` holds those callables, and it hands out
/// nothing but the feedback on an executed tour.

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

/// @brief Band reading of Eq. 12/13 at one point of one person's ground-truth field value `f`:
/// inside the private area (f > e⁻²·(1 + tol)) the point adds f to UD; in the quality band
/// (e⁻³ < f, not inside) it adds 1 − f to ID; farther out it adds nothing.
inline Degrees band_point(double f, const FeedbackParameters& p) {
  Degrees d;
  if (f > p.private_level() * (1.0 + p.boundary_tolerance)) {
    d.unacceptable_degree = f;
  } else if (f > p.interaction_level()) {
    d.interaction_degree = 1.0 - f;
  }
  return d;
}

/// @brief Band reading (SPEC §8) on one straight approach from `from` to `to`, resampled every
/// `p.spacing` metres (both ends included), against one person's ground-truth field.
/// @tparam PersonField callable `double(const Point&)`: f_i^gt.
template <class PersonField>
Degrees band_degrees(const PersonField& f_gt, const Point& from, const Point& to, const FeedbackParameters& p) {
  const double len = (to - from).norm();
  const auto steps = static_cast<std::size_t>(std::ceil(len / p.spacing));
  Degrees total;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = steps == 0 ? 1.0 : static_cast<double>(k) / static_cast<double>(steps);
    total += band_point(static_cast<double>(f_gt(Point(from + (to - from) * t))), p);
  }
  return total;
}

/// @brief Paper-literal Eq. 12/13 for one person: ID = Σ (1 − f_i(p)), UD = Σ f_i(p) over the
/// points p of `points` (an already resampled path) within `p.literal_distance_limit` of the person.
template <class PersonField>
Degrees literal_degrees(const PersonField& f_gt, const Point& person_position, const Polyline& points,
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
  Degrees band;            ///< SPEC §8 reading, summed over people
  Degrees literal;         ///< paper-literal reading, summed over people
  double band_reward = 0.0;     ///< Eq. 11 on `band`, c = c_per_person · n
  double literal_reward = 0.0;  ///< Eq. 11 on `literal`, c = c_per_person · n
};

/// @brief The simulated people: they alone know their ground-truth fields.
///
/// The ground truth enters through the constructor and stays private: the only query is
/// `feedback(tour)`. The robot-side types (the estimator, the learners) are never given this
/// object's internals, so learning from rewards alone is a property of the types, not a promise.
/// @tparam PersonField callable `double(const Point&)`, copyable, const-callable from several threads.
template <class PersonField>
class SimulatedHuman {
 public:
  /// @param fields one ground-truth field f_i^gt per person (in the scenario's order)
  /// @param positions the people's positions (metres), same order
  /// @param parameters the feedback parameters (validated here)
  SimulatedHuman(std::vector<PersonField> fields, std::vector<Point> positions, FeedbackParameters parameters)
      : fields_(std::move(fields)), positions_(std::move(positions)), parameters_(parameters) {
    parameters_.validate();
    if (fields_.empty()) throw std::invalid_argument("proxemics::experiment::SimulatedHuman: no people");
    if (fields_.size() != positions_.size())
      throw std::invalid_argument("proxemics::experiment::SimulatedHuman: fields and positions differ in size");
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
  std::vector<PersonField> fields_;
  std::vector<Point> positions_;
  FeedbackParameters parameters_;
};

}  // namespace proxemics::experiment
