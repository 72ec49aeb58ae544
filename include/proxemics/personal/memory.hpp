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
#include <proxemics/personal/means_lattice.hpp>
#include <proxemics/personal/signals.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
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
    const MeansLattice lattice = geometry.lattice();
    const auto on_grid = [&](double v) { return lattice.index_of(v) != MeansLattice::npos; };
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

/// @brief What `feedback(id, trial, answer)` did: learned only when `learned`.
enum class FeedbackStatus {
  learned,           ///< the answer was for the pending trial: learned, the trial closed
  unknown_person,    ///< no person with this id (never seen, or erased)
  no_pending_trial,  ///< the person has no pending proposal (answered or withdrawn already)
  other_trial        ///< the pending proposal has another trial number (a late or early answer)
};

/// The status as a word: "learned", "unknown person", "no pending trial", "other trial".
inline const char* to_string(FeedbackStatus s) {
  switch (s) {
    case FeedbackStatus::learned: return "learned";
    case FeedbackStatus::unknown_person: return "unknown person";
    case FeedbackStatus::no_pending_trial: return "no pending trial";
    case FeedbackStatus::other_trial: return "other trial";
  }
  return "unknown status";
}

/// @brief One person in the memory: what resuming needs and nothing derived (io/memory_json.hpp
/// saves all of it; the approach chain is a cache of the memory, rebuilt when needed).
///
/// The answer table holds the tried strictly increasing means states only, numbered by
/// MeansLattice::valid_index (of 165 at a step of 0.1): use `answers_at` / `mean_at` with a flat
/// state.
struct PersonRecord {
  /// One tried state: its number (MeansLattice::valid_index), answers (≥ 1) and mean reward.
  struct Tried {
    std::uint32_t index = 0;
    std::uint32_t answers = 0;
    double mean = 0.0;
    bool operator==(const Tried& o) const {
      return index == o.index && answers == o.answers && mean == o.mean;
    }
  };

  /// The observation of the last proposal; its `time` is when the person was last seen.
  Observation last_observation;
  Eigen::Vector2d last_robot = Eigen::Vector2d::Zero();  ///< the robot position then
  std::size_t state = 0;         ///< the current means state (flat grid index, strictly increasing)
  std::vector<Tried> tried;      ///< the tried states, by ascending index (answers > 0)
  std::uint64_t trials = 0;      ///< answers learned from (ε's t)
  std::uint64_t next_trial = 0;  ///< the trial number of the next new proposal (withdrawn count)
  std::uint64_t rng_state = 0;   ///< the person's SplitMix64 state
  std::optional<Proposal> pending;  ///< the proposal awaiting feedback
  std::size_t pending_action = 0;   ///< its move (ApproachMove)
  /// The band posterior (band_posterior.hpp): a WeightCode per (band width, valid state), the
  /// largest weight code 0, from the prior and the person's yes/no and reaction answers; empty
  /// while it is default_belief (a person who gave rewards only and had no population prior).
  std::vector<WeightCode> belief;
  bool structured = false;  ///< has answered yes/no or with a reaction: the posterior chooses
  bool reacts = false;      ///< has reacted at least once (a later no is then not "too close")
  bool informed = false;    ///< the prior came from people met (the first approach follows it)

  /// Answers at flat state `state` (0 for a state that is not strictly increasing).
  std::uint32_t answers_at(const MeansLattice& lattice, std::size_t flat) const {
    const Tried* t = find(lattice.valid_index(flat));
    return t ? t->answers : 0;
  }
  /// Mean reward at flat state `state` (0 where never answered).
  double mean_at(const MeansLattice& lattice, std::size_t flat) const {
    const Tried* t = find(lattice.valid_index(flat));
    return t ? t->mean : 0.0;
  }
  /// The entry of state number `index`, nullptr if never tried.
  const Tried* find(std::size_t index) const {
    const auto it = std::lower_bound(tried.begin(), tried.end(), index,
                                     [](const Tried& t, std::size_t i) { return t.index < i; });
    return it != tried.end() && it->index == index ? &*it : nullptr;
  }
  /// @brief The mean reward and answers of every one of `states` valid states (0 where never
  /// tried): the dense tables plan_chain reads.
  void dense_tables(std::size_t states, std::vector<double>& mean,
                    std::vector<std::uint32_t>& answers) const {
    mean.assign(states, 0.0);
    answers.assign(states, 0);
    for (const Tried& t : tried) {
      mean.at(t.index) = t.mean;
      answers[t.index] = t.answers;
    }
  }
};

