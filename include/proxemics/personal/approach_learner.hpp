#pragma once
/// @file
/// @brief The per-person learner of the personal memory (docs/model.md, "Personal proxemics"):
/// average-reward learning over the relationship means, with a learned reward model and moves
/// ranked by the approach distance they give this person.
///
/// The state is the grid of means (μ_Fam, μ_Acq, μ_Str) as in the paper (Sec. 3.2.2), kept strictly
/// increasing. For one person only σ_si matters, and σ_si orders the states along one line: the
/// "approach chain", whose nodes are the distinct approach distances the means can give this
/// person (states with the same σ_si share a node). The actions move along that chain: stay,
/// one node closer, one node farther, and a long move of about `jump` metres closer or farther.
/// So every action changes what the person experiences (the paper's one-mean moves often do not,
/// and their local maxima trap a learner), and a person's preferred distance, one number, is
/// found along one line instead of in three dimensions.
///
/// The moves are the robot's own and known exactly; only the rewards are learned. So the learner
/// keeps the mean reward of every state it tried and computes the average-reward values of the
/// chain from them (relative value iteration, `plan_chain`): model-based R-learning in the manner
/// of Tadepalli and Ok's H-learning (1998), with optimism for untried and rarely tried nodes.

#include <proxemics/constants.hpp>
#include <proxemics/learning/grid_space.hpp>
#include <proxemics/learning/policies.hpp>
#include <proxemics/personal/means_lattice.hpp>
#include <proxemics/personal/signals.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/relationship_model.hpp>
#include <proxemics/social/spreads.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::personal {

/// @brief The actions of the approach learner (action 0 is stay, so greedy ties stay).
enum class ApproachMove : std::size_t {
  stay = 0,
  closer = 1,
  farther = 2,
  much_closer = 3,
  much_farther = 4
};

/// Number of actions of the approach learner.
inline constexpr std::size_t approach_moves = 5;

/// @brief The learner's parameters. Defaults are sized for tens to hundreds of trials per person
/// (docs/model.md, "Personal proxemics", has the reasons).
struct LearnerParameters {
  /// The mean reward of a means state is a running average with step max(alpha_min, 1/n), n the
  /// answers at that state: the first answer is taken whole, later ones averaged (noisy answers
  /// cancel), and a floor above 0 lets a person who changes be followed. [0, 1]
  double alpha_min = 0.02;
  /// Optimism: a node's value is its mean reward plus optimism · spread / √n (spread = the range of
  /// the mean rewards seen so far for the person); a node never tried counts above every tried one,
  /// so the chain is explored before the robot settles. ≥ 0, ≤ 100.
  double optimism = 0.25;
  double epsilon_start =
      0.05;  ///< ε_t = max(epsilon_min, epsilon_start · epsilon_decay^t), t = trials
  double epsilon_decay = 0.98;  ///< (0, 1]
  double epsilon_min = 0.0;     ///< [0, epsilon_start]
  double jump = 0.03;           ///< length of the long moves along the approach chain, metres, > 0

  /// Throws std::invalid_argument naming the parameter.
  void validate() const {
    const auto fail = [](const std::string& what, double v) {
      throw std::invalid_argument("proxemics::personal::LearnerParameters: " + what + ", got " +
                                  std::to_string(v));
    };
    if (!(alpha_min >= 0.0 && alpha_min <= 1.0)) fail("alpha_min must be in [0, 1]", alpha_min);
    if (!(optimism >= 0.0 && optimism <= 100.0)) fail("optimism must be in [0, 100]", optimism);
    if (!(epsilon_start >= 0.0 && epsilon_start <= 1.0))
      fail("epsilon_start must be in [0, 1]", epsilon_start);
    if (!(epsilon_decay > 0.0 && epsilon_decay <= 1.0))
      fail("epsilon_decay must be in (0, 1]", epsilon_decay);
    if (!(epsilon_min >= 0.0 && epsilon_min <= epsilon_start))
      fail("epsilon_min must be in [0, epsilon_start]", epsilon_min);
    if (!(jump > 0.0 && jump < 10.0)) fail("jump must be in (0, 10) metres", jump);
  }
};

