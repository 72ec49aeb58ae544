#pragma once
/// @file
/// @brief The paper's experiment composed from the library's parts (Fig. 2, Fig. 4): the robot
/// estimates the social map from its membership means, plans a tour (visit order and sides, legs
/// over the estimated map between pre-approach points, straight final approaches), the simulated
/// people answer with ID/UD on their ground-truth fields, and a learner turns the reward into
/// new means.
///
/// The three roles are separate objects: `Robot` (no ground truth), `SimulatedHuman` (the ground
/// truth, answers tours), and the referee inside `Experiment` that measures the social map error
/// for the report only.

#include <proxemics/experiment/approach.hpp>
#include <proxemics/experiment/concepts.hpp>
#include <proxemics/experiment/feedback.hpp>
#include <proxemics/experiment/learners.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/run.hpp>
#include <proxemics/experiment/scenario.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/experiment/visit_plan.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/grid.hpp>
#include <proxemics/social/spreads.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace proxemics::experiment {

/// @brief One person's term f_i of a shared field, as a callable `double(const Point&)`.
struct PersonTerm {
  std::shared_ptr<const social::SocialField<double>> field;
  std::size_t index = 0;
  double operator()(const Point& p) const { return field->person_cost(index, p); }
};

/// @brief Legs as straight segments (ignores the map): a baseline and a test double.
struct StraightLegs {
  LegResult operator()(const social::SocialField<double>& /*estimated*/, const Point& from,
                       const Point& to, std::uint64_t /*seed*/) const {
    return LegResult{{from, to}, true};
  }
};

namespace detail {
/// SplitMix64: decorrelates (run seed, state, leg) into independent planner seeds.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

template <class Spread>
social::SocialField<double> make_field(const std::vector<social::Person<double>>& people,
                                       const social::FieldParameters<double>& fp, FrontalLaw law,
                                       const Point& robot, const Spread& spread) {
  if (law == FrontalLaw::growing)
    return social::SocialField<double>(people, fp, robot, spread, social::GrowingFrontalLaw{});
  return social::SocialField<double>(people, fp, robot, spread, social::PaperFrontalLaw{});
}
}  // namespace detail

/// @brief The robot: what it observes (people's poses and social factors), its protocol and its
/// base relationship model. It is never given the ground truth.
/// @tparam Model a MeansModel (is_means_model_v, docs/concepts.md)
/// @tparam Legs a LegPlanner (is_leg_planner_v, docs/concepts.md)
template <class Model, class Legs>
class Robot {
  static_assert(
      is_means_model_v<Model>,
      "the relationship model must be copyable and have `Model with_means(const "
      "social::RelationshipMeans<double>&) const` and `double sigma_si(social::Gender, "
      "double distance_cm, double relationship) const` (see docs/concepts.md, MeansModel)");
  static_assert(is_leg_planner_v<Legs>,
                "the leg planner must be callable as `LegResult legs(const "
                "social::SocialField<double>& estimated, const Point& from, const Point& to, "
                "std::uint64_t seed) const` (see docs/concepts.md, LegPlanner)");

 public:
  Robot(std::vector<social::Person<double>> people, social::FieldParameters<double> field,
        FrontalLaw law, Point start, Protocol protocol, Model base_model, Legs legs, VisitPlan plan)
      : people_(std::move(people)),
        field_(field),
        law_(law),
        start_(start),
        protocol_(protocol),
        model_(std::move(base_model)),
        legs_(std::move(legs)),
        plan_(std::move(plan)) {}

  /// @brief The estimated social map for the means at grid indices `s` (Eq. 1–9 with the model's
  /// membership means replaced).
  social::SocialField<double> estimate(const MeansIndex& s) const {
    return detail::make_field(
        people_, field_, law_, start_,
        social::PaperLateralSpread<double, Model>(model_.with_means(protocol_.means.means_of(s))));
  }

  /// @brief The tour over an estimated map: start → (leg) → pre-approach → straight approach to
  /// the goal on the estimated boundary → straight back → (leg) → … (open tour). Legs are planned
  /// with seeds derived from `seed`.
  Tour tour(const std::shared_ptr<const social::SocialField<double>>& est,
            std::uint64_t seed) const {
    Tour t;
    t.path.push_back(start_);
    Point at = start_;
    for (std::size_t k = 0; k < plan_.order.size(); ++k) {
      const std::size_t i = plan_.order[k];
      const Approach a = make_approach(*est, i, plan_.sides[k], protocol_.visit,
                                       protocol_.feedback.private_level());
      const LegResult leg = legs_(*est, at, a.pre_approach, detail::mix(seed + k));
      t.legs_reached = t.legs_reached && leg.reached;
      for (std::size_t q = 1; q < leg.path.size(); ++q) t.path.push_back(leg.path[q]);
      // Whatever the leg did, the approach starts from the pre-approach point.
      if ((t.path.back() - a.pre_approach).norm() > 1e-12) t.path.push_back(a.pre_approach);
      t.path.push_back(a.goal);
      t.path.push_back(a.pre_approach);
      t.approaches.push_back(a);
      at = a.pre_approach;
    }
    return t;
  }

