#pragma once
/// @file
/// @brief The personal memory as a versioned JSON document (docs/model.md, "Personal proxemics",
/// "The memory file"): every parameter, every person's last observation, answers per means
/// state, trial count, random stream and pending proposal. A memory saved and loaded resumes
/// exactly as one that never stopped.
///
/// `save_memory` writes a temporary file and renames it over the old one, so a crash mid-write
/// leaves the previous file whole. `load_memory` refuses a corrupt, truncated, newer-version or
/// inconsistent file with an io::Error naming the file and the key, and never writes.
/// Needs nlohmann-json (target proxemics::io).

#include <proxemics/io/detail/json_file.hpp>
#include <proxemics/io/error.hpp>
#include <proxemics/personal/memory.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace proxemics::io {

/// The format name and the version this library writes (and the newest it reads).
inline constexpr const char* memory_format = "proxemics.personal_memory";
inline constexpr std::uint64_t memory_version = 1;
/// The largest memory file read, bytes (a cap before anything is allocated).
inline constexpr std::size_t memory_file_limit = std::size_t{1} << 30;
/// The most people a memory file may hold.
inline constexpr std::size_t memory_people_limit = 1000000;

namespace detail {

inline json gaussian_json(const social::GaussianParameters<double>& g) {
  return {g.mean, g.standard_deviation};
}

inline json parameters_json(const personal::MemoryParameters& p) {
  const auto& m = p.geometry.model.parameters();
  const auto& f = p.geometry.field;
  const auto& l = p.learner;
  return {{"model",
           {{"relationship_sd", m.relationship_sd},
            {"near_slope", m.near_slope},
            {"far_slope", m.far_slope},
            {"distance_inflection_cm", m.distance_inflection_cm},
            {"pa", gaussian_json(m.pa)},
            {"sa", gaussian_json(m.sa)},
            {"fpa", gaussian_json(m.fpa)},
            {"npa", gaussian_json(m.npa)},
            {"output_minimum", m.output_minimum},
            {"output_maximum", m.output_maximum},
            {"resolution", m.resolution},
            {"fallback_output", m.fallback_output},
            {"output_to_metres", m.output_to_metres}}},
          {"field",
           {{"amplitude", f.amplitude},
            {"sigma_f0", f.sigma_f0},
            {"gamma_f", f.gamma_f},
            {"combination", f.combination == social::Combination::sum ? "sum" : "max"}}},
          {"private_level", p.geometry.private_level},
          {"approach_angle", p.geometry.approach_angle},
          {"grid_step", p.geometry.grid_step},
          {"initial", {p.initial.familiar, p.initial.acquaintance, p.initial.stranger}},
          {"learner",
           {{"alpha_min", l.alpha_min},
            {"optimism", l.optimism},
            {"epsilon_start", l.epsilon_start},
            {"epsilon_decay", l.epsilon_decay},
            {"epsilon_min", l.epsilon_min},
            {"jump", l.jump}}},
          {"reaction_scale", p.reaction_scale}};
}

inline json observation_json(const personal::Observation& o) {
  return {{"gender", social::gender_name(o.gender)},
          {"relationship", o.relationship},
          {"position", {o.position.x(), o.position.y()}},
          {"facing", o.facing},
          {"velocity", {o.velocity.x(), o.velocity.y()}}};
}

inline json person_json(const personal::MeansLattice& lattice, const std::string& id,
                        const personal::PersonRecord& r) {
  json answers = json::array();
  for (std::size_t k = 0; k < r.answers.size(); ++k)
    if (r.answers[k] > 0) answers.push_back({lattice.valid_state(k), r.answers[k], r.mean[k]});
  json pending = nullptr;
  if (r.pending)
    pending = {{"state", r.pending->state},
               {"trial", r.pending->trial},
               {"action", r.pending_action},
               {"sigma_si", r.pending->sigma_si},
               {"approach_distance", r.pending->approach_distance}};
  return {{"id", id},
          {"last_seen", observation_json(r.last_observation)},
          {"last_robot", {r.last_robot.x(), r.last_robot.y()}},
          {"state", r.state},
          {"trials", r.trials},
          {"rng_state", std::to_string(r.rng_state)},
          {"answers", answers},
          {"pending", pending}};
}

inline double number_at(const Reader& rd, const json& a, const std::string& key, std::size_t i) {
  if (!a.is_array() || i >= a.size() || !a[i].is_number())
    rd.fail(key, "must be an array of numbers");
  const double x = a[i].get<double>();
  if (!std::isfinite(x)) rd.fail(key, "must hold finite numbers");
  return x;
}

inline Eigen::Vector2d pair_of(const Reader& rd, const json& o, const std::string& parent,
                               const char* key) {
  const json& a = rd.member(o, parent, key);
  const std::string k = Reader::join(parent, key);
  if (!a.is_array() || a.size() != 2) rd.fail(k, "must be an array of two numbers");
  return Eigen::Vector2d(number_at(rd, a, k, 0), number_at(rd, a, k, 1));
}

inline social::GaussianParameters<double> gaussian_of(const Reader& rd, const json& o,
                                                      const std::string& parent, const char* key) {
  const json& a = rd.member(o, parent, key);
  const std::string k = Reader::join(parent, key);
  if (!a.is_array() || a.size() != 2) rd.fail(k, "must be [mean, standard_deviation]");
  return {number_at(rd, a, k, 0), number_at(rd, a, k, 1)};
}

inline personal::MemoryParameters parameters_of(const Reader& rd, const json& j) {
  const std::string P = "parameters";
  rd.only(j, P,
          {"model", "field", "private_level", "approach_angle", "grid_step", "initial", "learner",
           "reaction_scale"});
  personal::MemoryParameters p;
  const json& m = rd.member(j, P, "model");
  const std::string M = P + ".model";
  rd.only(m, M,
          {"relationship_sd", "near_slope", "far_slope", "distance_inflection_cm", "pa", "sa",
           "fpa", "npa", "output_minimum", "output_maximum", "resolution", "fallback_output",
           "output_to_metres"});
  social::RelationshipModelParameters<double> mp;
  mp.relationship_sd = rd.number(m, M, "relationship_sd");
  mp.near_slope = rd.number(m, M, "near_slope");
  mp.far_slope = rd.number(m, M, "far_slope");
  mp.distance_inflection_cm = rd.number(m, M, "distance_inflection_cm");
  mp.pa = gaussian_of(rd, m, M, "pa");
  mp.sa = gaussian_of(rd, m, M, "sa");
  mp.fpa = gaussian_of(rd, m, M, "fpa");
  mp.npa = gaussian_of(rd, m, M, "npa");
  mp.output_minimum = rd.number(m, M, "output_minimum");
  mp.output_maximum = rd.number(m, M, "output_maximum");
  mp.resolution = static_cast<std::size_t>(rd.unsigned_integer(m, M, "resolution", 1u << 20));
  mp.fallback_output = rd.number(m, M, "fallback_output");
  mp.output_to_metres = rd.number(m, M, "output_to_metres");
  try {
    p.geometry.model = social::RelationshipModel<double>(mp);
  } catch (const std::exception& e) {
    rd.fail(M, e.what());
  }
  const json& f = rd.member(j, P, "field");
  const std::string F = P + ".field";
  rd.only(f, F, {"amplitude", "sigma_f0", "gamma_f", "combination"});
  p.geometry.field.amplitude = rd.number(f, F, "amplitude");
  p.geometry.field.sigma_f0 = rd.number(f, F, "sigma_f0");
  p.geometry.field.gamma_f = rd.number(f, F, "gamma_f");
  const std::string c = rd.text(f, F, "combination");
  if (c == "sum")
    p.geometry.field.combination = social::Combination::sum;
  else if (c == "max")
    p.geometry.field.combination = social::Combination::max;
  else
    rd.fail(F + ".combination", "must be \"sum\" or \"max\"");
  p.geometry.private_level = rd.number(j, P, "private_level");
  p.geometry.approach_angle = rd.number(j, P, "approach_angle");
  p.geometry.grid_step = rd.number(j, P, "grid_step");
  const json& init = rd.member(j, P, "initial");
  if (!init.is_array() || init.size() != 3)
    rd.fail(P + ".initial", "must be [mu_Fam, mu_Acq, mu_Str]");
  p.initial = {number_at(rd, init, P + ".initial", 0), number_at(rd, init, P + ".initial", 1),
               number_at(rd, init, P + ".initial", 2)};
  const json& l = rd.member(j, P, "learner");
  const std::string L = P + ".learner";
  rd.only(l, L, {"alpha_min", "optimism", "epsilon_start", "epsilon_decay", "epsilon_min", "jump"});
  p.learner.alpha_min = rd.number(l, L, "alpha_min");
  p.learner.optimism = rd.number(l, L, "optimism");
  p.learner.epsilon_start = rd.number(l, L, "epsilon_start");
  p.learner.epsilon_decay = rd.number(l, L, "epsilon_decay");
  p.learner.epsilon_min = rd.number(l, L, "epsilon_min");
  p.learner.jump = rd.number(l, L, "jump");
  p.reaction_scale = rd.number(j, P, "reaction_scale");
  try {
    p.validate();
  } catch (const std::exception& e) {
    rd.fail(P, e.what());
  }
  return p;
}

inline personal::Observation observation_of(const Reader& rd, const json& o,
                                            const std::string& parent, const std::string& id) {
  rd.only(o, parent, {"gender", "relationship", "position", "facing", "velocity"});
  personal::Observation ob;
  ob.id = id;
  const std::optional<social::Gender> g = social::parse_gender(rd.text(o, parent, "gender"));
  if (!g) rd.fail(parent + ".gender", "must be \"male\" or \"female\"");
  ob.gender = *g;
  ob.relationship = rd.number(o, parent, "relationship");
  if (!(ob.relationship >= 0.0 && ob.relationship <= 1.0))
    rd.fail(parent + ".relationship", "must be in [0, 1]");
  ob.position = pair_of(rd, o, parent, "position");
  ob.facing = rd.number(o, parent, "facing");
  ob.velocity = pair_of(rd, o, parent, "velocity");
  return ob;
}

}  // namespace detail

