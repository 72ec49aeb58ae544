#pragma once
/// @file
/// @brief What yes/no answers and reaction distances say about a person (docs/model.md, "Personal
/// proxemics", "What each answer says"): a posterior over the means states of the robot's own
/// model, each state a hypothesis about where the person's private boundary B_p lies on the
/// approach ray (its approach distance) and so where their comfortable band [B_p, c·B_p] lies.
///
/// A yes at distance d is likely under the states whose band holds d, a no under the others (each
/// answer wrong with probability `flip`, so no answer is final); a reaction at r is a measurement
/// of B_p (Gaussian, sd `reaction_sd`, with a share `outlier` of reactions unrelated to B_p). The
/// next approach is the chain node of largest P(band) − caution · P(inside B_p): it goes straight
/// to a measured B_p, brackets the band with yes/no, and weighs every intrusion.

#include <proxemics/constants.hpp>
#include <proxemics/personal/approach_learner.hpp>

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

/// @brief The parameters of the band posterior (docs/model.md has the reasons; they were chosen
/// before measuring, from the model's geometry, and checked on held-out casts 1001–1010).
struct PosteriorParameters {
  /// Probability that a yes/no answer says the opposite of the person's comfort; keeps every
  /// hypothesis alive, so contradictory answers shift the posterior instead of locking it. (0, 0.5)
  double flip = 0.1;
  /// sd of a reaction distance around B_p, metres (> 0, ≤ 10).
  double reaction_sd = 0.05;
  /// Share of reactions unrelated to B_p (uniform over [0, 10] m): one wild reaction cannot
  /// override several consistent ones. [0, 1)
  double outlier = 0.05;
  /// Weight of an intrusion (an approach inside B_p) against a good approach in the choice of the
  /// next node. [0, 100]
  double caution = 1.0;
  /// A newcomer's prior: this share of the people met's pooled posterior over the means, the rest
  /// uniform (so their own answers override it). [0, 1); 0 turns the population prior off.
  double population = 0.8;

  /// Throws std::invalid_argument naming the parameter.
  void validate() const {
    const auto fail = [](const std::string& what, double v) {
      throw std::invalid_argument("proxemics::personal::PosteriorParameters: " + what + ", got " +
                                  std::to_string(v));
    };
    if (!(flip > 0.0 && flip < 0.5)) fail("flip must be in (0, 0.5)", flip);
    if (!(reaction_sd > 0.0 && reaction_sd <= 10.0))
      fail("reaction_sd must be in (0, 10] metres", reaction_sd);
    if (!(outlier >= 0.0 && outlier < 1.0)) fail("outlier must be in [0, 1)", outlier);
    if (!(caution >= 0.0 && caution <= 100.0)) fail("caution must be in [0, 100]", caution);
    if (!(population >= 0.0 && population < 1.0)) fail("population must be in [0, 1)", population);
  }
};

/// The least log-weight of a hypothesis relative to the best (see posterior_update).
inline constexpr double log_floor = -20.0;

/// @brief A hypothesis' log-weight as a number of steps of `log_step` below the best (0 the best,
/// floor_code at log_floor): the posterior's canonical form, 2 bytes a hypothesis, so that a saved
/// memory reloads exactly and updates are integer sums (a step of 2^-11 is 0.05 % of a weight).
using WeightCode = std::uint16_t;
inline constexpr double log_step = 1.0 / 2048.0;
inline constexpr WeightCode floor_code = 40960;  ///< −log_floor / log_step

