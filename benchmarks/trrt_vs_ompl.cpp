// trrt_vs_ompl: our T-RRT / BiT-RRT against OMPL's TRRT / BiTRRT on the same cost fields.
//
// Every planner gets the same field object, box, start, goal, goal tolerance, step (OMPL
// "range"), goal bias and time budget; every path is scored by the same evaluator
// (proxemics/planning/path_cost.hpp). Other settings are each planner's defaults. Prints one
// table per field: success rate, median time to the first solution (failures counted at the
// budget), median mechanical work and integral cost of the solved paths, ratios to OMPL's TRRT,
// and a bootstrap interval of the work ratio; then how time and tree size grow with the
// iteration budget, and how many queries on nearly flat fields each of our transition tests
// solves. Timed: our solve() and OMPL's
// SimpleSetup::solve() after setup() (building either planner is not timed).
//
//   trrt_vs_ompl [--seeds N] [--first-seed N] [--time-budget S] [--growth MAX_ITERATIONS]
//                [--flat QUERIES] [--ancestors K] [--reach R] [--warm-up] [--no-settle]
//                [--classic-first]
//
// --first-seed: seeds N0…N0+N−1 (held-out runs); --ancestors / --reach: our planners' parent
// choice (TrrtSettings::ancestor_parents / ancestor_reach; the row "classic" always has none);
// --warm-up: every planner first makes the same run untimed (fresh objects, same seed), so that
// each timed run follows its own code, not the other library's (see docs/benchmarks.md);
// --no-settle: skip the heap settling before each timed run (see settle_heap());
// --classic-first: run the "classic" row before the default one (the run-order effect).
//
// Without OMPL (PROXEMICS_HAVE_OMPL undefined) only our planners run.

#include <proxemics/constants.hpp>
#include <proxemics/planning/bitrrt.hpp>
#include <proxemics/planning/cost_field.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/trrt.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/spreads.hpp>

#include "../examples/common/cli.hpp"
#include "planner_common.hpp"

#ifdef PROXEMICS_HAVE_OMPL
#include <proxemics/ompl.hpp>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using proxemics::benchmarks::median;
using proxemics::benchmarks::settle_heap;
using Common = proxemics::benchmarks::CommonSettings;
namespace cli = proxemics::examples::cli;
using P2 = Eigen::Vector2d;
using proxemics::pi;

// ---- Fields ---------------------------------------------------------------------------------

// Isotropic Gaussian bumps: F = Σ A_k exp(−‖p − c_k‖² / (2 σ_k²)).
struct Bump {
  P2 centre;
  double sigma = 0.5;
  double amplitude = 1.0;
};

// The field of a scene: the social field of its people, or bumps when it has none. One branch per
// evaluation, paid alike by every planner.
struct SceneField {
  std::vector<Bump> bumps;
  std::optional<proxemics::social::SocialField<double>> social;
  double cost(const P2& p) const {
    if (social) return social->cost(p);
    double sum = 0.0;
    for (const Bump& b : bumps) {
      sum += b.amplitude * std::exp(-(p - b.centre).squaredNorm() / (2.0 * b.sigma * b.sigma));
    }
    return sum;
  }
};

// A query over the box [0, upper]: the field, start and goal.
struct Scene {
  Scene(std::string scene_name, const P2& box_upper, const P2& from, const P2& to)
      : name(std::move(scene_name)), lower(P2::Zero()), upper(box_upper), start(from), goal(to) {}
  std::string name;
  SceneField field;
  P2 lower, upper, start, goal;
};

