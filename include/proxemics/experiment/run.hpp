#pragma once
/// @file
/// @brief The learning loop of Algorithm 1 / Fig. 4: propose means, execute a tour with them, get
/// the people's feedback, learn from the reward alone. Per iteration it records what the paper
/// plots (map error, ID, UD in both readings, reward, means).

#include <proxemics/experiment/concepts.hpp>
#include <proxemics/experiment/feedback.hpp>
#include <proxemics/experiment/learners.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/learning/grid_space.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::experiment {

/// @brief Everything that happens when the robot runs one tour with given means.
struct Outcome {
  Feedback feedback;  ///< the people's answers (the only part that reaches the learner: a reward)
  double map_error = 0.0;  ///< mean |F_est − F_gt| over the room grid: reported, never learned from
  bool legs_reached = true;  ///< every planned leg reached its pre-approach point
};

namespace detail {
template <class E, class = void>
struct is_means_evaluator : std::false_type {};
template <class E>
struct is_means_evaluator<
    E, std::void_t<decltype(std::declval<E&>()(std::declval<const MeansIndex&>()))>>
    : std::is_convertible<decltype(std::declval<E&>()(std::declval<const MeansIndex&>())),
                          Outcome> {};
}  // namespace detail

/// @brief True if an `E&` is callable as `evaluate(s)` with a `const MeansIndex&`, returning
/// something convertible to Outcome (MeansEvaluator, docs/concepts.md).
template <class E>
inline constexpr bool is_means_evaluator_v = detail::is_means_evaluator<E>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// @brief C++20 spelling of is_means_evaluator_v.
template <class E>
concept MeansEvaluator = is_means_evaluator_v<E>;
#endif

/// @brief One iteration as recorded.
struct IterationRecord {
  MeansIndex state;  ///< the means the tour was run with
  double reward = 0.0;
  Degrees band;
  Degrees literal;
  double map_error = 0.0;
};

/// @brief A whole learning run.
struct RunRecord {
  Outcome initial;  ///< the tour with the initial means (iteration 0)
  std::vector<IterationRecord> iterations;
  MeansIndex final_greedy;               ///< greedy fixed point of the learner at the end
  Outcome final_outcome;                 ///< the tour with final_greedy
  std::optional<std::size_t> first_hit;  ///< first iteration whose means equal the target
  std::size_t distinct_states = 0;       ///< tours actually planned (the rest came from the cache)
  /// Personal protocol (personal_run.hpp): each person's final means and whether it is a best one.
  std::vector<MeansIndex> final_personal;
  std::size_t people_best = 0;  ///< people whose final means are a best state
  bool all_best = false;        ///< every person's final means are a best state
};

/// @brief What a run is asked to do.
struct RunOptions {
  Reading reading = Reading::band;  ///< which reward the learner receives
  bool learn = true;                ///< false: the fixed-parameter model (means never change)
  std::size_t iterations = 20000;
  std::optional<MeansIndex> target;  ///< for first_hit (the ground truth, if on the grid)
  bool rho0_from_initial_reward =
      true;  ///< ρ0 = the reward of the initial means (docs/model.md, Experiment protocol)
};

/// @brief Caches a pure function of the means state (see `run`).
class OutcomeCache {
 public:
  explicit OutcomeCache(std::size_t states_per_axis)
      : space_(learning::GridSpace::uniform(3, learning::GridAxis{0.0, 1.0, states_per_axis})),
        slots_(space_.num_states()) {}
  template <class Evaluate>
  const Outcome& get(const MeansIndex& s, Evaluate& evaluate) {
    auto& slot = slots_.at(space_.encode(s));
    if (!slot) {
      slot = evaluate(s);
      ++misses_;
    }
    return *slot;
  }
  std::size_t misses() const { return misses_; }

 private:
  learning::GridSpace space_;
  std::vector<std::optional<Outcome>> slots_;
  std::size_t misses_ = 0;
};

/// @brief Runs the loop: at each iteration the learner proposes means, `evaluate(means)` returns
/// the outcome of a tour with them, and the learner learns from the reward of `opts.reading`.
///
/// `evaluate` must be a pure function of the means (the planner seeded from the run seed and the
/// means, docs/reproduction.md), so outcomes are cached per state and each state is planned once
/// per run.
/// @tparam Learner a MeansLearner, e.g. FactoredMeansLearner or JointMeansLearner (constructed by
///   the caller; docs/concepts.md)
/// @tparam Evaluate a MeansEvaluator: callable `Outcome(const MeansIndex&)` (docs/concepts.md)
/// @tparam Rng UniformRandomBitGenerator, the learner's exploration
template <class Learner, class Evaluate, class Rng>
RunRecord run(Learner& learner, Evaluate evaluate, const RunOptions& opts,
              std::size_t states_per_axis, Rng& rng) {
  static_assert(is_means_learner_v<Learner, Rng>,
                "the learner must have `MeansIndex state() const`, `MeansIndex propose(Rng&)`, "
                "`learn(double reward)`, `MeansIndex greedy_state() const` and `set_rho(double)` "
                "(see docs/concepts.md, MeansLearner)");
  static_assert(is_means_evaluator_v<Evaluate>,
                "the evaluator must be callable as `Outcome evaluate(const MeansIndex&)` (see "
                "docs/concepts.md, MeansEvaluator)");
  OutcomeCache cache(states_per_axis);
  RunRecord rec;
  rec.initial = cache.get(learner.state(), evaluate);
  rec.iterations.reserve(opts.iterations);
  const auto pick = [&](const Outcome& o) {
    return opts.reading == Reading::band ? o.feedback.band_reward : o.feedback.literal_reward;
  };
  if (opts.learn && opts.rho0_from_initial_reward) learner.set_rho(pick(rec.initial));
  for (std::size_t t = 0; t < opts.iterations; ++t) {
    MeansIndex s = learner.state();
    if (opts.learn) s = learner.propose(rng);
    const Outcome& o = cache.get(s, evaluate);
    if (opts.learn) learner.learn(pick(o));
    if (opts.target && !rec.first_hit && s == *opts.target) rec.first_hit = t + 1;
    IterationRecord it;
    it.state = s;
    it.reward = pick(o);
    it.band = o.feedback.band;
    it.literal = o.feedback.literal;
    it.map_error = o.map_error;
    rec.iterations.push_back(std::move(it));
  }
  rec.final_greedy = opts.learn ? learner.greedy_state() : learner.state();
  rec.final_outcome = cache.get(rec.final_greedy, evaluate);
  rec.distinct_states = cache.misses();
  return rec;
}

}  // namespace proxemics::experiment