namespace detail {

/// SplitMix64 (Steele, Lea, Flood 2014): a generator whose whole state is one integer, so a saved
/// memory resumes its random stream exactly.
struct SplitMix64 {
  using result_type = std::uint64_t;
  std::uint64_t state = 0;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits (the same on every standard library).
  double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }
  /// Uniform in [0, n), 1 ≤ n ≤ 2^32 (53 random bits scaled: the bias, below n · 2^-53, is
  /// immaterial here).
  std::size_t below(std::size_t n) {
    return static_cast<std::size_t>(uniform() * static_cast<double>(n));
  }
};

/// FNV-1a of a person id: a seed that does not depend on the standard library's std::hash.
inline std::uint64_t hash_id(const std::string& id) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : id) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace detail

/// @brief The means grid and how a means state becomes σ_si and an approach distance for one
/// person: the robot's own model (never the person's ground truth).
struct ApproachGeometry {
  social::RelationshipModel<double> model;  ///< the base model; its means are replaced per state
  social::FieldParameters<double> field;    ///< A, σ_f0, γ_f (Eq. 2, 4)
  /// The level of B_p, where the robot stops (default e⁻², social::BoundaryThresholds).
  double private_level = social::BoundaryThresholds<double>{}.private_area;
  /// The level of B_i, the far edge of the comfortable band [B_p, B_i] (default e⁻³): the yes/no
  /// answers are read against it (band_posterior.hpp).
  double interaction_level = social::BoundaryThresholds<double>{}.interaction;
  double approach_angle = proxemics::pi / 4;  ///< the approach ray, radians from the facing (45°)
  double grid_step = 0.1;                     ///< the means grid on [0, 1]

  /// The means lattice of `grid_step` (MeansLattice: its size, state space and values).
  MeansLattice lattice() const { return MeansLattice{grid_step}; }
  std::size_t grid_size() const { return lattice().size(); }
  learning::GridSpace space() const { return lattice().space(); }
  social::RelationshipMeans<double> means_of(const learning::GridPoint& p) const {
    return lattice().means_of(p);
  }
  /// σ_si [m] of the person seen from `robot` with means `m` (Eq. 5–8, r_r in cm).
  double sigma_si(const social::RelationshipMeans<double>& m, const Observation& o,
                  const Eigen::Vector2d& robot) const {
    return model.sigma_si(o.gender, distance_cm(o.position, robot), o.relationship, m);
  }
  /// @brief What σ_si of every means state depends on in an observation: the gender and
  /// distance terms as the rules see them (RelationshipModel::person_terms) and r_i. Observations
  /// with equal keys share their approach chain's order (ApproachChain).
  struct SigmaKey {
    social::RelationshipModel<double>::Engine::Memberships terms{};
    double relationship = 0.0;
    bool operator==(const SigmaKey& o) const {
      return terms == o.terms && relationship == o.relationship;
    }
  };
  SigmaKey sigma_key(const Observation& o, const Eigen::Vector2d& robot) const {
    return {model.person_terms(o.gender, distance_cm(o.position, robot)), o.relationship};
  }
  /// The distance along the approach ray at which f_i falls to the private level, for σ_si
  /// (closed form, social/boundary.hpp).
  double approach_distance(double sigma_si, const Observation& o) const {
    return social::level_set_distance(field_of(sigma_si, o), 0, approach_angle, private_level);
  }
  /// approach_distance for each of `sigmas` (one field; social::level_set_distances).
  std::vector<double> approach_distances(const std::vector<double>& sigmas,
                                         const Observation& o) const {
    return social::level_set_distances(field_of(sigmas.empty() ? 1.0 : sigmas.front(), o), 0,
                                       approach_angle, private_level, sigmas);
  }
  /// The field of the person of `o` alone, with σ_si given (a fixed lateral spread, so that
  /// building the field builds no fuzzy model).
  social::SocialField<double> field_of(double sigma_si, const Observation& o) const {
    social::Person<double> p;
    p.position = o.position;
    p.velocity = o.velocity;
    p.facing = o.facing;
    p.gender = o.gender;
    p.relationship = o.relationship;
    p.sigma_si = sigma_si;
    return social::SocialField<double>({p}, field, Eigen::Vector2d::Zero(),
                                       social::FixedLateralSpread<double>{sigma_si});
  }

  /// r_r [cm] of Eq. 6: the person's distance from the robot.
  static double distance_cm(const Eigen::Vector2d& person, const Eigen::Vector2d& robot) {
    return 100.0 * (person - robot).norm();
  }

