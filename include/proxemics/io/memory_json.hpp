#pragma once
/// @file
/// @brief The personal memory as a versioned JSON file (docs/formats.md, "The memory file";
/// docs/model.md, "Personal proxemics"): every parameter and, per person, the last observation
/// and its time, the answers of every tried means state, the trial counters, the random stream
/// and the pending proposal. A memory saved and loaded resumes exactly as one that never stopped.
///
/// `save_memory` checks the memory first (ids UTF-8, numbers finite), then replaces the file
/// atomically and durably under a lock (detail/atomic_file.hpp). `load_memory` refuses a
/// corrupt, truncated, newer-version or inconsistent file with an io::Error naming the file and
/// the key, and never writes; version 1 and 2 files load (migrated). Every failure of either is an
/// io::Error. Needs nlohmann-json (target proxemics::io) and POSIX.

#include <proxemics/io/detail/atomic_file.hpp>
#include <proxemics/io/detail/belief_text.hpp>
#include <proxemics/io/detail/json_cursor.hpp>
#include <proxemics/io/detail/json_file.hpp>
#include <proxemics/io/error.hpp>
#include <proxemics/personal/memory.hpp>
#include <proxemics/social/person.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace proxemics::io {

/// The format name and the version this library writes (and the newest it reads).
inline constexpr const char* memory_format = "proxemics.personal_memory";
inline constexpr std::uint64_t memory_version = 3;
/// The largest memory file read, bytes (a cap before anything is allocated).
inline constexpr std::size_t memory_file_limit = std::size_t{1} << 30;
/// The most people a memory file may hold.
inline constexpr std::size_t memory_people_limit = 1000000;
/// The most answer-table entries (people × the grid's strictly increasing states) a file may make
/// a memory allocate: 2^27, 1.5 GiB (at the 0.1 grid the people limit comes first).
inline constexpr std::size_t memory_table_limit = std::size_t{1} << 27;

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
          {"interaction_level", p.geometry.interaction_level},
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
          {"reaction_scale", p.reaction_scale},
          {"posterior",
           {{"flip", p.posterior.flip},
            {"reaction_sd", p.posterior.reaction_sd},
            {"outlier", p.posterior.outlier},
            {"caution", p.posterior.caution},
            {"population", p.posterior.population}}}};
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
          {"model", "field", "private_level", "interaction_level", "approach_angle", "grid_step",
           "initial", "learner", "reaction_scale", "posterior"});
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
  // The band posterior's parameters and B_i's level (files written before them: the defaults).
  if (j.contains("interaction_level"))
    p.geometry.interaction_level = rd.number(j, P, "interaction_level");
  if (j.contains("posterior")) {
    const json& q = rd.member(j, P, "posterior");
    const std::string Q = P + ".posterior";
    rd.only(q, Q, {"flip", "reaction_sd", "outlier", "caution", "population"});
    p.posterior.flip = rd.number(q, Q, "flip");
    p.posterior.reaction_sd = rd.number(q, Q, "reaction_sd");
    p.posterior.outlier = rd.number(q, Q, "outlier");
    p.posterior.caution = rd.number(q, Q, "caution");
    p.posterior.population = rd.number(q, Q, "population");
  }
  try {
    p.validate();
  } catch (const std::exception& e) {
    rd.fail(P, e.what());
  }
  return p;
}

// Every number of a JSON value finite (nlohmann writes NaN and ±inf as null).
inline void check_finite(const json& j, const std::string& file, const std::string& key) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw Error(file, key, "is not finite: the memory cannot be saved");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it)
      check_finite(*it, file, Reader::join(key, it.key()));
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i)
      check_finite(j[i], file, key + "[" + std::to_string(i) + "]");
}

inline void append_pair(std::string& out, const Eigen::Vector2d& v) {
  out += '[';
  append_number(out, v.x());
  out += ", ";
  append_number(out, v.y());
  out += ']';
}

