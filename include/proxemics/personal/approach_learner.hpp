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
  /// σ_si [m] for each of `means` (what sigma_si gives, the person's terms evaluated once).
  std::vector<double> sigma_si_for_each(const std::vector<social::RelationshipMeans<double>>& means,
                                        const Observation& o, const Eigen::Vector2d& robot) const {
    return model.sigma_si_for_each(o.gender, distance_cm(o.position, robot), o.relationship, means);
  }
  /// The distance along the approach ray at which f_i falls to the private level, for σ_si
  /// (closed form, social/boundary.hpp).
  double approach_distance(double sigma_si, const Observation& o) const {
    social::Person<double> p;
    p.position = o.position;
    p.velocity = o.velocity;
    p.facing = o.facing;
    p.gender = o.gender;
    p.relationship = o.relationship;
    p.sigma_si = sigma_si;
    // σ_si is given: a fixed lateral spread, so that building the field builds no fuzzy model.
    const social::SocialField<double> f({p}, field, Eigen::Vector2d::Zero(),
                                        social::FixedLateralSpread<double>{sigma_si});
    return social::level_set_distance(f, 0, approach_angle, private_level);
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
class ApproachChain {
 public:
  ApproachChain() = default;

  ApproachChain(const ApproachGeometry& g, const Observation& o, const Eigen::Vector2d& robot) {
    const learning::GridSpace space = g.space();
    const MeansLattice lattice = g.lattice();
    const std::size_t n = g.grid_size();
    node_of_.assign(space.num_states(), npos);
    struct Entry {
      double sigma;
      std::size_t state;
    };
    std::vector<Entry> entries;
    std::vector<social::RelationshipMeans<double>> means;
    entries.reserve(n * (n - 1) * (n - 2) / 6);
    means.reserve(entries.capacity());
    learning::GridPoint p(
        3);  // one point for all states (a GridPoint is a vector: no allocation each)
    for (p[0] = 0; p[0] < n; ++p[0])
      for (p[1] = p[0] + 1; p[1] < n; ++p[1])
        for (p[2] = p[1] + 1; p[2] < n; ++p[2]) {
          means.push_back(g.means_of(p));
          entries.push_back({0.0, space.encode(p)});
        }
    const std::vector<double> sigma = g.sigma_si_for_each(means, o, robot);
    for (std::size_t i = 0; i < entries.size(); ++i) entries[i].sigma = sigma[i];
    std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
      return x.sigma < y.sigma || (x.sigma == y.sigma && x.state < y.state);
    });
    // Node k is entries[first[k], first[k + 1]). Equal up to rounding: the same person experience
    // (the fuzzy engine ignores strengths below 1e-6, so moving a mean far from r_i often changes
    // nothing at all).
    std::vector<std::size_t> first;
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (i == 0 || entries[i].sigma - entries[first.back()].sigma > 1e-12 * entries[i].sigma)
        first.push_back(i);
    first.push_back(entries.size());
    sigma_of_.assign(space.num_states(), 0.0);
    distance_of_.assign(space.num_states(), 0.0);
    node_of_index_.assign(lattice.valid_states(), 0);
    nodes_.resize(first.size() - 1);
    double distance = 0.0;
    for (std::size_t k = 0; k + 1 < first.size(); ++k) {
      Node& node = nodes_[k];
      node.states.reserve(first[k + 1] - first[k]);
      node.indices.reserve(first[k + 1] - first[k]);
      for (std::size_t i = first[k]; i < first[k + 1]; ++i) {
        const Entry& e = entries[i];
        // Many states give exactly the same σ_si (5 to 47 distinct values of 165 for 12 random
        // people), and sorted they are adjacent: the distance, a function of σ_si, is computed once
        // for each.
        if (i == 0 || e.sigma != entries[i - 1].sigma) distance = g.approach_distance(e.sigma, o);
        sigma_of_[e.state] = e.sigma;
        distance_of_[e.state] = distance;
        node.states.push_back(e.state);
        node.indices.push_back(lattice.valid_index(e.state));
        node_of_[e.state] = k;
        node_of_index_[node.indices.back()] = static_cast<std::uint32_t>(k);
      }
      node.sigma_si = entries[first[k]].sigma;
      node.approach_distance = distance_of_[entries[first[k]].state];
    }
    space_ = space;
    lattice_ = g.lattice();
  }

  struct Node {
    double sigma_si;                  ///< metres
    double approach_distance;         ///< metres
    std::vector<std::size_t> states;  ///< flat means states, ascending
    /// The same states as numbers of a person's answer tables (MeansLattice::valid_index).
    std::vector<std::size_t> indices;
  };

  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  const std::vector<Node>& nodes() const { return nodes_; }
  /// σ_si [m] and the approach distance [m] a flat state gives this observation (0 for a state
  /// that is not strictly increasing).
  double sigma_si(std::size_t state) const { return sigma_of_.at(state); }
  double approach_distance(std::size_t state) const { return distance_of_.at(state); }

  /// The node of a flat state, npos for a state that is not strictly increasing.
  std::size_t node_of(std::size_t state) const { return node_of_.at(state); }
  /// The node of every strictly increasing state by its number (MeansLattice::valid_index): what
  /// a pass over a person's tables in their order reads.
  const std::vector<std::uint32_t>& node_of_index() const { return node_of_index_; }
  /// The number of a strictly increasing flat state in a person's answer tables
  /// (MeansLattice::valid_index).
  std::size_t valid_index(std::size_t state) const { return lattice_.valid_index(state); }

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
    const learning::GridPoint from = space_.decode(state);
    std::size_t best = nodes_.at(k).states.front();
    std::size_t best_dist = std::numeric_limits<std::size_t>::max();
    for (std::size_t s : nodes_[k].states) {
      const learning::GridPoint p = space_.decode(s);
      std::size_t dist = 0;
      for (std::size_t i = 0; i < 3; ++i) dist += p[i] > from[i] ? p[i] - from[i] : from[i] - p[i];
      if (dist < best_dist) {
        best_dist = dist;
        best = s;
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
  learning::GridSpace space_ = learning::GridSpace::uniform(1, learning::GridAxis{0.0, 1.0, 1});
  MeansLattice lattice_;
  std::vector<Node> nodes_;
  std::vector<std::size_t> node_of_;
  std::vector<std::uint32_t> node_of_index_;
  std::vector<double> sigma_of_, distance_of_;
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
