// The access-control queuing task (Sutton & Barto, Example 10.2, 2nd ed.) learned with
// R-learning and checked against the exact optimum of its MDP.
//
//   access_control [--steps N] [--seed S] [--epsilon E] [--alpha A] [--beta B] [--differential]
// (--help explains them)
// Defaults: 2,000,000 steps, seed 1, epsilon 0.1, alpha 0.01, beta 0.01, gated rho.
// Prints the learned greedy policy (1 = accept, 0 = reject, for 0 … 10 free servers), the learned
// ρ, the optimal average reward by relative value iteration, and the exact average reward of the
// learned greedy policy (ties broken towards reject).
#include <proxemics/learning.hpp>

#include "common/access_control_mdp.hpp"
#include "common/cli.hpp"

#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace cli = proxemics::examples::cli;
namespace access_control = proxemics::examples::access_control;

// Sutton & Barto's step size for this task. With the library's default alpha = 0.1 the Q noise
// (alpha times the variance of the next state's value) is larger than the gaps between accept and
// reject near the thresholds, and the greedy policy comes within 2 % of the optimum for only about
// half of the seeds (docs/model.md, "Learning"); --alpha 0.1 reproduces that.
proxemics::learning::RLearningParameters<double> defaults() {
  proxemics::learning::RLearningParameters<double> p;
  p.alpha = 0.01;
  return p;
}

struct Options {
  std::uint64_t steps = 2000000;  // as in Sutton & Barto's figure
  unsigned long long seed = 1;
  double epsilon = 0.1;
  proxemics::learning::RLearningParameters<double> learning = defaults();
};

const cli::Program program{
    "access_control",
    "usage: access_control [--steps N] [--seed S] [--epsilon E] [--alpha A] [--beta B] "
    "[--differential]\n",
    "  --steps N       learning steps (default 2000000, at most 10^10)\n"
    "  --seed S        random seed, 0 to 2^64 - 1 (default 1)\n"
    "  --epsilon E     exploration rate, in [0, 1] (default 0.1)\n"
    "  --alpha A       Q step size, in (0, 1] (default 0.01)\n"
    "  --beta B        average-reward step size, in (0, 1] (default 0.01)\n"
    "  --differential  update rho on every step (default: only after greedy actions)\n"
    "  --help, -h      this text\n"};

Options parse(int argc, char** argv) {
  Options o;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--differential"))
      o.learning.rho_update = proxemics::learning::RhoUpdate::differential;
    else if (args.is("--steps"))
      o.steps = args.count(0, 10000000000ULL);
    else if (args.is("--seed"))
      o.seed = args.count(0, ~0ULL);
    else if (args.is("--epsilon"))
      o.epsilon = args.number(0.0, 1.0);
    else if (args.is("--alpha"))
      o.learning.alpha = args.number_above(0.0, 1.0);
    else if (args.is("--beta"))
      o.learning.beta = args.number_above(0.0, 1.0);
    else
      args.unknown();
  }
  return o;
}

int learn(int argc, char** argv) {
  namespace pl = proxemics::learning;
  const Options opt = parse(argc, argv);
  const access_control::Task task{};
  access_control::Simulator env(task, opt.seed);
  pl::RLearner<double> learner(pl::action_counts(env, task.num_states()), opt.learning);
  pl::EpsilonGreedyPolicy policy(opt.epsilon);
  // The policy's generator is separate from the simulator's, both derived from the seed.
  std::mt19937_64 rng(opt.seed ^ 0x9e3779b97f4a7c15ULL);
  pl::run(env, learner, policy, opt.steps, rng);

  std::vector<std::size_t> greedy(task.num_states());
  for (std::size_t s = 0; s < greedy.size(); ++s) {
    greedy[s] = learner.q().first_greedy_action(s);
  }
  for (std::size_t p = 0; p < access_control::priorities.size(); ++p) {
    std::cout << "policy priority=" << access_control::priorities[p] << ":";
    for (std::size_t free = 0; free <= task.servers; ++free) {
      std::cout << ' ' << greedy[task.state(free, p)];
    }
    std::cout << '\n';
  }
  const pl::TabularMdp mdp = access_control::make_mdp(task);
  const auto optimum = pl::relative_value_iteration(mdp);
  if (!optimum.converged) {
    throw std::runtime_error("relative value iteration did not converge");
  }
  std::printf("rho=%.6f\noptimal_rho=%.6f\npolicy_rho=%.6f\n", learner.rho(), optimum.rho,
              pl::average_reward(mdp, greedy));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return learn(argc, argv); });
}