// One person on one line of the file (version 3).
inline void append_person(std::string& out, const personal::MeansLattice& lattice,
                          const std::string& id, const personal::PersonRecord& r) {
  const personal::Observation& o = r.last_observation;
  out += "{\"id\": ";
  append_string(out, id);
  out += ", \"last_seen\": {\"time\": ";
  append_number(out, o.time);
  out += ", \"gender\": \"";
  out += social::gender_name(o.gender);
  out += "\", \"relationship\": ";
  append_number(out, o.relationship);
  out += ", \"position\": ";
  append_pair(out, o.position);
  out += ", \"facing\": ";
  append_number(out, o.facing);
  out += ", \"velocity\": ";
  append_pair(out, o.velocity);
  out += "}, \"last_robot\": ";
  append_pair(out, r.last_robot);
  out += ", \"state\": ";
  append_number(out, std::uint64_t{r.state});
  out += ", \"trials\": ";
  append_number(out, r.trials);
  out += ", \"next_trial\": ";
  append_number(out, r.next_trial);
  out += ", \"rng_state\": \"";
  append_number(out, r.rng_state);
  out += "\", \"answers\": [";
  bool first = true;
  for (const personal::PersonRecord::Tried& t : r.tried) {
    out += first ? "[" : ", [";
    first = false;
    append_number(out, std::uint64_t{lattice.valid_state(t.index)});
    out += ", ";
    append_number(out, std::uint64_t{t.answers});
    out += ", ";
    append_number(out, t.mean);
    out += ']';
  }
  // The band posterior (band_posterior.hpp): its flags and its weight codes (belief_text.hpp),
  // null while it is the default prior.
  out += "], \"belief\": {\"structured\": ";
  out += r.structured ? "true" : "false";
  out += ", \"reacts\": ";
  out += r.reacts ? "true" : "false";
  out += ", \"informed\": ";
  out += r.informed ? "true" : "false";
  out += ", \"codes\": ";
  if (r.belief.empty()) {
    out += "null";
  } else {
    out += '"';
    append_belief(out, r.belief);
    out += '"';
  }
  out += "}, \"pending\": ";
  if (!r.pending) {
    out += "null}";
    return;
  }
  out += "{\"state\": ";
  append_number(out, std::uint64_t{r.pending->state});
  out += ", \"trial\": ";
  append_number(out, r.pending->trial);
  out += ", \"action\": ";
  append_number(out, std::uint64_t{r.pending_action});
  out += ", \"sigma_si\": ";
  append_number(out, r.pending->sigma_si);
  out += ", \"approach_distance\": ";
  append_number(out, r.pending->approach_distance);
  out += "}}";
}

// What a person must be to be saved, so that the file loads back: a UTF-8 id, finite numbers,
// mean rewards within the reward limit (the memory keeps them so; a record put back by hand may
// not be).
inline void check_person(const std::string& file, std::size_t i, const std::string& id,
                         const personal::PersonRecord& r) {
  const std::string P = "people[" + std::to_string(i) + "]";
  const std::size_t bad = invalid_utf8(id);
  if (bad != std::string_view::npos)
    throw Error(file, P + ".id",
                "is not valid UTF-8 (byte " + std::to_string(bad) +
                    "): the memory cannot be saved; erase the person or give UTF-8 ids");
  const personal::Observation& o = r.last_observation;
  if (!std::isfinite(o.time) || !std::isfinite(o.relationship) || !o.position.allFinite() ||
      !std::isfinite(o.facing) || !o.velocity.allFinite() || !r.last_robot.allFinite())
    throw Error(file, P + ".last_seen", "holds a non-finite number: the memory cannot be saved");
  for (const personal::PersonRecord::Tried& t : r.tried)
    if (!(std::abs(t.mean) <= personal::PersonalMemory::reward_limit))
      throw Error(file, P + ".answers",
                  "holds a mean reward that is not finite or beyond the reward limit");
  if (r.pending &&
      !(std::isfinite(r.pending->sigma_si) && std::isfinite(r.pending->approach_distance)))
    throw Error(file, P + ".pending", "holds a non-finite number: the memory cannot be saved");
}

inline Eigen::Vector2d read_pair(JsonCursor& c, const std::string& key) {
  Eigen::Vector2d v;
  std::size_t n = 0;
  c.array(key, [&](std::size_t k) {
    if (k >= 2) c.fail(key, "must be an array of two numbers");
    v[static_cast<Eigen::Index>(k)] = c.number(key + "[" + std::to_string(k) + "]");
    n = k + 1;
  });
  if (n != 2) c.fail(key, "must be an array of two numbers");
  return v;
}