  const VisitPlan& visit_plan() const { return plan_; }
  const std::vector<social::Person<double>>& people() const { return people_; }
  const Protocol& protocol() const { return protocol_; }
  const Point& start() const { return start_; }

 private:
  std::vector<social::Person<double>> people_;
  social::FieldParameters<double> field_;
  FrontalLaw law_;
  Point start_;
  Protocol protocol_;
  Model model_;
  Legs legs_;
  VisitPlan plan_;
};

/// @brief The paper's experiment on one scenario: evaluates means states and runs learners.
/// `evaluate` and `run` are const and may be called from several threads at once.
/// @tparam Model a MeansModel, @tparam Legs a LegPlanner (checked by Robot; docs/concepts.md)
template <class Model, class Legs = StraightLegs>
class Experiment {
 public:
  using RobotType = Robot<Model, Legs>;

  /// @param s the scenario (validated)
  /// @param base_model the relationship model with its initial parameters (its means are replaced
  ///   by the learner's; the ground-truth model is
  ///   `base_model.with_means(s.truth.relationship_means())`)
  /// @param legs the leg planner
  /// @param plan the visit order and sides (see `visit_plan_for`)
  Experiment(const Scenario& s, const Model& base_model, Legs legs, VisitPlan plan)
      : scenario_(validated(s)),
        robot_(s.people, s.field, s.frontal_law, s.robot_start, s.protocol, base_model,
               std::move(legs), plan),
        human_(make_human(s, base_model)),
        grid_(social::Grid<double>::covering(
            Eigen::Vector2d(0, 0), Eigen::Vector2d(s.protocol.room.width, s.protocol.room.height),
            s.protocol.room.cell)),
        gt_map_(social::rasterize(*gt_field_, grid_, raster_options())),
        store_(std::make_shared<OutcomeStore>(means_space_.num_states())),
        initial_(s.protocol.means.initial_index()),
        target_(s.protocol.means.index_of(s.truth.relationship_means())) {}

  /// @brief The outcome of one tour with the means `s`, its legs seeded from (plan_seed, s): a pure
  /// function of its arguments.
  Outcome evaluate(const MeansIndex& s, std::uint64_t plan_seed) const {
    auto est = std::make_shared<const social::SocialField<double>>(robot_.estimate(s));
    const Tour tour = robot_.tour(est, detail::mix(plan_seed ^ detail::mix(flat_index(s))));
    Outcome o;
    o.feedback = human_.feedback(tour);
    o.legs_reached = tour.legs_reached;
    o.map_error = map_error(*est);
    return o;
  }

  /// @brief The outcome with the scenario's planner seed (protocol.planner.seed), computed once
  /// per state and shared by every run and thread.
  Outcome outcome(const MeansIndex& s) const {
    const std::size_t k = flat_index(s);
    {
      std::lock_guard<std::mutex> lock(store_->mutex);
      if (store_->values.at(k)) return *store_->values[k];
    }
    Outcome o = evaluate(s, robot_.protocol().planner.seed);
    std::lock_guard<std::mutex> lock(store_->mutex);
    if (!store_->values[k]) store_->values[k] = o;
    return *store_->values[k];
  }

  /// @brief A learning run: the default protocol (band reading, factored learners), the literal
  /// one (literal reading, joint learner), or, with learn = false, the fixed-parameter model.
  /// `seed` seeds the learner's exploration; the tours come from `outcome` (see there).
  RunRecord run(Reading reading, bool learn, std::uint64_t seed,
                std::optional<std::size_t> iterations = {}) const {
    const Protocol& p = robot_.protocol();
    RunOptions opts;
    opts.reading = reading;
    opts.learn = learn;
    opts.iterations = iterations ? *iterations : p.learning.iterations;
    opts.target = target_;
    opts.rho0_from_initial_reward = p.learning.rho0_from_initial_reward;
    std::mt19937_64 rng(detail::mix(seed * 2 + (reading == Reading::band ? 0u : 1u)));
    const auto eval = [&](const MeansIndex& s) { return outcome(s); };
    const auto n = static_cast<std::size_t>(p.means.grid_size());
    if (reading == Reading::band) {
      FactoredMeansLearner l(p.means, p.learning, p.learning.rho0_value);
      return experiment::run(l, eval, opts, n, rng);
    }
    JointMeansLearner l(p.means, p.literal_learning, p.learning.rho0_value);
    return experiment::run(l, eval, opts, n, rng);
  }

