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
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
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
  p.geometry.interaction_level = s.protocol.feedback.interaction_level();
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
  double reward_sd = 0.0;    ///< Gaussian noise on R, as a fraction of the person's reward range
  double flip = 0.0;         ///< probability that a yes/no answer is flipped
  double reaction_sd = 0.0;  ///< Gaussian noise on a reaction distance, metres
};

/// @brief A person outside the robot's model family: an elliptical private boundary with its own
/// front and side radii, and a comfort that falls as exp(ln(e⁻²) ρ^k) with the elliptical radius
/// ρ (ρ = 1 on B_p), so the band [B_p, B_i] is (ln e⁻³ / ln e⁻²)^(1/k) = 1.5^(1/k) times B_p
/// wide on every ray, where the model's Gaussian gives 1.22 for every person.
struct EllipseComfort {
  double front = 0.8;     ///< B_p straight ahead, metres, > 0
  double side = 0.5;      ///< B_p to the side, metres, > 0
  double exponent = 2.0;  ///< k > 0
};

/// @brief Who a simulated person is, beyond the scenario: by default the scenario's ground truth.
struct PersonTruth {
  /// Their own ground-truth means (on the grid) instead of the scenario's.
  std::optional<social::RelationshipMeans<double>> means;
  /// A person outside the model family (then `means` is not used).
  std::optional<EllipseComfort> ellipse;
};

