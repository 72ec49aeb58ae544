// An evaluator that returns only the reward does not model MeansEvaluator: the learning loop
// rejects it with a static_assert naming docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the evaluator must be callable as `Outcome evaluate
#include <proxemics/experiment/run.hpp>

#include <cstddef>
#include <random>

std::size_t iterations() {
  namespace ex = proxemics::experiment;
  ex::FactoredMeansLearner learner(ex::MeansGrid{}, ex::LearningParameters{}, 0.0);
  std::mt19937_64 rng(1);
#ifdef PROXEMICS_FAIL_TEST
  const auto evaluate = [](const ex::MeansIndex&) { return 1.0; };  // the reward alone
#else
  const auto evaluate = [](const ex::MeansIndex&) { return ex::Outcome{}; };
#endif
  return ex::run(learner, evaluate, ex::RunOptions{}, 11, rng).iterations.size();
}
