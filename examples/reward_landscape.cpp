// reward_landscape: the band reward of every ordered means state of a scenario (Eq. 11), as the
// robot would receive it. Prints the best states, where the ground truth ranks, and the local
// maxima under one-mean moves, the traps of a learner that moves one grid step at a time.
//
//   reward_landscape SCENARIO.json [--top N] [--strict]
//
// --strict keeps to μ_Fam < μ_Acq < μ_Str (the default learner's order); otherwise ≤.
// A referee's tool: it reads the ground truth to rank it, so no learner may use its output.
#include "common/reproduction.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace {
struct StateReward {
  double reward;
  proxemics::experiment::MeansIndex state;
};

const proxemics::examples::cli::Program program{
    "reward_landscape", "usage: reward_landscape SCENARIO.json [--top N] [--strict]\n",
    "  SCENARIO.json  an experiment scenario (docs/reproduction.md)\n"
    "  --top N        print the N best states, 1 to 1000000 (default 10)\n"
    "  --strict       keep to mu_Fam < mu_Acq < mu_Str (default: <=)\n"
    "  --help, -h     this text\n"};

int landscape(int argc, char** argv) {
  using namespace proxemics::examples;
  std::string file;
  std::size_t top = 10;
  bool strict = false;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--top"))
      top = static_cast<std::size_t>(args.count(1, 1000000));
    else if (args.is("--strict"))
      strict = true;
    else if (args.positional() && file.empty())
      file = args.current();
    else
      args.unknown();
  }
  if (file.empty()) throw cli::UsageError("", "no scenario file given");
  {
    const ex::Scenario s = proxemics::io::read_scenario(file);
    const PaperExperiment e(s, relationship_model_for(s),
                            LegPlanner(s.protocol.room, s.protocol.planner),
                            ex::ga_visit_plan_for(s));
    const auto n = static_cast<std::size_t>(s.protocol.means.grid_size());
    // The learner's own order predicates (proxemics/learning/grid_space.hpp).
    const auto ordered = [&](std::size_t a, std::size_t b, std::size_t c) {
      const proxemics::learning::GridPoint g{a, b, c};
      return strict ? proxemics::learning::increasing(g) : proxemics::learning::non_decreasing(g);
    };
    std::vector<double> table(n * n * n, 0.0);
    std::vector<StateReward> all;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a; b < n; ++b)
        for (std::size_t c = b; c < n; ++c) {
          if (!ordered(a, b, c)) continue;
          const ex::MeansIndex m{a, b, c};
          const double r = e.outcome(m).feedback.band_reward;
          table[a + n * (b + n * c)] = r;
          all.push_back({r, m});
        }
    std::stable_sort(all.begin(), all.end(), [](const StateReward& x, const StateReward& y) {
      return x.reward > y.reward;
    });
    const auto& g = s.protocol.means;
    const auto show = [&](const ex::MeansIndex& m) {
      char buf[64];
      const auto v = g.means_of(m);
      std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.familiar, v.acquaintance, v.stranger);
      return std::string(buf);
    };
    std::cout << s.name << ": " << all.size() << " ordered states (" << (strict ? "<" : "<=")
              << ")\n";
    for (std::size_t k = 0; k < std::min(top, all.size()); ++k)
      std::printf("  %2zu. %s  R = %.6f\n", k + 1, show(all[k].state).c_str(), all[k].reward);
    if (e.target()) {
      std::size_t rank = 0;
      while (rank < all.size() && all[rank].state != *e.target()) ++rank;
      if (rank < all.size())
        std::printf("ground truth %s: rank %zu of %zu\n", show(*e.target()).c_str(), rank + 1,
                    all.size());
      else
        std::printf("ground truth %s: not an ordered state\n", show(*e.target()).c_str());
    } else {
      std::printf("ground truth: off the learner's grid\n");
    }
    std::size_t maxima = 0;
    for (const auto& x : all) {
      bool is_max = true;
      for (std::size_t k = 0; k < 3 && is_max; ++k)
        for (int d : {-1, 1}) {
          ex::MeansIndex w = x.state;
          if ((d < 0 && w[k] == 0) || (d > 0 && w[k] + 1 >= n)) continue;
          w[k] = d < 0 ? w[k] - 1 : w[k] + 1;
          if (!ordered(w[0], w[1], w[2])) continue;
          if (table[w[0] + n * (w[1] + n * w[2])] > x.reward) is_max = false;
        }
      if (is_max) ++maxima;
    }
    std::printf("local maxima under one-mean moves: %zu\n", maxima);
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return proxemics::examples::cli::run(program, [&] { return landscape(argc, argv); });
}
