#pragma once
/// @file
/// @brief The personal memory: one learner per person id, proposing relationship means (and from
/// them σ_si and the approach distance) and learning from the feedback a robot can observe
/// (docs/model.md, "Personal proxemics").
///
/// The loop of a robot: `propose(observation, robot)` before an approach (the proposal becomes
/// the person's pending one), approach to `Proposal::approach_distance`, then `feedback(id, …)`
/// with what the person did. Save the memory with io/memory_json.hpp to keep it across restarts.

#include <proxemics/learning/grid_space.hpp>
#include <proxemics/personal/approach_learner.hpp>
#include <proxemics/personal/band_posterior.hpp>
#include <proxemics/personal/signals.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::personal {

/// @brief Everything the memory needs besides the people.
struct MemoryParameters {
  ApproachGeometry geometry;  ///< the robot's model, field, B_p level, approach ray, grid
  /// The means a new person starts from (on the grid, strictly increasing): the paper's initial
  /// estimate (0, 0.5, 1).
  social::RelationshipMeans<double> initial{0.0, 0.5, 1.0};
  LearnerParameters learner;      ///< exploration and step sizes (reward answers)
  PosteriorParameters posterior;  ///< what yes/no and reaction answers say (band_posterior.hpp)
  /// ReactedAt: an approach that ends `reaction_scale` metres or more inside the distance at which
  /// the person reacted scores −1 (metres, > 0).
  double reaction_scale = 0.1;

  /// Throws std::invalid_argument naming the parameter.
  void validate() const {
    geometry.validate();
    learner.validate();
    posterior.validate();
    const auto on_grid = [&](double v) {
      const double k = v / geometry.grid_step;
      return std::isfinite(v) && v >= 0.0 && v <= 1.0 && std::abs(k - std::round(k)) < 1e-9;
    };
    if (!on_grid(initial.familiar) || !on_grid(initial.acquaintance) ||
        !on_grid(initial.stranger) ||
        !(initial.familiar < initial.acquaintance && initial.acquaintance < initial.stranger))
      throw std::invalid_argument(
          "proxemics::personal::MemoryParameters: initial means must lie on the grid and be "
          "strictly increasing");
    if (!(reaction_scale > 0.0 && reaction_scale < 100.0))
      throw std::invalid_argument(
          "proxemics::personal::MemoryParameters: reaction_scale must be in (0, 100) metres, got " +
          std::to_string(reaction_scale));
  }
};

/// @brief What the memory proposes for one person.
struct Proposal {
  social::RelationshipMeans<double> means{0.0, 0.5, 1.0};  ///< μ_Fam, μ_Acq, μ_Str
  std::size_t state = 0;                                   ///< the means as a flat grid index
  double sigma_si = 0.0;                                   ///< metres (Eq. 5–9 with these means)
  double approach_distance =
      0.0;  ///< metres from the person along the approach ray, where f_i = B_p's level
  std::uint64_t trial = 0;  ///< the person's trial number (0 = first meeting)
};

/// @brief One person in the memory: their last observation, their answers per means state, their
/// random stream and their pending proposal. Every saved member is what resuming needs;
/// io/memory_json.hpp saves all of them.
struct PersonRecord {
  Observation last_seen;  ///< the observation of the last proposal
  Eigen::Vector2d last_robot =
      Eigen::Vector2d::Zero();         ///< the robot position of the last proposal
  std::size_t state = 0;               ///< the current means state (flat grid index)
  std::vector<double> mean;            ///< mean reward per flat state (0 where never answered)
  std::vector<std::uint32_t> answers;  ///< answers per flat state
  std::uint64_t trials = 0;            ///< answers learned from (ε's t)
  std::uint64_t rng_state = 0;         ///< the person's SplitMix64 state
  std::optional<Proposal> pending;     ///< the proposal awaiting feedback
  std::size_t pending_action = 0;      ///< its move (ApproachMove)
  /// Log-posterior weight per flat state (band_posterior.hpp; the largest 0), from the prior and
  /// the person's yes/no and reaction answers.
  std::vector<double> log_weight;
  bool structured = false;  ///< has answered yes/no or with a reaction: the posterior chooses
  bool reacts = false;      ///< has reacted at least once (a later no is then not "too close")
  bool informed = false;    ///< the prior came from people met (the first approach follows it)

