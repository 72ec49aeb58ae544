// personal_casts: personal proxemics on any cast. Runs the personal memory (one learner per
// person) on random casts or scenario files, the simulated people answering every approach, and
// prints per scenario the fraction of seeds whose final models are all best ones, the median
// number of tours until every person's proposal first was, the intrusions inside B_p, and on
// request the learning curve, newcomers' first meetings and the baselines (docs/reproduction.md).
//
//   personal_casts --help   (the options)
#include <proxemics/experiment/personal_run.hpp>
#include <proxemics/experiment/personal_study.hpp>
#include <proxemics/io/scenario_json.hpp>

#include "common/cli.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace ex = proxemics::experiment;
namespace cli = proxemics::examples::cli;
namespace personal = proxemics::personal;

namespace {
const cli::Program program{
    "personal_casts",
    "usage: personal_casts [--casts N] [--cast-seed S] [--scenario FILE]... [--seeds N] [--tours "
    "N]\n"
    "       [--answer reward|yes-no|reaction] [--noise X] [--flip P] [--reaction-noise M]\n"
    "       [--people model|ellipse|differ] [--baseline random|stay] [--curve] [--newcomers K]\n"
    "       [--tolerance M] [--optimism K] [--alpha-min A] [--epsilon-start E] [--epsilon-decay "
    "D]\n"
    "       [--epsilon-min E] [--jump M] [--belief-flip P] [--reaction-sd M] [--outlier P]\n"
    "       [--caution L] [--population W]\n",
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
    "  --reaction-noise M Gaussian noise on a reaction distance, sd M metres, [0, 1]\n"
    "  --people KIND      model (default: the scenario's truth), ellipse (each person an "
    "elliptical\n"
    "                     private boundary, front 0.5-1.3 m, side 0.3-0.9 m, band 1.5^(1/k) B_p "
    "wide,\n"
    "                     k in 1-4: outside the model family), differ (each person the truth plus "
    "one\n"
    "                     grid step in one random mean)\n"
    "  --baseline KIND    run a baseline instead of the memory: random (random means every "
    "meeting,\n"
    "                     keeps the best-rewarded) or stay (the initial means forever)\n"
    "  (first best: the mean meeting of a person's first best proposal, tours + 1 if none; intr:\n"
    "  approaches inside B_p per person in the first 20 meetings; late intr: after the first "
    "best)\n"
    "  --curve            print the share of people at a best state (5 mm and exact ties) and "
    "inside\n"
    "                     [B_p, B_i] after meetings 1, 2, 3, 5, 10, 20, 50\n"
    "  --newcomers K      after the tours, meet K new people of the cast's population once each "
    "and\n"
    "                     print the share approached inside [B_p, B_i] (at most 1000)\n"
    "  --tolerance M      a best state: reward tie or approach within M metres of a best one "
    "(default\n"
    "                     0.005)\n"
    "  --optimism ... --jump  the R-learner's parameters (personal::LearnerParameters)\n"
    "  --belief-flip ... --population  the band posterior's (personal::PosteriorParameters);\n"
    "                     --population 0 turns the population prior off\n"
    "  --help, -h         this text\n"};

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The q-quantile (nearest rank) of v.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[k == 0 ? 0 : k - 1];
}

enum class People { model, ellipse, differ };