// The room of docs/model.md, Experiment protocol: 7.5 m, robot at (3.75, 0.5), n people on a ring
// of radius 1.6 m around (3.75, 3.9), person k at −90° + off + 360°·k/n, facing out. The social
// field with A = 1, σ_f0 = 0.5 m, v = 0; the lateral spreads are fixed stand-ins in the fuzzy
// model's output range (0.28–0.45 m), one per cast member (M 0.8, Fe 0.4, M 0.7, M 0.9, Fe 0.5).
// The goal is across the room, behind the group.
Scene room(int n) {
  const double offsets[] = {0.0, 0.0, 0.0, 0.0, 45.0, 36.0};
  const double sigma_si[] = {0.30, 0.42, 0.33, 0.28, 0.40};
  Scene s("room, " + std::to_string(n) + " people", P2(7.5, 7.5), P2(3.75, 0.5), P2(3.75, 7.0));
  std::vector<proxemics::social::Persond> people;
  for (int k = 0; k < n; ++k) {
    const double angle = (-90.0 + offsets[n] + 360.0 * k / n) * pi / 180.0;
    proxemics::social::Persond person;
    person.position = P2(3.75, 3.9) + 1.6 * P2(std::cos(angle), std::sin(angle));
    person.facing = angle;
    person.sigma_si = sigma_si[k];
    people.push_back(person);
  }
  s.field.social.emplace(std::move(people), proxemics::social::FieldParameters<double>{}, s.start,
                         proxemics::social::FixedLateralSpread<double>{});
  return s;
}

// A 12 m × 4 m corridor crossed at x = 6 by a wall of people 0.5 m apart, facing the robot, with
// one gap (1.5 m wide, centred at y = 3.0, off the straight line y = 2). Social field as in the
// room, with σ_si fixed at 0.3 m so that the gap is as described.
Scene corridor() {
  Scene s("corridor, wall with a gap", P2(12, 4), P2(0.5, 2.0), P2(11.5, 2.0));
  std::vector<proxemics::social::Persond> people;
  for (const double y : {0.25, 0.75, 1.25, 1.75, 2.25, 3.75}) {
    proxemics::social::Persond person;
    person.position = P2(6.0, y);
    person.facing = pi;
    person.sigma_si = 0.3;
    people.push_back(person);
  }
  s.field.social.emplace(std::move(people), proxemics::social::FieldParameters<double>{}, s.start,
                         proxemics::social::FixedLateralSpread<double>{0.3});
  return s;
}

// 30 isotropic bumps (amplitude U[0.5, 1.5], σ U[0.3, 0.8] m, centres U[1, 9]²) in a 10 m box,
// from start (0.5, 0.5) to goal (9.5, 9.5); a new field for every seed.
Scene random_bumps(std::uint64_t seed) {
  std::mt19937_64 rng(1000003u * (seed + 1));
  std::uniform_real_distribution<double> amplitude(0.5, 1.5), sigma(0.3, 0.8), centre(1.0, 9.0);
  Scene s("random bumps (30)", P2(10, 10), P2(0.5, 0.5), P2(9.5, 9.5));
  for (int k = 0; k < 30; ++k) {
    Bump b;
    b.amplitude = amplitude(rng);
    b.sigma = sigma(rng);
    b.centre = P2(centre(rng), centre(rng));
    s.field.bumps.push_back(b);
  }
  return s;
}

// ---- The common settings: benchmarks/planner_common.hpp; motions checked every step / 10 -------

double motion_check_step(const Common& c) { return c.step / 10.0; }

struct Run {
  bool solved = false;
  double time_s = 0.0;
  std::vector<P2> path;
  double evaluations_per_iteration = std::nan("");  // ours only
  double seconds_per_iteration = std::nan("");      // ours only
};

using Planner = std::function<Run(const Scene&, const Common&, std::uint32_t seed)>;

proxemics::planning::TrrtSettings our_settings(const Common& c, std::uint32_t seed) {
  return proxemics::benchmarks::our_settings(c, seed, motion_check_step(c));
}

