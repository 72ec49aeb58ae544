// Learner steps per second on the paper-sized tables, and visit-order solver time by the number
// of people: the genetic algorithm (default parameters) beside exact Held–Karp.
#include <proxemics/learning.hpp>
#include <proxemics/planning/visit_order.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {
namespace pl = proxemics::learning;
namespace pp = proxemics::planning;

// Random transitions over a states × actions table, drawn once so the loop times only step().
struct Transitions {
  std::vector<std::size_t> s, a, s_next;
  std::vector<double> r;
  Transitions(std::size_t states, std::size_t actions, std::size_t n)
      : s(n), a(n), s_next(n), r(n) {
    std::mt19937_64 rng(1);
    std::uniform_int_distribution<std::size_t> us(0, states - 1), ua(0, actions - 1);
    std::uniform_real_distribution<double> ur(0.0, 2.0);
    for (std::size_t k = 0; k < n; ++k) {
      s[k] = us(rng);
      a[k] = ua(rng);
      s_next[k] = us(rng);
      r[k] = ur(rng);
    }
  }
};

template <class Learner>
void learner_step(benchmark::State& state, std::size_t states, std::size_t actions) {
  Learner learner(states, actions);
  const Transitions t(states, actions, 4096);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(learner.step(t.s[k], t.a[k], t.r[k], t.s_next[k]));
    k = (k + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RLearning_step_joint_1331x27(benchmark::State& s) {
  learner_step<pl::RLearner<double>>(s, 1331, 27);
}
void BM_QLearning_step_joint_1331x27(benchmark::State& s) {
  learner_step<pl::QLearner<double>>(s, 1331, 27);
}
void BM_RLearning_step_factored_11x3(benchmark::State& s) {
  learner_step<pl::RLearner<double>>(s, 11, 3);
}

// One full iteration of the paper's loop without the reward: ε-greedy selection, the joint move
// on the constrained 11³ grid, and the learner step.
void BM_RLearning_iteration_joint_1331x27(benchmark::State& state) {
  const pl::JointMoves moves(pl::GridSpace::uniform(3, {0.0, 0.1, 11}), pl::non_decreasing);
  pl::RLearner<double> learner(1331, 27);
  pl::EpsilonGreedyPolicy policy(0.1);
  std::mt19937_64 rng(2);
  std::size_t s = moves.space().encode({0, 5, 10});
  for (auto _ : state) {
    const std::size_t a = policy.select(learner.q(), s, rng);
    const std::size_t s_next = moves.apply(s, a);
    learner.step(s, a, 1.0, s_next);
    s = s_next;
  }
  state.SetItemsProcessed(state.iterations());
}

Eigen::MatrixXd room(std::size_t people) {
  std::mt19937_64 rng(people);
  std::uniform_real_distribution<double> u(0.0, 7.5);
  Eigen::MatrixX2d p(static_cast<Eigen::Index>(people + 1), 2);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    p(i, 0) = u(rng);
    p(i, 1) = u(rng);
  }
  return pp::euclidean_cost_matrix(p);
}

void BM_VisitOrder_genetic(benchmark::State& state) {
  const Eigen::MatrixXd m = room(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(pp::visit_order_genetic(m).cost);
  }
}

void BM_VisitOrder_held_karp(benchmark::State& state) {
  const Eigen::MatrixXd m = room(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(pp::visit_order_held_karp(m).cost);
  }
}
}  // namespace

BENCHMARK(BM_RLearning_step_joint_1331x27);
BENCHMARK(BM_QLearning_step_joint_1331x27);
BENCHMARK(BM_RLearning_step_factored_11x3);
BENCHMARK(BM_RLearning_iteration_joint_1331x27);
// The visit-order sizes, the same for the GA and the exact solver.
void visit_order_sizes(benchmark::internal::Benchmark* b) {
  for (const int n : {3, 5, 8, 10, 12, 14}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_VisitOrder_genetic)->Apply(visit_order_sizes);
BENCHMARK(BM_VisitOrder_held_karp)->Apply(visit_order_sizes);

BENCHMARK_MAIN();
