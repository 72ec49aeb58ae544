#pragma once
/// @file
/// @brief The personal memory (proxemics/personal/memory.hpp) as a file, for the node's
/// `memory_file`: everything resuming needs, so a restarted node continues where it stopped;
/// written through a temporary file and a rename, so a crash never leaves half a file.
///
/// With the library's io/memory_json.hpp (on main since this node was written) the file is the
/// library's format and holds the memory's parameters too. Without it, the format below (JSON: the
/// seed and every member of each PersonRecord, the memory of this branch).

#include <proxemics/personal/memory.hpp>
#include <proxemics/social/person.hpp>

#if __has_include(<proxemics/io/memory_json.hpp>)
#include <proxemics/io/memory_json.hpp>
#define PROXEMICS_ROS_LIBRARY_MEMORY_FILE 1
#else
#define PROXEMICS_ROS_LIBRARY_MEMORY_FILE 0
#endif

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace proxemics_ros {

namespace personal = proxemics::personal;

/// @brief A memory file that cannot be read or written: the message names the file and the key.
class MemoryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief What the memory observes of a tracked person.
inline personal::Observation observation_of(const proxemics::social::Person<double>& p) {
  personal::Observation o;
  o.id = p.id;
  o.gender = p.gender;
  o.relationship = p.relationship;
  o.position = p.position;
  o.facing = p.facing;
  o.velocity = p.velocity;
  return o;
}

#if PROXEMICS_ROS_LIBRARY_MEMORY_FILE

/// @brief Writes `memory` to `path` (through a temporary file and a rename).
/// @throws MemoryFileError naming the file if it cannot be written.
inline void save_memory_file(const personal::PersonalMemory& memory, const std::string& path) {
  try {
    proxemics::io::save_memory(memory, path);
  } catch (const proxemics::io::Error& e) {
    throw MemoryFileError(std::string("memory file ") + e.what());
  }
}

/// @brief Reads a memory written by save_memory_file; the file holds its parameters, so
/// `parameters` is not used.
/// @throws MemoryFileError naming the file and the key.
inline personal::PersonalMemory load_memory_file(const std::string& path, const personal::MemoryParameters& parameters) {
  (void)parameters;
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw MemoryFileError("memory file '" + path + "': cannot be opened");
  try {
    return proxemics::io::load_memory(path);
  } catch (const proxemics::io::Error& e) {
    throw MemoryFileError(std::string("memory file ") + e.what());
  }
}

#else

namespace detail {

using Json = nlohmann::json;

inline Json vector_json(const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); }

// Reading: each step names its key, so an error says where it is.
class Reader {
 public:
  Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw MemoryFileError("memory file '" + file_ + "': key '" + key + "': " + what);
  }
  const Json& at(const Json& object, const std::string& name, const std::string& key) const {
    if (!object.is_object()) fail(key, "must be an object");
    const auto it = object.find(name);
    if (it == object.end()) fail(key + "/" + name, "is missing");
    return *it;
  }
  double number(const Json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }
  std::uint64_t count(const Json& j, const std::string& key) const {
    if (!j.is_number_unsigned()) fail(key, "must be a non-negative integer");
    return j.get<std::uint64_t>();
  }
  std::size_t index(const Json& j, const std::string& key, std::size_t bound) const {
    const std::uint64_t v = count(j, key);
    if (v >= bound) fail(key, "must be below " + std::to_string(bound) + ", got " + std::to_string(v));
    return static_cast<std::size_t>(v);
  }
  bool flag(const Json& j, const std::string& key) const {
    if (!j.is_boolean()) fail(key, "must be true or false");
    return j.get<bool>();
  }
  Eigen::Vector2d vector(const Json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 2) fail(key, "must be [x, y]");
    return {number(j[0], key + "[0]"), number(j[1], key + "[1]")};
  }

 private:
  std::string file_;
};

}  // namespace detail

