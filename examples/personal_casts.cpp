// personal_casts: personal proxemics on any cast. Runs the personal memory (one learner per
// person) on random casts or scenario files, the simulated people answering every approach, and
// prints per scenario the fraction of seeds whose final models are all best ones and the median
// number of tours until every person's proposal first was (docs/reproduction.md).
//
//   personal_casts --help   (the options)
#include <proxemics/experiment/personal_run.hpp>
#include <proxemics/experiment/personal_study.hpp>
#include <proxemics/io/scenario_json.hpp>

#include "common/cli.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace ex = proxemics::experiment;
namespace cli = proxemics::examples::cli;

namespace {
const cli::Program program{
    "personal_casts",
    "usage: personal_casts [--casts N] [--cast-seed S] [--scenario FILE]... [--seeds N] [--tours "
    "N]\n"
    "       [--answer reward|yes-no|reaction] [--noise X] [--flip P] [--tolerance M]\n"
    "       [--optimism K] [--alpha-min A] [--epsilon-start E] [--epsilon-decay D] [--epsilon-min "
    "E] [--jump M]\n",
    "  --casts N          random casts (default 20, at most 10000), from --cast-seed S (default 1) "
    "on\n"
    "  --scenario FILE    a scenario file instead of random casts (repeatable)\n"
    "  --seeds N          learning seeds per scenario (default 20, at most 100000)\n"
    "  --tours N          tours per seed, each visiting everyone once (default 300, at most "
    "1000000)\n"
    "  --answer KIND      what the simulated people say: reward (default), yes-no, reaction\n"
    "  --noise X          Gaussian noise on the reward, sd = X times the person's reward range, "
    "[0, 10]\n"
    "  --flip P           probability that a yes/no answer is flipped, [0, 0.5]\n"
    "  --tolerance M      a best state: reward tie or approach within M metres of a best one "
    "(default 0.005)\n"
    "  --optimism ... --jump  the learner's parameters (personal::LearnerParameters)\n"
    "  --help, -h         this text\n"};

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int casts_main(int argc, char** argv) {
  std::size_t casts = 20, seeds = 20, tours = 300;
  std::uint64_t cast_seed = 1;
  std::vector<std::string> files;
  ex::PersonalJudge judge;
  ex::AnswerNoise noise;
  proxemics::personal::MemoryParameters mp;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--casts"))
      casts = static_cast<std::size_t>(args.count(1, 10000));
    else if (args.is("--seeds"))
      seeds = static_cast<std::size_t>(args.count(1, 100000));
    else if (args.is("--tours"))
      tours = static_cast<std::size_t>(args.count(1, 1000000));
    else if (args.is("--cast-seed"))
      cast_seed = args.count(0, ~0ULL);
    else if (args.is("--scenario"))
      files.push_back(args.text());
    else if (args.is("--answer")) {
      const std::string v = args.text();
      if (v == "reward")
        judge.kind = ex::Answer::reward;
      else if (v == "yes-no")
        judge.kind = ex::Answer::yes_no;
      else if (v == "reaction")
        judge.kind = ex::Answer::reaction;
      else
        throw cli::UsageError("--answer", "'" + v + "' is not reward, yes-no or reaction");
    } else if (args.is("--noise"))
      noise.reward_sd = args.number(0.0, 10.0);
    else if (args.is("--flip"))
      noise.flip = args.number(0.0, 0.5);
    else if (args.is("--tolerance"))
      judge.tolerance = args.number(0.0, 1.0);
    else if (args.is("--optimism"))
      mp.learner.optimism = args.number(0.0, 100.0);
    else if (args.is("--alpha-min"))
      mp.learner.alpha_min = args.number(0.0, 1.0);
    else if (args.is("--epsilon-start"))
      mp.learner.epsilon_start = args.number(0.0, 1.0);
    else if (args.is("--epsilon-decay"))
      mp.learner.epsilon_decay = args.number_above(0.0, 1.0);
    else if (args.is("--epsilon-min"))
      mp.learner.epsilon_min = args.number(0.0, 1.0);
    else if (args.is("--jump"))
      mp.learner.jump = args.number_above(0.0, 1.0);
    else
      args.unknown();
  }
  {
    std::vector<ex::Scenario> scenarios;
    for (const auto& f : files) scenarios.push_back(proxemics::io::read_scenario(f));
    if (files.empty())
      for (std::size_t k = 0; k < casts; ++k) scenarios.push_back(ex::random_cast(cast_seed + k));
    mp.validate();
    std::printf(
        "# %zu seeds x %zu tours; answers: %s, noise %.3g of the range, flips %.3g; best = reward "
        "tie or "
        "within %.4g m of a best approach (yes-no/reaction: inside [B_p, B_i])\n",
        seeds, tours,
        judge.kind == ex::Answer::reward   ? "reward"
        : judge.kind == ex::Answer::yes_no ? "yes-no"
                                           : "reaction",
        noise.reward_sd, noise.flip, judge.tolerance);
    std::printf("%-34s %6s %9s %11s %13s\n", "scenario", "people", "all best", "per person",
                "median tours");
    double sum = 0.0, worst = 1.0;
    std::vector<double> medians;
    for (const auto& s : scenarios) {
      // The scenario's robot (model with its means.spread, field, B_p level, approach ray, grid),
      // with the learner of the command line.
      proxemics::personal::MemoryParameters smp = ex::memory_parameters_for(s);
      smp.learner = mp.learner;
      const std::vector<ex::PersonReferee> people = ex::referees_for(s, smp);
      std::size_t all_best = 0, person_best = 0;
      std::vector<double> first;
      for (std::size_t k = 0; k < seeds; ++k) {
        const ex::PersonalRun r = ex::run_personal(people, smp, tours, judge, noise, k + 1);
        bool all = true;
        for (std::size_t i = 0; i < people.size(); ++i) {
          const bool b = judge.best(people[i], r.final_state[i]);
          person_best += b ? 1 : 0;
          all = all && b;
        }
        all_best += all ? 1 : 0;
        first.push_back(r.first_all_best ? static_cast<double>(*r.first_all_best)
                                         : std::numeric_limits<double>::infinity());
      }
      const double frac = static_cast<double>(all_best) / static_cast<double>(seeds);
      const double med = median(first);
      sum += frac;
      worst = std::min(worst, frac);
      medians.push_back(med);
      std::printf("%-34s %6zu %9.2f %11.2f %13.0f\n", s.name.c_str(), s.people.size(), frac,
                  static_cast<double>(person_best) / static_cast<double>(seeds * people.size()),
                  med);
    }
    std::printf("mean all-best fraction %.3f, worst %.2f, median of the medians %.0f tours\n",
                sum / static_cast<double>(scenarios.size()), worst, median(medians));
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return casts_main(argc, argv); });
}