  /// The approach chain of `last_seen` (derived, not saved: rebuilt when the observation changes).
  mutable std::shared_ptr<const ApproachChain> chain;
  mutable std::array<double, 4> chain_key{{-1.0, -1.0, -1.0, -1.0}};
};

/// @brief A memory of people keyed by id. A copyable value; const members are safe to call from
/// several threads, `propose` and `feedback` need exclusive access.
class PersonalMemory {
 public:
  explicit PersonalMemory(MemoryParameters parameters = {}, std::uint64_t seed = 1)
      : parameters_((parameters.validate(), std::move(parameters))), seed_(seed) {
    const learning::GridSpace space = parameters_.geometry.space();
    initial_state_ =
        space.encode(space.point_of({parameters_.initial.familiar, parameters_.initial.acquaintance,
                                     parameters_.initial.stranger}));
    band_ratio_ = band_ratio(parameters_.geometry);
  }

  /// @brief Proposes the means for the next approach to `person`, seen from `robot` (metres).
  /// A new id is added. If the person already has a pending proposal, the same means are
  /// returned, re-evaluated for this observation (no new decision).
  /// @throws std::invalid_argument for an empty id, a relationship outside [0, 1], non-finite
  ///   position, facing, velocity or robot.
  const Proposal& propose(const Observation& person, const Eigen::Vector2d& robot) {
    check(person, robot);
    auto it = people_.find(person.id);
    if (it == people_.end()) it = people_.emplace(person.id, new_record(person.id)).first;
    PersonRecord& r = it->second;
    r.last_seen = person;
    r.last_robot = robot;
    const ApproachChain& chain = chain_of(r);
    if (r.pending) {
      *r.pending = evaluate(chain, r.pending->state, r.pending->trial);
      return *r.pending;
    }
    std::size_t a = static_cast<std::size_t>(ApproachMove::stay);
    std::size_t next;
    if (r.structured || (r.trials == 0 && r.informed)) {
      next = posterior_state(r, chain);
    } else {
      if (r.trials > 0) a = choose(r, chain);
      next = chain.move(r.state, static_cast<ApproachMove>(a), parameters_.learner.jump);
    }
    r.pending_action = a;
    r.pending = evaluate(chain, next, r.trials);
    return *r.pending;
  }

  /// @brief The paper's reward R for the pending approach. @throws std::invalid_argument for a
  /// non-finite reward; std::out_of_range for an unknown id; std::logic_error with no pending
  /// proposal.
  void feedback(const std::string& id, Reward reward) {
    if (!std::isfinite(reward.value))
      throw std::invalid_argument("proxemics::personal::PersonalMemory: the reward for '" + id +
                                  "' must be finite, got " + std::to_string(reward.value));
    learn(pending_record(id), reward.value);
  }

  /// @brief Yes/no: +1 / −1.
  void feedback(const std::string& id, Acceptable answer) {
    PersonRecord& r = pending_record(id);
    observe(r, std::numeric_limits<double>::quiet_NaN(), answer.yes);
    learn(r, answer.yes ? 1.0 : -1.0);
  }

  /// @brief The person reacted `d.distance` metres away: −min(1, |approach − d| / reaction_scale).
  void feedback(const std::string& id, ReactedAt d) {
    if (!(std::isfinite(d.distance) && d.distance >= 0.0))
      throw std::invalid_argument(
          "proxemics::personal::PersonalMemory: the reaction distance for '" + id +
          "' must be finite and >= 0, got " + std::to_string(d.distance));
    PersonRecord& r = pending_record(id);
    const double off =
        std::abs(r.pending->approach_distance - d.distance) / parameters_.reaction_scale;
    observe(r, d.distance, false);
    r.reacts = true;
    learn(r, -std::min(1.0, off));
  }

  /// @brief Drops the person's pending proposal without learning (the approach did not happen).
  void withdraw(const std::string& id) { record(id).pending.reset(); }

  /// The pending proposal of `id`, nullptr if none (or unknown id).
  const Proposal* pending(const std::string& id) const {
    const auto it = people_.find(id);
    return it == people_.end() || !it->second.pending ? nullptr : &*it->second.pending;
  }