/// @brief Writes `memory` to `path` (through `path`.tmp and a rename).
/// @throws MemoryFileError naming the file if it cannot be written.
inline void save_memory_file(const personal::PersonalMemory& memory, const std::string& path) {
  using detail::Json;
  Json people = Json::object();
  for (const auto& [id, r] : memory.people()) {
    Json p;
    p["last_seen"] = {{"gender", r.last_seen.gender == proxemics::social::Gender::male ? "male" : "female"},
                      {"relationship", r.last_seen.relationship},
                      {"position", detail::vector_json(r.last_seen.position)},
                      {"facing", r.last_seen.facing},
                      {"velocity", detail::vector_json(r.last_seen.velocity)}};
    p["last_robot"] = detail::vector_json(r.last_robot);
    p["state"] = r.state;
    // Q and the tries start at 0 and most entries stay there: only the others, as [s, a, value].
    Json q = Json::array();
    const auto& table = r.learner.q();
    for (std::size_t s = 0; s < table.num_states(); ++s)
      for (std::size_t a = 0; a < table.num_actions(s); ++a)
        if (table(s, a) != 0.0) q.push_back(Json::array({s, a, table(s, a)}));
    p["q"] = std::move(q);
    Json tries = Json::array();
    for (std::size_t k = 0; k < r.tries.size(); ++k)
      if (r.tries[k] != 0) tries.push_back(Json::array({k, r.tries[k]}));
    p["tries"] = std::move(tries);
    p["rho"] = r.learner.rho();
    p["rho_set"] = r.rho_set;
    p["trials"] = r.trials;
    p["rng_state"] = r.rng_state;
    if (r.pending) {
      const auto& m = r.pending->means;
      p["pending"] = {{"means", {m.familiar, m.acquaintance, m.stranger}},
                      {"state", r.pending->state},
                      {"sigma_si", r.pending->sigma_si},
                      {"approach_distance", r.pending->approach_distance},
                      {"trial", r.pending->trial},
                      {"action", r.pending_action},
                      {"from", r.pending_from}};
    } else {
      p["pending"] = nullptr;
    }
    people[id] = std::move(p);
  }
  const Json doc = {{"format", "proxemics_ros memory"}, {"version", 1}, {"seed", memory.seed()}, {"people", people}};
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << doc.dump(1) << "\n";
    out.close();
    if (!out) throw MemoryFileError("memory file '" + path + "': cannot write '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw MemoryFileError("memory file '" + path + "': cannot rename '" + tmp + "' to it");
  }
}

