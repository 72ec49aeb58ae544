// A learner that learns from the whole outcome instead of the reward does not model
// MeansLearner: the learning loop rejects it with a static_assert naming docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the learner must have `MeansIndex state\(\) const`
#include <proxemics/experiment/run.hpp>

#include <cstddef>
#include <random>

namespace {
namespace ex = proxemics::experiment;
struct PeekingLearner {
  ex::MeansIndex s{0, 5, 10};
  const ex::MeansIndex& state() const { return s; }
  template <class Rng>
  ex::MeansIndex propose(Rng&) {
    return s;
  }
  void learn(const ex::Outcome&) {}
  ex::MeansIndex greedy_state() const { return s; }
  void set_rho(double) {}
};
ex::Outcome evaluate(const ex::MeansIndex&) { return {}; }
}  // namespace

std::size_t iterations() {
  std::mt19937_64 rng(1);
  ex::RunOptions opts;
  opts.iterations = 3;
#ifdef PROXEMICS_FAIL_TEST
  PeekingLearner learner;
  return ex::run(learner, evaluate, opts, 11, rng).iterations.size();
#else
  PeekingLearner{}.learn(ex::Outcome{});
  ex::FactoredMeansLearner learner(ex::MeansGrid{}, ex::LearningParameters{}, 0.0);
  return ex::run(learner, evaluate, opts, 11, rng).iterations.size();
#endif
}
