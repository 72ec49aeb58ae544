#pragma once
// Reading scenario files (JSON, via nlohmann_json) for the example programs.
//
// A scenario holds the field parameters, the robot and the people:
//   {"field":  {"amplitude": 1, "sigma_f0": 0.5, "gamma_f": 1, "frontal_law": "paper"|"growing",
//               "combination": "sum"|"max" (optional, default "sum")},
//    "robot":  {"position": [x, y]},
//    "people": [{"id": "name" (optional), "position": [x, y], "velocity": [vx, vy] (optional, 0),
//                "facing": radians, "gender": "M"|"Fe", "relationship": r in [0, 1],
//                "sigma_si": metres (optional; overrides the fuzzy model)}],
//    "map":    {"origin": [x, y], "size": [width, height]} (optional, metres)}
// Lengths in metres, velocities in m/s, angles in radians.
//
// Unknown keys are errors (they are usually typos). To add a key or a section: add its name to
// ScenarioSchema below (the defaults are what every program accepts), then read it from
// Scenario::document with the helpers of namespace scenario_json, which name the key in errors.
#include <proxemics/social.hpp>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::examples {

/// A malformed scenario: the message names the file and the key.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The keys allowed in each section of a scenario.
struct ScenarioSchema {
  std::set<std::string> top_level{"field", "robot", "people", "map"};
  std::set<std::string> field{"amplitude", "sigma_f0", "gamma_f", "frontal_law", "combination"};
  std::set<std::string> robot{"position"};
  std::set<std::string> person{"id",     "position",     "velocity", "facing",
                               "gender", "relationship", "sigma_si"};
  std::set<std::string> map{"origin", "size"};
};

/// The optional map extent (metres).
struct ScenarioMap {
  Eigen::Vector2d origin;  ///< lower-left corner
  Eigen::Vector2d size;    ///< width (x), height (y)
};

/// A parsed scenario.
struct Scenario {
  std::string source;  ///< the file name, for messages
  social::FieldParameters<double> field;
  std::string frontal_law = "paper";  ///< "paper" or "growing"
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  std::vector<social::Person<double>> people;
  std::optional<ScenarioMap> map;
  nlohmann::json document;  ///< the whole file, for sections other programs read
};

namespace scenario_json {

using nlohmann::json;

[[noreturn]] inline void fail(const std::string& source, const std::string& message) {
  throw ScenarioError(source + ": " + message);
}

inline std::string join(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// Requires `value` (at `path`) to be an object whose keys are all in `allowed`.
inline void check_object(const std::string& source, const json& value, const std::string& path,
                         const std::set<std::string>& allowed) {
  if (!value.is_object()) fail(source, "'" + path + "' must be an object");
  for (const auto& item : value.items())
    if (allowed.count(item.key()) == 0)
      fail(source, "unknown key '" + (path.empty() ? "" : path + ".") + item.key() +
                       "' (allowed: " + join(allowed) + ")");
}

inline std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

/// The member `key` of `object` (at `path`); a missing key is an error naming it.
inline const json& require(const std::string& source, const json& object, const std::string& path,
                           const std::string& key) {
  const auto it = object.find(key);
  if (it == object.end()) fail(source, "missing key '" + child(path, key) + "'");
  return *it;
}

inline double number(const std::string& source, const json& value, const std::string& path) {
  if (!value.is_number()) fail(source, "'" + path + "' must be a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(source, "'" + path + "' must be a finite number");
  return x;
}

inline double number(const std::string& source, const json& object, const std::string& path,
                     const std::string& key) {
  return number(source, require(source, object, path, key), child(path, key));
}

inline std::string string(const std::string& source, const json& object, const std::string& path,
                          const std::string& key) {
  const json& v = require(source, object, path, key);
  if (!v.is_string()) fail(source, "'" + child(path, key) + "' must be a string");
  return v.get<std::string>();
}

inline Eigen::Vector2d vector2(const std::string& source, const json& object,
                               const std::string& path, const std::string& key) {
  const json& v = require(source, object, path, key);
  const std::string where = child(path, key);
  if (!v.is_array() || v.size() != 2) fail(source, "'" + where + "' must be an array [x, y]");
  return {number(source, v[0], where + "[0]"), number(source, v[1], where + "[1]")};
}

}  // namespace scenario_json

/// Parses a scenario document. @throws ScenarioError naming the key.
inline Scenario parse_scenario(const nlohmann::json& doc, const std::string& source = "scenario",
                               const ScenarioSchema& schema = {}) {
  using namespace scenario_json;
  Scenario s;
  s.source = source;
  s.document = doc;
  check_object(source, doc, "", schema.top_level);

  const json& field = require(source, doc, "", "field");
  check_object(source, field, "field", schema.field);
  s.field.amplitude = number(source, field, "field", "amplitude");
  s.field.sigma_f0 = number(source, field, "field", "sigma_f0");
  s.field.gamma_f = number(source, field, "field", "gamma_f");
  s.frontal_law = string(source, field, "field", "frontal_law");
  if (s.frontal_law != "paper" && s.frontal_law != "growing")
    fail(source, "'field.frontal_law' must be \"paper\" or \"growing\" (got \"" + s.frontal_law +
                     "\")");
  if (field.contains("combination")) {
    const std::string c = string(source, field, "field", "combination");
    if (c == "sum")
      s.field.combination = social::Combination::sum;
    else if (c == "max")
      s.field.combination = social::Combination::max;
    else
      fail(source, "'field.combination' must be \"sum\" or \"max\" (got \"" + c + "\")");
  }

  const json& robot = require(source, doc, "", "robot");
  check_object(source, robot, "robot", schema.robot);
  s.robot = vector2(source, robot, "robot", "position");

  const json& people = require(source, doc, "", "people");
  if (!people.is_array()) fail(source, "'people' must be an array");
  for (std::size_t i = 0; i < people.size(); ++i) {
    const std::string path = "people[" + std::to_string(i) + "]";
    const json& p = people[i];
    check_object(source, p, path, schema.person);
    social::Person<double> person;
    if (p.contains("id")) person.id = string(source, p, path, "id");
    person.position = vector2(source, p, path, "position");
    // A person standing still needs no velocity (Eq. 3 then gives sigma_front = sigma_f0).
    person.velocity = p.contains("velocity") ? vector2(source, p, path, "velocity") : Eigen::Vector2d::Zero();
    person.facing = number(source, p, path, "facing");
    const std::string gender = string(source, p, path, "gender");
    if (gender == "M")
      person.gender = social::Gender::male;
    else if (gender == "Fe")
      person.gender = social::Gender::female;
    else
      fail(source, "'" + path + ".gender' must be \"M\" or \"Fe\" (got \"" + gender + "\")");
    person.relationship = number(source, p, path, "relationship");
    if (p.contains("sigma_si")) person.sigma_si = number(source, p, path, "sigma_si");
    s.people.push_back(person);
  }

  if (doc.contains("map")) {
    const json& map = doc["map"];
    check_object(source, map, "map", schema.map);
    ScenarioMap m{vector2(source, map, "map", "origin"), vector2(source, map, "map", "size")};
    if (!(m.size.x() > 0) || !(m.size.y() > 0)) fail(source, "'map.size' must be positive");
    s.map = m;
  }
  return s;
}

namespace scenario_json {

/// "line L, column C" of byte offset `byte` (1-based, as nlohmann counts) in `text`.
inline std::string position_of(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k + 1 < byte && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// Tracks the key path while nlohmann parses, to refuse a key that occurs twice in one object
// (nlohmann keeps the last silently).
class DuplicateKeys {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start: frames_.push_back({false, 0, {}, {}}); break;
      case E::array_start: frames_.push_back({true, 0, {}, {}}); break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.seen.insert(f.key).second) throw ScenarioError("duplicate key '" + path() + "'");
        break;
      }
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        element_done();
        break;
      case E::value: element_done(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
    std::set<std::string> seen;
  };
  void element_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_) {
      if (f.array) out += "[" + std::to_string(f.index) + "]";
      else out += (out.empty() ? "" : ".") + f.key;
    }
    return out;
  }
  std::vector<Frame> frames_;
};

}  // namespace scenario_json