template <template <class, int, class, class> class Algorithm>
Run run_ours(const Scene& scene, const Common& c, std::uint32_t seed,
             proxemics::planning::TransitionTest test) {
  auto settings = our_settings(c, seed);
  settings.transition = test;
  const Algorithm<SceneField, 2, proxemics::planning::AlwaysValid, std::mt19937_64> planner(
      scene.field, proxemics::planning::Box<2>{scene.lower, scene.upper}, settings);
  const auto t0 = std::chrono::steady_clock::now();
  auto result = planner.solve(scene.start, scene.goal);
  Run run;
  run.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.solved = result.solved();
  run.path = std::move(result.path);
  const auto iterations = static_cast<double>(std::max<std::size_t>(1, result.stats.iterations));
  run.evaluations_per_iteration = static_cast<double>(result.stats.cost_evaluations) / iterations;
  run.seconds_per_iteration = run.time_s / iterations;
  return run;
}

#ifdef PROXEMICS_HAVE_OMPL
proxemics::ompl::BoxProblem<2> ompl_problem(const Scene& scene, const Common& c) {
  const proxemics::planning::Box<2> box{scene.lower, scene.upper};
  return proxemics::benchmarks::ompl_problem(box, scene.start, scene.goal, c, motion_check_step(c));
}

Run run_ompl(const Scene& scene, const Common& c, std::uint32_t seed,
             proxemics::ompl::PlannerKind kind) {
  auto solution =
      proxemics::benchmarks::solve_ompl(ompl_problem(scene, c), scene.field, kind, seed, c);
  Run run;
  run.solved = solution.exact;
  run.time_s = solution.time_s;
  if (run.solved) run.path = std::move(solution.path);
  return run;
}
#endif

// The mean time of one field evaluation, at 2,000 uniform points of each scene's box (in turn,
// so that every seed's field counts).
double seconds_per_evaluation(const std::vector<Scene>& scenes) {
  constexpr std::size_t per_scene = 2000;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<P2> points;
  for (const Scene& sc : scenes)
    for (std::size_t k = 0; k < per_scene; ++k)
      points.push_back(sc.lower + P2(u(rng), u(rng)).cwiseProduct(sc.upper - sc.lower));
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < points.size(); ++i)
    sink += scenes[i / per_scene].field.cost(points[i]);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (sink == -1.0) std::printf(" ");  // keeps the loop
  return seconds / static_cast<double>(points.size());
}

// ---- Statistics and the table ------------------------------------------------------------------

struct Summary {
  std::string planner;
  double success = 0.0;
  double time_ms = 0.0;
  double mechanical_work = 0.0;
  double integral_cost = 0.0;
  double length = 0.0;
  std::vector<double> work_by_seed;  // NaN where the run failed
};

// 95 % percentile-bootstrap interval of median(a) / median(b) over the seeds solved by both,
// resampling seeds jointly (a field per seed for the bumps): is a work ratio distinguishable
// from 1 with this many seeds? 2,000 resamples, a fixed generator: the interval repeats.
std::pair<double, double> ratio_interval(const std::vector<double>& a,
                                         const std::vector<double>& b) {
  std::vector<std::size_t> both;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (!std::isnan(a[i]) && !std::isnan(b[i])) both.push_back(i);
  if (both.empty()) return {std::nan(""), std::nan("")};
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(0, both.size() - 1);
  std::vector<double> ratios, sa(both.size()), sb(both.size());
  for (int r = 0; r < 2000; ++r) {
    for (std::size_t k = 0; k < both.size(); ++k) {
      const std::size_t i = both[pick(rng)];
      sa[k] = a[i];
      sb[k] = b[i];
    }
    ratios.push_back(median(sa) / median(sb));
  }
  std::sort(ratios.begin(), ratios.end());
  return {ratios[50], ratios[1949]};  // the 2.5th and 97.5th percentiles
}

