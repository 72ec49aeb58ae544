// The band posterior of the personal memory (band_posterior.hpp): what yes/no answers and reaction
// distances do to the next approach, recovery from wrong answers, and the population prior.
#include <proxemics/personal.hpp>

#include "common.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

using Catch::Matchers::Contains;
using proxemics::personal::Acceptable;
using proxemics::personal::ApproachChain;
using proxemics::personal::band_ratio;
using proxemics::personal::MemoryParameters;
using proxemics::personal::Observation;
using proxemics::personal::PersonalMemory;
using proxemics::personal::PosteriorParameters;
using proxemics::personal::ReactedAt;
using proxemics::social::Gender;
using test_personal::robot;

namespace {

Observation person(const std::string& id, double x, double r, Gender g) {
  Observation o;
  o.id = id;
  o.gender = g;
  o.relationship = r;
  o.position = Eigen::Vector2d(x, 3.0);
  o.facing = 0.3;
  return o;
}

// The k-th of four people at different distances, relationships and genders.
Observation varied_person(int k) {
  return person("a", 1.2 + 0.9 * k, 0.15 + 0.25 * k, k % 2 ? Gender::female : Gender::male);
}

// A simulated person whose B_p is `b` on the approach ray and whose band is [b, c b]: they react
// at b inside it (when `reacts`), else say yes inside the band and no outside.
struct Subject {
  double b, c;
  bool reacts;
  bool in_band(double d) const { return d >= b && d <= c * b; }
  void answer(PersonalMemory& m, const std::string& id, double d) const {
    if (reacts && d < b)
      m.feedback(id, ReactedAt{b});
    else
      m.feedback(id, Acceptable{in_band(d)});
  }
};

namespace pe = proxemics::personal;

// The default memory's band posterior: its parameters, band ratio, the hypotheses' ratios and the
// number of means states.
struct PosteriorSetup {
  MemoryParameters p;
  double c = band_ratio(p.geometry);
  std::array<double, pe::band_widths> ratios = pe::band_ratios(c);
  std::size_t states = p.geometry.lattice().valid_states();
};

// The person's B_p under the means of chain node `k` (a hypothesis of the robot's own model).
double node_distance(const MemoryParameters& p, const Observation& o, std::size_t k) {
  return ApproachChain(p.geometry, o, robot).nodes().at(k).approach_distance;
}
}  // namespace

TEST_CASE("band posterior: a reaction goes straight to the node of the measured B_p",
          "[personal]") {
  MemoryParameters p;
  p.posterior.population = 0.0;
  const Observation o = person("ann", 3.0, 0.58, Gender::female);
  const ApproachChain chain(p.geometry, o, robot);
  REQUIRE(chain.nodes().size() >= 6);
  const double c = band_ratio(p.geometry);
  CHECK(c > 1.2);
  CHECK(c < 1.25);  // sqrt(3 / 2) for the default levels e^-2, e^-3 and A = 1
  // A person whose B_p lies beyond every node the robot can reach but the last: the first
  // approach (the initial means) is too close, the person reacts, the next approach is in band.
  PersonalMemory m(p, 1);
  const double first = m.propose(o, robot).approach_distance;
  const Subject s{chain.nodes().back().approach_distance, c, true};
  REQUIRE(first < s.b);
  s.answer(m, "ann", first);
  const double second = m.propose(o, robot).approach_distance;
  CHECK(s.in_band(second));
  s.answer(m, "ann", second);
  // Found: the robot stays there (no intrusion after the best was found).
  for (int t = 0; t < 10; ++t) {
    const double d = m.propose(o, robot).approach_distance;
    CHECK(d == second);
    s.answer(m, "ann", d);
  }
  CHECK(m.person("ann").structured);
  CHECK(m.person("ann").reacts);
}

TEST_CASE("band posterior: yes/no answers bracket the band; wrong answers do not lock it",
          "[personal]") {
  MemoryParameters p;
  p.posterior.population = 0.0;
  const Observation o = person("bob", 2.0, 0.5, Gender::male);
  const ApproachChain chain(p.geometry, o, robot);
  const double c = band_ratio(p.geometry);
  const std::size_t n = chain.nodes().size();
  REQUIRE(n >= 6);
  for (std::size_t target : {std::size_t{0}, n / 2, n - 1}) {
    const Subject s{node_distance(p, o, target), c, false};
    PersonalMemory m(p, 3);
    // Five wrong answers first: "no" where the approach was in the band and "yes" where not.
    for (int t = 0; t < 5; ++t) {
      const double d = m.propose(o, robot).approach_distance;
      m.feedback("bob", Acceptable{!s.in_band(d)});
    }
    // Then the truth: within 10 answers the robot is in the band and stays there.
    std::size_t in = 0;
    for (int t = 0; t < 20; ++t) {
      const double d = m.propose(o, robot).approach_distance;
      if (t >= 10) in += s.in_band(d) ? 1 : 0;
      s.answer(m, "bob", d);
    }
    CHECK(in == 10);
    CHECK(s.in_band(chain.approach_distance(m.best_state("bob"))));
  }
}