// A 64-bit integer written as a decimal string (exact in every JSON reader).
inline std::uint64_t read_big_integer(JsonCursor& c, const std::string& key) {
  const std::string s = c.string(key);
  std::uint64_t x = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos ||
      r.ec != std::errc() || r.ptr != s.data() + s.size())
    c.fail(key, "must be a decimal string of an integer in [0, 2^64)");
  return x;
}

// Records each key of an object once: a key given twice or not among `names` is an error.
class KeySet {
 public:
  KeySet(const JsonCursor& c, std::string path, std::initializer_list<const char*> names)
      : c_(&c), path_(std::move(path)) {
    for (const char* n : names) names_[count_++] = n;
  }
  /// The index of `key` in the names; throws for an unknown or repeated key.
  std::size_t see(const std::string& key) {
    for (std::size_t i = 0; i < count_; ++i) {
      if (key == names_[i]) {
        if (seen_ & (1u << i)) c_->fail(Reader::join(path_, key), "key given twice in one object");
        seen_ |= 1u << i;
        return i;
      }
    }
    std::string all;
    for (std::size_t i = 0; i < count_; ++i) all += (i == 0 ? "" : ", ") + std::string(names_[i]);
    c_->fail(Reader::join(path_, key), "is not a known key (allowed: " + all + ")");
  }
  bool has(std::size_t i) const { return (seen_ >> i) & 1u; }
  /// Throws naming the first of `required` (indices) that was not seen.
  void require(std::initializer_list<std::size_t> required) const {
    for (std::size_t i : required)
      if (!has(i)) c_->fail(Reader::join(path_, names_[i]), "is missing");
  }

 private:
  const JsonCursor* c_;
  std::string path_;
  std::array<const char*, 12> names_{};
  std::size_t count_ = 0;
  std::uint32_t seen_ = 0;
};

inline personal::Observation read_observation(JsonCursor& c, const std::string& P,
                                              std::uint64_t version) {
  personal::Observation o;
  enum { time, gender, relationship, position, facing, velocity };
  KeySet keys(c, P, {"time", "gender", "relationship", "position", "facing", "velocity"});
  c.object(P, [&](const std::string& key) {
    const std::string K = Reader::join(P, key);
    switch (keys.see(key)) {
      case time:
        if (version < 2) c.fail(K, "is not a known key in a version 1 file");
        o.time = c.number(K);
        break;
      case gender: {
        const std::optional<social::Gender> g = social::parse_gender(c.string(K));
        if (!g) c.fail(K, "must be \"male\" or \"female\"");
        o.gender = *g;
        break;
      }
      case relationship:
        o.relationship = c.number(K);
        if (!(o.relationship >= 0.0 && o.relationship <= 1.0)) c.fail(K, "must be in [0, 1]");
        break;
      case position: o.position = read_pair(c, K); break;
      case facing: o.facing = c.number(K); break;
      case velocity: o.velocity = read_pair(c, K); break;
    }
  });
  keys.require({gender, relationship, position, facing, velocity});
  if (version >= 2) keys.require({time});
  return o;
}

