#pragma once
/// @file
/// @brief The experiment's protocol parameters (defaults: docs/model.md, Experiment protocol), with
/// validation.
///
/// Every number the paper leaves open is a named member here, with the default we use and a
/// check that names the parameter when it is out of range. Lengths are in metres.

#include <proxemics/learning/grid_space.hpp>
#include <proxemics/personal/means_lattice.hpp>
#include <proxemics/planning/trrt_settings.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace proxemics::experiment {

namespace detail {
inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("proxemics::experiment: " + what);
}
inline bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
inline social::RelationshipMeans<double> as_means(const std::array<double, 3>& m) {
  return {m[0], m[1], m[2]};
}
}  // namespace detail

/// Grid indices of (μ_Fam, μ_Acq, μ_Str) on the learner's grid (MeansGrid); their values are a
/// social::RelationshipMeans<double>, converted by MeansGrid::means_of and MeansGrid::index_of.
using MeansIndex = learning::GridPoint;

/// @brief Which reading of Eq. 11–13 (and which learner) a run uses.
enum class Reading {
  band,    ///< our reading: band/private feedback on the straight approaches, factored learners.
  literal  ///< The paper read literally: every path point within a distance limit, joint learner.
};

/// @brief The map the social map error is measured on (paper Fig. 5: the room).
struct Room {
  double width = 7.5;   ///< metres, > 0
  double height = 7.5;  ///< metres, > 0
  double cell = 0.05;   ///< map cell edge, metres, > 0 and ≤ min(width, height)

  void validate() const {
    detail::require(detail::finite_positive(width), "room.width must be finite and > 0");
    detail::require(detail::finite_positive(height), "room.height must be finite and > 0");
    detail::require(detail::finite_positive(cell) && cell <= width && cell <= height,
                    "room.cell must be > 0 and no larger than the room");
  }
};

/// @brief Where and how each person is visited (docs/model.md, Experiment protocol).
struct VisitParameters {
  /// The goal lies on the ray θ_i ± side_angle_deg from the person (degrees, in (0, 180)).
  double side_angle_deg = 45.0;
  /// The planner's legs end at this distance from the person on that ray (metres, > 0); the final
  /// approach from there to the goal is straight.
  double pre_approach_distance = 1.45;

  void validate() const {
    detail::require(std::isfinite(side_angle_deg) && side_angle_deg > 0.0 && side_angle_deg < 180.0,
                    "visit.side_angle_deg must be in (0, 180)");
    detail::require(detail::finite_positive(pre_approach_distance),
                    "visit.pre_approach_distance must be finite and > 0");
  }
};

/// @brief How the band reading turns a straight approach into ID and UD.
enum class BandQuadrature {
  /// ∫ over the approach, divided by `spacing` (the limit of ever finer sampling, in units of one
  /// sample every `spacing` metres): ID and UD are continuous, monotone functions of the goal.
  integral,
  /// Σ over the approach resampled into equal pieces of at most `spacing` (both ends): the sample
  /// lattice moves with the goal, so the reward jitters by about one sample between states.
  points
};

/// @brief The simulated human feedback (Eq. 11–13) in both readings.
struct FeedbackParameters {
  /// Private-area boundary B_p: the level set f_i = exp(−private_exponent) (default e⁻²).
  double private_exponent = social::private_area_exponent;
  /// Quality-interaction boundary B_i: f_i = exp(−interaction_exponent) (default e⁻³); >
  /// private_exponent.
  double interaction_exponent = social::interaction_exponent;
  /// Band reading: the length of one sample, metres (ID and UD count one unit per `spacing`
  /// metres).
  double spacing = 0.005;
  /// Band reading: exact integral (default) or the resampled points.
  BandQuadrature band_quadrature = BandQuadrature::integral;
  double k1 = 1.0;  ///< Eq. 11 weight of ID, > 0
  double k2 = 1.0;  ///< Eq. 11 weight of UD, ≥ 0
  /// Eq. 11's constant c, per person: c = c_per_person · n (> 0).
  double c_per_person = 3.0;
  /// A point with f_i ≤ exp(−private_exponent)·(1 + tolerance) counts as outside the private area,
  /// so a goal exactly on the boundary is not an intrusion.
  double boundary_tolerance = 1e-9;
  /// Literal reading: the "distance limit" of Eq. 12/13 around each person, metres.
  double literal_distance_limit = 1.5;
  /// Literal reading: spacing of the path points p (one map cell), metres.
  double literal_spacing = 0.05;