  /// The tour the robot runs with means `s` (the one `outcome(s)` judges; for figures).
  Tour tour(const MeansIndex& s) const {
    auto est = std::make_shared<const social::SocialField<double>>(robot_.estimate(s));
    return robot_.tour(est,
                       detail::mix(robot_.protocol().planner.seed ^ detail::mix(flat_index(s))));
  }

  const RobotType& robot() const { return robot_; }
  const MeansIndex& initial_state() const { return initial_; }
  /// The ground truth's grid indices, if it lies on the learner's grid.
  const std::optional<MeansIndex>& target() const { return target_; }
  const social::Grid<double>& grid() const { return grid_; }
  /// The ground-truth map (the referee's, for figures and the map error).
  const social::GridArray<double>& ground_truth_map() const { return gt_map_; }
  /// The ground-truth field (the referee's, for figures).
  const social::SocialField<double>& ground_truth_field() const { return *gt_field_; }

  /// @brief The social map error of an estimated field: mean |F_est − F_gt| over the room grid (the
  /// referee's; reported, never learned from). Cells where every f_i < 1e-9 are skipped (the
  /// rasterizer's cut-off): the error bound n·1e-9 is far below any map error reported.
  double map_error(const social::SocialField<double>& est) const {
    return social::map_error(social::rasterize(est, grid_, raster_options()), gt_map_).mean;
  }
  /// The scenario (validated).
  const Scenario& scenario() const { return scenario_; }

 private:
  struct OutcomeStore {
    explicit OutcomeStore(std::size_t states) : values(states) {}
    std::mutex mutex;
    std::vector<std::optional<Outcome>> values;
  };

  static const Scenario& validated(const Scenario& s) {
    s.validate();
    return s;
  }

  std::size_t flat_index(const MeansIndex& s) const { return means_space_.encode(s); }

  static social::RasterOptions<double> raster_options() {
    social::RasterOptions<double> o;
    o.cutoff = true;
    o.cutoff_epsilon = 1e-9;
    return o;
  }

  SimulatedHuman<PersonTerm> make_human(const Scenario& s, const Model& base) {
    gt_field_ = std::make_shared<const social::SocialField<double>>(detail::make_field(
        s.people, s.field, s.frontal_law, s.robot_start,
        social::PaperLateralSpread<double, Model>(base.with_means(s.truth.relationship_means()))));
    std::vector<PersonTerm> terms;
    std::vector<Point> positions;
    for (std::size_t i = 0; i < s.people.size(); ++i) {
      terms.push_back(PersonTerm{gt_field_, i});
      positions.push_back(s.people[i].position);
    }
    return SimulatedHuman<PersonTerm>(std::move(terms), std::move(positions), s.protocol.feedback);
  }

  Scenario scenario_;
  learning::GridSpace means_space_ = scenario_.protocol.means.space();
  RobotType robot_;
  std::shared_ptr<const social::SocialField<double>> gt_field_;  // set by make_human
  SimulatedHuman<PersonTerm> human_;
  social::Grid<double> grid_;
  social::GridArray<double> gt_map_;
  std::shared_ptr<OutcomeStore> store_;
  MeansIndex initial_;
  std::optional<MeansIndex> target_;
};

/// @brief The candidate pre-approach points of a scenario's people.
inline SideCandidates side_candidates_for(const Scenario& s) {
  std::vector<Point> pos;
  std::vector<double> facing;
  for (const auto& p : s.people) {
    pos.push_back(p.position);
    facing.push_back(p.facing);
  }
  return side_candidates(pos, facing, s.protocol.visit);
}

/// @brief The exact visit plan (order and sides, shortest open tour) of a scenario.
inline VisitPlan exact_visit_plan_for(const Scenario& s) {
  return exact_visit_plan(s.robot_start, side_candidates_for(s));
}

/// @brief The GA's visit plan of a scenario (what the robot uses; Fig. 4).
inline VisitPlan ga_visit_plan_for(const Scenario& s) {
  return ga_visit_plan(s.robot_start, side_candidates_for(s));
}

}  // namespace proxemics::experiment
