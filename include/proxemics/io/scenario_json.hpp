#pragma once
/// @file
/// @brief Scenario files (JSON): the scene a social field is built from (field, robot, people,
/// an optional map extent) and the experiment's scenario (the same scene plus the "experiment"
/// key: protocol, means, ground truth). The format: docs/formats.md.
///
/// Every error is an io::Error naming the file, the key path (e.g. "experiment.room.cell",
/// "people[2].gender", "line 4, column 7") and the reason. A value the library refuses (the
/// protocol's checks, the social field's) is refused with the key the reader read it from.

#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/scenario.hpp>
#include <proxemics/io/detail/json_file.hpp>
#include <proxemics/io/error.hpp>
#include <proxemics/personal/means_lattice.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/person.hpp>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::io {

/// The largest scenario file read (bytes): far above any scene, far below exhausting memory.
inline constexpr std::size_t scenario_file_limit = std::size_t(64) << 20;

/// @brief The optional map extent of a scene, metres.
struct MapExtent {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< lower-left corner
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    ///< width (x), height (y); both > 0
};

/// @brief What a social field is built from: the "field", "robot", "people" and "map" keys.
struct Scene {
  std::string file;                       ///< the file it was read from, for messages
  social::FieldParameters<double> field;  ///< A, σ_f0, γ_f, combination (Eq. 1–4)
  experiment::FrontalLaw frontal_law = experiment::FrontalLaw::paper;  ///< Eq. 4's law
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();                     ///< metres
  std::vector<social::Person<double>> people;
  std::optional<MapExtent> map;
};

namespace detail {

using Vector2 = Eigen::Vector2d;

/// The reader's bounds on the experiment's values whose products could overflow or exhaust
/// memory later (what the protocol's own checks let through); docs/formats.md lists them.
struct ScenarioBounds {
  static constexpr double room_side = 1000.0;  // metres
  static constexpr double map_cells = 25e6;    // room cells
  static constexpr std::int64_t iterations =
      10000000;                                       // learning.iterations, planner.max_iterations
  static constexpr std::int64_t shortcuts = 1000000;  // planner.shortcut_attempts
  static constexpr double amplitude = 1e6;            // field.amplitude, in the experiment
};

/// The typed accessors a scenario needs beyond Reader's: optional members written into a
/// default, bounded numbers, counts, two-way choices, [x, y] and [μ_Fam, μ_Acq, μ_Str].
class ScenarioReader : public Reader {
 public:
  using Reader::Reader;

  void number(const json& object, const std::string& parent, const char* key, double& out) const {
    if (const json* v = find(object, parent, key)) out = finite(*v, join(parent, key));
  }
  using Reader::number;
  /// A number that must also lie in [lo, hi] (a bound of the reader).
  void bounded(const json& object, const std::string& parent, const char* key, double lo, double hi,
               double& out) const {
    const json* v = find(object, parent, key);
    if (!v) return;
    const double x = finite(*v, join(parent, key));
    if (!(x >= lo && x <= hi)) {
      char range[64];
      std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
      fail(join(parent, key), std::string("must be in ") + range + " (the reader's bound)");
    }
    out = x;
  }
  void count(const json& object, const std::string& parent, const char* key, std::size_t& out,
             std::int64_t least, std::int64_t most) const {
    const json* v = find(object, parent, key);
    if (!v) return;
    if (!v->is_number_integer() ||
        (v->is_number_unsigned() && v->get<std::uint64_t>() > std::uint64_t(most)) ||
        v->get<std::int64_t>() < least || v->get<std::int64_t>() > most)
      fail(join(parent, key),
           "must be an integer in [" + std::to_string(least) + ", " + std::to_string(most) + "]");
    out = static_cast<std::size_t>(v->get<std::int64_t>());
  }
  void flag(const json& object, const std::string& parent, const char* key, bool& out) const {
    if (find(object, parent, key)) out = boolean(object, parent, key);
  }
  /// `out` = first.second if the value is the string first.first, second.second if second.first.
  template <class T>
  void choice(const json& object, const std::string& parent, const char* key,
              const std::pair<const char*, T>& first, const std::pair<const char*, T>& second,
              T& out) const {
    const json* v = find(object, parent, key);
    if (!v) return;
    if (*v == first.first)
      out = first.second;
    else if (*v == second.first)
      out = second.second;
    else
      fail(join(parent, key),
           std::string("must be \"") + first.first + "\" or \"" + second.first + "\"");
  }
  void triple(const json& object, const std::string& parent, const char* key,
              std::array<double, 3>& out) const {
    const json* v = find(object, parent, key);
    if (!v) return;
    if (!v->is_array() || v->size() != 3)
      fail(join(parent, key), "must be an array of three numbers [mu_Fam, mu_Acq, mu_Str]");
    for (std::size_t k = 0; k < 3; ++k)
      out[k] = finite((*v)[k], join(parent, key) + "[" + std::to_string(k) + "]");
  }
  Vector2 vector2(const json& object, const std::string& parent, const char* key) const {
    const json& v = member(object, parent, key);
    const std::string where = join(parent, key);
    if (!v.is_array() || v.size() != 2) fail(where, "must be an array [x, y]");
    return {finite(v[0], where + "[0]"), finite(v[1], where + "[1]")};
  }

