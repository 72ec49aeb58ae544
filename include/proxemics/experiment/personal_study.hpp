#pragma once
/// @file
/// @brief Personal proxemics on any cast (docs/reproduction.md, "Personal proxemics on any cast"):
/// a generator of random casts, simulated people who answer each approach with the band reward
/// (Eq. 11–13), a yes/no answer or a reaction distance (optionally noisy), and the loop that runs
/// a personal::PersonalMemory on them: every tour visits each person once.
///
/// The memory is told nothing but the answers. The referee (`PersonReferee`) knows the ground
/// truth and the robot's model, ranks every means state by the reward it earns, and judges
/// whether a final model is a best one; it is never handed to the memory.

#include <proxemics/constants.hpp>
#include <proxemics/experiment/approach.hpp>
#include <proxemics/experiment/feedback.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/scenario.hpp>
#include <proxemics/personal/memory.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::experiment {

/// @brief How random casts are drawn.
struct CastOptions {
  std::size_t min_people = 3;       ///< ≥ 1
  std::size_t max_people = 5;       ///< ≥ min_people, ≤ 12
  double room = 7.5;                ///< square room edge, metres
  double margin = 0.8;              ///< people stand at least this far from the walls, metres
  double min_separation = 1.2;      ///< between people, metres
  double min_robot_distance = 1.0;  ///< from the robot's start, metres
  Point robot_start = Point(3.75, 0.5);
};

/// @brief A random cast (people, facings, genders, relationship degrees, ground truth) in the
/// room of the paper's scenarios; everything else as in `examples/scenarios/people4.json`.
///
/// Positions are uniform in the room less the margin, rejected when closer than min_separation to
/// another person or min_robot_distance to the robot; facings uniform; genders fair coins;
/// relationship degrees uniform within a third of [0, 1], the thirds dealt in turn from a shuffled
/// (Fam, Acq, Str), so every cast of three or more spans the three terms; the ground-truth means
/// three distinct values of the 0.1 grid, sorted.
inline Scenario random_cast(std::uint64_t seed, const CastOptions& o = {}) {
  if (o.min_people < 1 || o.max_people < o.min_people || o.max_people > 12)
    throw std::invalid_argument(
        "proxemics::experiment::random_cast: need 1 <= min_people <= max_people <= 12");
  std::mt19937_64 rng(seed);
  const auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  Scenario s;
  s.name = "cast " + std::to_string(seed);
  s.robot_start = o.robot_start;
  s.protocol.room.width = o.room;
  s.protocol.room.height = o.room;
  const auto n = static_cast<std::size_t>(
      std::uniform_int_distribution<std::size_t>(o.min_people, o.max_people)(rng));
  std::vector<int> thirds{0, 1, 2};
  std::shuffle(thirds.begin(), thirds.end(), rng);
  for (std::size_t i = 0; i < n; ++i) {
    social::Person<double> p;
    for (int attempt = 0;; ++attempt) {
      if (attempt > 10000)
        throw std::runtime_error("proxemics::experiment::random_cast: no room for the cast");
      p.position =
          Point(uniform(o.margin, o.room - o.margin), uniform(o.margin, o.room - o.margin));
      bool ok = (p.position - o.robot_start).norm() >= o.min_robot_distance;
      for (const auto& q : s.people)
        ok = ok && (p.position - q.position).norm() >= o.min_separation;
      if (ok) break;
    }
    p.facing = uniform(-pi, pi);
    p.gender =
        std::bernoulli_distribution(0.5)(rng) ? social::Gender::female : social::Gender::male;
    const int third = thirds[i % 3];
    p.relationship = uniform(third / 3.0, (third + 1) / 3.0);
    p.id = "p" + std::to_string(i + 1);
    s.people.push_back(p);
  }
  std::vector<int> grid(11);
  for (int k = 0; k < 11; ++k) grid[static_cast<std::size_t>(k)] = k;
  std::shuffle(grid.begin(), grid.end(), rng);
  std::sort(grid.begin(), grid.begin() + 3);
  s.truth.means = {grid[0] / 10.0, grid[1] / 10.0, grid[2] / 10.0};
  s.validate();
  return s;
}

/// @brief The memory parameters that match a scenario's robot: its relationship model (default:
/// relationship_model_for(s)), field, B_p level, approach ray (visit.side_angle_deg), means grid
/// and initial means.
inline personal::MemoryParameters memory_parameters_for(
    const Scenario& s, const social::RelationshipModel<double>& model) {
  for (const auto& q : s.people)
    if (s.frontal_law != FrontalLaw::paper && q.velocity.norm() > 0.0)
      throw std::invalid_argument(
          "proxemics::experiment::memory_parameters_for: the personal memory uses the paper's "
          "frontal law; "
          "this scenario has walking people and frontal_law 'growing'");
  personal::MemoryParameters p;
  p.geometry.model = model;
  p.geometry.field = s.field;
  p.geometry.private_level = s.protocol.feedback.private_level();
  p.geometry.approach_angle = approach_angle(ApproachSide::left, s.protocol.visit);
  p.geometry.grid_step = s.protocol.means.grid_step;
  p.initial = s.protocol.means.initial_means();
  p.validate();
  return p;
}