inline void read_person(JsonCursor& c, const std::string& P, std::uint64_t version,
                        personal::PersonalMemory& memory) {
  const personal::MeansLattice& lattice = memory.lattice();
  const std::size_t states = lattice.space().num_states();
  personal::PersonRecord r;
  std::vector<bool> tried(lattice.valid_states(), false);
  std::string id;
  enum {
    id_,
    last_seen,
    last_robot,
    state,
    trials,
    next_trial,
    rng_state,
    answers,
    belief,
    pending
  };
  KeySet keys(c, P,
              {"id", "last_seen", "last_robot", "state", "trials", "next_trial", "rng_state",
               "answers", "belief", "pending"});
  c.object(P, [&](const std::string& key) {
    const std::string K = Reader::join(P, key);  // (one per key: the answers dominate)
    switch (keys.see(key)) {
      case id_:
        id = c.string(K);
        if (id.empty()) c.fail(K, "must not be empty");
        break;
      case last_seen: r.last_observation = read_observation(c, K, version); break;
      case last_robot: r.last_robot = read_pair(c, K); break;
      case state: r.state = static_cast<std::size_t>(c.unsigned_integer(K, states - 1)); break;
      case trials: r.trials = c.unsigned_integer(K); break;
      case next_trial:
        if (version < 2) c.fail(K, "is not a known key in a version 1 file");
        r.next_trial = c.unsigned_integer(K);
        break;
      case rng_state: r.rng_state = read_big_integer(c, K); break;
      case answers:
        c.array(K, [&](std::size_t k) {
          const auto A = [&] { return K + "[" + std::to_string(k) + "]"; };
          if (k >= lattice.valid_states())
            c.fail(K, "has more than " + std::to_string(lattice.valid_states()) + " entries");
          std::uint64_t s = 0, n = 0;
          double mean = 0.0;
          std::size_t parts = 0;
          c.array(A, [&](std::size_t m) {
            if (m == 0)
              s = c.unsigned_integer(A);
            else if (m == 1)
              n = c.unsigned_integer(A);
            else if (m == 2)
              mean = c.number(A);
            else
              c.fail(A(), "must be [state, answers, mean reward]");
            parts = m + 1;
          });
          if (parts != 3) c.fail(A(), "must be [state, answers, mean reward]");
          if (s >= states)
            c.fail(A(), "state " + std::to_string(s) + " is outside the grid (" +
                            std::to_string(states) + ")");
          const std::size_t v = lattice.valid_index(static_cast<std::size_t>(s));
          if (v == personal::MeansLattice::npos)
            c.fail(A(), "state " + std::to_string(s) + " is not strictly increasing");
          if (tried[v]) c.fail(A(), "state " + std::to_string(s) + " is given twice");
          if (n < 1 || n > std::numeric_limits<std::uint32_t>::max())
            c.fail(A(), "answers must be in [1, 2^32)");
          if (!(std::abs(mean) <= personal::PersonalMemory::reward_limit))
            c.fail(A(), "the mean reward must be within the reward limit (1e12)");
          tried[v] = true;
          r.tried.push_back({static_cast<std::uint32_t>(v), static_cast<std::uint32_t>(n), mean});
        });
        std::sort(r.tried.begin(), r.tried.end(),
                  [](const auto& x, const auto& y) { return x.index < y.index; });
        break;
      case belief: {  // optional: a file without it starts from the default prior
        // Version 2 gave the log-weights that are not 0 as [hypothesis, log-weight] (read as the
        // nearest codes), version 3 the codes as text (null: the default prior).
        enum { b_structured, b_reacts, b_informed, b_weights, b_codes };
        KeySet bk(c, K, {"structured", "reacts", "informed", "log_weights", "codes"});
        const std::size_t hypotheses = lattice.valid_states() * personal::band_widths;
        std::vector<bool> seen;
        c.object(K, [&](const std::string& k2) {
          const std::string B = Reader::join(K, k2);
          switch (bk.see(k2)) {
            case b_structured: r.structured = c.boolean(B); break;
            case b_reacts: r.reacts = c.boolean(B); break;
            case b_informed: r.informed = c.boolean(B); break;
            case b_codes:
              if (version < 3) c.fail(B, "is not a known key in a version 2 file");
              if (!c.null()) {
                BeliefText t = parse_belief(c.string(B), hypotheses);
                if (!t.error.empty()) c.fail(B, t.error);
                r.belief = std::move(t.codes);
              }
              break;
            case b_weights:
              if (version >= 3) c.fail(B, "is not a known key in a version 3 file (codes is)");
              r.belief.assign(hypotheses, 0);
              seen.assign(hypotheses, false);
              c.array(B, [&](std::size_t k) {
                const auto W = [&] { return B + "[" + std::to_string(k) + "]"; };
                if (k >= hypotheses)
                  c.fail(B, "has more than " + std::to_string(hypotheses) + " entries");
                std::uint64_t h = 0;
                double w = 0.0;
                std::size_t parts = 0;
                c.array(W, [&](std::size_t m) {
                  if (m == 0)
                    h = c.unsigned_integer(W);
                  else if (m == 1)
                    w = c.number(W);
                  else
                    c.fail(W(), "must be [hypothesis, log-weight]");
                  parts = m + 1;
                });
                if (parts != 2) c.fail(W(), "must be [hypothesis, log-weight]");
                if (h >= hypotheses)
                  c.fail(W(), "hypothesis " + std::to_string(h) + " is outside [0, " +
                                  std::to_string(hypotheses) + ")");
                if (seen[h]) c.fail(W(), "hypothesis " + std::to_string(h) + " is given twice");
                if (!(w >= personal::log_floor && w <= 0.0))
                  c.fail(W(), "the log-weight must be in [" + std::to_string(personal::log_floor) +
                                  ", 0]");
                seen[h] = true;
                r.belief[h] = personal::code_of(w);
              });
              break;
          }
        });
        bk.require({b_structured, b_reacts, b_informed, version >= 3 ? b_codes : b_weights});
        break;
      }
      case pending: {
        if (c.null()) break;
        enum { q_state, q_trial, q_action, q_sigma, q_distance };
        KeySet qk(c, K, {"state", "trial", "action", "sigma_si", "approach_distance"});
        personal::Proposal q;
        c.object(K, [&](const std::string& k2) {
          const std::string Q = Reader::join(K, k2);
          switch (qk.see(k2)) {
            case q_state:
              q.state = static_cast<std::size_t>(c.unsigned_integer(Q, states - 1));
              break;
            case q_trial: q.trial = c.unsigned_integer(Q); break;
            case q_action:
              r.pending_action =
                  static_cast<std::size_t>(c.unsigned_integer(Q, personal::approach_moves - 1));
              break;
            case q_sigma: q.sigma_si = c.number(Q); break;
            case q_distance: q.approach_distance = c.number(Q); break;
          }
        });
        qk.require({q_state, q_trial, q_action, q_sigma, q_distance});
        r.pending = q;
        break;
      }
    }
  });
  keys.require({id_, last_seen, last_robot, state, trials, rng_state, answers, pending});
  if (version >= 2) {
    keys.require({next_trial});
  } else {
    // Version 1 numbered a trial by the answers before it: the next new trial is past both.
    r.next_trial = std::max(r.trials, r.pending ? r.pending->trial + 1 : 0);
  }
  if (memory.contains(id)) c.fail(P + ".id", "'" + id + "' is given twice");
  try {
    memory.restore(id, std::move(r));
  } catch (const std::exception& e) {
    c.fail(P, e.what());
  }
}

}  // namespace detail

