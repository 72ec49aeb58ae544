#pragma once
// The experiment's scenario files: field_eval's scenario format (field, robot, people; parsed by
// scenario_json.hpp) plus one key "experiment" holding the protocol, the means and the ground
// truth. Every key of "experiment" is optional (the defaults of docs/reproduction.md); an unknown
// key, a duplicate key, a wrong type or an out-of-range value is a std::invalid_argument
// "<file>: key '<path>' <reason>". See docs/reproduction.md.
//
// Besides the protocol's own checks, the reader bounds the values whose products could overflow
// or exhaust memory later (what the checks of protocol.hpp alone let through):
//   feedback.k1, feedback.c_per_person in [1e-6, 1e6], feedback.k2 in [0, 1e6] (the reward
//     R = k1 ID / (k2 UD + c n) of Eq. 11 stays finite and non-zero for ID, UD below 1e9);
//   feedback.spacing in [1e-4, 1] m, feedback.literal_spacing in [1e-3, 1] m (samples per path);
//   room.width, room.height at most 1000 m, and at most 25,000,000 map cells;
//   means.grid_step at least 0.01 (at most 101^3 means states);
//   learning.iterations, planner.max_iterations at most 10,000,000; planner.shortcut_attempts at
//     most 1,000,000;
//   field.amplitude above exp(-feedback.interaction_exponent) (else no person has a B_i) and at
//     most 1e6.

#include <proxemics/experiment/protocol.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace proxemics_examples {

namespace experiment_json_detail {

using nlohmann::json;

inline std::invalid_argument error(const std::string& key, const std::string& what) {
  return std::invalid_argument("key '" + key + "' " + what);
}

// An object whose keys must all be among `allowed`.
inline const json& object(const json& j, const std::string& key, std::initializer_list<const char*> allowed) {
  if (!j.is_object()) throw error(key, "must be an object");
  std::set<std::string> ok(allowed.begin(), allowed.end());
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!ok.count(it.key())) throw error(key + "." + it.key(), "is not a known key");
  return j;
}

inline void number(const json& j, const std::string& parent, const char* key, double& out) {
  if (!j.contains(key)) return;
  const json& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw error(parent + "." + key, "must be a finite number");
  out = v.get<double>();
}

// A number that must also lie in [lo, hi] (bounds of the reader, see the top of this file).
inline void bounded(const json& j, const std::string& parent, const char* key, double lo, double hi, double& out) {
  if (!j.contains(key)) return;
  double v = 0.0;
  number(j, parent, key, v);
  if (!(v >= lo && v <= hi)) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    throw error(parent + "." + key, std::string("must be in ") + range + " (the reader's bound)");
  }
  out = v;
}

inline void count(const json& j, const std::string& parent, const char* key, std::size_t& out,
                  long long least = 1, long long most = 10000000) {
  if (!j.contains(key)) return;
  const json& v = j.at(key);
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<unsigned long long>() > 1ULL << 62) ||
      v.get<long long>() < least || v.get<long long>() > most)
    throw error(parent + "." + key,
                "must be an integer in [" + std::to_string(least) + ", " + std::to_string(most) + "]");
  out = static_cast<std::size_t>(v.get<long long>());
}

inline void boolean(const json& j, const std::string& parent, const char* key, bool& out) {
  if (!j.contains(key)) return;
  const json& v = j.at(key);
  if (!v.is_boolean()) throw error(parent + "." + key, "must be true or false");
  out = v.get<bool>();
}

// One of two named values: `out` = first.second if j[key] is first.first, second.second if
// second.first; anything else is an error listing both names.
template <class T>
void choice(const json& j, const std::string& parent, const char* key, const std::pair<const char*, T>& first,
            const std::pair<const char*, T>& second, T& out) {
  if (!j.contains(key)) return;
  const json& v = j.at(key);
  if (v == first.first) out = first.second;
  else if (v == second.first) out = second.second;
  else throw error(parent + "." + key, std::string("must be \"") + first.first + "\" or \"" + second.first + "\"");
}

inline void triple(const json& j, const std::string& parent, const char* key, std::array<double, 3>& out) {
  if (!j.contains(key)) return;
  const json& v = j.at(key);
  if (!v.is_array() || v.size() != 3)
    throw error(parent + "." + key, "must be an array of three numbers [mu_Fam, mu_Acq, mu_Str]");
  for (std::size_t k = 0; k < 3; ++k) {
    if (!v[k].is_number() || !std::isfinite(v[k].get<double>()))
      throw error(parent + "." + key, "must be an array of three finite numbers");
    out[k] = v[k].get<double>();
  }
}