/// @brief The memory as a JSON document (format `memory_format`, version `memory_version`).
inline nlohmann::json memory_to_json(const personal::PersonalMemory& memory) {
  nlohmann::json people = nlohmann::json::array();
  for (const auto& [id, r] : memory.people())
    people.push_back(detail::person_json(memory.lattice(), id, r));
  return {{"format", memory_format},
          {"version", memory_version},
          {"seed", std::to_string(memory.seed())},
          {"parameters", detail::parameters_json(memory.parameters())},
          {"people", people}};
}

/// @brief A memory from its JSON document; `file` names the source in errors.
/// @throws io::Error naming the file and the key for anything missing, mistyped, out of range,
///   inconsistent with the parameters, or from a newer version.
inline personal::PersonalMemory memory_from_json(const nlohmann::json& j, const std::string& file) {
  const detail::Reader rd(file);
  if (!j.is_object()) rd.fail("", "must be a JSON object");
  rd.only(j, "", {"format", "version", "seed", "parameters", "people"});
  if (rd.text(j, "", "format") != memory_format)
    rd.fail("format", std::string("must be \"") + memory_format + "\"");
  const std::uint64_t version = rd.unsigned_integer(j, "", "version");
  if (version > memory_version)
    rd.fail("version", "is " + std::to_string(version) + ", newer than this library reads (" +
                           std::to_string(memory_version) + ")");
  if (version < 1) rd.fail("version", "must be >= 1");
  const std::uint64_t seed = rd.big_integer(j, "", "seed");
  personal::PersonalMemory memory(detail::parameters_of(rd, rd.member(j, "", "parameters")), seed);
  const std::size_t states = memory.parameters().geometry.space().num_states();
  const nlohmann::json& people = rd.array(j, "", "people", memory_people_limit);
  for (std::size_t i = 0; i < people.size(); ++i) {
    const std::string P = "people[" + std::to_string(i) + "]";
    const nlohmann::json& pj = people[i];
    rd.only(
        pj, P,
        {"id", "last_seen", "last_robot", "state", "trials", "rng_state", "answers", "pending"});
    const std::string id = rd.text(pj, P, "id");
    if (id.empty()) rd.fail(P + ".id", "must not be empty");
    if (memory.contains(id)) rd.fail(P + ".id", "'" + id + "' is given twice");
    personal::PersonRecord r;
    r.last_observation =
        detail::observation_of(rd, rd.member(pj, P, "last_seen"), P + ".last_seen", id);
    r.last_robot = detail::pair_of(rd, pj, P, "last_robot");
    r.state = static_cast<std::size_t>(rd.unsigned_integer(pj, P, "state", states - 1));
    r.trials = rd.unsigned_integer(pj, P, "trials");
    r.rng_state = rd.big_integer(pj, P, "rng_state");
    const personal::MeansLattice& lattice = memory.lattice();
    r.mean.assign(lattice.valid_states(), 0.0);
    r.answers.assign(lattice.valid_states(), 0);
    const nlohmann::json& answers = rd.array(pj, P, "answers", states);
    for (std::size_t k = 0; k < answers.size(); ++k) {
      const std::string A = P + ".answers[" + std::to_string(k) + "]";
      const nlohmann::json& a = answers[k];
      if (!a.is_array() || a.size() != 3 || !a[0].is_number_unsigned() ||
          !a[1].is_number_unsigned() || !a[2].is_number())
        rd.fail(A, "must be [state, answers, mean reward]");
      const auto s = a[0].get<std::uint64_t>();
      const auto n = a[1].get<std::uint64_t>();
      const double mean = a[2].get<double>();
      if (s >= states)
        rd.fail(A, "state " + std::to_string(s) + " is outside the grid (" +
                       std::to_string(states) + ")");
      const std::size_t v = lattice.valid_index(static_cast<std::size_t>(s));
      if (v == personal::MeansLattice::npos)
        rd.fail(A, "state " + std::to_string(s) + " is not strictly increasing");
      if (r.answers[v] != 0) rd.fail(A, "state " + std::to_string(s) + " is given twice");
      if (n < 1 || n > std::numeric_limits<std::uint32_t>::max())
        rd.fail(A, "answers must be in [1, 2^32)");
      if (!std::isfinite(mean)) rd.fail(A, "the mean reward must be finite");
      r.answers[v] = static_cast<std::uint32_t>(n);
      r.mean[v] = mean;
    }
    const nlohmann::json& pending = rd.member(pj, P, "pending");
    if (!pending.is_null()) {
      const std::string Q = P + ".pending";
      rd.only(pending, Q, {"state", "trial", "action", "sigma_si", "approach_distance"});
      personal::Proposal q;
      q.state = static_cast<std::size_t>(rd.unsigned_integer(pending, Q, "state", states - 1));
      q.trial = rd.unsigned_integer(pending, Q, "trial");
      q.means = memory.means_of(q.state);
      q.sigma_si = rd.number(pending, Q, "sigma_si");
      q.approach_distance = rd.number(pending, Q, "approach_distance");
      r.pending_action = static_cast<std::size_t>(
          rd.unsigned_integer(pending, Q, "action", personal::approach_moves - 1));
      r.pending = q;
    }
    // Version 1 numbered a trial by the answers before it: the next new trial is past both.
    r.next_trial = std::max(r.trials, r.pending ? r.pending->trial + 1 : 0);
    try {
      memory.restore(id, std::move(r));
    } catch (const std::exception& e) {
      rd.fail(P, e.what());
    }
  }
  return memory;
}

/// @brief Saves the memory to `path` atomically (a temporary file beside it, synced, then renamed).
/// @throws io::Error naming the file if any step fails; the previous file is then untouched.
inline void save_memory(const personal::PersonalMemory& memory, const std::string& path) {
  detail::write_atomically(path, memory_to_json(memory).dump(1) + "\n");
}

/// @brief Loads a memory saved by save_memory. Never writes to `path`.
/// @throws io::Error naming the file and the key.
inline personal::PersonalMemory load_memory(const std::string& path) {
  return memory_from_json(detail::parse(detail::read_text(path, memory_file_limit), path), path);
}

}  // namespace proxemics::io