/// @brief A memory of people keyed by id. A copyable value; const members are safe to call from
/// several threads, `propose`, `feedback`, `withdraw`, `erase`, `forget_unseen_since` and
/// `restore` need exclusive access.
///
/// The approach chains (about 33 KB a person at a step of 0.1) are a cache, not part of a person:
/// kept for the `chain_cache_size` people proposed to most recently, rebuilt from the last
/// observation otherwise, never saved. A person at rest costs their tried states (16 bytes each),
/// their posterior's weight codes once it differs from the default prior (2.3 KB at a step of
/// 0.1), their observation and an entry of the population pool's index.
class PersonalMemory {
 public:
  /// The most approach chains kept (the people proposed to most recently).
  static constexpr std::size_t chain_cache_size = 64;
  /// The most people a newcomer's population prior pools: those who answered and were seen last
  /// (band_posterior.hpp, PosteriorParameters::population).
  static constexpr std::size_t population_pool = 64;
  /// The largest |R| a Reward may have: a mean reward is a weighted average of rewards, so no
  /// mean can overflow (to ±inf) and every memory can be saved and read back.
  static constexpr double reward_limit = 1e12;

  explicit PersonalMemory(MemoryParameters parameters = {}, std::uint64_t seed = 1)
      : d_(std::make_shared<Data>(std::move(parameters), seed)) {}

  /// A deep copy: the copy and the original learn independently.
  PersonalMemory(const PersonalMemory& o) : d_(std::make_shared<Data>(*o.d_)) {}
  /// @brief Takes over `o`'s people; `o` is left an empty memory of the same parameters and seed.
  /// A lateral_spread() made from `o` now reads this memory.
  PersonalMemory(PersonalMemory&& o) : d_(std::move(o.d_)) {
    o.d_ = std::make_shared<Data>(d_->parameters, d_->seed);
  }
  /// Copies `o`'s content into this memory (a lateral_spread() made from this memory reads it).
  PersonalMemory& operator=(const PersonalMemory& o) {
    if (this != &o) {
      Data copy = *o.d_;
      *d_ = std::move(copy);
    }
    return *this;
  }
  /// Moves `o`'s content into this memory; `o` keeps its parameters and is left empty.
  PersonalMemory& operator=(PersonalMemory&& o) {
    if (this != &o) {
      Data empty(o.d_->parameters, o.d_->seed);
      *d_ = std::move(*o.d_);
      *o.d_ = std::move(empty);
    }
    return *this;
  }
  ~PersonalMemory() = default;

  /// @brief Proposes the means for the next approach to `person`, seen from `robot` (metres).
  /// A new id is added. If the person already has a pending proposal, the same means are
  /// returned, re-evaluated for this observation (no new decision, the same trial number).
  /// `person.time` becomes the person's last-seen time.
  /// @throws std::invalid_argument for an empty id, a relationship outside [0, 1], non-finite
  ///   time, position, facing, velocity or robot; whatever building the approach chain throws
  ///   (e.g. a walking person with a negative γ_f). On any exception the memory is unchanged.
  const Proposal& propose(const Observation& person, const Eigen::Vector2d& robot) {
    check(person, robot);
    Data& d = *d_;
    const auto it = d.people.find(person.id);
    const PersonRecord* known = it == d.people.end() ? nullptr : &it->second;
    // Everything that can throw comes before the first change: the chain, the decision (on a copy
    // of the random stream) and a new record.
    const ChainKey key = key_of(person, robot);
    const std::size_t entry = d.chain_entry(person.id);
    std::shared_ptr<const ApproachChain> chain =
        d.chain_for(person.id, person, robot, key, entry, &d.memo);
    std::optional<PersonRecord> fresh;
    if (!known) {
      fresh = d.new_record(person.id);
      population_prior(*fresh);
      fresh->last_observation = person;
    }
    const PersonRecord& r = known ? *known : *fresh;
    std::uint64_t rng = r.rng_state;
    std::size_t action = r.pending_action;
    Proposal next;
    if (r.pending) {
      next = evaluate(*chain, r.pending->state, r.pending->trial);
    } else {
      action = static_cast<std::size_t>(ApproachMove::stay);
      std::size_t to;
      if (r.structured || (r.trials == 0 && r.informed)) {
        to = posterior_state(r, *chain);
      } else {
        if (r.trials > 0) action = choose(r, *chain, rng);
        to = chain->move(r.state, static_cast<ApproachMove>(action), d.parameters.learner.jump);
      }
      next = evaluate(*chain, to, r.next_trial);
    }
    // The (last seen, id) entry to move if the time changes (found before: finding may allocate).
    auto met_entry = d.met.end();
    if (known && known->trials > 0 && known->last_observation.time != person.time)
      met_entry = d.met.find({known->last_observation.time, person.id});
    d.keep_chain(person.id, key, chain, entry);  // a cache: harmless if what follows throws
    PersonRecord& w =
        known ? it->second : d.people.emplace(person.id, std::move(*fresh)).first->second;
    // From here nothing throws (a node of `met` is moved, not allocated).
    if (met_entry != d.met.end()) {
      auto node = d.met.extract(met_entry);
      node.value().first = person.time;
      d.met.insert(std::move(node));
    }
    set_observation(w.last_observation, person);
    w.last_robot = robot;
    w.rng_state = rng;
    if (!w.pending) {
      w.pending_action = action;
      ++w.next_trial;
    }
    w.pending = next;
    return *w.pending;
  }