// Re-throws a protocol validation message ("proxemics::experiment: room.cell must be ...")
// with the key path of the scenario file ("scenario: key 'experiment.room.cell' must be ...").
template <class F>
void validated(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    std::string m = e.what();
    const std::string prefix = "proxemics::experiment: ";
    if (m.compare(0, prefix.size(), prefix) == 0) m = m.substr(prefix.size());
    const auto space = m.find(' ');
    if (space == std::string::npos) throw std::invalid_argument(m);
    throw error("experiment." + m.substr(0, space), m.substr(space + 1));
  }
}

}  // namespace experiment_json_detail

/// The experiment section of a scenario file.
struct ExperimentSection {
  std::string name;
  proxemics::experiment::Protocol protocol;
  proxemics::experiment::GroundTruth truth;
};

/// Parses the value of the "experiment" key (all members optional, the defaults of docs/reproduction.md).
inline ExperimentSection parse_experiment_section(const nlohmann::json& j) {
  namespace d = experiment_json_detail;
  ExperimentSection out;
  auto& p = out.protocol;
  d::object(j, "experiment",
            {"name", "room", "means", "visit", "feedback", "learning", "literal_learning", "planner"});
  if (j.contains("name")) {
    if (!j.at("name").is_string()) throw d::error("experiment.name", "must be a string");
    out.name = j.at("name").get<std::string>();
  }
  if (j.contains("room")) {
    const auto& r = d::object(j.at("room"), "experiment.room", {"width", "height", "cell"});
    d::bounded(r, "experiment.room", "width", 0.0, 1000.0, p.room.width);
    d::bounded(r, "experiment.room", "height", 0.0, 1000.0, p.room.height);
    d::number(r, "experiment.room", "cell", p.room.cell);
    if (p.room.cell > 0.0 && (p.room.width / p.room.cell) * (p.room.height / p.room.cell) > 25e6)
      throw d::error("experiment.room.cell", "gives more than 25000000 map cells (the reader's bound)");
  }
  if (j.contains("means")) {
    const auto& m =
        d::object(j.at("means"), "experiment.means", {"ground_truth", "initial", "spread", "grid_step"});
    d::triple(m, "experiment.means", "ground_truth", out.truth.means);
    d::triple(m, "experiment.means", "initial", p.means.initial);
    d::number(m, "experiment.means", "spread", p.means.spread);
    d::bounded(m, "experiment.means", "grid_step", 0.01, 0.5, p.means.grid_step);
  }
  if (j.contains("visit")) {
    const auto& v = d::object(j.at("visit"), "experiment.visit", {"side_angle_deg", "pre_approach_distance"});
    d::number(v, "experiment.visit", "side_angle_deg", p.visit.side_angle_deg);
    d::number(v, "experiment.visit", "pre_approach_distance", p.visit.pre_approach_distance);
  }
  if (j.contains("feedback")) {
    const auto& f = d::object(j.at("feedback"), "experiment.feedback",
                              {"private_exponent", "interaction_exponent", "spacing", "k1", "k2", "c_per_person",
                               "boundary_tolerance", "literal_distance_limit", "literal_spacing", "band_quadrature"});
    const std::string k = "experiment.feedback";
    d::number(f, k, "private_exponent", p.feedback.private_exponent);
    d::number(f, k, "interaction_exponent", p.feedback.interaction_exponent);
    d::bounded(f, k, "spacing", 1e-4, 1.0, p.feedback.spacing);
    d::bounded(f, k, "k1", 1e-6, 1e6, p.feedback.k1);
    d::bounded(f, k, "k2", 0.0, 1e6, p.feedback.k2);
    d::bounded(f, k, "c_per_person", 1e-6, 1e6, p.feedback.c_per_person);
    d::number(f, k, "boundary_tolerance", p.feedback.boundary_tolerance);
    d::number(f, k, "literal_distance_limit", p.feedback.literal_distance_limit);
    d::bounded(f, k, "literal_spacing", 1e-3, 1.0, p.feedback.literal_spacing);
    using Q = proxemics::experiment::BandQuadrature;
    d::choice(f, k, "band_quadrature", {"integral", Q::integral}, {"points", Q::points}, p.feedback.band_quadrature);
  }
  if (j.contains("learning")) {
    const auto& l = d::object(j.at("learning"), "experiment.learning",
                              {"iterations", "alpha", "beta", "epsilon_start", "epsilon_decay", "epsilon_min",
                               "order_constraint", "strict_order", "ties", "rho0"});
    const std::string k = "experiment.learning";
    d::count(l, k, "iterations", p.learning.iterations);
    d::number(l, k, "alpha", p.learning.alpha);
    d::number(l, k, "beta", p.learning.beta);
    d::number(l, k, "epsilon_start", p.learning.epsilon_start);
    d::number(l, k, "epsilon_decay", p.learning.epsilon_decay);
    d::number(l, k, "epsilon_min", p.learning.epsilon_min);
    d::boolean(l, k, "order_constraint", p.learning.order_constraint);
    d::boolean(l, k, "strict_order", p.learning.strict_order);
    d::choice(l, k, "ties", {"stay", true}, {"random", false}, p.learning.ties_stay);
    if (l.contains("rho0")) {
      const auto& r = l.at("rho0");
      if (r.is_string() && r.get<std::string>() == "initial_reward") {
        p.learning.rho0_from_initial_reward = true;
      } else if (r.is_number()) {
        p.learning.rho0_from_initial_reward = false;
        p.learning.rho0_value = r.get<double>();
        if (!std::isfinite(p.learning.rho0_value)) throw d::error(k + ".rho0", "must be a finite number");
      } else {
        throw d::error(k + ".rho0", "must be a number or \"initial_reward\"");
      }
    }
  }
  if (j.contains("literal_learning")) {
    const auto& l = d::object(j.at("literal_learning"), "experiment.literal_learning", {"alpha", "beta", "epsilon"});
    const std::string k = "experiment.literal_learning";
    d::number(l, k, "alpha", p.literal_learning.alpha);
    d::number(l, k, "beta", p.literal_learning.beta);
    d::number(l, k, "epsilon", p.literal_learning.epsilon);
  }
  if (j.contains("planner")) {
    const auto& l = d::object(j.at("planner"), "experiment.planner",
                              {"max_iterations", "step", "goal_bias", "goal_tolerance", "transition",
                               "shortcut_attempts", "seed"});
    const std::string k = "experiment.planner";
    d::count(l, k, "max_iterations", p.planner.max_iterations);
    d::number(l, k, "step", p.planner.step);
    d::number(l, k, "goal_bias", p.planner.goal_bias);
    d::number(l, k, "goal_tolerance", p.planner.goal_tolerance);
    using T = proxemics::planning::TransitionTest;
    d::choice(l, k, "transition", {"devaurs", T::devaurs}, {"jaillet", T::jaillet}, p.planner.transition);
    {
      d::count(l, k, "shortcut_attempts", p.planner.shortcut_attempts, 0, 1000000);
    }
    if (l.contains("seed")) {
      const auto& v = l.at("seed");
      if (!v.is_number_unsigned()) throw d::error(k + ".seed", "must be an integer >= 0");
      p.planner.seed = v.get<std::uint64_t>();
    }
  }
  d::validated([&] {
    p.validate();
    out.truth.validate();
  });
  return out;
}

}  // namespace proxemics_examples