/// The log-weight of a code: −code · log_step.
inline double log_weight_of(WeightCode q) { return -static_cast<double>(q) * log_step; }
/// The code nearest a log-weight in [log_floor, 0] (clamped there).
inline WeightCode code_of(double log_weight) {
  const double q = std::round(-log_weight / log_step);
  return static_cast<WeightCode>(std::clamp(q, 0.0, static_cast<double>(floor_code)));
}
/// @brief e^(log_weight_of(q)) for every code q, tabulated (320 KB, one table a process) as
/// e^(−hi/8) · e^(−lo/2048) for q = 256 hi + lo: the posterior's sums read every hypothesis at
/// every step, with no std::exp and one load each.
struct WeightTable {
  std::vector<double> all;  ///< the weight of every code
  WeightTable() : all(floor_code + 1u) {
    std::array<double, floor_code / 256 + 1> hi;
    std::array<double, 256> lo;
    for (std::size_t i = 0; i < hi.size(); ++i)
      hi[i] = std::exp(-static_cast<double>(i * 256) * log_step);
    for (std::size_t i = 0; i < lo.size(); ++i)
      lo[i] = std::exp(-static_cast<double>(i) * log_step);
    for (std::size_t q = 0; q < all.size(); ++q) all[q] = hi[q >> 8] * lo[q & 255u];
  }
  double operator()(WeightCode q) const { return all[q]; }
};
/// The one WeightTable (built on first use).
inline const WeightTable& weight_table() {
  static const WeightTable t;
  return t;
}
/// e^(log_weight_of(q)).
inline double weight_of(WeightCode q) { return weight_table()(q); }

/// @brief The band widths the posterior considers: B_i / B_p = 1 + (c − 1) · factor, c the
/// model's ratio (band_ratio). A real person's band need not be the model's (the paper's subjects,
/// Figs. 13–17, have B_i / B_p of 1.08–1.11 where the model gives 1.22): narrower and wider bands
/// are hypotheses too, the model's own has half the prior.
inline constexpr std::array<double, 7> band_width_factors{{0.2, 0.4, 0.6, 0.8, 1.0, 1.5, 2.0}};
inline constexpr std::size_t model_band_width = 4;  ///< the index of factor 1
inline constexpr std::size_t band_widths = band_width_factors.size();

/// @brief Where an approach to `d` ends for a person whose B_p is `b` and band ratio `c`.
enum class BandSide { inside, band, outside };

/// @brief Whether an approach to `d` [m] ends inside B_p = `b` [m] (band_side's first test; a
/// relative 1e-9 of slack, so that an approach to b itself is not inside).
inline bool inside_bp(double d, double b) { return d < b * (1.0 - 1e-9); }
/// @brief Whether an approach to `d` ends no farther than the band's outer edge `c` · `b`
/// (band_side's second test).
inline bool within_band_edge(double d, double b, double c) { return d <= c * b * (1.0 + 1e-9); }

/// @brief Where an approach to `d` [m] ends for B_p = `b` [m] and band ratio `c`.
inline BandSide band_side(double d, double b, double c) {
  if (inside_bp(d, b)) return BandSide::inside;
  return within_band_edge(d, b, c) ? BandSide::band : BandSide::outside;
}

/// @brief The ratio B_i / B_p of the robot's model on any ray: f falls as a Gaussian along a ray
/// (Eq. 1, 2), so d(level) = σ √(2 ln(A / level)) and the ratio does not depend on σ.
inline double band_ratio(const ApproachGeometry& g) {
  return std::sqrt(std::log(g.field.amplitude / g.interaction_level) /
                   std::log(g.field.amplitude / g.private_level));
}

/// @brief The hypotheses' band ratios for the model's ratio `c`.
inline std::array<double, band_widths> band_ratios(double c) {
  std::array<double, band_widths> r{};
  for (std::size_t j = 0; j < band_widths; ++j) r[j] = 1.0 + (c - 1.0) * band_width_factors[j];
  return r;
}

/// @brief The prior of a person never met, for `states` strictly increasing means states: uniform
/// over the states, half the mass on the model's band width and the rest shared by the others (the
/// largest weight is 0, code 0). Index: width j, state s at j · states + MeansLattice::valid_index(s).
inline std::vector<WeightCode> default_belief(std::size_t states) {
  std::vector<WeightCode> w(states * band_widths, code_of(std::log(0.5 / (band_widths - 1) / 0.5)));
  std::fill(w.begin() + static_cast<std::ptrdiff_t>(model_band_width * states),
            w.begin() + static_cast<std::ptrdiff_t>((model_band_width + 1) * states),
            WeightCode{0});
  return w;
}