/// @brief Reads a memory written by save_memory_file, with `parameters` (the file holds the
/// seed and the people, not the parameters).
/// @throws MemoryFileError naming the file and the key for a file that cannot be read, is not
///   JSON, or holds a value out of place.
inline personal::PersonalMemory load_memory_file(const std::string& path, const personal::MemoryParameters& parameters) {
  using detail::Json;
  const detail::Reader rd(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MemoryFileError("memory file '" + path + "': cannot be opened");
  Json doc;
  try {
    doc = Json::parse(in);
  } catch (const Json::exception& e) {
    throw MemoryFileError("memory file '" + path + "': not JSON: " + e.what());
  }
  if (rd.at(doc, "format", "") != "proxemics_ros memory") rd.fail("format", "must be \"proxemics_ros memory\"");
  if (rd.count(rd.at(doc, "version", ""), "version") != 1) rd.fail("version", "must be 1");
  personal::PersonalMemory memory(parameters, rd.count(rd.at(doc, "seed", ""), "seed"));
  const std::size_t states = parameters.geometry.space().num_states();
  const Json& people = rd.at(doc, "people", "");
  if (!people.is_object()) rd.fail("people", "must be an object keyed by person id");
  for (auto it = people.begin(); it != people.end(); ++it) {
    const std::string key = "people/" + it.key();
    const Json& p = it.value();
    personal::PersonRecord r;
    const Json& seen = rd.at(p, "last_seen", key);
    const std::string sk = key + "/last_seen";
    r.last_seen.id = it.key();
    const Json& gender = rd.at(seen, "gender", sk);
    if (gender == "male")
      r.last_seen.gender = proxemics::social::Gender::male;
    else if (gender == "female")
      r.last_seen.gender = proxemics::social::Gender::female;
    else
      rd.fail(sk + "/gender", "must be \"male\" or \"female\"");
    r.last_seen.relationship = rd.number(rd.at(seen, "relationship", sk), sk + "/relationship");
    if (!(r.last_seen.relationship >= 0.0 && r.last_seen.relationship <= 1.0)) rd.fail(sk + "/relationship", "must lie in [0, 1]");
    r.last_seen.position = rd.vector(rd.at(seen, "position", sk), sk + "/position");
    r.last_seen.facing = rd.number(rd.at(seen, "facing", sk), sk + "/facing");
    r.last_seen.velocity = rd.vector(rd.at(seen, "velocity", sk), sk + "/velocity");
    r.last_robot = rd.vector(rd.at(p, "last_robot", key), key + "/last_robot");
    r.state = rd.index(rd.at(p, "state", key), key + "/state", states);
    proxemics::learning::RLearningParameters<double> lp;
    lp.beta = parameters.learner.beta;  // as the memory builds a new person's learner
    r.learner = proxemics::learning::RLearner<double>(states, personal::approach_moves, lp);
    const Json& q = rd.at(p, "q", key);
    if (!q.is_array()) rd.fail(key + "/q", "must be a list of [state, action, value]");
    for (std::size_t k = 0; k < q.size(); ++k) {
      const std::string qk = key + "/q[" + std::to_string(k) + "]";
      if (!q[k].is_array() || q[k].size() != 3) rd.fail(qk, "must be [state, action, value]");
      r.learner.q()(rd.index(q[k][0], qk, states), rd.index(q[k][1], qk, personal::approach_moves)) = rd.number(q[k][2], qk);
    }
    r.tries.assign(states * personal::approach_moves, 0);
    const Json& tries = rd.at(p, "tries", key);
    if (!tries.is_array()) rd.fail(key + "/tries", "must be a list of [index, count]");
    for (std::size_t k = 0; k < tries.size(); ++k) {
      const std::string tk = key + "/tries[" + std::to_string(k) + "]";
      if (!tries[k].is_array() || tries[k].size() != 2) rd.fail(tk, "must be [index, count]");
      const std::uint64_t n = rd.count(tries[k][1], tk);
      if (n > 0xffffffffULL) rd.fail(tk, "count out of range");
      r.tries[rd.index(tries[k][0], tk, r.tries.size())] = static_cast<std::uint32_t>(n);
    }
    r.learner.set_rho(rd.number(rd.at(p, "rho", key), key + "/rho"));
    r.rho_set = rd.flag(rd.at(p, "rho_set", key), key + "/rho_set");
    r.trials = rd.count(rd.at(p, "trials", key), key + "/trials");
    r.rng_state = rd.count(rd.at(p, "rng_state", key), key + "/rng_state");
    const Json& pending = rd.at(p, "pending", key);
    if (!pending.is_null()) {
      const std::string pk = key + "/pending";
      personal::Proposal pr;
      const Json& m = rd.at(pending, "means", pk);
      if (!m.is_array() || m.size() != 3) rd.fail(pk + "/means", "must be [familiar, acquaintance, stranger]");
      pr.means = {rd.number(m[0], pk + "/means"), rd.number(m[1], pk + "/means"), rd.number(m[2], pk + "/means")};
      pr.state = rd.index(rd.at(pending, "state", pk), pk + "/state", states);
      pr.sigma_si = rd.number(rd.at(pending, "sigma_si", pk), pk + "/sigma_si");
      if (!(pr.sigma_si > 0.0)) rd.fail(pk + "/sigma_si", "must be positive");
      pr.approach_distance = rd.number(rd.at(pending, "approach_distance", pk), pk + "/approach_distance");
      pr.trial = rd.count(rd.at(pending, "trial", pk), pk + "/trial");
      r.pending = pr;
      r.pending_action = rd.index(rd.at(pending, "action", pk), pk + "/action", personal::approach_moves);
      r.pending_from = rd.index(rd.at(pending, "from", pk), pk + "/from", states);
    }
    try {
      memory.restore(it.key(), std::move(r));
    } catch (const std::invalid_argument& e) {
      rd.fail(key, e.what());
    }
  }
  return memory;
}

#endif

}  // namespace proxemics_ros
