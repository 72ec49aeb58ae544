#pragma once
/// @file
/// @brief The humanoid-robot study (Sec. 4.2, Figs. 13–17) in simulation: a subject with hidden
/// private and quality-interaction boundaries B_p < B_i answers each approach with positive
/// feedback when the robot stops inside [B_p, B_i] and negative feedback when it stops inside
/// B_p or beyond B_i. The robot learns its membership means from these answers alone, with the
/// personal memory (personal/memory.hpp).

#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/personal/memory.hpp>
#include <proxemics/social/person.hpp>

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
                        std::isfinite(b.interaction_distance) &&
                        b.interaction_distance > b.private_distance,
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
  std::size_t trials = 150;             ///< approaches per subject, ≥ 1
  personal::MemoryParameters memory{};  ///< the robot's model, approach ray (45°) and learner
};

/// @brief One subject's run: the interaction distance per trial and the feedback.
struct StudyRecord {
  std::vector<double> distance;    ///< metres, per trial
  std::vector<double> answer;      ///< ±1, per trial
  std::vector<std::size_t> state;  ///< the proposed means (flat grid index), per trial
  /// The first trial (1-based) from which every later distance lies inside [B_p, B_i].
  std::optional<std::size_t> stays_from;
};

/// @brief Runs the study with one subject: at trial t the robot's personal memory proposes means,
/// the robot approaches to the proposal's distance (where its estimated f_i falls to e⁻² on the
/// approach ray), the subject answers yes or no, the memory learns from the answer alone
/// (personal::Acceptable): the same learner a robot runs.
inline StudyRecord run_study(const social::Person<double>& person, const Point& robot,
                             const StudySubject& subject, const StudyParameters& p,
                             std::uint64_t seed) {
  detail::require(p.trials >= 1, "study.trials must be >= 1");
  personal::PersonalMemory memory(p.memory, seed);
  personal::Observation o = personal::observation_of(person);
  if (o.id.empty()) o.id = "subject";
  StudyRecord rec;
  for (std::size_t t = 0; t < p.trials; ++t) {
    const personal::Proposal& q = memory.propose(o, robot);
    const double d = q.approach_distance;
    const double a = subject.answer(d);
    rec.distance.push_back(d);
    rec.answer.push_back(a);
    rec.state.push_back(q.state);
    memory.feedback(o.id, personal::Acceptable{a > 0});
  }
  std::size_t k = p.trials;
  while (k > 0 && rec.answer[k - 1] > 0) --k;
  if (k < p.trials) rec.stays_from = k + 1;
  return rec;
}

}  // namespace proxemics::experiment