/// @brief P(band) and P(inside B_p) of each chain node's approach under the posterior.
struct NodeOdds {
  std::vector<double> band, inside;
};

namespace detail {
// The working arrays of node_odds and posterior_update, one set per thread: a learning step
// allocates none once they have grown (neither function calls the other).
struct PosteriorScratch {
  std::vector<double> weight, prefix;
  std::vector<std::int32_t> steps;
  NodeOdds odds;
};
inline PosteriorScratch& posterior_scratch() {
  thread_local PosteriorScratch s;
  return s;
}

// node_odds with its sets written out (band_side per node and width), O(n²): for nodes whose
// B_p do not ascend (ApproachChain::ascending). weight[m · band_widths + j] is width j's weight
// of node m, `total` their sum; o.band and o.inside hold one entry per node.
inline void odds_by_sets(const std::vector<ApproachChain::Node>& nodes, const double* weight,
                         const std::array<double, band_widths>& ratios, double total, NodeOdds& o) {
  const std::size_t n = nodes.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double d = nodes[k].approach_distance;
    double inside = 0.0, band = 0.0;
    for (std::size_t m = 0; m < n; ++m)
      for (std::size_t j = 0; j < band_widths; ++j) {
        const BandSide side = band_side(d, nodes[m].approach_distance, ratios[j]);
        if (side == BandSide::inside) inside += weight[m * band_widths + j];
        if (side == BandSide::band) band += weight[m * band_widths + j];
      }
    o.band[k] = band / total;
    o.inside[k] = inside / total;
  }
}
}  // namespace detail