/// Parses JSON text; malformed JSON and duplicate keys are ScenarioErrors starting with `source`
/// (and, for syntax errors, the line and column).
inline nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text, scenario_json::DuplicateKeys{});
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
    const auto colon = what.find(": ");
    if (what.rfind("[json.exception.", 0) == 0 && colon != std::string::npos) what = what.substr(colon + 2);
    throw ScenarioError(source + ":" + scenario_json::position_of(text, e.byte) + ": not valid JSON: " + what);
  } catch (const ScenarioError& e) {
    throw ScenarioError(source + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number that overflows a double (out_of_range.406)
    std::string what = e.what();
    if (what.rfind("[json.exception.", 0) == 0 && what.find("] ") != std::string::npos)
      what = what.substr(what.find("] ") + 2);
    throw ScenarioError(source + ": not valid JSON: " + what);
  }
}

/// Reads a JSON file (at most 64 MB); a missing or unreadable file is a ScenarioError naming it.
inline nlohmann::json read_json_document(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ScenarioError(path + ": is a directory, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the file: " + std::strerror(errno));
  std::string text;
  constexpr std::size_t limit = std::size_t(64) << 20;
  try {
    char buffer[1 << 14];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
      text.append(buffer, static_cast<std::size_t>(in.gcount()));
      if (text.size() > limit) throw ScenarioError(path + ": larger than 64 MB, not a scenario");
      if (!in) break;
    }
  } catch (const std::ios_base::failure&) {  // libstdc++ throws on read errors
    in.setstate(std::ios::badbit);
  }
  if (in.bad()) throw ScenarioError(path + ": cannot read the file: " + std::strerror(errno));
  return parse_json_text(text, path);
}

/// Reads and parses a scenario file. @throws ScenarioError naming the file and the key.
inline Scenario load_scenario(const std::string& path, const ScenarioSchema& schema = {}) {
  return parse_scenario(read_json_document(path), path, schema);
}

/// The scenario's social field with the given lateral-spread callable (used for people without
/// a sigma_si) and the frontal law the scenario names.
/// @throws std::invalid_argument from the field for bad values (naming the person).
template <class LateralSpreadFn>
social::SocialField<double> make_field(const Scenario& s, const LateralSpreadFn& lateral) {
  if (s.frontal_law == "growing")
    return social::SocialField<double>(s.people, s.field, s.robot, lateral,
                                       social::GrowingFrontalLaw{});
  return social::SocialField<double>(s.people, s.field, s.robot, lateral,
                                     social::PaperFrontalLaw{});
}

/// The scenario's social field with the paper's fuzzy lateral spread (initial means 0, 0.5, 1)
/// for people without a sigma_si.
inline social::SocialField<double> make_field(const Scenario& s) {
  return make_field(s, social::PaperLateralSpread<double>{});
}

}  // namespace proxemics::examples