TEST_CASE("band posterior: one wild reaction does not undo several consistent ones", "[personal]") {
  MemoryParameters p;
  p.posterior.population = 0.0;
  const Observation o = person("cid", 4.0, 0.7, Gender::female);
  const ApproachChain chain(p.geometry, o, robot);
  const double c = band_ratio(p.geometry);
  const Subject s{chain.nodes().back().approach_distance, c, true};
  PersonalMemory m(p, 5);
  // Three reactions at B_p, whatever the approach, then one at 0.1 m (a sneeze, not B_p).
  for (double at : {s.b, s.b, s.b, 0.1}) {
    m.propose(o, robot);
    m.feedback("cid", ReactedAt{at});
  }
  CHECK(s.in_band(m.propose(o, robot).approach_distance));
}

TEST_CASE(
    "population prior: a newcomer starts where the people met are comfortable; one who differs "
    "is not hurt",
    "[personal]") {
  MemoryParameters p;
  const double c = band_ratio(p.geometry);
  // Everyone met prefers the means (0.2, 0.5, 0.8): their B_p is where those means stop the robot.
  const auto truth_distance = [&](const Observation& o,
                                  proxemics::social::RelationshipMeans<double> m) {
    return p.geometry.approach_distance(p.geometry.sigma_si(m, o, robot), o);
  };
  const proxemics::social::RelationshipMeans<double> population{0.2, 0.5, 0.8};
  PersonalMemory with(p, 7);
  MemoryParameters off = p;
  off.posterior.population = 0.0;
  PersonalMemory without(off, 7);
  for (int k = 0; k < 4; ++k) {
    const Observation o = person("met" + std::to_string(k), 1.5 + k, 0.1 + 0.25 * k,
                                 k % 2 ? Gender::female : Gender::male);
    const Subject s{truth_distance(o, population), c, true};
    for (int t = 0; t < 6; ++t) {
      s.answer(with, o.id, with.propose(o, robot).approach_distance);
      s.answer(without, o.id, without.propose(o, robot).approach_distance);
    }
  }
  const Observation fresh = person("new", 5.5, 0.45, Gender::female);
  const Subject like{truth_distance(fresh, population), c, true};
  CHECK(with.person("met0").trials == 6);
  const double first = with.propose(fresh, robot).approach_distance;
  CHECK(like.in_band(first));
  CHECK(with.person("new").informed);
  CHECK_FALSE(without.contains("new"));
  // A person far from the population (means 0.0, 0.1, 0.2): with the prior they reach their band
  // no later than without it.
  const Observation odd = person("odd", 2.5, 0.9, Gender::male);
  const Subject differs{truth_distance(odd, {0.0, 0.1, 0.2}), c, true};
  const auto meetings_to_band = [&](PersonalMemory& m) {
    for (int t = 1; t <= 20; ++t) {
      const double d = m.propose(odd, robot).approach_distance;
      if (differs.in_band(d)) return t;
      differs.answer(m, "odd", d);
    }
    return 21;
  };
  const int prior = meetings_to_band(with), plain = meetings_to_band(without);
  CHECK(prior <= plain);
  CHECK(prior <= 3);
}

