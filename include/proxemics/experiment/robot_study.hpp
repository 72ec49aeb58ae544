#pragma once
/// @file
/// @brief The humanoid-robot study (Sec. 4.2, Figs. 13–17) in simulation: a subject with hidden
/// private and quality-interaction boundaries B_p < B_i answers each approach with positive
/// feedback when the robot stops inside [B_p, B_i] and negative feedback when it stops inside
/// B_p or beyond B_i. The robot learns its membership means from these answers alone.

#include <proxemics/experiment/approach.hpp>
#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/learners.hpp>
#include <proxemics/experiment/protocol.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace proxemics::experiment {

/// @brief What the subject hides: the band the robot should stop in, metres from the subject.
struct HiddenBoundaries {
  double private_distance = 0.8;      ///< B_p
  double interaction_distance = 1.0;  ///< B_i > B_p
};

/// @brief The simulated subject: knows its boundaries, answers ±1 to an interaction distance.
class StudySubject {
 public:
  explicit StudySubject(HiddenBoundaries b) : b_(b) {
    detail::require(std::isfinite(b.private_distance) && b.private_distance > 0.0 &&
                        std::isfinite(b.interaction_distance) && b.interaction_distance > b.private_distance,
                    "study subject: need 0 < B_p < B_i");
  }
  /// +1 inside [B_p, B_i], −1 inside B_p or beyond B_i.
  double answer(double distance) const {
    return distance >= b_.private_distance && distance <= b_.interaction_distance ? 1.0 : -1.0;
  }

 private:
  HiddenBoundaries b_;
};

/// @brief The study's parameters.
struct StudyParameters {
  std::size_t trials = 150;       ///< approaches per subject, ≥ 1
  LearningParameters learning{};  ///< the factored learners (ε schedule per trial)
  VisitParameters visit{};        ///< the approach ray (θ_i ± side angle)
  double private_exponent = 2.0;  ///< the robot stops where its estimated f_i = e^-private_exponent
  double rho0 = 1.0;              ///< initial average-reward estimate (answers are ±1)
};

/// @brief One subject's run: the interaction distance per trial and the feedback.
struct StudyRecord {
  std::vector<double> distance;  ///< metres, per trial
  std::vector<double> answer;    ///< ±1, per trial
  std::vector<MeansIndex> state;
  /// The first trial (1-based) from which every later distance lies inside [B_p, B_i].
  std::optional<std::size_t> stays_from;
};

/// @brief The robot's interaction distance to `person` with membership means at grid indices `s`:
/// the distance along the approach ray at which the estimated f_i falls to e^-private_exponent.
template <class Model>
double interaction_distance(const Model& base, const social::Person<double>& person, const Point& robot,
                            const social::FieldParameters<double>& field, const MeansGrid& grid, const MeansIndex& s,
                            const StudyParameters& p) {
  using Means = std::decay_t<decltype(base.means())>;
  const Means m{grid.value_of(static_cast<int>(s.at(0))), grid.value_of(static_cast<int>(s.at(1))),
                grid.value_of(static_cast<int>(s.at(2)))};
  auto est = std::make_shared<const social::SocialField<double>>(
      detail::make_field({person}, field, FrontalLaw::paper, robot, RelationshipSpread<Model>{base.with_means(m)}));
  const Point u = approach_direction(person.facing, +1, p.visit);
  return level_distance(PersonTerm{est, 0}, person.position, u, std::exp(-p.private_exponent), 5.0);
}

/// @brief Runs the study with one subject: trial t proposes means, the robot approaches to its
/// interaction distance, the subject answers, the learner learns from the answer.
template <class Model>
StudyRecord run_study(const Model& base, const social::Person<double>& person, const Point& robot,
                      const social::FieldParameters<double>& field, const MeansGrid& grid, const StudySubject& subject,
                      const StudyParameters& p, std::uint64_t seed) {
  detail::require(p.trials >= 1, "study.trials must be >= 1");
  std::mt19937_64 rng(detail::mix(seed));
  std::vector<std::optional<double>> cache(static_cast<std::size_t>(grid.grid_size() * grid.grid_size() * grid.grid_size()));
  const auto n = static_cast<std::size_t>(grid.grid_size());
  const auto distance_at = [&](const MeansIndex& s) {
    auto& slot = cache[s[0] + n * (s[1] + n * s[2])];
    if (!slot) slot = interaction_distance(base, person, robot, field, grid, s, p);
    return *slot;
  };
  const MeansIndex start = detail::means_space(grid).point_of({grid.initial[0], grid.initial[1], grid.initial[2]});
  // ρ0 = +1, the best answer: any cycle through a negative answer then looks unprofitable, and
  // untried moves look better than tried ones that drew a negative answer.
  FactoredMeansLearner learner(grid, p.learning, p.rho0);
  StudyRecord rec;
  for (std::size_t t = 0; t < p.trials; ++t) {
    const MeansIndex s = t == 0 ? start : learner.propose(rng);
    const double d = distance_at(s);
    const double a = subject.answer(d);
    if (t > 0) learner.learn(a);
    rec.distance.push_back(d);
    rec.answer.push_back(a);
    rec.state.push_back(s);
  }
  std::size_t k = p.trials;
  while (k > 0 && rec.answer[k - 1] > 0) --k;
  if (k < p.trials) rec.stays_from = k + 1;
  return rec;
}

}  // namespace proxemics::experiment