// The people of a scenario as the command line asks: their own truth drawn from a stream seeded
// by the scenario's name (the same for every learner and seed).
std::vector<ex::PersonReferee> referees(const ex::Scenario& s, const personal::MemoryParameters& mp,
                                        People kind, std::uint64_t salt) {
  ex::Scenario c = s;
  c.people = ex::people_with_ids(s);
  std::mt19937_64 rng(personal::detail::hash_id(s.name) ^ salt);
  const auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  std::vector<ex::PersonReferee> r;
  for (std::size_t i = 0; i < c.people.size(); ++i) {
    ex::PersonTruth who;
    if (kind == People::ellipse) {
      who.ellipse = ex::EllipseComfort{uniform(0.5, 1.3), uniform(0.3, 0.9), uniform(1.0, 4.0)};
    } else if (kind == People::differ) {
      // One grid step up or down in one random mean, kept on the grid and strictly increasing.
      std::array<int, 3> m{};
      for (std::size_t k = 0; k < 3; ++k)
        m[k] = static_cast<int>(std::lround(s.truth.means[k] / mp.geometry.grid_step));
      const int top = static_cast<int>(mp.geometry.grid_size()) - 1;
      for (;;) {
        std::array<int, 3> t = m;
        t[std::uniform_int_distribution<std::size_t>(0, 2)(rng)] +=
            std::bernoulli_distribution(0.5)(rng) ? 1 : -1;
        if (t[0] >= 0 && t[0] < t[1] && t[1] < t[2] && t[2] <= top) {
          m = t;
          break;
        }
      }
      const double g = mp.geometry.grid_step;
      who.means = proxemics::social::RelationshipMeans<double>{g * m[0], g * m[1], g * m[2]};
    }
    r.emplace_back(c, i, mp, who);
  }
  return r;
}

// K new people of the scenario's population: positions, facings, genders and relationships of
// random casts drawn from a stream of the scenario's name, the scenario's ground truth.
std::vector<ex::PersonReferee> newcomers_for(const ex::Scenario& s,
                                             const personal::MemoryParameters& mp, std::size_t k) {
  ex::Scenario c = s;
  c.people.clear();
  const std::uint64_t base = personal::detail::hash_id("newcomers of " + s.name);
  for (std::uint64_t j = 0; c.people.size() < k; ++j)
    for (auto p : ex::random_cast(base + j).people) {
      if (c.people.size() == k) break;
      p.id = "newcomer" + std::to_string(c.people.size() + 1);
      c.people.push_back(p);
    }
  std::vector<ex::PersonReferee> r;
  for (std::size_t i = 0; i < c.people.size(); ++i) r.emplace_back(c, i, mp);
  return r;
}