TEST_CASE(
    "band posterior: a newcomer's prior pools the population_pool people seen last, and no one "
    "seen before them",
    "[personal]") {
  // Records trained apart (no population prior, so each is only its own answers), then put back
  // with restore into memories that differ in who else is there.
  MemoryParameters alone;
  alone.posterior.population = 0.0;
  PersonalMemory trained(alone);
  const double c = band_ratio(alone.geometry);
  const std::size_t pool = PersonalMemory::population_pool;
  std::vector<std::string> ids;
  for (std::size_t k = 0; k <= pool; ++k) {
    // Person 0, seen first, is comfortable far away; the others near.
    Observation o = person("p" + std::to_string(k), 1.0 + 0.05 * static_cast<double>(k % 40),
                           0.2 + 0.01 * static_cast<double>(k % 50), Gender::female);
    o.time = static_cast<double>(k);
    const std::size_t nodes = ApproachChain(alone.geometry, o, robot).nodes().size();
    const Subject s{node_distance(alone, o, k == 0 ? nodes - 1 : 1), c, true};
    for (int t = 0; t < 6; ++t)
      s.answer(trained, o.id, trained.propose(o, robot).approach_distance);
    ids.push_back(o.id);
  }
  // The newcomer's prior in a memory of `from` … `to` (indices into ids).
  const auto prior_with = [&](std::size_t from, std::size_t to) {
    PersonalMemory m;
    for (std::size_t k = from; k <= to; ++k) m.restore(ids[k], trained.person(ids[k]));
    Observation n = person("newcomer", 3.0, 0.5, Gender::male);
    n.time = 1000.0;
    m.propose(n, robot);
    REQUIRE(m.person("newcomer").informed);
    return m.person("newcomer").belief;
  };
  // With pool + 1 people met, person 0 (seen first) is left out: the same prior as without them.
  CHECK(prior_with(0, pool) == prior_with(1, pool));
  // With pool people met, person 0 is in the pool and changes the prior.
  CHECK(prior_with(0, pool - 1) != prior_with(1, pool - 1));
}

TEST_CASE("band posterior: parameters are checked", "[personal]") {
  PosteriorParameters q;
  q.flip = 0.0;
  CHECK_THROWS_WITH(q.validate(), Contains("flip"));
  q = PosteriorParameters{};
  q.reaction_sd = -1.0;
  CHECK_THROWS_WITH(q.validate(), Contains("reaction_sd"));
  q = PosteriorParameters{};
  q.population = 1.0;
  CHECK_THROWS_WITH(q.validate(), Contains("population"));
  MemoryParameters p;
  p.geometry.interaction_level = p.geometry.private_level;
  CHECK_THROWS_WITH(p.validate(), Contains("interaction_level"));
}

TEST_CASE("posterior_update: each hypothesis gains its answer's likelihood, state by state",
          "[personal]") {
  // The update against its definition written out per (band width, state): a yes fits the band,
  // a no the rest (a no inside B_p from a person who reacts does not), a reaction is a Gaussian
  // measurement of B_p; each weight code gains -log-likelihood / log_step (rounded), then all are
  // shifted so the least is 0 and capped at floor_code.
  const PosteriorSetup setup;
  const auto& [p, c, ratios, states] = setup;
  const pe::PosteriorParameters& q = p.posterior;
  const auto steps_of = [](double ll) {
    return static_cast<std::int32_t>(std::lround(-ll / pe::log_step));
  };
  std::size_t cases = 0;
  for (int o_k = 0; o_k < 4; ++o_k) {
    const Observation o = varied_person(o_k);
    const ApproachChain chain(p.geometry, o, robot);
    const auto& nodes = chain.nodes();
    const auto& node_of = chain.node_of_index();
    std::vector<pe::WeightCode> belief = pe::default_belief(states);
    for (int t = 0; t < 24; ++t, ++cases) {
      const double approach =
          nodes[static_cast<std::size_t>(t * 7) % nodes.size()].approach_distance *
          (t % 3 == 0 ? 1.0 : 1.05 + 0.01 * t);
      const bool yes = t % 2 == 0, reacts = t % 4 == 1;
      const double reacted = t % 5 == 4 ? approach * 0.9 : std::nan("");
      std::vector<std::int32_t> gained(belief.size());
      for (std::size_t j = 0; j < pe::band_widths; ++j)
        for (std::size_t k = 0; k < states; ++k) {
          const double b = nodes[node_of[k]].approach_distance;
          const pe::BandSide side = pe::band_side(approach, b, ratios[j]);
          const double lp = std::log(1.0 - q.flip), lq = std::log(q.flip);
          std::int32_t s;
          if (std::isnan(reacted)) {
            const bool fits = (side == pe::BandSide::band) == yes;
            s = steps_of(fits && !(!yes && reacts && side == pe::BandSide::inside) ? lp : lq);
          } else {
            const double z = (reacted - b) / q.reaction_sd;
            const double norm = 1.0 / (std::sqrt(2.0 * proxemics::pi) * q.reaction_sd);
            const double lr = std::max(
                std::log((1.0 - q.outlier) * norm * std::exp(-0.5 * z * z) + q.outlier / 10.0),
                -700.0);
            s = steps_of(lr + (side == pe::BandSide::inside ? lp : lq));
          }
          gained[j * states + k] = belief[j * states + k] + s;
        }
      const std::int32_t least = *std::min_element(gained.begin(), gained.end());
      std::vector<pe::WeightCode> expected(belief.size());
      for (std::size_t i = 0; i < belief.size(); ++i)
        expected[i] =
            static_cast<pe::WeightCode>(std::min<std::int32_t>(gained[i] - least, pe::floor_code));
      pe::posterior_update(belief, chain, c, approach, reacted, yes, reacts, q);
      REQUIRE(belief == expected);
    }
  }
  CHECK(cases == 96);
}

