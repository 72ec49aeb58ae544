// The access-control queuing task (Sutton & Barto, Example 10.2, 2nd ed.) learned with
// R-learning and checked against the exact optimum of its MDP.
//
//   access_control [--steps N] [--seed S] [--epsilon E] [--alpha A] [--beta B] [--differential]
//
// Defaults: 2,000,000 steps, seed 1, epsilon 0.1, alpha 0.01, beta 0.01, gated rho.
// Prints the learned greedy policy (1 = accept, 0 = reject, for 0 … 10 free servers), the learned
// ρ, the optimal average reward by relative value iteration, and the exact average reward of the
// learned greedy policy (ties broken towards reject).
#include "common/access_control_mdp.hpp"
#include "common/number.hpp"

#include <proxemics/learning.hpp>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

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

double parse_double(const std::string& flag, const char* text) {
  if (const auto v = proxemics::examples::whole_number(text)) return *v;
  throw std::invalid_argument(flag + ": not a finite number: " + text);
}

unsigned long long parse_unsigned(const std::string& flag, const char* text) {
  if (const auto v = proxemics::examples::whole_count(text)) return *v;
  throw std::invalid_argument(flag + ": not a non-negative integer: " + text);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--differential") {
      o.learning.rho_update = proxemics::learning::RhoUpdate::differential;
      continue;
    }
    if (i + 1 >= argc) {
      throw std::invalid_argument("unknown option or missing value: " + flag);
    }
    const char* value = argv[++i];
    if (flag == "--steps") {
      o.steps = parse_unsigned(flag, value);
    } else if (flag == "--seed") {
      o.seed = parse_unsigned(flag, value);
    } else if (flag == "--epsilon") {
      o.epsilon = parse_double(flag, value);
    } else if (flag == "--alpha") {
      o.learning.alpha = parse_double(flag, value);
    } else if (flag == "--beta") {
      o.learning.beta = parse_double(flag, value);
    } else {
      throw std::invalid_argument("unknown option: " + flag);
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  namespace pl = proxemics::learning;
  try {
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
  } catch (const std::exception& e) {
    std::cerr << "access_control: " << e.what() << '\n';
    return 2;
  }
}