/// @brief Adds the log-likelihood of one answer to `belief` (default_belief's layout). `approach`
/// is where the robot stopped, `reacted` the reaction distance (NaN for a yes/no), `yes` the
/// yes/no, `reacts` whether this person has reacted before (then a no inside B_p is unlikely: they
/// would have reacted). `c` is the model's band ratio. Each (node, width)'s log-likelihood is
/// rounded to a whole number of log_steps once, so the update is exact integer arithmetic.
inline void posterior_update(std::vector<WeightCode>& belief, const ApproachChain& chain, double c,
                             double approach, double reacted, bool yes, bool reacts,
                             const PosteriorParameters& p) {
  const std::size_t states = belief.size() / band_widths;
  const auto ratios = band_ratios(c);
  const double lp = std::log(1.0 - p.flip), lq = std::log(p.flip);
  const double norm = 1.0 / (std::sqrt(2.0 * proxemics::pi) * p.reaction_sd);
  const auto& nodes = chain.nodes();
  const std::vector<std::uint32_t>& node_of = chain.node_of_index();
  // −log-likelihood in steps per (width, node): the new codes are q + steps, shifted so that the
  // least is 0 (the largest weight 1).
  // Each (width, node)'s log-likelihood is one of two per node (a yes/no's: lp or lq; a
  // reaction's: lr + lp or lr + lq), so each is rounded once.
  const auto steps_of = [](double ll) {
    return static_cast<std::int32_t>(std::lround(-ll / log_step));
  };
  const std::int32_t sp = steps_of(lp), sq = steps_of(lq);
  // A yes/no's step by the side of the band the approach fell on: a yes fits the band, a no the
  // rest (but a no inside B_p from a person who reacts is unlikely: they would have reacted).
  const std::int32_t yes_no_step[3] = {yes || reacts ? sq : sp,  // inside
                                       yes ? sp : sq,            // band
                                       yes ? sq : sp};           // outside
  static_assert(static_cast<int>(BandSide::inside) == 0 && static_cast<int>(BandSide::band) == 1 &&
                static_cast<int>(BandSide::outside) == 2);
  const std::size_t n = nodes.size();
  // A yes/no along nodes whose B_p ascend (as they do: σ_si ascends, and B_p with it) falls
  // outside, then in the band, then inside, each a run of nodes (maybe empty) found by
  // band_side's own tests: a width's steps are one value on a run of nodes [first, first +
  // length) and another elsewhere, and each state gets its step by comparing its node with the
  // run (no table, no gather). A reaction's steps differ node by node: a table.
  struct Run {
    std::uint32_t first = 0, length = 0;
    std::int32_t in = 0, out = 0;
  };
  std::array<Run, band_widths> runs{};
  const bool by_runs = std::isnan(reacted) && chain.ascending();
  std::vector<std::int32_t>& steps = detail::posterior_scratch().steps;
  if (by_runs) {
    std::size_t first_inside = 0;
    while (first_inside < n && band_side(approach, nodes[first_inside].approach_distance,
                                         ratios[0]) != BandSide::inside)
      ++first_inside;
    const std::int32_t inside = yes_no_step[0], band = yes_no_step[1], outside = yes_no_step[2];
    for (std::size_t j = 0; j < band_widths; ++j) {
      std::size_t first_band = 0;
      while (first_band < first_inside && band_side(approach, nodes[first_band].approach_distance,
                                                    ratios[j]) == BandSide::outside)
        ++first_band;
      const std::size_t last = inside == outside ? first_inside : n;  // inside joins the band's
      runs[j] = {static_cast<std::uint32_t>(first_band),
                 static_cast<std::uint32_t>(last - first_band), band, outside};
    }
  } else {
    steps.resize(band_widths * n);
    for (std::size_t m = 0; m < n; ++m) {
      const double b = nodes[m].approach_distance;
      // The reaction's Gaussian term depends on the node only. Bounded below, so that a reaction
      // far from every hypothesis (no outliers allowed) leaves the weights finite.
      std::int32_t inside = sp, other = sq;
      if (!std::isnan(reacted)) {
        const double z = (reacted - b) / p.reaction_sd;
        const double lr = std::max(
            std::log((1.0 - p.outlier) * norm * std::exp(-0.5 * z * z) + p.outlier / 10.0), -700.0);
        inside = steps_of(lr + lp);
        other = steps_of(lr + lq);
      }
      for (std::size_t j = 0; j < band_widths; ++j) {
        const BandSide side = band_side(approach, b, ratios[j]);
        steps[j * n + m] = !std::isnan(reacted) ? (side == BandSide::inside ? inside : other)
                                                : yes_no_step[static_cast<int>(side)];
      }
    }
  }
  // Two passes in the tables' order (each state reads its node's steps): the least, then the
  // shifted codes. Renormalised (the largest is 0) and every hypothesis kept within e^log_floor
  // of the best: no history is final, a run of consistent answers (9 at the default flip)
  // overturns any, so a person who changes is followed.
  // Calls visit(row, k, step) for every state k of every width's row, the step from the width's
  // run or from the steps' table.
  const auto each_state = [&](auto&& visit) {
    for (std::size_t j = 0; j < band_widths; ++j) {
      WeightCode* row = belief.data() + j * states;
      const Run r = runs[j];
      if (by_runs) {
        for (std::size_t k = 0; k < states; ++k)
          visit(row, k, node_of[k] - r.first < r.length ? r.in : r.out);
      } else {
        const std::int32_t* step = steps.data() + j * n;
        for (std::size_t k = 0; k < states; ++k) visit(row, k, step[node_of[k]]);
      }
    }
  };
  std::int32_t least = std::numeric_limits<std::int32_t>::max();
  each_state([&](const WeightCode* row, std::size_t k, std::int32_t s) {
    least = std::min(least, row[k] + s);
  });
  each_state([&](WeightCode* row, std::size_t k, std::int32_t s) {
    row[k] = static_cast<WeightCode>(std::min<std::int32_t>(row[k] + s - least, floor_code));
  });
}