  /// @brief The means the robot should use now for `id`: the pending proposal's, else the current
  /// state's; the initial means for an unknown id.
  social::RelationshipMeans<double> means(const std::string& id) const {
    const auto it = people_.find(id);
    if (it == people_.end()) return parameters_.initial;
    return means_of(it->second.pending ? it->second.pending->state : it->second.state);
  }

  /// @brief The learned model without exploration: the tried means state of largest mean reward
  /// on the chain of the person's last observation (ties: the current node, else the nearest to
  /// it); the member of that node nearest the current state. The initial means for an unknown id.
  social::RelationshipMeans<double> best_means(const std::string& id) const {
    return means_of(best_state(id));
  }

  /// The flat state of best_means (see there).
  std::size_t best_state(const std::string& id) const {
    const auto it = people_.find(id);
    if (it == people_.end()) return initial_state_;
    const PersonRecord& r = it->second;
    std::shared_ptr<const ApproachChain> own;
    if (!r.chain)
      own = std::make_shared<const ApproachChain>(parameters_.geometry, r.last_seen, r.last_robot);
    const ApproachChain& chain = r.chain ? *r.chain : *own;
    if (r.structured) return posterior_state(r, chain);
    const ChainValues v = plan_chain(chain, r.mean, r.answers, parameters_.learner);
    const std::size_t here = chain.node_of(r.state);
    std::size_t best = here;
    for (std::size_t k = 0; k < v.mean.size(); ++k) {
      if (v.answers[k] == 0) continue;
      if (v.answers[best] == 0 || v.mean[k] > v.mean[best] ||
          (v.mean[k] == v.mean[best] && best != here &&
           (k > here ? k - here : here - k) < (best > here ? best - here : here - best)))
        best = k;
    }
    return best == here ? r.state : chain.representative(best, r.state);
  }

  /// @brief σ_si [m] of a person with the means of `means(person.id)`, seen from `robot`: a
  /// LateralSpread (docs/concepts.md) for social::SocialField.
  double sigma_si(const social::Person<double>& person, const Eigen::Vector2d& robot) const {
    const double r_r = ApproachGeometry::distance_cm(person.position, robot);
    return parameters_.geometry.model.sigma_si(person.gender, r_r, person.relationship,
                                               means(person.id));
  }

  /// @brief A LateralSpread callable reading this memory (which must outlive it).
  struct Spread {
    const PersonalMemory* memory;
    double operator()(const social::Person<double>& p, const Eigen::Vector2d& robot) const {
      return memory->sigma_si(p, robot);
    }
  };
  Spread lateral_spread() const { return Spread{this}; }

  bool contains(const std::string& id) const { return people_.count(id) != 0; }
  std::size_t size() const { return people_.size(); }
  /// @throws std::out_of_range naming the id.
  const PersonRecord& person(const std::string& id) const {
    const auto it = people_.find(id);
    if (it == people_.end())
      throw std::out_of_range("proxemics::personal::PersonalMemory: unknown person '" + id + "'");
    return it->second;
  }
  const std::map<std::string, PersonRecord>& people() const { return people_; }
  const MemoryParameters& parameters() const { return parameters_; }
  std::uint64_t seed() const { return seed_; }
  social::RelationshipMeans<double> means_of(std::size_t state) const {
    return parameters_.geometry.means_of(parameters_.geometry.space().decode(state));
  }

  /// @brief Puts a saved person back (io/memory_json.hpp). @throws std::invalid_argument if the
  /// record does not fit these parameters (table size, states).
  void restore(const std::string& id, PersonRecord r) {
    const std::size_t states = parameters_.geometry.space().num_states();
    if (id.empty())
      throw std::invalid_argument("proxemics::personal::PersonalMemory: empty person id");
    const learning::GridSpace space = parameters_.geometry.space();
    const auto proposable = [&](std::size_t s) {
      return s < states && learning::increasing(space.decode(s));
    };
    if (r.mean.size() != states || r.answers.size() != states || !proposable(r.state) ||
        (!r.log_weight.empty() && r.log_weight.size() != states * band_widths) ||
        !finite_record(r) ||
        (r.pending && (!proposable(r.pending->state) || r.pending_action >= approach_moves)))
      throw std::invalid_argument("proxemics::personal::PersonalMemory: the record of '" + id +
                                  "' does not fit the memory's grid");
    if (r.log_weight.empty()) r.log_weight = default_belief(states);
    r.chain.reset();
    people_[id] = std::move(r);
  }