Summary summarize(const std::string& name, const std::vector<Scene>& scenes,
                  const std::vector<Run>& runs, const Common& c) {
  std::vector<double> times, work, integral, length, by_seed;  // by_seed: NaN where unsolved
  std::size_t solved = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    times.push_back(r.solved ? r.time_s : c.time_budget);
    if (!r.solved) {
      by_seed.push_back(std::nan(""));
      continue;
    }
    ++solved;
    const auto costs = proxemics::planning::evaluate_path(scenes[i].field, r.path);
    work.push_back(costs.mechanical_work);
    by_seed.push_back(costs.mechanical_work);
    integral.push_back(costs.integral_cost);
    length.push_back(costs.length);
  }
  Summary s;
  s.planner = name;
  s.success = runs.empty() ? 0.0 : static_cast<double>(solved) / static_cast<double>(runs.size());
  s.time_ms = 1e3 * median(times);
  s.mechanical_work = median(work);
  s.integral_cost = median(integral);
  s.length = median(length);
  s.work_by_seed = std::move(by_seed);
  return s;
}

void print_table(const std::string& field, const std::vector<Summary>& rows, std::size_t ref) {
  std::printf("\n### %s\n\n", field.c_str());
  std::printf(
      "| planner | success | median time [ms] | median mech. work | median integral cost "
      "| median length [m] | time / OMPL TRRT | work / OMPL TRRT | work ratio 95%% CI "
      "| integral / OMPL TRRT |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Summary& s : rows) {
    const Summary& r = rows[std::min(ref, rows.size() - 1)];
    const auto ci = ratio_interval(s.work_by_seed, r.work_by_seed);
    std::printf("| %s | %.0f%% | %.3g | %.4g | %.4g | %.3g | %.3f | %.3f | %.2f–%.2f | %.3f |\n",
                s.planner.c_str(), 100.0 * s.success, s.time_ms, s.mechanical_work, s.integral_cost,
                s.length, s.time_ms / r.time_ms, s.mechanical_work / r.mechanical_work, ci.first,
                ci.second, s.integral_cost / r.integral_cost);
  }
  std::fflush(stdout);
}

struct Options {
  int seeds = 50;
  int first_seed = 0;
  long ancestors = -1;  // -1: the default
  bool warm_up = false;
  bool settle = true;
  bool classic_first = false;
  double reach = 0.0;  // 0: the default
  double time_budget = 5.0;
  std::size_t growth = 100000;
  int flat_queries = 100;
};

const cli::Program program{
    "trrt_vs_ompl",
    "usage: trrt_vs_ompl [--seeds N] [--first-seed N] [--time-budget S] [--growth MAX_ITERATIONS]\n"
    "                    [--flat QUERIES] [--ancestors K] [--reach R] [--warm-up] [--no-settle]\n"
    "                    [--classic-first]\n",
    "  --seeds N           seeds per field, 1 to 100000 (default 50)\n"
    "  --first-seed N      the first seed, 0 to 2^30 (default 0; held-out runs)\n"
    "  --time-budget S     time budget per solve [s], > 0 (default 5)\n"
    "  --growth N          the growth table up to N iterations, 0 to 2^30 (default 100000;\n"
    "                      below 1000: none)\n"
    "  --flat QUERIES      queries per height of the nearly flat fields, 0 to 2^30 (default 100; "
    "0: none)\n"
    "  --ancestors K       our planners' parent choice among K ancestors, 0 to 2^30 (default "
    "TrrtSettings')\n"
    "  --reach R           within R steps, >= 1 (default TrrtSettings')\n"
    "  --warm-up           every run first made untimed\n"
    "  --no-settle         no heap settling before a timed run\n"
    "  --classic-first     the \"classic\" row before the default one\n"
    "  --help, -h          this text (docs/benchmarks.md explains the options)\n"};

Options parse(int argc, char** argv) {
  constexpr unsigned long long most = 1ULL << 30;
  Options o;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--seeds"))
      o.seeds = static_cast<int>(args.count(1, 100000));  // a scene per seed
    else if (args.is("--time-budget"))
      o.time_budget = args.number_above(0.0);
    else if (args.is("--flat"))
      o.flat_queries = static_cast<int>(args.count(0, most));
    else if (args.is("--growth"))
      o.growth = static_cast<std::size_t>(args.count(0, most));
    else if (args.is("--warm-up"))
      o.warm_up = true;
    else if (args.is("--no-settle"))
      o.settle = false;
    else if (args.is("--classic-first"))
      o.classic_first = true;
    else if (args.is("--first-seed"))
      o.first_seed = static_cast<int>(args.count(0, most));
    else if (args.is("--ancestors"))
      o.ancestors = static_cast<long>(args.count(0, most));
    else if (args.is("--reach"))
      o.reach = args.number(1.0);
    else
      args.unknown();
  }
  return o;
}