  /// Throws std::invalid_argument naming the parameter (the grid: MeansLattice::validate).
  void validate() const {
    lattice().validate("proxemics::personal::ApproachGeometry: grid_step");
    if (!(private_level > 0.0 && private_level < field.amplitude))
      throw std::invalid_argument(
          "proxemics::personal::ApproachGeometry: private_level must be in (0, amplitude), got " +
          std::to_string(private_level));
    if (!(interaction_level > 0.0 && interaction_level < private_level))
      throw std::invalid_argument(
          "proxemics::personal::ApproachGeometry: interaction_level must be in (0, "
          "private_level), got " +
          std::to_string(interaction_level));
    if (!std::isfinite(approach_angle))
      throw std::invalid_argument(
          "proxemics::personal::ApproachGeometry: approach_angle must be finite");
  }
};

/// @brief The approach chain of one observation: the strictly increasing means states sorted by
/// the σ_si (and so the approach distance) they give this person, states of equal σ_si merged.
///
/// What σ_si fixes (the nodes and their members) is shared, immutable, by the chains of every
/// observation with the same ApproachGeometry::sigma_key; a chain adds the approach distances of
/// its own observation (Eq. 3: they depend on the speed too). A copy is cheap.
class ApproachChain {
  struct Order;

 public:
  /// A node's members: a view into the chain's shared storage, valid as long as a chain holding
  /// it (or a copy) lives.
  class Members {
   public:
    Members() = default;
    Members(const std::size_t* first, const std::size_t* last) : first_(first), last_(last) {}
    const std::size_t* begin() const { return first_; }
    const std::size_t* end() const { return last_; }
    std::size_t size() const { return static_cast<std::size_t>(last_ - first_); }
    bool empty() const { return first_ == last_; }
    std::size_t operator[](std::size_t i) const { return first_[i]; }
    std::size_t front() const { return *first_; }
    std::size_t back() const { return last_[-1]; }

   private:
    const std::size_t* first_ = nullptr;
    const std::size_t* last_ = nullptr;
  };

  struct Node {
    double sigma_si;           ///< metres
    double approach_distance;  ///< metres
    Members states;            ///< flat means states (ascending σ_si, then state)
    /// The same states as numbers of a person's answer tables (MeansLattice::valid_index).
    Members indices;
  };

  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  ApproachChain() = default;

  /// @brief A cache of σ_si by the fuzzy aggregate's degrees (RelationshipModel::SigmaMemo).
  using SigmaMemo = social::RelationshipModel<double>::SigmaMemo;