/// @brief The referee and simulated person for person i of a scenario: the ground-truth field,
/// the approach ray, the reward of every means state of the robot's model.
class PersonReferee {
 public:
  /// @param s the scenario (its truth is read here, by the referee only)
  /// @param i the person
  /// @param memory the memory's parameters (the robot's model and geometry: the referee ranks the
  ///   states the robot can propose)
  /// @param who the person's own truth (default: the scenario's)
  PersonReferee(const Scenario& s, std::size_t i, const personal::MemoryParameters& memory,
                const PersonTruth& who = {})
      : person_(s.people.at(i)),
        robot_(s.robot_start),
        feedback_(s.protocol.feedback),
        pre_approach_(s.protocol.visit.pre_approach_distance),
        angle_(memory.geometry.approach_angle),
        ellipse_(who.ellipse) {
    const social::RelationshipModel<double> truth =
        memory.geometry.model.with_means(who.means ? *who.means : s.truth.relationship_means());
    social::Person<double> p = person_;
    p.sigma_si = truth.sigma_si(p.gender, 100.0 * (p.position - robot_).norm(), p.relationship);
    truth_ = social::SocialField<double>({p}, memory.geometry.field);
    if (ellipse_) {
      const EllipseComfort& e = *ellipse_;
      if (!(e.front > 0.0 && e.side > 0.0 && e.exponent > 0.0))
        throw std::invalid_argument(
            "proxemics::experiment::PersonReferee: ellipse radii and exponent must be > 0");
      const double g = std::hypot(std::cos(angle_) / e.front, std::sin(angle_) / e.side);
      b_p_ = 1.0 / g;
      b_i_ = std::pow(std::log(feedback_.interaction_level()) / std::log(feedback_.private_level()),
                      1.0 / e.exponent) /
             g;
    } else {
      b_p_ = social::level_set_distance(truth_, 0, angle_, feedback_.private_level());
      b_i_ = social::level_set_distance(truth_, 0, angle_, feedback_.interaction_level());
    }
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

  /// The person's comfort at q: the ground-truth field, or the elliptical comfort.
  double comfort(const Point& q) const {
    if (!ellipse_) return truth_.person_cost(0, q);
    const Point v = q - person_.position;
    const double c = std::cos(person_.facing), s = std::sin(person_.facing);
    const double x = (c * v.x() + s * v.y()) / ellipse_->front;
    const double y = (-s * v.x() + c * v.y()) / ellipse_->side;
    return std::exp(std::log(feedback_.private_level()) *
                    std::pow(std::hypot(x, y), ellipse_->exponent));
  }

  /// ID and UD of a straight approach from the pre-approach point to `distance` (Eq. 12, 13; the
  /// band reading). The field is symmetric about the facing, so either side's ray gives the same.
  Degrees band(double distance) const {
    const Point u(std::cos(person_.facing + angle_), std::sin(person_.facing + angle_));
    const auto f = [this](const Point& q) { return comfort(q); };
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
  /// Some state of the robot's model stops the robot inside the person's band (for a person
  /// outside the model family, not always so).
  bool reachable() const {
    for (std::size_t k = 0; k < reward_.size(); ++k)
      if (std::isfinite(reward_[k]) && in_band_distance(distance_[k])) return true;
    return false;
  }
  /// An approach to `d` ends inside the person's B_p (an intrusion they feel).
  bool intrudes(double d) const { return d < b_p_ * (1.0 - feedback_.boundary_tolerance); }

  /// @brief Answers an approach to `distance` into `memory`'s pending proposal for this person
  /// (any memory with PersonalMemory's three feedback calls).
  template <class Memory, class Rng>
  void answer(Memory& memory, double distance, Answer kind, const AnswerNoise& noise,
              Rng& rng) const {
    switch (kind) {
      case Answer::reward: {
        double r = band_reward(distance);
        if (noise.reward_sd > 0.0)
          r += std::normal_distribution<double>(0.0, noise.reward_sd * reward_range())(rng);
        memory.feedback(person_.id, personal::Reward{r});
        return;
      }
      case Answer::reaction:
        if (intrudes(distance)) {
          double at = b_p_;
          if (noise.reaction_sd > 0.0)
            at = std::max(0.0, at + std::normal_distribution<double>(0.0, noise.reaction_sd)(rng));
          memory.feedback(person_.id, personal::ReactedAt{at});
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
  std::optional<EllipseComfort> ellipse_;
  social::SocialField<double> truth_;
  double b_p_ = 0.0, b_i_ = 0.0;
  std::vector<double> reward_, distance_, best_distances_;
  std::vector<Degrees> degrees_;
  double best_ = 0.0, worst_ = 0.0;
};

/// @brief The baselines a learner is compared with.
enum class Baseline {
  random,  ///< uniformly random means every meeting; the model is the best-rewarded one tried
  stay     ///< the initial means forever
};

/// @brief A baseline with PersonalMemory's loop calls (propose, the three feedbacks,
/// best_state). Answers become rewards as the memory's R-learner reads them: yes +1, no −1, a
/// reaction −min(1, |approach − reaction| / reaction_scale).
class BaselineMemory {
 public:
  BaselineMemory(personal::MemoryParameters mp, Baseline kind, std::uint64_t seed)
      : mp_((mp.validate(), std::move(mp))), kind_(kind), rng_{seed} {
    const learning::GridSpace space = mp_.geometry.space();
    initial_ = space.encode(
        space.point_of({mp_.initial.familiar, mp_.initial.acquaintance, mp_.initial.stranger}));
  }

  const personal::Proposal& propose(const personal::Observation& o, const Point& robot) {
    auto it = people_.find(o.id);
    if (it == people_.end()) {
      Person p;
      p.chain = personal::ApproachChain(mp_.geometry, o, robot);
      for (const auto& n : p.chain.nodes())
        p.states.insert(p.states.end(), n.states.begin(), n.states.end());
      const std::size_t n = mp_.geometry.space().num_states();
      p.mean.assign(n, 0.0);
      p.answers.assign(n, 0);
      it = people_.emplace(o.id, std::move(p)).first;
    }
    Person& p = it->second;
    const std::size_t s =
        kind_ == Baseline::stay ? initial_ : p.states[rng_.below(p.states.size())];
    p.pending.state = s;
    p.pending.means = mp_.geometry.means_of(mp_.geometry.space().decode(s));
    p.pending.sigma_si = p.chain.sigma_si(s);
    p.pending.approach_distance = p.chain.approach_distance(s);
    return p.pending;
  }
  void feedback(const std::string& id, personal::Reward r) { learn(id, r.value); }
  void feedback(const std::string& id, personal::Acceptable a) { learn(id, a.yes ? 1.0 : -1.0); }
  void feedback(const std::string& id, personal::ReactedAt d) {
    const Person& p = people_.at(id);
    learn(id,
          -std::min(1.0, std::abs(p.pending.approach_distance - d.distance) / mp_.reaction_scale));
  }
  /// The tried state of largest mean reward (the earliest on ties); the initial means if none.
  std::size_t best_state(const std::string& id) const {
    const auto it = people_.find(id);
    if (it == people_.end() || kind_ == Baseline::stay) return initial_;
    const Person& p = it->second;
    std::size_t best = initial_;
    for (std::size_t s : p.tried)
      if (p.answers[best] == 0 || p.mean[s] > p.mean[best]) best = s;
    return best;
  }

 private:
  struct Person {
    personal::ApproachChain chain;
    std::vector<std::size_t> states, tried;
    std::vector<double> mean;
    std::vector<std::uint32_t> answers;
    personal::Proposal pending;
  };
  void learn(const std::string& id, double reward) {
    Person& p = people_.at(id);
    const std::size_t s = p.pending.state;
    if (p.answers[s]++ == 0) p.tried.push_back(s);
    p.mean[s] += (reward - p.mean[s]) / static_cast<double>(p.answers[s]);
  }

  personal::MemoryParameters mp_;
  Baseline kind_;
  personal::detail::SplitMix64 rng_;
  std::size_t initial_ = 0;
  std::map<std::string, Person> people_;
};

/// @brief The one propose → answer → feedback loop of every personal run: `tours` tours, each
/// meeting the people in `order`; `observer.proposed(tour, i, proposal)` sees each proposal
/// before `answer(i, proposal)` feeds the person's answer back, `observer.toured(tour, memory)`
/// each finished tour.
template <class Memory, class Person, class AnswerFn, class Observer>
void meet_people(Memory& memory, const std::vector<Person>& people,
                 const std::vector<std::size_t>& order, std::size_t tours, AnswerFn&& answer,
                 Observer&& observer) {
  for (std::size_t t = 0; t < tours; ++t) {
    for (std::size_t i : order) {
      const personal::Proposal& p = memory.propose(people[i].observation(), people[i].robot());
      observer.proposed(t, i, p);
      answer(i, p);
    }
    observer.toured(t, memory);
  }
}

/// @brief One seed of a personal run on a cast.
struct PersonalRun {
  std::vector<std::size_t> final_state;  ///< per person: best_state() at the end
  std::vector<std::optional<std::size_t>>
      first_best;  ///< per person: first tour (1-based) proposing a best state
  std::optional<std::size_t>
      first_all_best;  ///< first tour in which every person's proposal was best
  /// Per checkpoint (CastRunOptions::checkpoints within the tours): people whose best_state is a
  /// best one (the judge), an exact reward tie, inside their band [B_p, B_i].
  std::vector<std::size_t> curve_best, curve_exact, curve_band;
  /// Per person: approaches inside their B_p in the first `intrusion_window` meetings, and after
  /// the first meeting whose proposal was a best one.
  std::vector<std::size_t> intrusions, late_intrusions;
  /// Newcomers (met once each after the tours) whose first approach is inside [B_p, B_i].
  std::size_t newcomers_in_band = 0;
};

/// @brief What a personal run is judged by.
struct PersonalJudge {
  Answer kind = Answer::reward;
  double tolerance =
      0.005;  ///< metres: a state within this of a best state's approach distance is best
  bool best(const PersonReferee& r, std::size_t state) const {
    return kind == Answer::reward ? r.is_best(state, tolerance) : r.in_band(state);
  }
  /// The same with exact reward ties only (no tolerance).
  bool exact(const PersonReferee& r, std::size_t state) const {
    return kind == Answer::reward ? r.is_best(state, 0.0) : r.in_band(state);
  }
};

/// @brief What a run on a cast records besides its end.
struct CastRunOptions {
  std::size_t tours = 300;  ///< ≥ 1
  /// Meetings after which the learning curve is read (those beyond `tours` are skipped).
  std::vector<std::size_t> checkpoints{1, 2, 3, 5, 10, 20, 50};
  std::size_t intrusion_window = 20;  ///< meetings per person counted for intrusions
};

/// @brief Runs `memory` (PersonalMemory or BaselineMemory) over the tours of the cast (each
/// person once per tour, in order), the simulated people answering with `judge.kind` and `noise`,
/// seeded by `seed`; then meets each of `newcomers` once.
template <class Memory>
PersonalRun run_personal(Memory memory, const std::vector<PersonReferee>& people,
                         const CastRunOptions& o, const PersonalJudge& judge,
                         const AnswerNoise& noise, std::uint64_t seed,
                         const std::vector<PersonReferee>& newcomers = {}) {
  if (o.tours < 1)
    throw std::invalid_argument("proxemics::experiment::run_personal: tours must be >= 1");
  std::mt19937_64 rng(seed ^ 0x5DEECE66Dull);
  PersonalRun run;
  run.first_best.assign(people.size(), std::nullopt);
  run.intrusions.assign(people.size(), 0);
  run.late_intrusions.assign(people.size(), 0);
  std::vector<std::size_t> order(people.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  struct Observer {
    const std::vector<PersonReferee>& people;
    const CastRunOptions& o;
    const PersonalJudge& judge;
    PersonalRun& run;
    bool all = true;
    void proposed(std::size_t t, std::size_t i, const personal::Proposal& p) {
      const bool best = judge.best(people[i], p.state);
      all = all && best;
      const bool in = people[i].intrudes(p.approach_distance);
      if (in && t < o.intrusion_window) ++run.intrusions[i];
      if (in && run.first_best[i]) ++run.late_intrusions[i];
      if (best && !run.first_best[i]) run.first_best[i] = t + 1;
    }
    void toured(std::size_t t, const Memory& m) {
      if (all && !run.first_all_best) run.first_all_best = t + 1;
      all = true;
      if (std::find(o.checkpoints.begin(), o.checkpoints.end(), t + 1) == o.checkpoints.end())
        return;
      std::size_t best = 0, exact = 0, band = 0;
      for (const auto& r : people) {
        const std::size_t s = m.best_state(r.observation().id);
        best += judge.best(r, s) ? 1 : 0;
        exact += judge.exact(r, s) ? 1 : 0;
        band += r.in_band(s) ? 1 : 0;
      }
      run.curve_best.push_back(best);
      run.curve_exact.push_back(exact);
      run.curve_band.push_back(band);
    }
  } observer{people, o, judge, run};
  meet_people(
      memory, people, order, o.tours,
      [&](std::size_t i, const personal::Proposal& p) {
        people[i].answer(memory, p.approach_distance, judge.kind, noise, rng);
      },
      observer);
  for (const auto& r : people) run.final_state.push_back(memory.best_state(r.observation().id));
  for (const auto& r : newcomers) {
    const personal::Proposal& p = memory.propose(r.observation(), r.robot());
    run.newcomers_in_band += r.in_band(p.state) ? 1 : 0;
  }
  return run;
}

}  // namespace proxemics::experiment