// How time and tree size grow with the iteration budget: the goal cannot be reached (tolerance
// 1e-9, no goal bias), so every planner spends exactly its budget.
void growth_table(std::size_t max_iterations, const Common& c, bool settle) {
  if (max_iterations < 1000) return;
  const Scene scene = room(5);
  std::printf("\n### Growth: room with 5 people, unreachable goal, iteration budget\n\n");
  std::printf(
      "| iterations | ours T-RRT (Devaurs) nodes | time [ms] | ours T-RRT (Jaillet) nodes | time "
      "[ms]"
      " | ours RRT nodes | time [ms]"
#ifdef PROXEMICS_HAVE_OMPL
      " | OMPL TRRT nodes | time [ms]"
#endif
      " |\n|---|---|---|---|---|---|---"
#ifdef PROXEMICS_HAVE_OMPL
      "|---|---"
#endif
      "|\n");
  for (std::size_t n = 1000; n <= max_iterations; n *= 10) {
    std::printf("| %zu", n);
    for (const auto test : {proxemics::planning::TransitionTest::devaurs,
                            proxemics::planning::TransitionTest::jaillet,
                            proxemics::planning::TransitionTest::none}) {
      auto s = our_settings(c, 1);
      s.transition = test;
      s.goal_tolerance = 1e-9;
      s.goal_bias = 0.0;
      s.max_iterations = n;
      s.max_time = std::numeric_limits<double>::infinity();
      const proxemics::planning::Trrt planner(
          scene.field, proxemics::planning::Box<2>{scene.lower, scene.upper}, s);
      if (settle) settle_heap();
      const auto result = planner.solve(scene.start, scene.goal);
      std::printf(" | %zu | %.3g", result.stats.nodes, 1e3 * result.stats.time_seconds);
    }
#ifdef PROXEMICS_HAVE_OMPL
    ::ompl::RNG::setSeed(2);
    auto q = ompl_problem(scene, c);
    q.goal_tolerance = 1e-9;
    auto setup = proxemics::ompl::make_simple_setup(q, scene.field);
    Common unbiased = c;
    unbiased.goal_bias = 0.0;
    setup->setPlanner(proxemics::benchmarks::ompl_planner(proxemics::ompl::PlannerKind::trrt,
                                                          setup->getSpaceInformation(), unbiased));
    std::size_t checks = 0;  // TRRT checks the condition once per iteration
    if (settle) settle_heap();
    const auto solution = proxemics::ompl::solve_points(
        *setup, ::ompl::base::PlannerTerminationCondition([&checks, n] { return ++checks > n; }));
    ::ompl::base::PlannerData data(setup->getSpaceInformation());
    setup->getPlannerData(data);
    std::printf(" | %u | %.3g", data.numVertices(), 1e3 * solution.time_s);
#endif
    std::printf(" |\n");
    std::fflush(stdout);
  }
}

