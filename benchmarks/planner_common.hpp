#pragma once
// What the planner benchmarks (trrt_vs_ompl, trrt_grid) share: the settings every planner of a
// comparison gets alike, our TrrtSettings and OMPL's problem and planner made from them, OMPL's
// timed solve, the heap settling before a timed run and the median.

#include <proxemics/planning/trrt_settings.hpp>

#ifdef PROXEMICS_HAVE_OMPL
#include <proxemics/ompl.hpp>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::benchmarks {

/// What every planner of a comparison gets alike, ours and OMPL's.
struct CommonSettings {
  double step = 0.25;            ///< δ = OMPL range [m]
  double goal_tolerance = 0.25;  ///< [m]
  double goal_bias = 0.05;       ///< OMPL TRRT's default
  double time_budget = 5.0;      ///< [s]
  double path_length_weight = 1e-5;
  /// The minimum-expansion control's frontier threshold [m], set for both when given; otherwise
  /// each planner keeps its own default (ours TrrtSettings', OMPL's 1 % of the space's extent).
  std::optional<double> frontier_threshold;
  /// Our planners' parent choice (TrrtSettings::ancestor_parents / ancestor_reach).
  std::size_t ancestor_parents = planning::TrrtSettings{}.ancestor_parents;
  double ancestor_reach = planning::TrrtSettings{}.ancestor_reach;
};

/// Our planners' settings for one run: the common ones, motions checked every
/// `motion_check_step`, the time budget deciding (no iteration cap), and the path ending at the
/// node within the tolerance, as OMPL's does.
inline planning::TrrtSettings our_settings(const CommonSettings& c, std::uint64_t seed,
                                           double motion_check_step) {
  planning::TrrtSettings s;
  s.step = c.step;
  s.goal_tolerance = c.goal_tolerance;
  s.goal_bias = c.goal_bias;
  s.max_time = c.time_budget;
  s.max_iterations = std::size_t(1) << 40;  // the time budget decides
  s.seed = seed;
  s.path_length_weight = c.path_length_weight;
  s.collision_resolution = motion_check_step;
  s.append_goal = false;  // end at the node within the tolerance, as OMPL does
  s.ancestor_parents = c.ancestor_parents;
  s.ancestor_reach = c.ancestor_reach;
  if (c.frontier_threshold) s.frontier_threshold = *c.frontier_threshold;
  return s;
}

#ifdef PROXEMICS_HAVE_OMPL
/// OMPL's query for the same run: the box, start and goal, the common tolerance and length
/// weight, motions checked every `motion_check_step`.
inline proxemics::ompl::BoxProblem<2> ompl_problem(const planning::Box<2>& bounds,
                                                   const Eigen::Vector2d& start,
                                                   const Eigen::Vector2d& goal,
                                                   const CommonSettings& c,
                                                   double motion_check_step) {
  proxemics::ompl::BoxProblem<2> q;
  q.bounds = bounds;
  q.start = start;
  q.goal = goal;
  q.goal_tolerance = c.goal_tolerance;
  q.motion_check_step = motion_check_step;
  q.path_length_weight = c.path_length_weight;
  return q;
}

/// OMPL's planner of `kind` with the common range (step), goal bias and frontier threshold.
inline ::ompl::base::PlannerPtr ompl_planner(proxemics::ompl::PlannerKind kind,
                                             const ::ompl::base::SpaceInformationPtr& si,
                                             const CommonSettings& c) {
  auto planner = proxemics::ompl::make_planner(kind, si, c.step);
  planner->params().setParam("goal_bias", std::to_string(c.goal_bias));
  if (c.frontier_threshold)
    planner->params().setParam("frontier_threshold", std::to_string(*c.frontier_threshold));
  return planner;
}

/// One timed OMPL run: seeded (OMPL treats 0 as "no seed": seed + 1), set up untimed like
/// constructing our planner, then SimpleSetup::solve() within the time budget.
/// OMPL's RNG seeds every generator from one global seed generator. OMPL 1.5 logs an error when
/// the seed changes after the first generator was made but reseeds anyway; every OMPL object here
/// is built after setSeed, so runs repeat (trrt_vs_ompl checks it).
template <class Field, class Checker = planning::AlwaysValid>
proxemics::ompl::OmplSolution<2> solve_ompl(const proxemics::ompl::BoxProblem<2>& problem,
                                            const Field& field, proxemics::ompl::PlannerKind kind,
                                            std::uint32_t seed, const CommonSettings& c,
                                            Checker checker = {}) {
  ::ompl::RNG::setSeed(seed + 1);
  auto setup = proxemics::ompl::make_simple_setup(problem, field, std::move(checker));
  setup->setPlanner(ompl_planner(kind, setup->getSpaceInformation(), c));
  setup->setup();  // untimed, like constructing our planner
  return proxemics::ompl::solve_points(
      *setup, ::ompl::base::timedPlannerTerminationCondition(c.time_budget));
}
#endif

// Untimed, before every timed run: one allocation of 64 KiB (above glibc's small-bin sizes,
// below its mmap threshold) and its release. glibc defers merging the small blocks a run frees
// (its fast bins) to the next large allocation, so without this the first large allocation of a
// run pays for the previous run's frees: OMPL's planners free thousands of small motions and
// states, and our trees allocate k-d buckets, so our first solve after OMPL's paid for OMPL's
// frees (compare trrt_vs_ompl --no-settle; docs/benchmarks.md, "Heap"). Every planner gets it,
// whatever ran before.
inline void settle_heap() {
  void* volatile block = std::malloc(std::size_t(64) << 10);
  std::free(block);
}

inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace proxemics::benchmarks