  /// @brief The paper's reward R for the pending approach. @throws std::invalid_argument for a
  /// non-finite reward or one beyond ±reward_limit; std::out_of_range for an unknown id; std::logic_error with no pending
  /// proposal.
  void feedback(const std::string& id, Reward reward) {
    learn(id, pending_record(id), signal(id, reward));
  }

  /// @brief Yes/no: +1 / −1.
  void feedback(const std::string& id, Acceptable answer) {
    PersonRecord& r = pending_record(id);
    observe(id, r, std::numeric_limits<double>::quiet_NaN(), answer.yes);
    learn(id, r, signal(answer));
  }

  /// @brief The person reacted `d.distance` metres away: −min(1, |approach − d| / reaction_scale).
  void feedback(const std::string& id, ReactedAt d) {
    check_reaction(id, d);
    PersonRecord& r = pending_record(id);
    observe(id, r, d.distance, false);
    learn(id, r, signal(r, d));
  }

  /// @brief The reward R for trial `trial` of `id`: learned only if that trial is the pending one
  /// (FeedbackStatus::learned); a late answer to an answered or withdrawn trial, an unknown id or
  /// no pending proposal change nothing and say so. @throws std::invalid_argument for a
  /// non-finite reward.
  FeedbackStatus feedback(const std::string& id, std::uint64_t trial, Reward reward) {
    const double r = signal(id, reward);
    return learn_if(id, trial, [&](PersonRecord&) { return r; });
  }
  /// @brief Yes/no for trial `trial` of `id` (see the Reward overload).
  FeedbackStatus feedback(const std::string& id, std::uint64_t trial, Acceptable answer) {
    return learn_if(id, trial, [&](PersonRecord& r) {
      observe(id, r, std::numeric_limits<double>::quiet_NaN(), answer.yes);
      return signal(answer);
    });
  }
  /// @brief A reaction for trial `trial` of `id` (see the Reward overload). @throws
  /// std::invalid_argument for a negative or non-finite distance.
  FeedbackStatus feedback(const std::string& id, std::uint64_t trial, ReactedAt d) {
    check_reaction(id, d);
    return learn_if(id, trial, [&](PersonRecord& r) {
      observe(id, r, d.distance, false);
      return signal(r, d);
    });
  }

  /// @brief Drops the person's pending proposal without learning (the approach did not happen);
  /// its trial number is not given again. @throws std::out_of_range for an unknown id.
  void withdraw(const std::string& id) { record(id).pending.reset(); }

  /// The pending proposal of `id`, nullptr if none (or unknown id).
  const Proposal* pending(const std::string& id) const {
    const auto it = d_->people.find(id);
    return it == d_->people.end() || !it->second.pending ? nullptr : &*it->second.pending;
  }

  /// @brief The means the robot should use now for `id`: the pending proposal's, else the current
  /// state's; the initial means for an unknown id.
  social::RelationshipMeans<double> means(const std::string& id) const { return d_->means(id); }

  /// @brief The learned model without exploration: the tried means state of largest mean reward
  /// on the chain of the person's last observation (ties: the current node, else the nearest to
  /// it); the member of that node nearest the current state. The initial means for an unknown id.
  social::RelationshipMeans<double> best_means(const std::string& id) const {
    return means_of(best_state(id));
  }

  /// The flat state of best_means (see there).
  std::size_t best_state(const std::string& id) const {
    const Data& d = *d_;
    const auto it = d.people.find(id);
    if (it == d.people.end()) return d.initial_state;
    const PersonRecord& r = it->second;
    return best_state_on(r, *chain_of(id, r));
  }