// Nearly flat fields: how many random queries each transition test solves within the
// experiment's leg budget (4,000 iterations, step 0.15 m, tolerance 0.1 m) when four bumps in a
// 7.5 m room have height 1, 1e-2, 1e-4 or 1e-8 — ours only (the point is our default).
void flat_table(int queries) {
  if (queries < 1) return;
  std::printf(
      "\n### Nearly flat fields: queries solved of %d (4 bumps of height h in a 7.5 m room, "
      "4000 iterations, step 0.15 m, tolerance 0.1 m)\n\n",
      queries);
  std::printf(
      "| bump height h | ours T-RRT (Devaurs, default) | ours T-RRT (Jaillet) |\n|---|---|---|\n");
  for (const double height : {1.0, 1e-2, 1e-4, 1e-8}) {
    int solved[2] = {0, 0};
    for (int q = 0; q < queries; ++q) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(q));
      std::uniform_real_distribution<double> u(0.5, 7.0);
      const auto point =
          [&] {  // x before y: the order of two calls in one expression is unspecified
            const double x = u(rng);
            return P2(x, u(rng));
          };
      SceneField field;
      for (int k = 0; k < 4; ++k) field.bumps.push_back(Bump{point(), 0.5, height});
      const P2 start = point();
      const P2 goal = point();
      int k = 0;
      for (const auto test : {proxemics::planning::TransitionTest::devaurs,
                              proxemics::planning::TransitionTest::jaillet}) {
        proxemics::planning::TrrtSettings s;
        s.step = 0.15;
        s.goal_tolerance = 0.1;
        s.max_iterations = 4000;
        s.seed = static_cast<std::uint64_t>(q);
        s.transition = test;
        const proxemics::planning::Trrt planner(
            field, proxemics::planning::Box<2>{P2(0, 0), P2(7.5, 7.5)}, s);
        solved[k++] += planner.solve(start, goal).solved() ? 1 : 0;
      }
    }
    std::printf("| %g | %d | %d |\n", height, solved[0], solved[1]);
  }
  std::fflush(stdout);
}

int compare(int argc, char** argv) {
  const Options options = parse(argc, argv);
  Common c;
  c.time_budget = options.time_budget;
  if (options.ancestors >= 0) c.ancestor_parents = static_cast<std::size_t>(options.ancestors);
  if (options.reach > 0.0) c.ancestor_reach = options.reach;
#ifdef PROXEMICS_HAVE_OMPL
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);  // silences the reseeding message (see run_ompl)
#endif

  using proxemics::planning::TransitionTest;
  std::vector<std::pair<std::string, Planner>> planners = {
      {"ours T-RRT (default: Devaurs test)",
       [](const Scene& s, const Common& k, std::uint32_t seed) {
         return run_ours<proxemics::planning::Trrt>(s, k, seed, TransitionTest::devaurs);
       }},
      {"ours T-RRT (Devaurs, classic: no parent choice)",
       [](const Scene& s, const Common& k, std::uint32_t seed) {
         Common classic = k;
         classic.ancestor_parents = 0;
         return run_ours<proxemics::planning::Trrt>(s, classic, seed, TransitionTest::devaurs);
       }},
      {"ours T-RRT (Jaillet test)",
       [](const Scene& s, const Common& k, std::uint32_t seed) {
         return run_ours<proxemics::planning::Trrt>(s, k, seed, TransitionTest::jaillet);
       }},
      {"ours BiT-RRT (Devaurs test)",
       [](const Scene& s, const Common& k, std::uint32_t seed) {
         return run_ours<proxemics::planning::BiTrrt>(s, k, seed, TransitionTest::devaurs);
       }},
      {"ours BiT-RRT (Jaillet test)",
       [](const Scene& s, const Common& k, std::uint32_t seed) {
         return run_ours<proxemics::planning::BiTrrt>(s, k, seed, TransitionTest::jaillet);
       }},
  };
  // The default row first, after the other library's planners (or, --classic-first, second).
  if (options.classic_first) std::swap(planners[0], planners[1]);
  const std::size_t ours_default = options.classic_first ? 1 : 0;
  std::size_t reference = 0;
#ifdef PROXEMICS_HAVE_OMPL
  reference = planners.size();
  planners.push_back({"OMPL TRRT", [](const Scene& s, const Common& k, std::uint32_t seed) {
                        return run_ompl(s, k, seed, proxemics::ompl::PlannerKind::trrt);
                      }});
  planners.push_back({"OMPL BiTRRT", [](const Scene& s, const Common& k, std::uint32_t seed) {
                        return run_ompl(s, k, seed, proxemics::ompl::PlannerKind::bitrrt);
                      }});
