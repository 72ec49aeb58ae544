#pragma once
/// @file
/// @brief The access-control queuing task (Sutton & Barto, Example 10.2 of the 2nd edition):
/// a simulator modelling proxemics::learning's Environment, and its exact MDP.
///
/// k servers; the customer at the head of the queue has priority 1, 2, 4 or 8, equally likely,
/// and is accepted (reward = priority, one server becomes busy) or rejected (reward 0). With no
/// free server the customer is always rejected. After the decision each busy server becomes free
/// with probability p. State = (free servers, priority); action 0 = reject, 1 = accept (state with
/// no free server: only action 0).

#include <proxemics/learning/environment.hpp>
#include <proxemics/learning/mdp.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace proxemics::examples::access_control {

inline constexpr std::array<double, 4> priorities{1.0, 2.0, 4.0, 8.0};

struct Task {
  std::size_t servers = 10;
  double free_probability = 0.06;

  std::size_t num_states() const { return (servers + 1) * priorities.size(); }
  std::size_t state(std::size_t free, std::size_t priority_index) const {
    return free * priorities.size() + priority_index;
  }
  std::size_t free_servers(std::size_t s) const { return s / priorities.size(); }
  std::size_t priority_index(std::size_t s) const { return s % priorities.size(); }
  std::size_t actions(std::size_t s) const { return free_servers(s) == 0 ? 1 : 2; }
};

/// P(X = k) for X ~ Binomial(n, p).
inline double binomial_pmf(std::size_t n, std::size_t k, double p) {
  const double dn = static_cast<double>(n);
  const double dk = static_cast<double>(k);
  const double log_choose =
      std::lgamma(dn + 1.0) - std::lgamma(dk + 1.0) - std::lgamma(dn - dk + 1.0);
  return std::exp(log_choose + dk * std::log(p) + (dn - dk) * std::log1p(-p));
}

/// The exact MDP: after the decision, busy b = servers − free + accepted; freed ~ Binomial(b, p);
/// next free = free − accepted + freed; next priority uniform.
inline proxemics::learning::TabularMdp make_mdp(const Task& task) {
  std::vector<std::size_t> counts(task.num_states());
  for (std::size_t s = 0; s < counts.size(); ++s) {
    counts[s] = task.actions(s);
  }
  proxemics::learning::TabularMdp mdp(counts);
  const double np = static_cast<double>(priorities.size());
  for (std::size_t s = 0; s < task.num_states(); ++s) {
    const std::size_t free = task.free_servers(s);
    for (std::size_t a = 0; a < task.actions(s); ++a) {
      const std::size_t free_after = free - a;
      const std::size_t busy = task.servers - free_after;
      mdp.add_reward(s, a, a == 1 ? priorities[task.priority_index(s)] : 0.0);
      for (std::size_t freed = 0; freed <= busy; ++freed) {
        const double pf = binomial_pmf(busy, freed, task.free_probability);
        if (pf <= 0.0) {
          continue;
        }
        for (std::size_t p = 0; p < priorities.size(); ++p) {
          mdp.add_transition(s, a, task.state(free_after + freed, p), pf / np);
        }
      }
    }
  }
  return mdp;
}

/// The simulator (an Environment): owns its random number generator.
class Simulator {
 public:
  explicit Simulator(const Task& task, unsigned long long seed) : task_(task), rng_(seed) {}

  std::size_t reset() { return task_.state(task_.servers, draw_priority()); }
  std::size_t actions(std::size_t s) const { return task_.actions(s); }

  proxemics::learning::Transition<double> step(std::size_t s, std::size_t a) {
    std::size_t free = task_.free_servers(s);
    double reward = 0.0;
    if (a == 1 && free > 0) {
      reward = priorities[task_.priority_index(s)];
      --free;
    }
    std::bernoulli_distribution frees(task_.free_probability);
    const std::size_t busy = task_.servers - free;
    for (std::size_t b = 0; b < busy; ++b) {
      free += frees(rng_) ? 1 : 0;
    }
    return {reward, task_.state(free, draw_priority())};
  }

 private:
  std::size_t draw_priority() {
    return std::uniform_int_distribution<std::size_t>(0, priorities.size() - 1)(rng_);
  }

  Task task_;
  std::mt19937_64 rng_;
};

static_assert(proxemics::learning::is_environment_v<Simulator>);

}  // namespace proxemics::examples::access_control