/// @brief The memory as the text of its file (format `memory_format`, version `memory_version`):
/// one line per person.
/// @throws io::Error (naming `file`, "" by default) for a memory that could not be read back: an
///   id that is not valid UTF-8, a non-finite number, a mean reward beyond the reward limit.
inline std::string memory_to_text(const personal::PersonalMemory& memory,
                                  const std::string& file = "") {
  const nlohmann::json parameters = detail::parameters_json(memory.parameters());
  detail::check_finite(parameters, file, "parameters");
  std::size_t i = 0;
  for (const auto& [id, r] : memory.people()) detail::check_person(file, i++, id, r);
  std::string out;
  out.reserve(4096 + memory.size() * 2048);  // a person line is about 1.7 KB
  out += "{\"format\": \"";
  out += memory_format;
  out += "\", \"version\": ";
  detail::append_number(out, memory_version);
  out += ", \"seed\": \"";
  detail::append_number(out, memory.seed());
  out += "\",\n\"parameters\": ";
  out += parameters.dump();
  out += ",\n\"people\": [";
  bool first = true;
  for (const auto& [id, r] : memory.people()) {
    out += first ? "\n" : ",\n";
    first = false;
    detail::append_person(out, memory.lattice(), id, r);
  }
  out += "\n]}\n";
  return out;
}