  /// @brief The chain of observation `o` seen from `robot`: σ_si of every strictly increasing
  /// means state (one inference per class of states with the same fuzzy aggregate, none for a
  /// class `memo` knows), sorted, then an approach distance per distinct σ_si.
  ApproachChain(const ApproachGeometry& g, const Observation& o, const Eigen::Vector2d& robot,
                SigmaMemo* memo = nullptr) {
    auto order = std::make_shared<Order>();
    order->key = g.sigma_key(o, robot);
    order->lattice = g.lattice();
    const MeansLattice& lattice = order->lattice;
    const std::size_t n = order->n = lattice.size();
    // Working arrays, one set per thread (no allocation once grown).
    thread_local struct {
      std::vector<double> values, sigma;
      std::vector<std::uint32_t> class_of, by_sigma, run_of_class;
      std::vector<std::size_t> start;
    } w;
    std::vector<double>& values = w.values;
    values.resize(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = lattice.value_of(i);
    const MeansLattice::IncreasingStates& grid = lattice.increasing_states();
    const std::vector<std::size_t>& flat = grid.flat;
    const std::vector<std::array<std::size_t, 3>>& index = grid.index;
    std::vector<double>& sigma = w.sigma;
    std::vector<std::uint32_t>& class_of = w.class_of;
    g.model.sigma_si_classes(order->key.terms, order->key.relationship, values, index, sigma,
                             class_of, memo);
    // The classes by σ_si, then the states of each run of equal σ_si in ascending order (a
    // counting sort: the states come ascending): the states sorted by (σ_si, state).
    std::vector<std::uint32_t>& by_sigma = w.by_sigma;
    by_sigma.resize(sigma.size());
    for (std::uint32_t k = 0; k < by_sigma.size(); ++k) by_sigma[k] = k;
    std::sort(by_sigma.begin(), by_sigma.end(), [&](std::uint32_t x, std::uint32_t y) {
      return sigma[x] < sigma[y] || (sigma[x] == sigma[y] && x < y);
    });
    Order& q = *order;
    q.run_sigma.reserve(sigma.size());
    q.first.reserve(sigma.size() + 1);
    std::vector<std::uint32_t>& run_of_class = w.run_of_class;
    run_of_class.resize(sigma.size());
    for (std::size_t k = 0; k < by_sigma.size(); ++k) {
      const double v = sigma[by_sigma[k]];
      if (k == 0 || v != q.run_sigma.back()) q.run_sigma.push_back(v);
      run_of_class[by_sigma[k]] = static_cast<std::uint32_t>(q.run_sigma.size() - 1);
    }
    std::vector<std::size_t>& start = w.start;
    start.assign(q.run_sigma.size() + 1, 0);
    for (const std::uint32_t c : class_of) ++start[run_of_class[c] + 1];
    for (std::size_t r = 1; r < start.size(); ++r) start[r] += start[r - 1];
    q.states.resize(flat.size());
    q.indices.resize(flat.size());
    q.run_of_index.resize(flat.size());
    q.node_of_index.resize(flat.size());
    for (std::size_t k = 0; k < flat.size(); ++k) {
      const std::uint32_t r = run_of_class[class_of[k]];
      const std::size_t at = start[r]++;
      q.states[at] = flat[k];
      q.indices[at] = k;  // the k-th state in ascending flat order is valid index k
      q.run_of_index[k] = r;
    }
    // Node k is states[first[k], first[k + 1]): runs equal up to rounding merged (the same
    // person experience). Many states give exactly the same σ_si (5 to 47 distinct values of 165
    // for 12 random people: the fuzzy engine ignores strengths below 1e-6, so moving a mean far
    // from r_i often changes nothing at all), and the distance, a function of σ_si, is computed
    // once for each run.
    for (std::size_t r = 0, at = 0; r < q.run_sigma.size(); ++r) {
      const double v = q.run_sigma[r];
      if (r == 0 || v - q.run_sigma[q.run_of_index[q.indices[q.first.back()]]] > 1e-12 * v)
        q.first.push_back(at);
      for (; at < start[r]; ++at)  // start[r] has moved to the run's end
        q.node_of_index[q.indices[at]] = static_cast<std::uint32_t>(q.first.size() - 1);
    }
    q.first.push_back(flat.size());
    order_ = std::move(order);
    place(g, o);
  }

  /// @brief The chain of observation `o` when `same_sigma`'s σ_si are this observation's too
  /// (`same_sigma.sigma_key() == g.sigma_key(o, robot)`): its nodes, with the approach distances
  /// of `o` (one per distinct σ_si, no inference).
  /// @throws std::invalid_argument if the keys differ.
  ApproachChain(const ApproachChain& same_sigma, const ApproachGeometry& g, const Observation& o,
                const Eigen::Vector2d& robot)
      : order_(same_sigma.order_) {
    if (!order_ || !(order_->key == g.sigma_key(o, robot)))
      throw std::invalid_argument(
          "proxemics::personal::ApproachChain: the observation's σ_si differ from the chain's");
    place(g, o);
  }

  const std::vector<Node>& nodes() const { return nodes_; }
  /// @brief Whether the nodes' approach distances never decrease. They follow σ_si (a wider
  /// field reaches the level farther out), but each is found by a numerical search, so two nodes
  /// of nearly equal σ_si could come out in the other order: node_odds and posterior_update take
  /// their run-based paths only when this holds, and write the sets out otherwise.
  bool ascending() const { return ascending_; }
  /// σ_si [m] and the approach distance [m] a flat state gives this observation (0 for a state
  /// that is not strictly increasing).
  double sigma_si(std::size_t state) const {
    const std::size_t i = index_of(state);
    return i == npos ? 0.0 : order_->run_sigma[order_->run_of_index[i]];
  }
  double approach_distance(std::size_t state) const {
    const std::size_t i = index_of(state);
    return i == npos ? 0.0 : run_distance_[order_->run_of_index[i]];
  }

  /// The node of a flat state, npos for a state that is not strictly increasing.
  std::size_t node_of(std::size_t state) const {
    const std::size_t i = index_of(state);
    return i == npos ? npos : order_->node_of_index[i];
  }
  /// The node of every strictly increasing state by its number (MeansLattice::valid_index): what
  /// a pass over a person's tables in their order reads.
  const std::vector<std::uint32_t>& node_of_index() const { return order().node_of_index; }
  /// The number of a strictly increasing flat state in a person's answer tables
  /// (MeansLattice::valid_index).
  std::size_t valid_index(std::size_t state) const { return order().lattice.valid_index(state); }
  /// What this chain's σ_si were computed from (ApproachGeometry::sigma_key).
  const ApproachGeometry::SigmaKey& sigma_key() const { return order().key; }

  /// @brief The node an action leads to from node k: one node closer or farther, or the farthest
  /// node within `jump` metres (at least one node) for the long moves. A move past either end of
  /// the chain stays.
  std::size_t target(std::size_t k, ApproachMove m, double jump) const {
    const double d = nodes_.at(k).approach_distance;
    std::size_t t = k;
    switch (m) {
      case ApproachMove::stay: break;
      case ApproachMove::closer: t = k == 0 ? k : k - 1; break;
      case ApproachMove::farther: t = k + 1 < nodes_.size() ? k + 1 : k; break;
      case ApproachMove::much_closer:
        t = k == 0 ? k : k - 1;
        while (t > 0 && nodes_[t - 1].approach_distance >= d - jump) --t;
        break;
      case ApproachMove::much_farther:
        t = k + 1 < nodes_.size() ? k + 1 : k;
        while (t + 1 < nodes_.size() && nodes_[t + 1].approach_distance <= d + jump) ++t;
        break;
    }
    return t;
  }

  /// @brief The member of node `k` nearest `state` on the grid (L1; ties to the lower index), so
  /// that a move changes as few means as it can.
  std::size_t representative(std::size_t k, std::size_t state) const {
    index_of(state);  // throws past the grid
    const std::array<std::size_t, 3> from = MeansLattice::indices_of(state, order_->n);
    // The members' grid indices by their numbers (no division per member).
    const auto& point = order_->lattice.increasing_states().index;
    const Node& node = nodes_.at(k);
    std::size_t best = node.states.front();
    std::size_t best_dist = std::numeric_limits<std::size_t>::max();
    for (std::size_t i = 0; i < node.states.size(); ++i) {
      const std::array<std::size_t, 3>& p = point[node.indices[i]];
      std::size_t dist = 0;
      for (std::size_t c = 0; c < 3; ++c) dist += p[c] > from[c] ? p[c] - from[c] : from[c] - p[c];
      if (dist < best_dist) {
        best_dist = dist;
        best = node.states[i];
      }
    }
    return best;
  }

  /// @brief The state an action leads to from `state` (strictly increasing): `state` itself if
  /// the node does not change, else the representative of the target node.
  std::size_t move(std::size_t state, ApproachMove m, double jump) const {
    const std::size_t k = node_of(state);
    if (k == npos)
      throw std::invalid_argument(
          "proxemics::personal::ApproachChain: state is not strictly increasing");
    const std::size_t t = target(k, m, jump);
    return t == k ? state : representative(t, state);
  }

 private:
  struct Order {
    ApproachGeometry::SigmaKey key;
    MeansLattice lattice;
    std::vector<std::size_t> states, indices;  // every node's members, node after node
    std::vector<std::size_t> first;            // node k is [first[k], first[k + 1])
    std::vector<double> run_sigma;             // the distinct σ_si, ascending
    std::vector<std::uint32_t> run_of_index;   // per valid index: its run_sigma
    std::size_t n = 0;  // lattice.size(), kept: index_of runs on every lookup
    std::vector<std::uint32_t> node_of_index;  // per valid index
  };

  const Order& order() const {
    if (!order_)
      throw std::logic_error("proxemics::personal::ApproachChain: a default-constructed chain");
    return *order_;
  }

  // The valid index of a flat state (npos if it is not strictly increasing); throws
  // std::out_of_range past the grid, as a table lookup would.
  std::size_t index_of(std::size_t state) const {
    const std::size_t n = order().n;
    if (state >= n * n * n)
      throw std::out_of_range("proxemics::personal::ApproachChain: state " + std::to_string(state) +
                              " is not below " + std::to_string(n * n * n));
    return MeansLattice::valid_index(state, n);
  }

  // The approach distances of `o` for the shared order: one per distinct σ_si.
  void place(const ApproachGeometry& g, const Observation& o) {
    const Order& q = *order_;
    run_distance_ = g.approach_distances(q.run_sigma, o);
    nodes_.resize(q.first.size() - 1);
    for (std::size_t k = 0; k + 1 < q.first.size(); ++k) {
      const std::size_t head = q.indices[q.first[k]];
      nodes_[k] = Node{q.run_sigma[q.run_of_index[head]], run_distance_[q.run_of_index[head]],
                       Members(q.states.data() + q.first[k], q.states.data() + q.first[k + 1]),
                       Members(q.indices.data() + q.first[k], q.indices.data() + q.first[k + 1])};
    }
    ascending_ = true;
    for (std::size_t k = 1; k < nodes_.size(); ++k)
      if (nodes_[k].approach_distance < nodes_[k - 1].approach_distance) ascending_ = false;
  }

  std::shared_ptr<const Order> order_;
  std::vector<Node> nodes_;
  std::vector<double> run_distance_;
  bool ascending_ = true;
};

/// @brief The values of the approach chain given a person's answers: average-reward relative
/// values (Puterman §8.5) of the deterministic chain MDP whose reward is the learned mean
/// reward of the node moved to.
///
/// u_k = mean_k + optimism · spread / √n_k for a node answered n_k > 0 times (spread: the range of
/// the tried nodes' means), and for an untried node the largest tried u plus max(optimism · spread,
/// 1e-9 (1 + |u|)): untried nodes come first. The gain is ρ = max_k u_k (the robot can stay), the
/// relative values V solve V(k) = max_a [u(t(k, a)) − ρ + V(t(k, a))] (value iteration from V = 0;
/// it converges in at most one sweep per node because every move is deterministic), and
/// Q(k, a) = u(t(k, a)) − ρ + V(t(k, a)).
struct ChainValues {
  std::vector<double> u;                              ///< per node
  double gain = 0.0;                                  ///< ρ
  std::vector<std::array<double, approach_moves>> q;  ///< per node and move
  std::vector<double> mean;                           ///< per node, NaN if untried
  std::vector<std::uint64_t> answers;                 ///< per node
};

/// @param mean the mean reward per strictly increasing state; @param answers the answers per
/// strictly increasing state (both numbered by MeansLattice::valid_index, as PersonRecord keeps
/// them: Node::indices).
inline ChainValues plan_chain(const ApproachChain& chain, const std::vector<double>& mean,
                              const std::vector<std::uint32_t>& answers,
                              const LearnerParameters& p) {
  const std::size_t n = chain.nodes().size();
  ChainValues v;
  v.u.assign(n, 0.0);
  v.mean.assign(n, std::numeric_limits<double>::quiet_NaN());
  v.answers.assign(n, 0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0.0;
    std::uint64_t count = 0;
    for (std::size_t i : chain.nodes()[k].indices) {
      sum += mean.at(i) * answers.at(i);
      count += answers[i];
    }
    if (count > 0) {
      v.mean[k] = sum / static_cast<double>(count);
      v.answers[k] = count;
      lo = std::min(lo, v.mean[k]);
      hi = std::max(hi, v.mean[k]);
    }
  }
  const double spread = hi >= lo ? hi - lo : 0.0;
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k)
    if (v.answers[k] > 0) {
      v.u[k] = v.mean[k] + p.optimism * spread / std::sqrt(static_cast<double>(v.answers[k]));
      top = std::max(top, v.u[k]);
    }
  if (!std::isfinite(top)) top = 0.0;
  const double untried = top + std::max(p.optimism * spread, 1e-9 * (1.0 + std::abs(top)));
  for (std::size_t k = 0; k < n; ++k)
    if (v.answers[k] == 0) v.u[k] = untried;
  v.gain = *std::max_element(v.u.begin(), v.u.end());
  std::vector<double> value(n, 0.0);
  std::vector<std::array<std::size_t, approach_moves>> to(n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t a = 0; a < approach_moves; ++a)
      to[k][a] = chain.target(k, static_cast<ApproachMove>(a), p.jump);
  v.q.assign(n, {});
  for (std::size_t sweep = 0; sweep <= n; ++sweep) {
    bool changed = false;
    for (std::size_t k = 0; k < n; ++k) {
      double best = -std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < approach_moves; ++a) {
        const std::size_t t = to[k][a];
        v.q[k][a] = v.u[t] - v.gain + value[t];
        best = std::max(best, v.q[k][a]);
      }
      if (best != value[k]) {
        value[k] = best;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return v;
}

/// The first move of largest Q(k, ·): stay wins ties.
inline std::size_t greedy_move(const ChainValues& v, std::size_t k) {
  std::size_t best = 0;
  for (std::size_t a = 1; a < approach_moves; ++a)
    if (v.q[k][a] > v.q[k][best]) best = a;
  return best;
}

}  // namespace proxemics::personal