  /// @brief Reads the section `name` of `parent_object` (if present) into `out` with `read`, then
  /// runs the library's `out.validate()`. A refused value is named by its key: the first key (in
  /// key order) that, read with the keys before it into the defaults, the library refuses.
  template <class Section, class Read>
  void section(const json& parent_object, const std::string& parent, const char* name,
               std::initializer_list<const char*> keys, Section& out, const Read& read) const {
    const json* j = find(parent_object, parent, name);
    if (!j) return;
    const std::string key = join(parent, name);
    only(*j, key, keys);
    const Section defaults = out;
    read(*j, key, out);
    try {
      out.validate();
    } catch (const std::invalid_argument& refused) {
      json prefix = json::object();
      for (auto it = j->begin(); it != j->end(); ++it) {
        prefix[it.key()] = it.value();
        Section probe = defaults;
        read(prefix, key, probe);
        try {
          probe.validate();
        } catch (const std::invalid_argument& e) {
          fail(join(key, it.key()), e.what());
        }
      }
      fail(key, refused.what());
    }
  }
};

inline std::string index_key(const char* array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

/// The scene of a parsed document; `extra` is the one top-level key besides field, robot and
/// people that the caller accepts ("map" for a scene, "experiment" for the experiment).
inline Scene scene_of(const json& doc, const ScenarioReader& r, const char* extra) {
  Scene s;
  s.file = r.file();
  r.only(doc, "", {"field", "robot", "people", extra});

  const json& field = r.member(doc, "", "field");
  r.only(field, "field", {"amplitude", "sigma_f0", "gamma_f", "frontal_law", "combination"});
  s.field.amplitude = r.number(field, "field", "amplitude");
  s.field.sigma_f0 = r.number(field, "field", "sigma_f0");
  s.field.gamma_f = r.number(field, "field", "gamma_f");
  (void)r.member(field, "field", "frontal_law");  // required
  r.choice(field, "field", "frontal_law", {"paper", experiment::FrontalLaw::paper},
           {"growing", experiment::FrontalLaw::growing}, s.frontal_law);
  r.choice(field, "field", "combination", {"sum", social::Combination::sum},
           {"max", social::Combination::max}, s.field.combination);

  const json& robot = r.member(doc, "", "robot");
  r.only(robot, "robot", {"position"});
  s.robot = r.vector2(robot, "robot", "position");

  const json& people = r.array(doc, "", "people", 100000);
  for (std::size_t i = 0; i < people.size(); ++i) {
    const std::string key = index_key("people", i);
    const json& p = people[i];
    r.only(p, key, {"id", "position", "velocity", "facing", "gender", "relationship", "sigma_si"});
    social::Person<double> person;
    if (r.find(p, key, "id")) person.id = r.text(p, key, "id");
    person.position = r.vector2(p, key, "position");
    // A person standing still needs no velocity (Eq. 3 then gives sigma_front = sigma_f0).
    if (r.find(p, key, "velocity")) person.velocity = r.vector2(p, key, "velocity");
    person.facing = r.number(p, key, "facing");
    const std::optional<social::Gender> gender =
        social::parse_gender(r.text(p, key, "gender"));  // required
    if (!gender)
      r.fail(key + ".gender", "must be \"M\" or \"Fe\" (or male, female, m, f in any case)");
    person.gender = *gender;
    person.relationship = r.number(p, key, "relationship");
    if (!(person.relationship >= 0.0 && person.relationship <= 1.0))
      r.fail(key + ".relationship", "must be in [0, 1]");
    if (r.find(p, key, "sigma_si")) person.sigma_si = r.number(p, key, "sigma_si");
    s.people.push_back(std::move(person));
  }

  if (std::string(extra) == "map" && r.find(doc, "", "map")) {
    const json& map = r.member(doc, "", "map");
    r.only(map, "map", {"origin", "size"});
    MapExtent m{r.vector2(map, "map", "origin"), r.vector2(map, "map", "size")};
    if (!(m.size.x() > 0.0) || !(m.size.y() > 0.0)) r.fail("map.size", "must be positive");
    s.map = m;
  }
  return s;
}

/// The means section's two halves: what the robot knows (MeansGrid) and the ground truth.
struct MeansSection {
  experiment::MeansGrid grid;
  experiment::GroundTruth truth;
  void validate() const {
    grid.validate();
    truth.validate();
  }
};

/// The "experiment" key (every member optional: the defaults of docs/reproduction.md).
inline void read_experiment(const json& doc, const ScenarioReader& r, experiment::Scenario& s) {
  const json* e = r.find(doc, "", "experiment");
  if (!e) return;
  const std::string k = "experiment";
  r.only(*e, k,
         {"name", "room", "means", "visit", "feedback", "learning", "literal_learning", "planner"});
  if (r.find(*e, k, "name")) s.name = r.text(*e, k, "name");
  experiment::Protocol& p = s.protocol;
  using B = ScenarioBounds;
  r.section(*e, k, "room", {"width", "height", "cell"}, p.room,
            [&](const json& j, const std::string& at, auto& room) {
              r.bounded(j, at, "width", 0.0, B::room_side, room.width);
              r.bounded(j, at, "height", 0.0, B::room_side, room.height);
              r.number(j, at, "cell", room.cell);
            });
  if (p.room.cell > 0.0 &&
      (p.room.width / p.room.cell) * (p.room.height / p.room.cell) > B::map_cells)
    r.fail("experiment.room.cell", "gives more than 25000000 map cells (the reader's bound)");
  MeansSection means{p.means, s.truth};
  r.section(*e, k, "means", {"ground_truth", "initial", "spread", "grid_step"}, means,
            [&](const json& j, const std::string& at, MeansSection& m) {
              r.triple(j, at, "ground_truth", m.truth.means);
              r.triple(j, at, "initial", m.grid.initial);
              r.number(j, at, "spread", m.grid.spread);
              r.bounded(j, at, "grid_step", personal::MeansLattice::min_step,
                        personal::MeansLattice::max_step, m.grid.grid_step);
            });
  p.means = means.grid;
  s.truth = means.truth;
  r.section(*e, k, "visit", {"side_angle_deg", "pre_approach_distance"}, p.visit,
            [&](const json& j, const std::string& at, auto& v) {
              r.number(j, at, "side_angle_deg", v.side_angle_deg);
              r.number(j, at, "pre_approach_distance", v.pre_approach_distance);
            });
  r.section(*e, k, "feedback",
            {"private_exponent", "interaction_exponent", "spacing", "k1", "k2", "c_per_person",
             "boundary_tolerance", "literal_distance_limit", "literal_spacing", "band_quadrature"},
            p.feedback, [&](const json& j, const std::string& at, auto& f) {
              // k1, k2, c bounded so that R = k1 ID / (k2 UD + c n) of Eq. 11 stays finite and
              // non-zero for ID, UD below 1e9; the spacings bound the samples per path.
              r.number(j, at, "private_exponent", f.private_exponent);
              r.number(j, at, "interaction_exponent", f.interaction_exponent);
              r.bounded(j, at, "spacing", 1e-4, 1.0, f.spacing);
              r.bounded(j, at, "k1", 1e-6, 1e6, f.k1);
              r.bounded(j, at, "k2", 0.0, 1e6, f.k2);
              r.bounded(j, at, "c_per_person", 1e-6, 1e6, f.c_per_person);
              r.number(j, at, "boundary_tolerance", f.boundary_tolerance);
              r.number(j, at, "literal_distance_limit", f.literal_distance_limit);
              r.bounded(j, at, "literal_spacing", 1e-3, 1.0, f.literal_spacing);
              using Q = experiment::BandQuadrature;
              r.choice(j, at, "band_quadrature", {"integral", Q::integral}, {"points", Q::points},
                       f.band_quadrature);
            });
  r.section(*e, k, "learning",
            {"iterations", "alpha", "beta", "epsilon_start", "epsilon_decay", "epsilon_min",
             "order_constraint", "strict_order", "ties", "rho0"},
            p.learning, [&](const json& j, const std::string& at, auto& l) {
              r.count(j, at, "iterations", l.iterations, 1, B::iterations);
              r.number(j, at, "alpha", l.alpha);
              r.number(j, at, "beta", l.beta);
              r.number(j, at, "epsilon_start", l.epsilon_start);
              r.number(j, at, "epsilon_decay", l.epsilon_decay);
              r.number(j, at, "epsilon_min", l.epsilon_min);
              r.flag(j, at, "order_constraint", l.order_constraint);
              r.flag(j, at, "strict_order", l.strict_order);
              r.choice(j, at, "ties", {"stay", true}, {"random", false}, l.ties_stay);
              if (const json* rho0 = r.find(j, at, "rho0")) {
                l.rho0_from_initial_reward = *rho0 == "initial_reward";
                if (!l.rho0_from_initial_reward) {
                  if (!rho0->is_number())
                    r.fail(at + ".rho0", "must be a number or \"initial_reward\"");
                  l.rho0_value = r.finite(*rho0, at + ".rho0");
                }
              }
            });
  r.section(*e, k, "literal_learning", {"alpha", "beta", "epsilon"}, p.literal_learning,
            [&](const json& j, const std::string& at, auto& l) {
              r.number(j, at, "alpha", l.alpha);
              r.number(j, at, "beta", l.beta);
              r.number(j, at, "epsilon", l.epsilon);
            });
  r.section(*e, k, "planner",
            {"max_iterations", "step", "goal_bias", "goal_tolerance", "transition",
             "shortcut_attempts", "seed"},
            p.planner, [&](const json& j, const std::string& at, auto& l) {
              r.count(j, at, "max_iterations", l.max_iterations, 1, B::iterations);
              r.number(j, at, "step", l.step);
              r.number(j, at, "goal_bias", l.goal_bias);
              r.number(j, at, "goal_tolerance", l.goal_tolerance);
              using T = planning::TransitionTest;
              r.choice(j, at, "transition", {"devaurs", T::devaurs}, {"jaillet", T::jaillet},
                       l.transition);
              r.count(j, at, "shortcut_attempts", l.shortcut_attempts, 0, B::shortcuts);
              if (r.find(j, at, "seed")) l.seed = r.unsigned_integer(j, at, "seed");
            });
  // Each section passed on its own; Protocol's one check across sections is the order of
  // means.initial under learning.order_constraint / strict_order.
  try {
    p.validate();
  } catch (const std::invalid_argument& refused) {
    r.fail("experiment.means.initial", refused.what());
  }
}

}  // namespace detail

/// @brief The social field of a scene: `lateral` gives σ_si for people without a "sigma_si", the
/// scene's frontal law the frontal spread (Eq. 1–4, 9).
/// @throws Error naming "field" or the person ("people[i]") whose value the field refuses.
template <class LateralSpread>
social::SocialField<double> social_field(const Scene& s, const LateralSpread& lateral) {
  const auto build = [&](const std::vector<social::Person<double>>& people) {
    return experiment::detail::make_field(people, s.field, s.frontal_law, s.robot, lateral);
  };
  try {
    return build(s.people);
  } catch (const std::invalid_argument& refused) {
    // The part refused on its own: the field parameters with nobody, else the first person alone.
    std::string key = "field";
    const auto accepted = [&](const std::vector<social::Person<double>>& people) {
      try {
        (void)build(people);
        return true;
      } catch (const std::invalid_argument&) {
        return false;
      }
    };
    if (accepted({}))
      for (std::size_t i = 0; i < s.people.size() && key == "field"; ++i)
        if (!accepted({s.people[i]})) key = detail::index_key("people", i);
    throw Error(s.file, key, refused.what());
  }
}

/// @brief The social field of a scene with the paper's fuzzy lateral spread (initial means 0,
/// 0.5, 1) for people without a "sigma_si". @throws Error as social_field(s, lateral).
inline social::SocialField<double> social_field(const Scene& s) {
  return social_field(s, social::PaperLateralSpread<double>{});
}

/// @brief Parses a scene (keys field, robot, people and optionally map).
/// @param text the file's content. @param file its name, for errors.
/// @throws Error naming the file, the key and the reason.
inline Scene parse_scene(const std::string& text, const std::string& file) {
  const detail::ScenarioReader r(file);
  return detail::scene_of(detail::parse(text, file), r, "map");
}

/// @brief Reads a scene file (at most scenario_file_limit bytes). @throws Error as parse_scene().
inline Scene read_scene(const std::string& path) {
  return parse_scene(detail::read_text(path, scenario_file_limit), path);
}

/// @brief Parses an experiment scenario: the scene (without "map": the experiment measures its
/// room, an ignored key would be a silent wrong answer) and the optional "experiment" key.
/// @throws Error naming the file, the key and the reason; also for any value the protocol
/// (experiment::Scenario::validate) or the social field refuses.
inline experiment::Scenario parse_scenario(const std::string& text, const std::string& file) {
  const detail::ScenarioReader r(file);
  const detail::json doc = detail::parse(text, file);
  const Scene scene = detail::scene_of(doc, r, "experiment");
  experiment::Scenario s;
  s.field = scene.field;
  s.frontal_law = scene.frontal_law;
  s.robot_start = scene.robot;
  s.people = scene.people;
  detail::read_experiment(doc, r, s);

  const experiment::Room& room = s.protocol.room;
  const auto inside = [&](const Eigen::Vector2d& p, const std::string& key) {
    if (!(p.x() >= 0.0 && p.y() >= 0.0 && p.x() <= room.width && p.y() <= room.height))
      r.fail(key, "must lie inside the room (experiment.room: [0, " + std::to_string(room.width) +
                      "] x [0, " + std::to_string(room.height) + "] m)");
  };
  if (s.people.empty()) r.fail("people", "must not be empty");
  inside(s.robot_start, "robot.position");
  for (std::size_t i = 0; i < s.people.size(); ++i) {
    const std::string key = detail::index_key("people", i);
    inside(s.people[i].position, key + ".position");
    if (s.people[i].sigma_si)
      r.fail(key + ".sigma_si", "must not be set: the experiment learns sigma_si");
  }
  // Eq. 1's amplitude A against the feedback's levels: at or below the level of B_i no person
  // has an interaction area (every ID would be 0); above 1e6 the sum over people may overflow.
  const double level = s.protocol.feedback.interaction_level();
  if (!(s.field.amplitude > level && s.field.amplitude <= detail::ScenarioBounds::amplitude)) {
    char what[160];
    std::snprintf(what, sizeof what,
                  "must be in (%.6g, 1e6]: above exp(-experiment.feedback.interaction_exponent), "
                  "the level of B_i",
                  level);
    r.fail("field.amplitude", what);
  }
  (void)social_field(scene);  // the field's own checks (spreads, speeds), named by key
  try {
    s.validate();  // the library's checks of the whole scenario, after the reader's own
  } catch (const std::invalid_argument& refused) {
    r.fail("", refused.what());
  }
  return s;
}

/// @brief Reads an experiment scenario file (at most scenario_file_limit bytes).
/// @throws Error as parse_scenario().
inline experiment::Scenario read_scenario(const std::string& path) {
  return parse_scenario(detail::read_text(path, scenario_file_limit), path);
}

}  // namespace proxemics::io