// ---- The field_eval part of the file (field, robot, people): scenario_json.hpp's reader, with
// "experiment" allowed and "map" not (the experiment measures its own room; an ignored key would
// be a silent wrong answer).
#include "scenario_json.hpp"

#include <proxemics/experiment/scenario.hpp>
#include <proxemics/social/relationship_model.hpp>

namespace proxemics_examples {

/// Parses an experiment scenario document; `source` (the file name) starts every message.
/// @throws std::invalid_argument (experiment keys) or proxemics::examples::ScenarioError (field,
/// robot, people), each naming the key.
inline proxemics::experiment::Scenario parse_experiment_scenario(const nlohmann::json& j, const std::string& source) {
  namespace d = experiment_json_detail;
  proxemics::examples::ScenarioSchema schema;
  schema.top_level.insert("experiment");
  schema.top_level.erase("map");
  const proxemics::examples::Scenario base = proxemics::examples::parse_scenario(j, source, schema);
  proxemics::experiment::Scenario s;
  s.field = base.field;
  s.frontal_law = base.frontal_law == "growing" ? proxemics::experiment::FrontalLaw::growing
                                                : proxemics::experiment::FrontalLaw::paper;
  s.robot_start = base.robot;
  s.people = base.people;
  try {
    if (j.contains("experiment")) {
      ExperimentSection e = parse_experiment_section(j.at("experiment"));
      s.name = e.name;
      s.protocol = e.protocol;
      s.truth = e.truth;
    }
    d::validated([&] { s.validate(); });
    // Eq. 1's amplitude A against the feedback's levels: with A at or below the level of B_i no
    // person has an interaction area (every ID would be 0); above 1e6 the sum over people
    // may overflow.
    const double level = s.protocol.feedback.interaction_level();
    if (!(s.field.amplitude > level && s.field.amplitude <= 1e6)) {
      char what[160];
      std::snprintf(what, sizeof what,
                    "must be in (%.6g, 1e6]: above exp(-experiment.feedback.interaction_exponent), the level of B_i",
                    level);
      throw d::error("field.amplitude", what);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return s;
}

/// Reads a scenario file of the experiment. @throws std::invalid_argument or
/// proxemics::examples::ScenarioError (a missing file, bad or duplicate-key JSON, any key), each
/// starting with the file name.
inline proxemics::experiment::Scenario load_experiment_scenario(const std::string& path) {
  return parse_experiment_scenario(proxemics::examples::read_json_document(path), path);
}

using proxemics::experiment::relationship_model_for;  // the library's (experiment/scenario.hpp)

}  // namespace proxemics_examples