  double private_level() const { return social::boundary_level(private_exponent); }
  double interaction_level() const { return social::boundary_level(interaction_exponent); }

  void validate() const {
    detail::require(detail::finite_positive(private_exponent),
                    "feedback.private_exponent must be > 0");
    detail::require(std::isfinite(interaction_exponent) && interaction_exponent > private_exponent,
                    "feedback.interaction_exponent must be > feedback.private_exponent");
    detail::require(detail::finite_positive(spacing), "feedback.spacing must be > 0");
    detail::require(detail::finite_positive(k1), "feedback.k1 must be > 0");
    detail::require(std::isfinite(k2) && k2 >= 0.0, "feedback.k2 must be >= 0");
    detail::require(detail::finite_positive(c_per_person), "feedback.c_per_person must be > 0");
    detail::require(
        std::isfinite(boundary_tolerance) && boundary_tolerance >= 0.0 && boundary_tolerance < 1e-3,
        "feedback.boundary_tolerance must be in [0, 1e-3)");
    detail::require(detail::finite_positive(literal_distance_limit),
                    "feedback.literal_distance_limit must be > 0");
    detail::require(detail::finite_positive(literal_spacing),
                    "feedback.literal_spacing must be > 0");
  }
};

/// @brief The learner of the default protocol (docs/model.md, Experiment protocol): one R-learner
/// per membership mean.
struct LearningParameters {
  std::size_t iterations = 20000;  ///< learning iterations (one tour each), ≥ 1
  double alpha = 0.5;              ///< Q step size, (0, 1]
  /// Average-reward step size, (0, 1]. 0.001 (0.01 was tried first): ρ on a slower time scale than
  /// Q (β/α = 0.002), so ρ averages over the other learners' exploration instead of chasing it; at
  /// 0.01 the learners locked into a neighbour of the optimum (docs/reproduction.md).
  double beta = 0.001;
  double epsilon_start = 0.1;      ///< ε_t = max(epsilon_min, epsilon_start · epsilon_decay^t)
  double epsilon_decay = 0.99985;  ///< (0, 1]
  double epsilon_min = 0.005;      ///< [0, epsilon_start]
  /// Moves that break the order of the means (μ_Fam ≤ μ_Acq ≤ μ_Str) are no-ops.
  bool order_constraint = true;
  /// With the order constraint: strictly increasing means (μ_Fam < μ_Acq < μ_Str). Two equal means
  /// make two linguistic terms the same function, so the rule base can no longer tell them apart.
  bool strict_order = true;
  /// A greedy choice between equal Q values: stay (true) or a uniformly random action (false).
  /// Staying means a learner moves only when it explores or has seen a move pay off; random
  /// tie-breaking on the untrained table is a random walk of all three means at once.
  bool ties_stay = true;
  /// ρ0 = the reward of the initial means (true) or rho0_value (false).
  bool rho0_from_initial_reward = true;
  double rho0_value = 0.0;