  /// @brief σ_si [m] of a person with the means of `means(person.id)`, seen from `robot`: a
  /// LateralSpread (docs/concepts.md) for social::SocialField.
  double sigma_si(const social::Person<double>& person, const Eigen::Vector2d& robot) const {
    return d_->sigma_si(person, robot);
  }

  class Spread;
  /// @brief A LateralSpread reading this memory's current means. It shares the memory's state
  /// (it never dangles): it reads this memory as it learns and as it is assigned; after this
  /// memory is moved from, the memory it was moved to; after this memory is destroyed, its last
  /// state. Reading it while the memory is changed needs the same exclusion as the memory.
  Spread lateral_spread() const;

  /// The ids of everyone in the memory, sorted.
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    out.reserve(d_->people.size());
    for (const auto& entry : d_->people) out.push_back(entry.first);
    return out;
  }
  bool contains(const std::string& id) const { return d_->people.count(id) != 0; }
  std::size_t size() const { return d_->people.size(); }
  /// @brief The time (the Observation::time of the latest proposal) `id` was last seen; nothing
  /// for an unknown id.
  std::optional<double> last_seen(const std::string& id) const {
    const auto it = d_->people.find(id);
    if (it == d_->people.end()) return std::nullopt;
    return it->second.last_observation.time;
  }
  /// @brief Forgets `id` (their answers, pending proposal and cache): true if they were there.
  /// They are gone from the next save; seen again, they start anew.
  bool erase(const std::string& id) {
    d_->drop_chain(id);
    const auto it = d_->people.find(id);
    if (it == d_->people.end()) return false;
    d_->forget(it);
    return true;
  }
  /// @brief Forgets everyone last seen before `time` (strictly); returns how many.
  /// @throws std::invalid_argument for a NaN time.
  std::size_t forget_unseen_since(double time) {
    if (std::isnan(time))
      throw std::invalid_argument(
          "proxemics::personal::PersonalMemory: forget_unseen_since needs a time, got NaN");
    std::size_t n = 0;
    for (auto it = d_->people.begin(); it != d_->people.end();) {
      if (it->second.last_observation.time < time) {
        d_->drop_chain(it->first);
        it = d_->forget(it);
        ++n;
      } else {
        ++it;
      }
    }
    return n;
  }

  /// @throws std::out_of_range naming the id.
  const PersonRecord& person(const std::string& id) const {
    const auto it = d_->people.find(id);
    if (it == d_->people.end())
      throw std::out_of_range("proxemics::personal::PersonalMemory: unknown person '" + id + "'");
    return it->second;
  }
  /// Everyone, by id (what is saved; no caches).
  const std::map<std::string, PersonRecord>& people() const { return d_->people; }
  const MemoryParameters& parameters() const { return d_->parameters; }
  std::uint64_t seed() const { return d_->seed; }
  /// The means lattice of the parameters' grid.
  const MeansLattice& lattice() const { return d_->lattice; }
  social::RelationshipMeans<double> means_of(std::size_t state) const {
    return d_->means_of(state);
  }

  /// @brief Puts a saved person back (io/memory_json.hpp), replacing one of the same id.
  /// @throws std::invalid_argument if the record does not fit these parameters (table sizes,
  ///   states, trial numbers) or holds a non-finite number or a bad observation; the memory is
  ///   then unchanged.
  void restore(const std::string& id, PersonRecord r) {
    Data& d = *d_;
    if (id.empty())
      throw std::invalid_argument("proxemics::personal::PersonalMemory: empty person id");
    r.last_observation.id = id;
    check(r.last_observation, r.last_robot);
    const std::size_t valid = d.lattice.valid_states();
    const auto proposable = [&](std::size_t s) {
      return d.lattice.valid_index(s) != MeansLattice::npos;
    };
    const std::string who = "proxemics::personal::PersonalMemory: the record of '" + id + "' ";
    if (!proposable(r.state) ||
        (r.pending && (!proposable(r.pending->state) || r.pending_action >= approach_moves)))
      throw std::invalid_argument(who + "does not fit the memory's grid");
    for (std::size_t k = 0; k < r.tried.size(); ++k) {
      const PersonRecord::Tried& t = r.tried[k];
      if (t.index >= valid || (k > 0 && t.index <= r.tried[k - 1].index) || t.answers == 0)
        throw std::invalid_argument(
            who +
            "has an answer table that does not fit the memory's grid "
            "(state numbers ascending, below the valid states, answers > 0)");
      if (!(std::abs(t.mean) <= reward_limit))
        throw std::invalid_argument(who +
                                    "holds a mean reward that is not finite or beyond "
                                    "reward_limit");
    }
    if (!r.belief.empty() && r.belief.size() != valid * band_widths)
      throw std::invalid_argument(who + "has a band posterior that does not fit the memory's grid");
    for (WeightCode q : r.belief)
      if (q > floor_code)
        throw std::invalid_argument(who + "has a weight code above floor_code (" +
                                    std::to_string(floor_code) + ")");
    if (r.belief == d.prior) r.belief = {};  // the default, kept implicitly
    if (r.pending &&
        (!std::isfinite(r.pending->sigma_si) || !std::isfinite(r.pending->approach_distance)))
      throw std::invalid_argument(who + "has a non-finite pending proposal");
    if (r.pending && r.pending->trial >= r.next_trial)
      throw std::invalid_argument(who + "has a pending trial number not below its next one");
    if (r.pending) r.pending->means = means_of(r.pending->state);
    r.tried.shrink_to_fit();
    // The (last seen, id) entry first, then the record: if either allocation fails the memory is
    // unchanged.
    const std::pair<double, std::string> key{r.last_observation.time, id};
    const bool added = r.trials > 0 && d.met.insert(key).second;
    auto it = d.people.end();
    try {
      it = d.people.try_emplace(id).first;
    } catch (...) {
      if (added) d.met.erase(key);
      throw;
    }
    PersonRecord& old = it->second;
    if (old.trials > 0 && !(r.trials > 0 && old.last_observation.time == key.first))
      d.met.erase({old.last_observation.time, id});
    d.drop_chain(id);
    old = std::move(r);
  }

 private:
  using ChainKey = std::array<double, 4>;

  struct CachedChain {
    std::string id;
    std::uint64_t id_hash = 0;  // detail::hash_id(id): a scan compares it before the id
    std::uint64_t used = 0;     // Data::chain_clock when last kept: the least is dropped first
    ChainKey key;
    std::shared_ptr<const ApproachChain> chain;
  };

  // All of a memory, shared with the lateral spreads made from it.
  struct Data {
    MemoryParameters parameters;
    std::uint64_t seed;
    MeansLattice lattice;
    double band_ratio;  // B_i / B_p of the robot's model (band_posterior.hpp)
    std::size_t initial_state = 0;
    std::vector<WeightCode>
        prior;  // default_belief, the posterior of a record whose belief is empty
    std::map<std::string, PersonRecord> people;
    // (last seen, id) of everyone who has answered (trials > 0): the population prior's pool is
    // its last population_pool entries.
    std::set<std::pair<double, std::string>> met;
    std::vector<CachedChain> chains;  // in no order (CachedChain::used)
    std::uint64_t chain_clock = 0;
    // σ_si the chains have inferred (a walker's chain is rebuilt at every step, mostly from
    // aggregates seen before); extended by propose only (const members leave it alone).
    ApproachChain::SigmaMemo memo;

    Data(MemoryParameters p, std::uint64_t s)
        : parameters((p.validate(), std::move(p))),
          seed(s),
          lattice(parameters.geometry.lattice()),
          band_ratio(personal::band_ratio(parameters.geometry)),
          prior(default_belief(lattice.valid_states())) {
      const learning::GridSpace space = lattice.space();
      initial_state =
          space.encode(space.point_of({parameters.initial.familiar, parameters.initial.acquaintance,
                                       parameters.initial.stranger}));
    }

    social::RelationshipMeans<double> means_of(std::size_t state) const {
      return lattice.means_of_state(state);
    }
    social::RelationshipMeans<double> means(const std::string& id) const {
      const auto it = people.find(id);
      if (it == people.end()) return parameters.initial;
      return means_of(it->second.pending ? it->second.pending->state : it->second.state);
    }
    double sigma_si(const social::Person<double>& person, const Eigen::Vector2d& robot) const {
      const double r_r = ApproachGeometry::distance_cm(person.position, robot);
      return parameters.geometry.model.sigma_si(person.gender, r_r, person.relationship,
                                                means(person.id));
    }

    PersonRecord new_record(const std::string& id) const {
      PersonRecord r;
      r.state = initial_state;
      r.rng_state = seed ^ detail::hash_id(id);
      return r;
    }

    // The cache entry of `id`, chains.size() if none.
    std::size_t chain_entry(const std::string& id) const {
      const std::uint64_t h = detail::hash_id(id);
      for (std::size_t k = 0; k < chains.size(); ++k)
        if (chains[k].id_hash == h && chains[k].id == id) return k;
      return chains.size();
    }
    // The chain of `o` seen from `robot` (`key` = key_of(o, robot), `entry` = the cache entry of
    // o.id): the cached one if its key is the same; the cached one's order with this
    // observation's approach distances if the σ_si are the same (ApproachGeometry::sigma_key:
    // the gender, r_i and the distance terms, which Eq. 6's sigmoids keep fixed below 1.95 m and
    // above 4.05 m); else built (one inference per class of means with the same fuzzy aggregate,
    // none for a class `learn` knows, which learns the others). Not cached here (keep_chain).
    std::shared_ptr<const ApproachChain> chain_for(
        const std::string& id, const Observation& o, const Eigen::Vector2d& robot,
        const ChainKey& key, std::size_t entry, ApproachChain::SigmaMemo* learn = nullptr) const {
      const ApproachGeometry& g = parameters.geometry;
      if (entry < chains.size() && chains[entry].id == id) {
        const CachedChain& c = chains[entry];
        if (c.key == key) return c.chain;
        if (c.chain->sigma_key() == g.sigma_key(o, robot))
          return c.key[3] == key[3] ? c.chain  // the same speed: the same distances too
                                    : std::make_shared<const ApproachChain>(*c.chain, g, o, robot);
      }
      return std::make_shared<const ApproachChain>(g, o, robot, learn);
    }
    std::shared_ptr<const ApproachChain> chain_for(const std::string& id, const Observation& o,
                                                   const Eigen::Vector2d& robot) const {
      return chain_for(id, o, robot, key_of(o, robot), chain_entry(id));
    }
    // Makes `chain` the most recent entry of `id` (at `entry`, from chain_entry), in place of
    // the least recent one beyond the limit (a stamp, not a move of the entries: a person's step
    // costs the same whatever their place in the cache).
    void keep_chain(const std::string& id, const ChainKey& key,
                    std::shared_ptr<const ApproachChain> chain, std::size_t entry) {
      if (entry >= chains.size()) {
        if (chains.size() < chain_cache_size) {
          chains.push_back({id, detail::hash_id(id), 0, key, nullptr});
          entry = chains.size() - 1;
        } else {
          entry = 0;
          for (std::size_t k = 1; k < chains.size(); ++k)
            if (chains[k].used < chains[entry].used) entry = k;
          chains[entry].id = id;
          chains[entry].id_hash = detail::hash_id(id);
        }
      }
      CachedChain& c = chains[entry];
      c.key = key;
      c.chain = std::move(chain);
      c.used = ++chain_clock;
    }
    // Erases a person (and their entry in `met`); the next person.
    std::map<std::string, PersonRecord>::iterator forget(
        std::map<std::string, PersonRecord>::iterator it) {
      if (it->second.trials > 0) met.erase({it->second.last_observation.time, it->first});
      return people.erase(it);
    }
    void drop_chain(const std::string& id) {
      for (auto it = chains.begin(); it != chains.end(); ++it)
        if (it->id == id) {
          chains.erase(it);
          return;
        }
    }
  };

  // Everything but the id, which is the record's already (assigning it could allocate).
  static void set_observation(Observation& to, const Observation& from) noexcept {
    to.gender = from.gender;
    to.relationship = from.relationship;
    to.position = from.position;
    to.facing = from.facing;
    to.velocity = from.velocity;
    to.time = from.time;
  }

  static void check(const Observation& o, const Eigen::Vector2d& robot) {
    // The message is built only for a bad observation (every propose checks).
    const auto fail = [&o](const std::string& what) {
      throw std::invalid_argument("proxemics::personal::PersonalMemory: person '" + o.id +
                                  "': " + what);
    };
    if (o.id.empty())
      throw std::invalid_argument("proxemics::personal::PersonalMemory: empty person id");
    if (!(o.relationship >= 0.0 && o.relationship <= 1.0))
      fail("relationship must be in [0, 1], got " + std::to_string(o.relationship));
    if (!o.position.allFinite() || !std::isfinite(o.facing) || !o.velocity.allFinite())
      fail("position, facing and velocity must be finite");
    if (!std::isfinite(o.time)) fail("the time must be finite");
    if (!robot.allFinite()) fail("the robot position must be finite");
  }

  // The chain depends on the observation through gender, r_i, r_r and the speed (σ_front): it is
  // rebuilt only when one of them changes.
  static ChainKey key_of(const Observation& o, const Eigen::Vector2d& robot) {
    return {{o.gender == social::Gender::male ? 0.0 : 1.0, o.relationship,
             (o.position - robot).norm(), o.velocity.norm()}};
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
  // move (stay wins ties). `rng_state` is the person's random stream, advanced.
  std::size_t choose(const PersonRecord& r, const ApproachChain& chain,
                     std::uint64_t& rng_state) const {
    detail::SplitMix64 rng{rng_state};
    std::size_t a;
    const LearnerParameters& l = d_->parameters.learner;
    const double eps =
        learning::EpsilonSchedule::exponential(l.epsilon_start, l.epsilon_decay, l.epsilon_min)
            .at(r.trials);
    if (eps > 0.0 && rng.uniform() < eps)
      a = rng.below(approach_moves);
    else
      a = greedy_move(plan_of(r, chain), chain.node_of(r.state));
    rng_state = rng.state;
    return a;
  }

  // The chain's values from the person's answers (plan_chain on their dense tables).
  ChainValues plan_of(const PersonRecord& r, const ApproachChain& chain) const {
    std::vector<double> mean;
    std::vector<std::uint32_t> answers;
    r.dense_tables(d_->lattice.valid_states(), mean, answers);
    return plan_chain(chain, mean, answers, d_->parameters.learner);
  }

  PersonRecord& record(const std::string& id) {
    const auto it = d_->people.find(id);
    if (it == d_->people.end())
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

  // The learning signal of each kind of feedback (docs/model.md, "Personal proxemics").
  static double signal(const std::string& id, Reward reward) {
    if (!(std::abs(reward.value) <= reward_limit))
      throw std::invalid_argument("proxemics::personal::PersonalMemory: the reward for '" + id +
                                  "' must be finite, at most 1e12 in magnitude (reward_limit), "
                                  "got " +
                                  std::to_string(reward.value));
    return reward.value;
  }
  static double signal(Acceptable answer) { return answer.yes ? 1.0 : -1.0; }
  static void check_reaction(const std::string& id, ReactedAt d) {
    if (!(std::isfinite(d.distance) && d.distance >= 0.0))
      throw std::invalid_argument(
          "proxemics::personal::PersonalMemory: the reaction distance for '" + id +
          "' must be finite and >= 0, got " + std::to_string(d.distance));
  }
  double signal(const PersonRecord& r, ReactedAt d) const {
    const double off =
        std::abs(r.pending->approach_distance - d.distance) / d_->parameters.reaction_scale;
    return -std::min(1.0, off);
  }

  // The chain of the person's last observation: the cached one, else built (not cached).
  std::shared_ptr<const ApproachChain> chain_of(const std::string& id,
                                                const PersonRecord& r) const {
    return d_->chain_for(id, r.last_observation, r.last_robot);
  }

  // A newcomer's prior over (band width, means state): `population` of the pooled beliefs of the
  // people met, the rest default_belief. The pool is the population_pool people who answered and
  // were seen last (ties: the larger id), so a newcomer costs the same in a memory of any size. A
  // person who answered yes/no or reacted gives their posterior; one who gave rewards only gives
  // the states of the node their R-learner rates best (with the default widths). Each belief
  // counts once, normalised to sum 1.
  void population_prior(PersonRecord& r) const {
    const double w = d_->parameters.posterior.population;
    if (w <= 0.0 || d_->met.empty()) return;
    const std::size_t states = d_->lattice.valid_states();
    const std::vector<WeightCode>& fallback = d_->prior;
    // Adds the weights of `belief` where `keep` (per valid state) holds, normalised to sum 1.
    const WeightTable& exp_of = weight_table();
    const auto add = [&](std::vector<double>& to, const std::vector<WeightCode>& belief,
                         const std::vector<bool>& keep) {
      double total = 0.0;
      for (std::size_t i = 0; i < belief.size(); ++i)
        if (keep[i % states]) total += exp_of(belief[i]);
      for (std::size_t i = 0; i < belief.size(); ++i)
        if (keep[i % states]) to[i] += exp_of(belief[i]) / total;
    };
    const std::vector<bool> all(states, true);
    std::vector<double> pooled(fallback.size(), 0.0);
    std::size_t met = 0;
    for (auto e = d_->met.rbegin(); e != d_->met.rend() && met < population_pool; ++e, ++met) {
      const std::string& id = e->second;
      const PersonRecord& q = d_->people.at(id);
      if (q.structured) {
        add(pooled, q.belief.empty() ? fallback : q.belief, all);
      } else {
        const std::shared_ptr<const ApproachChain> chain = chain_of(id, q);
        std::vector<bool> best(states, false);
        for (std::size_t k : chain->nodes()[chain->node_of(best_state_on(q, *chain))].indices)
          best[k] = true;
        add(pooled, fallback, best);
      }
    }
    std::vector<double> base(fallback.size(), 0.0);
    add(base, fallback, all);
    std::vector<double> log_weight(fallback.size());
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < pooled.size(); ++i) {
      log_weight[i] = std::max(
          std::log((1.0 - w) * base[i] + w * pooled[i] / static_cast<double>(met)), -700.0);
      top = std::max(top, log_weight[i]);
    }
    r.belief.resize(fallback.size());
    // Kept to 1/16 of a nat (a weight within 3 %): a prior of a few dozen distinct codes, which
    // the memory file holds in 6 bits each (io/detail/belief_text.hpp).
    for (std::size_t i = 0; i < pooled.size(); ++i)
      r.belief[i] = code_of(std::round((log_weight[i] - top) * 16.0) / 16.0);
    r.informed = true;
  }

  // best_state on the chain of the person's last observation (given, so that a caller holding it
  // does not build it again).
  std::size_t best_state_on(const PersonRecord& r, const ApproachChain& chain) const {
    if (r.structured) return posterior_state(r, chain);
    const ChainValues v = plan_of(r, chain);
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

  // The posterior's node for the person's chain (band_posterior.hpp), as a state: the current
  // one if the node does not change, else the member of the node nearest it.
  std::size_t posterior_state(const PersonRecord& r, const ApproachChain& chain) const {
    const std::size_t here = chain.node_of(r.state);
    const std::size_t k = posterior_node(r.belief.empty() ? d_->prior : r.belief, chain,
                                         d_->band_ratio, here, d_->parameters.posterior);
    return k == here ? r.state : chain.representative(k, r.state);
  }

  // A yes/no (reacted NaN) or reaction answer to the pending approach enters the posterior.
  void observe(const std::string& id, PersonRecord& r, double reacted, bool yes) const {
    const std::shared_ptr<const ApproachChain> chain = chain_of(id, r);
    if (r.belief.empty()) r.belief = d_->prior;
    posterior_update(r.belief, *chain, d_->band_ratio, r.pending->approach_distance, reacted, yes,
                     r.reacts, d_->parameters.posterior);
    r.structured = true;
    if (!std::isnan(reacted)) r.reacts = true;
  }

  template <class Signal>
  FeedbackStatus learn_if(const std::string& id, std::uint64_t trial, const Signal& signal_of) {
    const auto it = d_->people.find(id);
    if (it == d_->people.end()) return FeedbackStatus::unknown_person;
    PersonRecord& r = it->second;
    if (!r.pending) return FeedbackStatus::no_pending_trial;
    if (r.pending->trial != trial) return FeedbackStatus::other_trial;
    learn(id, r, signal_of(r));
    return FeedbackStatus::learned;
  }

  // The answer updates the running mean of the proposed state (step max(alpha_min, 1/n)).
  void learn(const std::string& id, PersonRecord& r, double reward) {
    const std::size_t s = r.pending->state;
    const std::uint32_t k = static_cast<std::uint32_t>(d_->lattice.valid_index(s));
    auto at =
        std::lower_bound(r.tried.begin(), r.tried.end(), k,
                         [](const PersonRecord::Tried& t, std::uint32_t i) { return t.index < i; });
    if (at == r.tried.end() || at->index != k) at = r.tried.insert(at, {k, 0, 0.0});
    if (r.trials == 0) {
      try {
        d_->met.insert({r.last_observation.time, id});
      } catch (...) {
        if (at->answers == 0) r.tried.erase(at);
        throw;
      }
    }
    PersonRecord::Tried& t = *at;
    if (t.answers < std::numeric_limits<std::uint32_t>::max()) ++t.answers;
    const double step =
        std::max(d_->parameters.learner.alpha_min, 1.0 / static_cast<double>(t.answers));
    t.mean += step * (reward - t.mean);
    ++r.trials;
    r.state = s;
    r.pending.reset();
  }

  std::shared_ptr<Data> d_;
};

/// @brief The LateralSpread of a memory (PersonalMemory::lateral_spread): holds the memory's
/// state, so it stays valid whatever happens to the memory object.
class PersonalMemory::Spread {
 public:
  double operator()(const social::Person<double>& p, const Eigen::Vector2d& robot) const {
    return d_->sigma_si(p, robot);
  }

 private:
  friend class PersonalMemory;
  explicit Spread(std::shared_ptr<const Data> d) : d_(std::move(d)) {}
  std::shared_ptr<const Data> d_;
};

inline PersonalMemory::Spread PersonalMemory::lateral_spread() const { return Spread(d_); }

}  // namespace proxemics::personal