#endif

  std::printf(
      "trrt_vs_ompl: seeds %d..%d per field, time budget %g s, step (range) %g m, goal "
      "tolerance %g m, goal bias %g, motion checks every %g m, length weight %g; ours: parent "
      "choice among %zu ancestors within %g steps\n",
      options.first_seed, options.first_seed + options.seeds - 1, c.time_budget, c.step,
      c.goal_tolerance, c.goal_bias, motion_check_step(c), c.path_length_weight, c.ancestor_parents,
      c.ancestor_reach);
  std::printf(
      "time: median wall-clock time to the first solution, failures counted at the budget%s%s;"
      " costs: medians over the solved runs, by planning/path_cost.hpp\n",
      options.warm_up ? " (each timed run after the same run untimed)" : "",
      options.settle ? "; the heap settled before each run" : "");

  std::vector<std::function<Scene(std::uint64_t)>> fields = {
      [](std::uint64_t) { return room(3); }, [](std::uint64_t) { return room(4); },
      [](std::uint64_t) { return room(5); }, [](std::uint64_t) { return corridor(); },
      [](std::uint64_t seed) { return random_bumps(seed); }};
  for (const auto& make_scene : fields) {
    std::vector<Scene> scenes;
    for (int seed = options.first_seed; seed < options.first_seed + options.seeds; ++seed) {
      scenes.push_back(make_scene(static_cast<std::uint64_t>(seed)));
    }
    // Seeds outermost, so that a change in the machine's load hits every planner alike.
    std::vector<std::vector<Run>> runs(planners.size());
    for (int i = 0; i < options.seeds; ++i) {
      for (std::size_t k = 0; k < planners.size(); ++k) {
        const Scene& scene = scenes[static_cast<std::size_t>(i)];
        const auto seed = static_cast<std::uint32_t>(options.first_seed + i);
        if (options.warm_up) (void)planners[k].second(scene, c, seed);  // the same run, untimed
        if (options.settle) settle_heap();
        runs[k].push_back(planners[k].second(scene, c, seed));
      }
    }
    std::vector<Summary> rows;
    for (std::size_t k = 0; k < planners.size(); ++k) {
      rows.push_back(summarize(planners[k].first, scenes, runs[k], c));
    }
    print_table(scenes.front().name, rows, reference);
    // Our default's iterations: field evaluations and time, and the field's share of that time
    // with the field timed apart (its cost at uniform points of each seed's box).
    double evaluations = 0.0;
    double per_iteration = 0.0;
    for (const Run& r : runs[ours_default]) {
      evaluations += r.evaluations_per_iteration;
      per_iteration += r.seconds_per_iteration;
    }
    const auto n = static_cast<double>(runs[ours_default].size());
    const double field_s = seconds_per_evaluation(scenes);
    std::printf(
        "\n%s: %.3f field evaluations per iteration (OMPL's TRRT makes 3 per sample past its "
        "expansion control), %.0f ns per iteration; the field alone, %.0f ns per evaluation, "
        "is %.0f %% of that (means over the seeds)\n",
        planners[ours_default].first.c_str(), evaluations / n, 1e9 * per_iteration / n,
        1e9 * field_s, 100.0 * field_s * evaluations / per_iteration);
  }

#ifdef PROXEMICS_HAVE_OMPL
  // Reseeding check: the same seed twice gives the same OMPL path.
  const Scene scene = room(4);
  const Run a = run_ompl(scene, c, 3, proxemics::ompl::PlannerKind::trrt);
  const Run b = run_ompl(scene, c, 3, proxemics::ompl::PlannerKind::trrt);
  std::printf("\nOMPL reseeding reproducible in one process: %s\n",
              a.solved && b.solved && a.path == b.path ? "yes" : "no");
#endif
  growth_table(options.growth, c, options.settle);
  flat_table(options.flat_queries);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return compare(argc, argv); });
}