TEST_CASE("node_odds: the runs give the sets written out; a chain out of order gets the sets",
          "[personal]") {
  const PosteriorSetup setup;
  const auto& [p, c, ratios, states] = setup;
  const pe::WeightTable& exp_of = pe::weight_table();
  for (int o_k = 0; o_k < 4; ++o_k) {
    const Observation o = varied_person(o_k);
    const ApproachChain chain(p.geometry, o, robot);
    REQUIRE(chain.ascending());  // B_p follow σ_si: the run-based path
    const auto& nodes = chain.nodes();
    std::vector<pe::WeightCode> belief = pe::default_belief(states);
    for (int t = 0; t < 3; ++t)  // weights that differ by node and width
      pe::posterior_update(belief, chain, c, nodes[(nodes.size() * (t + 1)) / 4].approach_distance,
                           std::nan(""), t != 1, false, p.posterior);
    std::vector<double> weight(nodes.size() * pe::band_widths, 0.0);
    double total = 0.0;
    for (std::size_t m = 0; m < nodes.size(); ++m)
      for (std::size_t j = 0; j < pe::band_widths; ++j) {
        for (std::size_t k : nodes[m].indices)
          weight[m * pe::band_widths + j] += exp_of(belief[j * states + k]);
        total += weight[m * pe::band_widths + j];
      }
    pe::NodeOdds sets;
    sets.band.resize(nodes.size());
    sets.inside.resize(nodes.size());
    pe::detail::odds_by_sets(nodes, weight.data(), ratios, total, sets);
    const pe::NodeOdds runs = pe::node_odds(belief, chain, c);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      CHECK(runs.band[k] == Approx(sets.band[k]).margin(1e-12));
      CHECK(runs.inside[k] == Approx(sets.inside[k]).margin(1e-12));
    }
  }
  // Nodes out of order (B_p 1.0, 0.9, 1.5), one weight per (node, width), band ratio 1.2: from
  // node 0 (at 1.0), node 2 lies beyond (an approach inside its B_p), nodes 0 and 1 hold it in
  // their bands ([1.0, 1.2] and [0.9, 1.08]); from node 1, nodes 0 and 2 lie beyond; from node 2,
  // only node 2's own band holds it.
  std::vector<ApproachChain::Node> nodes(3);
  nodes[0].approach_distance = 1.0;
  nodes[1].approach_distance = 0.9;
  nodes[2].approach_distance = 1.5;
  std::array<double, pe::band_widths> flat_ratios{};
  flat_ratios.fill(1.2);
  const std::vector<double> weight(3 * pe::band_widths, 1.0);
  pe::NodeOdds o;
  o.band.resize(3);
  o.inside.resize(3);
  pe::detail::odds_by_sets(nodes, weight.data(), flat_ratios, 3.0 * pe::band_widths, o);
  CHECK(o.inside[0] == Approx(1.0 / 3));
  CHECK(o.band[0] == Approx(2.0 / 3));
  CHECK(o.inside[1] == Approx(2.0 / 3));
  CHECK(o.band[1] == Approx(1.0 / 3));
  CHECK(o.inside[2] == Approx(0.0).margin(1e-15));
  CHECK(o.band[2] == Approx(1.0 / 3));
}

TEST_CASE("approach chains: B_p ascend with σ_si, so node_odds takes its prefix sums",
          "[personal]") {
  // Both genders, 40 positions and facings, 21 relationships, seen from the tests' robot: every
  // chain's approach distances ascend (ApproachChain::ascending), the order node_odds's and
  // posterior_update's fast paths need (docs/model.md).
  const MemoryParameters p;
  std::size_t chains = 0, out_of_order = 0;
  for (const Gender g : {Gender::male, Gender::female})
    for (int ix = 0; ix < 40; ++ix)
      for (int ir = 0; ir <= 20; ++ir, ++chains) {
        Observation o = person("a", 0.6 + 0.1 * ix, ir / 20.0, g);
        o.facing = 0.3 + 0.1 * ix;
        out_of_order += ApproachChain(p.geometry, o, robot).ascending() ? 0 : 1;
      }
  CHECK(chains == 1680);
  CHECK(out_of_order == 0);
}