  void validate() const {
    detail::require(iterations >= 1, "learning.iterations must be >= 1");
    detail::require(std::isfinite(alpha) && alpha > 0.0 && alpha <= 1.0,
                    "learning.alpha must be in (0, 1]");
    detail::require(std::isfinite(beta) && beta > 0.0 && beta <= 1.0,
                    "learning.beta must be in (0, 1]");
    detail::require(std::isfinite(epsilon_start) && epsilon_start >= 0.0 && epsilon_start <= 1.0,
                    "learning.epsilon_start must be in [0, 1]");
    detail::require(std::isfinite(epsilon_decay) && epsilon_decay > 0.0 && epsilon_decay <= 1.0,
                    "learning.epsilon_decay must be in (0, 1]");
    detail::require(
        std::isfinite(epsilon_min) && epsilon_min >= 0.0 && epsilon_min <= epsilon_start,
        "learning.epsilon_min must be in [0, learning.epsilon_start]");
    detail::require(std::isfinite(rho0_value), "learning.rho0 must be finite");
  }
};

/// @brief The learner of the paper-literal protocol (Sec. 3.2.2 read literally): 27 joint actions,
/// constant ε.
struct LiteralLearningParameters {
  double alpha = 0.1;    ///< (0, 1]
  double beta = 0.01;    ///< (0, 1]
  double epsilon = 0.1;  ///< [0, 1]

  void validate() const {
    detail::require(std::isfinite(alpha) && alpha > 0.0 && alpha <= 1.0,
                    "literal_learning.alpha must be in (0, 1]");
    detail::require(std::isfinite(beta) && beta > 0.0 && beta <= 1.0,
                    "literal_learning.beta must be in (0, 1]");
    detail::require(std::isfinite(epsilon) && epsilon >= 0.0 && epsilon <= 1.0,
                    "literal_learning.epsilon must be in [0, 1]");
  }
};

/// @brief The robot's side of the membership means: the initial estimate, the Gaussians' common
/// spread and the learner's grid. (The ground truth is not here: see GroundTruth.)
struct MeansGrid {
  std::array<double, 3> initial{
      {0.0, 0.5, 1.0}};    ///< μ_Fam, μ_Acq, μ_Str to start from (on the grid)
  double spread = 0.15;    ///< s of every relationship Gaussian (Eq. 7), > 0
  double grid_step = 0.1;  ///< learner grid step on [0, 1]; 1/grid_step integral

  /// The means lattice of `grid_step`, the one grid the personal memory uses too.
  personal::MeansLattice lattice() const { return personal::MeansLattice{grid_step}; }
  /// Number of grid values per mean (11 for a step of 0.1).
  int grid_size() const { return static_cast<int>(lattice().size()); }
  /// The learner's state space: three axes of grid_size() values from 0 by grid_step.
  learning::GridSpace space() const { return lattice().space(); }
  /// The value of grid index i: grid_step · i.
  double value_of(std::size_t index) const { return lattice().value_of(index); }
  /// A value of the grid (within 1e-9) in [0, 1] (MeansLattice::index_of).
  bool on_grid(double v) const { return lattice().index_of(v) != personal::MeansLattice::npos; }

  /// @brief The means at grid indices `s`: the one conversion from indices to values.
  social::RelationshipMeans<double> means_of(const MeansIndex& s) const {
    return lattice().means_of(s);
  }
  /// @brief The grid indices of `m`, if all three means lie on the grid: the one conversion from
  /// values to indices.
  std::optional<MeansIndex> index_of(const social::RelationshipMeans<double>& m) const {
    MeansIndex s;
    for (double v : {m.familiar, m.acquaintance, m.stranger}) {
      if (!on_grid(v)) return std::nullopt;
      s.push_back(lattice().index_of(v));
    }
    return s;
  }
  /// The initial means as values.
  social::RelationshipMeans<double> initial_means() const { return detail::as_means(initial); }
  /// The initial means as grid indices. @throws std::invalid_argument when they are off the grid.
  MeansIndex initial_index() const {
    const std::optional<MeansIndex> s = index_of(initial_means());
    detail::require(s.has_value(),
                    "means.initial values must lie on the learner's grid (means.grid_step)");
    return *s;
  }

