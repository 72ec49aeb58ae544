// personal_casts: personal proxemics on any cast. Runs the personal memory (one learner per
// person) on random casts or scenario files, the simulated people answering every approach, and
// prints per scenario the fraction of seeds whose final models are all best ones and the median
// number of tours until every person's proposal first was (docs/reproduction.md).
//
//   personal_casts [--casts N] [--cast-seed S] [--scenario FILE]... [--seeds N] [--tours N]
//                  [--answer reward|yes-no|reaction] [--noise X] [--flip P] [--tolerance M]
#include "common/experiment_json.hpp"
#include "common/number.hpp"

#include <proxemics/experiment/personal_study.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace ex = proxemics::experiment;

namespace {
[[noreturn]] void usage(const char* prog, const std::string& why, int code = 2) {
  (code == 0 ? std::cout : std::cerr)
      << (why.empty() ? std::string() : std::string(prog) + ": " + why + "\n") << "usage: " << prog
      << " [--casts N] [--cast-seed S] [--scenario FILE]... [--seeds N] [--tours N]\n"
         "       [--answer reward|yes-no|reaction] [--noise X] [--flip P] [--tolerance M]\n"
         "       [--optimism K] [--alpha-min A] [--epsilon-start E] [--epsilon-decay D] [--epsilon-min E] [--jump M]\n";
  std::exit(code);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv) {
  std::size_t casts = 20, seeds = 20, tours = 300;
  std::uint64_t cast_seed = 1;
  std::vector<std::string> files;
  ex::PersonalJudge judge;
  ex::AnswerNoise noise;
  proxemics::personal::MemoryParameters mp;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") usage(argv[0], "", 0);
    if (i + 1 >= argc) usage(argv[0], a + " needs a value");
    const std::string v = argv[++i];
    const auto count = [&](std::size_t cap) {
      const auto n = proxemics::examples::whole_count(v, cap);
      if (!n || *n < 1) usage(argv[0], a + " needs an integer in [1, " + std::to_string(cap) + "], got '" + v + "'");
      return static_cast<std::size_t>(*n);
    };
    const auto fraction = [&](double hi) {
      const auto x = proxemics::examples::whole_number(v);
      if (!x || !(*x >= 0.0 && *x <= hi)) usage(argv[0], a + " needs a number in [0, " + std::to_string(hi) + "]");
      return *x;
    };
    if (a == "--casts") casts = count(10000);
    else if (a == "--seeds") seeds = count(100000);
    else if (a == "--tours") tours = count(1000000);
    else if (a == "--cast-seed") {
      const auto n = proxemics::examples::whole_count(v);
      if (!n) usage(argv[0], "--cast-seed needs an integer >= 0");
      cast_seed = *n;
    } else if (a == "--scenario") files.push_back(v);
    else if (a == "--answer") {
      if (v == "reward") judge.kind = ex::Answer::reward;
      else if (v == "yes-no") judge.kind = ex::Answer::yes_no;
      else if (v == "reaction") judge.kind = ex::Answer::reaction;
      else usage(argv[0], "--answer must be reward, yes-no or reaction");
    } else if (a == "--noise") noise.reward_sd = fraction(10.0);
    else if (a == "--flip") noise.flip = fraction(0.5);
    else if (a == "--tolerance") judge.tolerance = fraction(1.0);
    else if (a == "--optimism") mp.learner.optimism = fraction(100.0);
    else if (a == "--alpha-min") mp.learner.alpha_min = fraction(1.0);
    else if (a == "--epsilon-start") mp.learner.epsilon_start = fraction(1.0);
    else if (a == "--epsilon-decay") mp.learner.epsilon_decay = fraction(1.0);
    else if (a == "--epsilon-min") mp.learner.epsilon_min = fraction(1.0);
    else if (a == "--jump") mp.learner.jump = fraction(1.0);
    else usage(argv[0], "unknown argument '" + a + "'");
  }
  try {
    std::vector<ex::Scenario> scenarios;
    for (const auto& f : files) scenarios.push_back(proxemics_examples::load_experiment_scenario(f));
    if (files.empty())
      for (std::size_t k = 0; k < casts; ++k) scenarios.push_back(ex::random_cast(cast_seed + k));
    mp.validate();
    std::printf("# %zu seeds x %zu tours; answers: %s, noise %.3g of the range, flips %.3g; best = reward tie or "
                "within %.4g m of a best approach (yes-no/reaction: inside [B_p, B_i])\n",
                seeds, tours, judge.kind == ex::Answer::reward ? "reward" : judge.kind == ex::Answer::yes_no ? "yes-no" : "reaction",
                noise.reward_sd, noise.flip, judge.tolerance);
    std::printf("%-34s %6s %9s %11s %13s\n", "scenario", "people", "all best", "per person", "median tours");
    double sum = 0.0, worst = 1.0;
    std::vector<double> medians;
    for (const auto& s : scenarios) {
      std::vector<ex::PersonReferee> people;
      for (std::size_t i = 0; i < s.people.size(); ++i) {
        ex::Scenario c = s;
        if (c.people[i].id.empty()) c.people[i].id = "p" + std::to_string(i + 1);
        people.emplace_back(c, i, mp);
      }
      std::size_t all_best = 0, person_best = 0;
      std::vector<double> first;
      for (std::size_t k = 0; k < seeds; ++k) {
        const ex::PersonalRun r = ex::run_personal(people, mp, tours, judge, noise, k + 1);
        bool all = true;
        for (std::size_t i = 0; i < people.size(); ++i) {
          const bool b = judge.best(people[i], r.final_state[i]);
          person_best += b ? 1 : 0;
          all = all && b;
        }
        all_best += all ? 1 : 0;
        first.push_back(r.first_all_best ? static_cast<double>(*r.first_all_best) : std::numeric_limits<double>::infinity());
      }
      const double frac = static_cast<double>(all_best) / static_cast<double>(seeds);
      const double med = median(first);
      sum += frac;
      worst = std::min(worst, frac);
      medians.push_back(med);
      std::printf("%-34s %6zu %9.2f %11.2f %13.0f\n", s.name.c_str(), s.people.size(), frac,
                  static_cast<double>(person_best) / static_cast<double>(seeds * people.size()), med);
    }
    std::printf("mean all-best fraction %.3f, worst %.2f, median of the medians %.0f tours\n",
                sum / static_cast<double>(scenarios.size()), worst, median(medians));
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