/// @brief memory_parameters_for with the scenario's own relationship model.
inline personal::MemoryParameters memory_parameters_for(const Scenario& s) {
  return memory_parameters_for(s, relationship_model_for(s));
}

/// @brief What the simulated people say about an approach.
enum class Answer {
  reward,   ///< the band reward R_i = ID_i / (UD_i + c_per_person) (Eq. 11–13)
  yes_no,   ///< yes inside the band [B_p, B_i], no inside B_p or beyond B_i
  reaction  ///< inside B_p: "too close" at B_p (ReactedAt); otherwise yes/no
};

/// @brief How the simulated people are noisy.
struct AnswerNoise {
  double reward_sd = 0.0;  ///< Gaussian noise on R, as a fraction of the person's reward range
  double flip = 0.0;       ///< probability that a yes/no answer is flipped
};

/// @brief The referee and simulated person for person i of a scenario: the ground-truth field,
/// the approach ray, the reward of every means state of the robot's model.
class PersonReferee {
 public:
  /// @param s the scenario (its truth is read here, by the referee only)
  /// @param i the person
  /// @param memory the memory's parameters (the robot's model and geometry: the referee ranks the
  ///   states the robot can propose)
  PersonReferee(const Scenario& s, std::size_t i, const personal::MemoryParameters& memory)
      : person_(s.people.at(i)),
        robot_(s.robot_start),
        feedback_(s.protocol.feedback),
        pre_approach_(s.protocol.visit.pre_approach_distance),
        angle_(memory.geometry.approach_angle) {
    const social::RelationshipModel<double> truth =
        memory.geometry.model.with_means(s.truth.relationship_means());
    social::Person<double> p = person_;
    p.sigma_si = truth.sigma_si(p.gender, 100.0 * (p.position - robot_).norm(), p.relationship);
    truth_ = social::SocialField<double>({p}, memory.geometry.field);
    b_p_ = social::level_set_distance(truth_, 0, angle_, feedback_.private_level());
    b_i_ = social::level_set_distance(truth_, 0, angle_, feedback_.interaction_level());
    // Every strictly increasing state of the robot's grid, as the memory would propose it.
    const personal::ApproachGeometry& g = memory.geometry;
    const learning::GridSpace space = g.space();
    const std::size_t n = g.grid_size();
    reward_.assign(space.num_states(), -std::numeric_limits<double>::infinity());
    distance_.assign(space.num_states(), 0.0);
    degrees_.assign(space.num_states(), Degrees{});
    const personal::Observation o = observation();
    best_ = -std::numeric_limits<double>::infinity();
    worst_ = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        for (std::size_t c = b + 1; c < n; ++c) {
          const std::size_t k = space.encode({a, b, c});
          distance_[k] = g.approach_distance(g.sigma_si(g.means_of({a, b, c}), o, robot_), o);
          degrees_[k] = band(distance_[k]);
          reward_[k] = reward(degrees_[k], feedback_.k1, feedback_.k2, feedback_.c_per_person);
          best_ = std::max(best_, reward_[k]);
          worst_ = std::min(worst_, reward_[k]);
        }
    for (std::size_t k = 0; k < reward_.size(); ++k)
      if (reward_[k] >= best_ - 1e-9 * std::abs(best_)) best_distances_.push_back(distance_[k]);
  }

  /// What the robot observes of the person.
  personal::Observation observation() const { return personal::observation_of(person_); }
  const Point& robot() const { return robot_; }

  /// ID and UD of a straight approach from the pre-approach point to `distance` (Eq. 12, 13; the
  /// band reading). The field is symmetric about the facing, so either side's ray gives the same.
  Degrees band(double distance) const {
    const Point u(std::cos(person_.facing + angle_), std::sin(person_.facing + angle_));
    const auto f = [this](const Point& q) { return truth_.person_cost(0, q); };
    return band_degrees(f, Point(person_.position + u * pre_approach_),
                        Point(person_.position + u * std::min(distance, pre_approach_)), feedback_);
  }

  /// The band reward R_i = k1 ID / (k2 UD + c_per_person) of that approach (Eq. 11).
  double band_reward(double distance) const {
    return reward(band(distance), feedback_.k1, feedback_.k2, feedback_.c_per_person);
  }

  /// The person's hidden boundaries on the approach ray, metres.
  double private_distance() const { return b_p_; }
  double interaction_distance() const { return b_i_; }