  void validate() const {
    detail::require(detail::finite_positive(spread), "means.spread must be > 0");
    detail::require(personal::MeansLattice::valid_step(grid_step),
                    "means.grid_step must divide 1 into an integer number of steps between 2 and "
                    "50 (e.g. 0.1)");
    for (double v : initial) {
      detail::require(std::isfinite(v) && v >= 0.0 && v <= 1.0,
                      "means.initial values must be in [0, 1]");
      detail::require(on_grid(v),
                      "means.initial values must lie on the learner's grid (means.grid_step)");
    }
  }
};

/// @brief The simulated people's true membership means: known to the simulated people (and the
/// referee that reports the map error) only. May lie off the learner's grid.
struct GroundTruth {
  std::array<double, 3> means{{0.2, 0.5, 0.8}};  ///< μ_Fam, μ_Acq, μ_Str

  /// The means as a relationship model takes them.
  social::RelationshipMeans<double> relationship_means() const { return detail::as_means(means); }

  void validate() const {
    for (double v : means)
      detail::require(std::isfinite(v) && v >= 0.0 && v <= 1.0,
                      "means.ground_truth values must be in [0, 1]");
  }
};

/// @brief The T-RRT legs between pre-approach points (over the estimated map): the members the
/// experiment sets, with its own defaults for a 7.5 m room (docs/model.md, Experiment protocol);
/// every other T-RRT setting is planning::TrrtSettings' default (see settings()).
struct PlannerParameters {
  std::size_t max_iterations = 4000;  ///< T-RRT iterations per leg, ≥ 1
  double step = 0.15;                 ///< extension step, metres, > 0
  double goal_bias = 0.05;            ///< [0, 1]
  double goal_tolerance = 0.1;        ///< metres, > 0
  /// The transition test: Devaurs/OMPL's (default) or Jaillet's (planning/trrt_settings.hpp).
  planning::TransitionTest transition = planning::TransitionTest::devaurs;
  std::size_t shortcut_attempts =
      20;  ///< random shortcuts per leg (mechanical work never increases)
  /// The legs of the tour with means s are planned with seeds derived from (seed, s): a state's
  /// outcome is a pure function of the state, shared by every learning run of the scenario.
  std::uint64_t seed = 1;

  /// @brief The T-RRT settings of one leg: planning::TrrtSettings with the members above (the seed
  /// is the leg's, see TrrtLegs).
  planning::TrrtSettings settings() const {
    planning::TrrtSettings s;
    s.step = step;
    s.goal_bias = goal_bias;
    s.goal_tolerance = goal_tolerance;
    s.max_iterations = max_iterations;
    s.transition = transition;
    return s;
  }

  void validate() const {
    detail::require(max_iterations >= 1, "planner.max_iterations must be >= 1");
    detail::require(detail::finite_positive(step), "planner.step must be > 0");
    detail::require(std::isfinite(goal_bias) && goal_bias >= 0.0 && goal_bias <= 1.0,
                    "planner.goal_bias must be in [0, 1]");
    detail::require(detail::finite_positive(goal_tolerance), "planner.goal_tolerance must be > 0");
  }
};

/// @brief All protocol parameters of one experiment: what the robot side knows (no ground truth).
struct Protocol {
  Room room;
  MeansGrid means;
  VisitParameters visit;
  FeedbackParameters feedback;
  LearningParameters learning;
  LiteralLearningParameters literal_learning;
  PlannerParameters planner;

  void validate() const {
    room.validate();
    means.validate();
    visit.validate();
    feedback.validate();
    learning.validate();
    literal_learning.validate();
    planner.validate();
    if (learning.order_constraint) {
      const auto& m = means.initial;
      const bool ok =
          learning.strict_order ? (m[0] < m[1] && m[1] < m[2]) : (m[0] <= m[1] && m[1] <= m[2]);
      detail::require(ok, learning.strict_order
                              ? "means.initial must be strictly increasing (learning.strict_order)"
                              : "means.initial must be non-decreasing (learning.order_constraint)");
    }
  }
};

}  // namespace proxemics::experiment