 private:
  static void check(const Observation& o, const Eigen::Vector2d& robot) {
    const std::string who = "proxemics::personal::PersonalMemory: person '" + o.id + "': ";
    if (o.id.empty())
      throw std::invalid_argument("proxemics::personal::PersonalMemory: empty person id");
    if (!(o.relationship >= 0.0 && o.relationship <= 1.0))
      throw std::invalid_argument(who + "relationship must be in [0, 1], got " +
                                  std::to_string(o.relationship));
    if (!o.position.allFinite() || !std::isfinite(o.facing) || !o.velocity.allFinite())
      throw std::invalid_argument(who + "position, facing and velocity must be finite");
    if (!robot.allFinite()) throw std::invalid_argument(who + "the robot position must be finite");
  }

  static bool finite_record(const PersonRecord& r) {
    for (double m : r.mean)
      if (!std::isfinite(m)) return false;
    for (double w : r.log_weight)
      if (!(w >= log_floor && w <= 0.0)) return false;
    return true;
  }

  PersonRecord new_record(const std::string& id) const {
    PersonRecord r;
    const std::size_t states = parameters_.geometry.space().num_states();
    r.state = initial_state_;
    r.mean.assign(states, 0.0);
    r.answers.assign(states, 0);
    r.rng_state = seed_ ^ detail::hash_id(id);
    population_prior(r);
    return r;
  }