/// @brief A memory from the text of its file (version 1, 2 or 3); `file` names the source in errors.
/// @throws io::Error naming the file and the key for anything malformed, missing, mistyped, out of
///   range, inconsistent with the parameters, or from a newer version.
inline personal::PersonalMemory memory_from_text(std::string_view text, const std::string& file) {
  detail::JsonCursor c(text, file);
  // The top level first (any key order): the people are read once the parameters are known,
  // and the format and version are checked before anything else (a newer file may have other
  // keys).
  enum { format, version, seed, parameters, people };
  static constexpr const char* names[] = {"format", "version", "seed", "parameters", "people"};
  std::string_view spans[5];
  bool seen[5] = {false, false, false, false, false};
  std::string unknown;
  if (c.kind() != detail::JsonCursor::Kind::object) c.fail("", "must be a JSON object");
  c.object("", [&](const std::string& key) {
    const auto k = static_cast<std::size_t>(std::find(names, names + 5, key) - names);
    if (k < 5 && seen[k]) c.fail(key, "key given twice in one object");
    if (k == 5 && unknown.empty()) unknown = key;
    const std::string_view v = c.skip();
    if (k < 5) spans[k] = v, seen[k] = true;
  });
  c.end();
  const auto at = [&](std::size_t k) {
    if (!seen[k]) c.fail(names[k], "is missing");
    detail::JsonCursor v(text, file);
    v.seek(static_cast<std::size_t>(spans[k].data() - text.data()));
    return v;
  };
  if (at(format).string("format") != memory_format)
    c.fail("format", std::string("must be \"") + memory_format + "\"");
  const std::uint64_t v = at(version).unsigned_integer("version");
  if (v > memory_version)
    c.fail("version", "is " + std::to_string(v) + ", newer than this library reads (" +
                          std::to_string(memory_version) + ")");
  if (v < 1) c.fail("version", "must be >= 1");
  if (!unknown.empty())
    c.fail(unknown, "is not a known key (allowed: format, version, seed, parameters, people)");
  auto seed_cursor = at(seed);
  const std::uint64_t s = detail::read_big_integer(seed_cursor, "seed");
  nlohmann::json pj;
  try {
    pj = detail::parse(std::string(spans[parameters]), file);
  } catch (const Error& e) {  // a key given twice (the syntax was checked above)
    c.fail(detail::Reader::join("parameters", e.key()), e.reason());
  }
  const detail::Reader rd(file);
  personal::PersonalMemory memory(detail::parameters_of(rd, pj), s);
  auto pc = at(people);
  pc.array("people", [&](std::size_t i) {
    if (i >= memory_people_limit)
      pc.fail("people", "has more than " + std::to_string(memory_people_limit) + " entries");
    // A cap before allocating: every person holds tables over the grid's valid states.
    if ((i + 1) * memory.lattice().valid_states() > memory_table_limit)
      pc.fail("people", "has more people than the limit for this grid (" +
                            std::to_string(memory_table_limit / memory.lattice().valid_states()) +
                            ")");
    detail::read_person(pc, "people[" + std::to_string(i) + "]", v, memory);
  });
  return memory;
}

/// @brief The memory as a JSON document (the file's content, parsed).
/// @throws io::Error as memory_to_text.
inline nlohmann::json memory_to_json(const personal::PersonalMemory& memory) {
  return nlohmann::json::parse(memory_to_text(memory));
}

/// @brief A memory from its JSON document; `file` names the source in errors.
/// @throws io::Error as memory_from_text.
inline personal::PersonalMemory memory_from_json(const nlohmann::json& j, const std::string& file) {
  std::string text;
  try {
    text = j.dump();
  } catch (const nlohmann::json::exception& e) {  // a string that is not UTF-8
    throw Error(file, "", std::string("cannot be written as JSON: ") + e.what());
  }
  return memory_from_text(text, file);
}

/// @brief Saves the memory to `path`: checked first (memory_to_text), then written atomically and
/// durably under an advisory lock (detail::write_atomically: a symlink is followed and its target
/// replaced; a new file is 0600, an existing file keeps its mode).
/// @throws io::Error naming the file if any step fails; the previous file is then whole.
inline void save_memory(const personal::PersonalMemory& memory, const std::string& path) {
  detail::write_atomically(path, memory_to_text(memory, path));
}

/// @brief Loads a memory saved by save_memory (or a version 1 or 2 file), or nothing if `path` does
/// not exist. Never writes.
/// @throws io::Error naming the file (and the key) for every other failure: permissions, a
///   directory, a read error, a corrupt or newer file.
inline std::optional<personal::PersonalMemory> load_memory_if_exists(const std::string& path) {
  const std::optional<std::string> text = detail::read_if_exists(path, memory_file_limit);
  if (!text) return std::nullopt;
  return memory_from_text(*text, path);
}

/// @brief Loads a memory saved by save_memory (or a version 1 or 2 file). Never writes.
/// @throws io::Error naming the file and the key; a missing file is "cannot open: No such file
///   or directory".
inline personal::PersonalMemory load_memory(const std::string& path) {
  std::optional<personal::PersonalMemory> m = load_memory_if_exists(path);
  if (!m) throw Error(path, "", "cannot open: No such file or directory");
  return std::move(*m);
}

}  // namespace proxemics::io