/// @brief node_odds into `o` (its vectors reused).
inline void node_odds(const std::vector<WeightCode>& belief, const ApproachChain& chain, double c,
                      NodeOdds& o) {
  const std::size_t states = belief.size() / band_widths;
  const auto ratios = band_ratios(c);
  const auto& nodes = chain.nodes();
  const std::size_t n = nodes.size();
  o.band.resize(n);
  o.inside.resize(n);
  detail::PosteriorScratch& scratch = detail::posterior_scratch();
  std::vector<double>&weight = scratch.weight, &prefix = scratch.prefix;
  weight.resize(n * band_widths);
  prefix.resize((n + 1) * band_widths);
  // weight[m · widths + j] = the weight of width j's states of node m (every state of a node
  // predicts the same B_p), summed member by member in the node's order; the widths side by side,
  // so that their sums do not wait on each other.
  const WeightTable& exp_of = weight_table();
  for (std::size_t m = 0; m < n; ++m) {
    std::array<double, band_widths> w{};
    for (std::size_t k : nodes[m].indices)
      for (std::size_t j = 0; j < band_widths; ++j) w[j] += exp_of(belief[j * states + k]);
    std::copy(w.begin(), w.end(), weight.begin() + static_cast<std::ptrdiff_t>(m * band_widths));
  }
  // prefix[m · widths + j] = width j's weight of the nodes before m, every width in one pass
  // (their sums do not wait on each other); run[j] = width j's total.
  std::array<double, band_widths> run{};
  std::fill(prefix.begin(), prefix.begin() + band_widths, 0.0);
  for (std::size_t m = 0; m < n; ++m)
    for (std::size_t j = 0; j < band_widths; ++j)
      prefix[(m + 1) * band_widths + j] = run[j] = run[j] + weight[m * band_widths + j];
  double total = 0.0;
  for (std::size_t j = 0; j < band_widths; ++j) total += run[j];
  if (!chain.ascending()) {
    detail::odds_by_sets(nodes, weight.data(), ratios, total, o);
    return;
  }
  // The nodes' B_p ascend, so for an approach d the hypotheses inside (d < b) and in the band
  // (b ≤ d ≤ c b) of one width are two runs of nodes whose ends only move up as d does
  // (band_side's tests, the same sets): pointers over the nodes, `in` (the first node whose B_p
  // is beyond node k's approach) the same for every width, near[j] one per width.
  std::array<std::size_t, band_widths> near{};
  for (std::size_t k = 0, in = 0; k < n; ++k) {
    const double d = nodes[k].approach_distance;
    while (in < n && !inside_bp(d, nodes[in].approach_distance)) ++in;
    double inside = 0.0, band = 0.0;
    for (std::size_t j = 0; j < band_widths; ++j) {
      std::size_t& nr = near[j];
      while (nr < n && !within_band_edge(d, nodes[nr].approach_distance, ratios[j])) ++nr;
      inside += run[j] - prefix[in * band_widths + j];
      band += prefix[in * band_widths + j] - prefix[nr * band_widths + j];
    }
    o.band[k] = band / total;
    o.inside[k] = inside / total;
  }
}
inline NodeOdds node_odds(const std::vector<WeightCode>& belief, const ApproachChain& chain,
                          double c) {
  NodeOdds o;
  node_odds(belief, chain, c, o);
  return o;
}

/// @brief The node of largest P(band) − caution · P(inside B_p); ties go to the node nearest
/// `here` (fewest changes for the person).
inline std::size_t posterior_node(const std::vector<WeightCode>& belief, const ApproachChain& chain,
                                  double c, std::size_t here, const PosteriorParameters& p) {
  NodeOdds& o = detail::posterior_scratch().odds;
  node_odds(belief, chain, c, o);
  std::size_t best = here;
  double best_score = -std::numeric_limits<double>::infinity();
  const auto gap = [here](std::size_t k) { return k > here ? k - here : here - k; };
  for (std::size_t k = 0; k < o.band.size(); ++k) {
    const double score = o.band[k] - p.caution * o.inside[k];
    if (score > best_score + 1e-12 ||
        (std::abs(score - best_score) <= 1e-12 && gap(k) < gap(best))) {
      best = k;
      best_score = score;
    }
  }
  return best;
}

}  // namespace proxemics::personal