int casts_main(int argc, char** argv) {
  std::size_t casts = 20, seeds = 20, newcomers = 0;
  std::uint64_t cast_seed = 1;
  std::vector<std::string> files;
  ex::PersonalJudge judge;
  ex::AnswerNoise noise;
  ex::CastRunOptions run;
  People people_kind = People::model;
  std::optional<ex::Baseline> baseline;
  bool curve = false;
  personal::MemoryParameters mp;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--casts"))
      casts = static_cast<std::size_t>(args.count(1, 10000));
    else if (args.is("--seeds"))
      seeds = static_cast<std::size_t>(args.count(1, 100000));
    else if (args.is("--tours"))
      run.tours = static_cast<std::size_t>(args.count(1, 1000000));
    else if (args.is("--cast-seed"))
      cast_seed = args.count(0, ~0ULL);
    else if (args.is("--scenario"))
      files.push_back(args.path());
    else if (args.is("--answer"))
      judge.kind = static_cast<ex::Answer>(args.choice({"reward", "yes-no", "reaction"}));
    else if (args.is("--noise"))
      noise.reward_sd = args.number(0.0, 10.0);
    else if (args.is("--flip"))
      noise.flip = args.number(0.0, 0.5);
    else if (args.is("--reaction-noise"))
      noise.reaction_sd = args.number(0.0, 1.0);
    else if (args.is("--people"))
      people_kind = static_cast<People>(args.choice({"model", "ellipse", "differ"}));
    else if (args.is("--baseline"))
      baseline = static_cast<ex::Baseline>(args.choice({"random", "stay"}));
    else if (args.is("--curve"))
      curve = true;
    else if (args.is("--newcomers"))
      newcomers = static_cast<std::size_t>(args.count(1, 1000));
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
    else if (args.is("--belief-flip"))
      mp.posterior.flip = args.number_above(0.0, 0.49);
    else if (args.is("--reaction-sd"))
      mp.posterior.reaction_sd = args.number_above(0.0, 10.0);
    else if (args.is("--outlier"))
      mp.posterior.outlier = args.number(0.0, 0.99);
    else if (args.is("--caution"))
      mp.posterior.caution = args.number(0.0, 100.0);
    else if (args.is("--population"))
      mp.posterior.population = args.number(0.0, 0.99);
    else
      args.unknown();
  }
  if (mp.learner.epsilon_min > mp.learner.epsilon_start)
    throw cli::UsageError("--epsilon-min", "must not exceed --epsilon-start");
  std::vector<ex::Scenario> scenarios;
  for (const auto& f : files) scenarios.push_back(proxemics::io::read_scenario(f));
  if (files.empty())
    for (std::size_t k = 0; k < casts; ++k) scenarios.push_back(ex::random_cast(cast_seed + k));
  mp.validate();
  const char* kinds[] = {"reward", "yes-no", "reaction"};
  const char* peoples[] = {"model", "ellipse", "differ"};
  std::printf(
      "# %zu seeds x %zu tours; answers: %s, noise %.3g of the range, flips %.3g, reaction noise "
      "%.3g m; people: %s; learner: %s; best = reward tie or within %.4g m of a best approach "
      "(yes-no/reaction: inside [B_p, B_i])\n",
      seeds, run.tours, kinds[static_cast<int>(judge.kind)], noise.reward_sd, noise.flip,
      noise.reaction_sd, peoples[static_cast<int>(people_kind)],
      !baseline                           ? "personal memory"
      : *baseline == ex::Baseline::random ? "baseline random"
                                          : "baseline stay",
      judge.tolerance);
  std::vector<std::size_t> checkpoints;
  for (std::size_t m : run.checkpoints)
    if (m <= run.tours) checkpoints.push_back(m);
  run.checkpoints = checkpoints;
  std::printf("%-20s %6s %9s %11s %7s %13s %11s %9s %9s %10s %10s\n", "scenario", "people",
              "all best", "per person", "exact", "median tours", "first best", "intr med",
              "intr p90", "intr mean", "late intr");
  double reachable = 0.0, everyone = 0.0;
  double sum = 0.0, worst = 1.0, prior_hits = 0.0, initial_hits = 0.0, met = 0.0;
  std::vector<double> medians;
  std::vector<std::vector<double>> curves;  // per scenario: best, exact, band per checkpoint
  for (const auto& s : scenarios) {
    // The scenario's robot (model with its means.spread, field, levels, approach ray, grid), with
    // the learner of the command line.
    personal::MemoryParameters smp = ex::memory_parameters_for(s);
    smp.learner = mp.learner;
    smp.posterior = mp.posterior;
    const std::vector<ex::PersonReferee> people = referees(s, smp, people_kind, 0x9E37u);
    const std::vector<ex::PersonReferee> fresh =
        newcomers > 0 ? newcomers_for(s, smp, newcomers) : std::vector<ex::PersonReferee>{};
    std::size_t all_best = 0, person_best = 0, person_exact = 0, late = 0;
    std::vector<double> first, intrusions, c(3 * checkpoints.size(), 0.0);
    double first_best = 0.0;  // the mean over people of the first meeting proposing a best state
    for (std::size_t k = 0; k < seeds; ++k) {
      const ex::PersonalRun r = baseline
                                    ? ex::run_personal(ex::BaselineMemory(smp, *baseline, k + 1),
                                                       people, run, judge, noise, k + 1, fresh)
                                    : ex::run_personal(personal::PersonalMemory(smp, k + 1), people,
                                                       run, judge, noise, k + 1, fresh);
      bool all = true;
      for (std::size_t i = 0; i < people.size(); ++i) {
        const bool b = judge.best(people[i], r.final_state[i]);
        person_best += b ? 1 : 0;
        person_exact += judge.exact(people[i], r.final_state[i]) ? 1 : 0;
        all = all && b;
        intrusions.push_back(static_cast<double>(r.intrusions[i]));
        first_best += static_cast<double>(r.first_best[i] ? *r.first_best[i] : run.tours + 1);
        late += r.late_intrusions[i];
      }
      all_best += all ? 1 : 0;
      first.push_back(r.first_all_best ? static_cast<double>(*r.first_all_best)
                                       : std::numeric_limits<double>::infinity());
      for (std::size_t j = 0; j < checkpoints.size(); ++j) {
        c[3 * j] += static_cast<double>(r.curve_best[j]);
        c[3 * j + 1] += static_cast<double>(r.curve_exact[j]);
        c[3 * j + 2] += static_cast<double>(r.curve_band[j]);
      }
      prior_hits += static_cast<double>(r.newcomers_in_band);
      met += static_cast<double>(fresh.size());
    }
    // The newcomers' share at the initial means: the same for every seed.
    const std::size_t initial_state = smp.geometry.space().encode(smp.geometry.space().point_of(
        {smp.initial.familiar, smp.initial.acquaintance, smp.initial.stranger}));
    for (const auto& r : fresh)
      initial_hits += r.in_band(initial_state) ? static_cast<double>(seeds) : 0.0;
    for (const auto& r : people) reachable += r.reachable() ? 1.0 : 0.0;
    everyone += static_cast<double>(people.size());
    const double n = static_cast<double>(seeds * people.size());
    for (double& v : c) v /= n;
    curves.push_back(c);
    const double frac = static_cast<double>(all_best) / static_cast<double>(seeds);
    const double med = median(first);
    sum += frac;
    worst = std::min(worst, frac);
    medians.push_back(med);
    double intrusion_sum = 0.0;
    for (double v : intrusions) intrusion_sum += v;
    std::printf("%-20s %6zu %9.2f %11.2f %7.2f %13.0f %11.3f %9.0f %9.0f %10.3f %10.3f\n",
                s.name.c_str(), s.people.size(), frac, static_cast<double>(person_best) / n,
                static_cast<double>(person_exact) / n, med, first_best / n, median(intrusions),
                quantile(intrusions, 0.9), intrusion_sum / n, static_cast<double>(late) / n);
  }
  std::printf("mean all-best fraction %.3f, worst %.2f, median of the medians %.0f tours\n",
              sum / static_cast<double>(scenarios.size()), worst, median(medians));
  std::printf("people with a state of the robot's model inside their band: %.2f\n",
              reachable / everyone);
  if (curve) {
    const char* what[] = {"at a best state (tolerance)", "at a best state (exact ties)",
                          "inside [B_p, B_i]"};
    for (std::size_t w = 0; w < 3; ++w) {
      std::printf("curve: share of people %s after meeting", what[w]);
      for (std::size_t m : checkpoints) std::printf(" %5zu", m);
      std::printf("\n");
      std::vector<double> mean(checkpoints.size(), 0.0), low(checkpoints.size(), 1.0);
      for (std::size_t k = 0; k < scenarios.size(); ++k) {
        std::printf("  %-20s", scenarios[k].name.c_str());
        for (std::size_t j = 0; j < checkpoints.size(); ++j) {
          const double v = curves[k][3 * j + w];
          std::printf(" %5.2f", v);
          mean[j] += v / static_cast<double>(scenarios.size());
          low[j] = std::min(low[j], v);
        }
        std::printf("\n");
      }
      std::printf("  %-20s", "mean");
      for (double v : mean) std::printf(" %5.3f", v);
      std::printf("\n  %-20s", "worst");
      for (double v : low) std::printf(" %5.2f", v);
      std::printf("\n");
    }
  }
  if (newcomers > 0)
    std::printf(
        "newcomers at their first meeting inside [B_p, B_i]: prior %.2f, initial means %.2f\n",
        prior_hits / met, initial_hits / met);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return casts_main(argc, argv); });
}