  // A newcomer's prior over (band width, means state): `population` of the pooled beliefs of the
  // people met, the rest default_belief. A person who answered yes/no or reacted gives their
  // posterior; one who gave rewards only gives the states of the node their R-learner rates best
  // (with the default widths). Each belief counts once, normalised over the proposable states.
  void population_prior(PersonRecord& r) const {
    const std::size_t states = parameters_.geometry.space().num_states();
    const std::vector<double> fallback = default_belief(states);
    r.log_weight = fallback;
    const double w = parameters_.posterior.population;
    if (w <= 0.0) return;
    const learning::GridSpace space = parameters_.geometry.space();
    std::vector<bool> valid(states);
    for (std::size_t s = 0; s < states; ++s) valid[s] = learning::increasing(space.decode(s));
    // exp(log-weights) of `belief` restricted to `keep` states, summing to 1.
    const auto normalised = [&](const std::vector<double>& belief, const std::vector<bool>& keep) {
      std::vector<double> x(belief.size(), 0.0);
      double total = 0.0;
      for (std::size_t i = 0; i < belief.size(); ++i)
        if (keep[i % states]) total += x[i] = std::exp(belief[i]);
      for (double& v : x) v /= total;
      return x;
    };
    std::vector<double> pooled(fallback.size(), 0.0);
    std::size_t met = 0;
    for (const auto& [id, q] : people_) {
      if (q.trials == 0) continue;
      std::vector<double> x;
      if (q.structured) {
        x = normalised(q.log_weight, valid);
      } else {
        const ApproachChain& chain = chain_of(q);
        std::vector<bool> best(states, false);
        for (std::size_t s : chain.nodes()[chain.node_of(best_state(id))].states) best[s] = true;
        x = normalised(fallback, best);
      }
      for (std::size_t i = 0; i < x.size(); ++i) pooled[i] += x[i];
      ++met;
    }
    if (met == 0) return;
    const std::vector<double> base = normalised(fallback, valid);
    for (std::size_t i = 0; i < pooled.size(); ++i)
      if (valid[i % states])
        r.log_weight[i] = std::max(
            std::log((1.0 - w) * base[i] + w * pooled[i] / static_cast<double>(met)), -700.0);
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < pooled.size(); ++i)
      if (valid[i % states]) top = std::max(top, r.log_weight[i]);
    for (std::size_t i = 0; i < pooled.size(); ++i)
      if (valid[i % states]) r.log_weight[i] = std::max(r.log_weight[i] - top, log_floor);
    r.informed = true;
  }

  // The posterior's node for the person's chain (band_posterior.hpp), as a state: the current
  // one if the node does not change, else the member of the node nearest it.
  std::size_t posterior_state(const PersonRecord& r, const ApproachChain& chain) const {
    const std::size_t here = chain.node_of(r.state);
    const std::size_t k =
        posterior_node(r.log_weight, chain, band_ratio_, here, parameters_.posterior);
    return k == here ? r.state : chain.representative(k, r.state);
  }

  // A yes/no (reacted NaN) or reaction answer to the pending approach enters the posterior.
  void observe(PersonRecord& r, double reacted, bool yes) const {
    posterior_update(r.log_weight, chain_of(r), band_ratio_, r.pending->approach_distance, reacted,
                     yes, r.reacts, parameters_.posterior);
    r.structured = true;
  }

  // The chain depends on the observation through gender, r_i, r_r and the speed (σ_front): it is
  // rebuilt only when one of them changes.
  const ApproachChain& chain_of(const PersonRecord& r) const {
    const Observation& o = r.last_seen;
    const std::array<double, 4> key{{o.gender == social::Gender::male ? 0.0 : 1.0, o.relationship,
                                     (o.position - r.last_robot).norm(), o.velocity.norm()}};
    if (!r.chain || key != r.chain_key) {
      r.chain = std::make_shared<const ApproachChain>(parameters_.geometry, o, r.last_robot);
      r.chain_key = key;
    }
    return *r.chain;
  }

  // The proposal of a state, read off the observation's chain (σ_si and the approach distance are
  // computed there once per observation).
  Proposal evaluate(const ApproachChain& chain, std::size_t state, std::uint64_t trial) const {
    Proposal p;
    p.state = state;
    p.means = means_of(state);
    p.sigma_si = chain.sigma_si(state);
    p.approach_distance = chain.approach_distance(state);
    p.trial = trial;
    return p;
  }

  // ε-greedy on the planned Q(node, ·): explore uniformly over all moves, else the first greedy
  // move (stay wins ties).
  std::size_t choose(PersonRecord& r, const ApproachChain& chain) const {
    detail::SplitMix64 rng{r.rng_state};
    std::size_t a;
    const LearnerParameters& l = parameters_.learner;
    const double eps =
        learning::EpsilonSchedule::exponential(l.epsilon_start, l.epsilon_decay, l.epsilon_min)
            .at(r.trials);
    if (eps > 0.0 && rng.uniform() < eps)
      a = rng.below(approach_moves);
    else
      a = greedy_move(plan_chain(chain, r.mean, r.answers, parameters_.learner),
                      chain.node_of(r.state));
    r.rng_state = rng.state;
    return a;
  }

  PersonRecord& record(const std::string& id) {
    const auto it = people_.find(id);
    if (it == people_.end())
      throw std::out_of_range("proxemics::personal::PersonalMemory: feedback for unknown person '" +
                              id + "'");
    return it->second;
  }

  PersonRecord& pending_record(const std::string& id) {
    PersonRecord& r = record(id);
    if (!r.pending)
      throw std::logic_error("proxemics::personal::PersonalMemory: feedback for '" + id +
                             "' without a pending proposal (call propose first)");
    return r;
  }

  // The answer updates the running mean of the proposed state (step max(alpha_min, 1/n)).
  void learn(PersonRecord& r, double reward) {
    const std::size_t s = r.pending->state;
    std::uint32_t& n = r.answers[s];
    if (n < std::numeric_limits<std::uint32_t>::max()) ++n;
    const double step = std::max(parameters_.learner.alpha_min, 1.0 / static_cast<double>(n));
    r.mean[s] += step * (reward - r.mean[s]);
    ++r.trials;
    r.state = s;
    r.pending.reset();
  }

  MemoryParameters parameters_;
  std::uint64_t seed_;
  std::size_t initial_state_ = 0;
  double band_ratio_ = 1.0;  // B_i / B_p of the robot's model (band_posterior.hpp)
  std::map<std::string, PersonRecord> people_;
};

}  // namespace proxemics::personal