  /// The reward of a means state (flat index), −∞ for a state the memory never proposes.
  double state_reward(std::size_t state) const { return reward_.at(state); }
  /// ID and UD of the approach a means state gives (zero for a state the memory never proposes).
  const Degrees& state_degrees(std::size_t state) const { return degrees_.at(state); }
  /// The approach distance of a means state, metres.
  double state_distance(std::size_t state) const { return distance_.at(state); }
  double best_reward() const { return best_; }
  double reward_range() const { return best_ - worst_; }

  /// @brief A best state: its reward ties the best (relative 1e-9), or, with `tolerance` > 0, its
  /// approach distance lies within `tolerance` metres of a best state's.
  bool is_best(std::size_t state, double tolerance) const {
    if (reward_.at(state) >= best_ - 1e-9 * std::abs(best_)) return true;
    for (double d : best_distances_)
      if (std::abs(distance_[state] - d) <= tolerance) return true;
    return false;
  }
  /// The state stops the robot inside [B_p, B_i] (the best yes/no answer).
  bool in_band(std::size_t state) const { return in_band_distance(distance_.at(state)); }
  bool in_band_distance(double d) const {
    return d >= b_p_ * (1.0 - feedback_.boundary_tolerance) && d <= b_i_;
  }

  /// @brief Answers an approach to `distance` into `memory`'s pending proposal for this person.
  template <class Rng>
  void answer(personal::PersonalMemory& memory, double distance, Answer kind,
              const AnswerNoise& noise, Rng& rng) const {
    switch (kind) {
      case Answer::reward: {
        double r = band_reward(distance);
        if (noise.reward_sd > 0.0)
          r += std::normal_distribution<double>(0.0, noise.reward_sd * reward_range())(rng);
        memory.feedback(person_.id, personal::Reward{r});
        return;
      }
      case Answer::reaction:
        if (distance < b_p_ * (1.0 - feedback_.boundary_tolerance)) {
          memory.feedback(person_.id, personal::ReactedAt{b_p_});
          return;
        }
        [[fallthrough]];
      case Answer::yes_no: {
        bool yes = in_band_distance(distance);
        if (noise.flip > 0.0 && std::bernoulli_distribution(noise.flip)(rng)) yes = !yes;
        memory.feedback(person_.id, personal::Acceptable{yes});
        return;
      }
    }
  }

 private:
  social::Person<double> person_;
  Point robot_;
  FeedbackParameters feedback_;
  double pre_approach_;
  double angle_;
  social::SocialField<double> truth_;
  double b_p_ = 0.0, b_i_ = 0.0;
  std::vector<double> reward_, distance_, best_distances_;
  std::vector<Degrees> degrees_;
  double best_ = 0.0, worst_ = 0.0;
};

/// @brief One seed of a personal run on a cast.
struct PersonalRun {
  std::vector<std::size_t> final_state;  ///< per person: best_state() at the end
  std::vector<std::optional<std::size_t>>
      first_best;  ///< per person: first tour (1-based) proposing a best state
  std::optional<std::size_t>
      first_all_best;  ///< first tour in which every person's proposal was best
};

/// @brief What a personal run is judged by.
struct PersonalJudge {
  Answer kind = Answer::reward;
  double tolerance =
      0.005;  ///< metres: a state within this of a best state's approach distance is best
  bool best(const PersonReferee& r, std::size_t state) const {
    return kind == Answer::reward ? r.is_best(state, tolerance) : r.in_band(state);
  }
};

/// @brief Runs a memory over `tours` tours of the cast (each person once per tour, in order),
/// the simulated people answering with `kind` and `noise`, seeded by `seed`.
inline PersonalRun run_personal(const std::vector<PersonReferee>& people,
                                const personal::MemoryParameters& mp, std::size_t tours,
                                const PersonalJudge& judge, const AnswerNoise& noise,
                                std::uint64_t seed) {
  personal::PersonalMemory memory(mp, seed);
  std::mt19937_64 rng(seed ^ 0x5DEECE66Dull);
  PersonalRun run;
  run.first_best.assign(people.size(), std::nullopt);
  for (std::size_t t = 0; t < tours; ++t) {
    bool all = true;
    for (std::size_t i = 0; i < people.size(); ++i) {
      const personal::Proposal& p = memory.propose(people[i].observation(), people[i].robot());
      const bool best = judge.best(people[i], p.state);
      all = all && best;
      if (best && !run.first_best[i]) run.first_best[i] = t + 1;
      people[i].answer(memory, p.approach_distance, judge.kind, noise, rng);
    }
    if (all && !run.first_all_best) run.first_all_best = t + 1;
  }
  for (const auto& r : people) run.final_state.push_back(memory.best_state(r.observation().id));
  return run;
}

}  // namespace proxemics::experiment
