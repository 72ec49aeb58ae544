#pragma once
/// @file
/// @brief The paper's fuzzy social-relationship model (Patompak et al. 2019, Sec. 3.2.1, Eq. 5–8,
/// Table 1) as a ready-made compile-time Mamdani engine: gender × relative distance × relationship
/// degree → the spread σ_si of a person's social area.
///
/// Decisions (docs/model.md, "Fuzzy social-relationship model"): output universe [0, 0.06] with
/// centroid over 100 midpoints; σ_si [m] = 10 × output; FPA/NPA as printed (the swapped reading is
/// `Parameters::swapped_fpa_npa()`); with no rule firing the output is `fallback_output`.

#include <proxemics/detail/scalar.hpp>
#include <proxemics/fuzzy/defuzzifiers.hpp>
#include <proxemics/fuzzy/membership.hpp>
#include <proxemics/fuzzy/norms.hpp>
#include <proxemics/fuzzy/static_engine.hpp>
#include <proxemics/social/gender.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::social {

/// @brief The means μ_Fam, μ_Acq, μ_Str of the relationship-degree Gaussians (Eq. 7): what the
/// learner adjusts.
template <class T>
struct RelationshipMeans {
  T familiar;
  T acquaintance;
  T stranger;
};

/// @brief The paper's initial estimate of the means: (0, 0.5, 1).
template <class T = double>
RelationshipMeans<T> paper_initial_means() {
  return {T(0), T(0.5), T(1)};
}

/// @brief Our reading of the paper's garbled ground truth: (0.2, 0.5, 0.8), on the learner's 0.1
/// grid (the literal print gives μ_Fam = 0.15; pass `{0.15, 0.5, 0.8}` to run it).
template <class T = double>
RelationshipMeans<T> paper_ground_truth_means() {
  return {T(0.2), T(0.5), T(0.8)};
}

/// @brief A Gaussian term's mean and standard deviation.
template <class T>
struct GaussianParameters {
  T mean;
  T standard_deviation;
};

/// @brief Every number of the model; the defaults are the paper's as printed (docs/model.md, "Fuzzy
/// social-relationship model").
template <class T>
struct RelationshipModelParameters {
  RelationshipMeans<T> means = paper_initial_means<T>();  ///< μ_Fam, μ_Acq, μ_Str in [0, 1], Eq. 7
  T relationship_sd = T(0.15);                            ///< s of the three Gaussians, Eq. 7
  T near_slope = T(-0.35);                                ///< a of Near [1/cm], Eq. 6
  T far_slope = T(0.35);                                  ///< a of Far [1/cm], Eq. 6
  T distance_inflection_cm = T(300);                      ///< c of Near and Far [cm], Eq. 6
  GaussianParameters<T> pa{T(0.035), T(0.005)};           ///< public area, Eq. 8
  GaussianParameters<T> sa{T(0.045), T(0.005)};           ///< social area, Eq. 8
  GaussianParameters<T> fpa{T(0.0035), T(0.06)};          ///< far personal area, Eq. 8 (as printed)
  GaussianParameters<T> npa{T(0.0035), T(0.065)};  ///< near personal area, Eq. 8 (as printed)
  T output_minimum = T(0);                         ///< output universe (not printed; our reading)
  T output_maximum = T(0.06);
  std::size_t resolution = 100;  ///< centroid samples (fuzzylite's default)
  /// Output when no rule fires (relationship degree far outside [0, 1]): the SA mean, the widest
  /// printed narrow term, so that an unknown person gets a large, cautious social area (σ_si 0.45
  /// m).
  T fallback_output = T(0.045);
  T output_to_metres = T(10);  ///< σ_si [m] = output_to_metres × output (docs/model.md, "Units")

  /// @brief The other reading of Eq. 8, with FPA's and NPA's means and spreads swapped:
  /// FPA (0.06, 0.0035), NPA (0.065, 0.0035).
  static RelationshipModelParameters swapped_fpa_npa() {
    RelationshipModelParameters p;
    p.fpa = {T(0.06), T(0.0035)};
    p.npa = {T(0.065), T(0.0035)};
    return p;
  }
};

namespace detail {

// "proxemics::social::RelationshipModel: <what>, got <value>" (docs/model.md, "Errors").
template <class T>
[[noreturn]] void fail_model(const std::string& what, const T& value) {
  proxemics::detail::fail("social", "RelationshipModel", what, value);
}

template <class T>
void require_in(const char* name, T value, T lo, T hi) {  // every call checks: not cold
  if (!(value >= lo && value <= hi))
    fail_model(std::string(name) + " must be in [" + proxemics::detail::format_value(lo) + ", " +
                   proxemics::detail::format_value(hi) + "]",
               value);
}

template <class T>
void validate_means(const RelationshipMeans<T>& m) {
  require_in("means.familiar", m.familiar, T(0), T(1));
  require_in("means.acquaintance", m.acquaintance, T(0), T(1));
  require_in("means.stranger", m.stranger, T(0), T(1));
}

template <class T>
[[gnu::cold]] void validate(const RelationshipModelParameters<T>& p) {
  const T inf = std::numeric_limits<T>::infinity();
  validate_means(p.means);
  auto positive = [](const char* name, T v) {
    if (!(v > T(0) && v < std::numeric_limits<T>::infinity()))
      fail_model(std::string(name) + " must be > 0 and finite", v);
  };
  positive("relationship_sd", p.relationship_sd);
  require_in("near_slope", p.near_slope, -inf, T(0));
  if (p.near_slope == T(0)) fail_model("near_slope must be < 0", p.near_slope);
  require_in("far_slope", p.far_slope, T(0), inf);
  if (p.far_slope == T(0) || p.far_slope == inf)
    fail_model("far_slope must be > 0 and finite", p.far_slope);
  if (p.near_slope == -inf) fail_model("near_slope must be finite", p.near_slope);
  if (!proxemics::detail::is_finite(p.distance_inflection_cm))
    fail_model("distance_inflection_cm must be finite", p.distance_inflection_cm);
  positive("pa.standard_deviation", p.pa.standard_deviation);
  positive("sa.standard_deviation", p.sa.standard_deviation);
  positive("fpa.standard_deviation", p.fpa.standard_deviation);
  positive("npa.standard_deviation", p.npa.standard_deviation);
  for (const auto& [name, g] : {std::pair{"pa.mean", p.pa}, std::pair{"sa.mean", p.sa},
                                std::pair{"fpa.mean", p.fpa}, std::pair{"npa.mean", p.npa}})
    if (!proxemics::detail::is_finite(g.mean))
      fail_model(std::string(name) + " must be finite", g.mean);
  if (!proxemics::detail::is_finite(p.output_minimum) ||
      !proxemics::detail::is_finite(p.output_maximum) || !(p.output_minimum < p.output_maximum))
    fail_model("output_minimum must be < output_maximum (" +
                   proxemics::detail::format_value(p.output_maximum) + "), both finite",
               p.output_minimum);
  if (p.resolution < 1 || p.resolution > fuzzy::static_engine_max_resolution)
    fail_model(
        "resolution must be in [1, " + std::to_string(fuzzy::static_engine_max_resolution) + "]",
        p.resolution);
  if (!proxemics::detail::is_finite(p.fallback_output))
    fail_model("fallback_output must be finite", p.fallback_output);
  positive("output_to_metres", p.output_to_metres);
}

// Whether two parameter sets are the same, field by field.
template <class T>
bool same_parameters(const RelationshipModelParameters<T>& a,
                     const RelationshipModelParameters<T>& b) {
  const auto same = [](const GaussianParameters<T>& x, const GaussianParameters<T>& y) {
    return x.mean == y.mean && x.standard_deviation == y.standard_deviation;
  };
  return a.means.familiar == b.means.familiar && a.means.acquaintance == b.means.acquaintance &&
         a.means.stranger == b.means.stranger && a.relationship_sd == b.relationship_sd &&
         a.near_slope == b.near_slope && a.far_slope == b.far_slope &&
         a.distance_inflection_cm == b.distance_inflection_cm && same(a.pa, b.pa) &&
         same(a.sa, b.sa) && same(a.fpa, b.fpa) && same(a.npa, b.npa) &&
         a.output_minimum == b.output_minimum && a.output_maximum == b.output_maximum &&
         a.resolution == b.resolution && a.fallback_output == b.fallback_output &&
         a.output_to_metres == b.output_to_metres;
}

// A map from fixed-size keys (a degree vector) to values, by open addressing in a power of two
// of slots kept at most half full; the caller gives each key's hash. clear() keeps the slots.
template <class Key, class Value>
class HashedTable {
 public:
  std::size_t size() const { return size_; }
  void clear() {
    if (size_ == 0) return;
    for (Slot& s : slots_) s.used = false;
    size_ = 0;
  }
  const Value* find(const Key& key, std::uint64_t hash) const {
    if (slots_.empty()) return nullptr;
    for (std::size_t i = static_cast<std::size_t>(hash);; ++i) {
      const Slot& s = slots_[i & (slots_.size() - 1)];
      if (!s.used) return nullptr;
      if (s.hash == hash && same(s.key, key)) return &s.value;
    }
  }
  // `key` must not be in the table.
  void insert(const Key& key, std::uint64_t hash, Value value) {
    if (2 * (size_ + 1) > slots_.size()) {
      std::vector<Slot> old = std::move(slots_);
      slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
      size_ = 0;
      for (const Slot& s : old)
        if (s.used) insert(s.key, s.hash, s.value);
    }
    for (std::size_t i = static_cast<std::size_t>(hash);; ++i) {
      Slot& s = slots_[i & (slots_.size() - 1)];
      if (!s.used) {
        s = Slot{hash, key, value, true};
        ++size_;
        return;
      }
    }
  }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    Key key{};
    Value value{};
    bool used = false;
  };
  // Every element compared (no early exit: a probe whose hash matches almost always matches).
  static bool same(const Key& a, const Key& b) {
    bool all = true;
    for (std::size_t k = 0; k < a.size(); ++k) all &= a[k] == b[k];
    return all;
  }
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

/// Table 1 as compile-time rules. Inputs: 0 gender (M, Fe), 1 distance (Near, Far),
/// 2 relationship (Fam, Acq, Str); output 0 area (PA, SA, FPA, NPA).
template <class T>
auto make_relationship_engine(const RelationshipModelParameters<T>& p) {
  using namespace proxemics::fuzzy;
  const T inf = std::numeric_limits<T>::infinity();
  enum : std::size_t { gender, distance, relationship };
  enum : std::size_t { M = 0, Fe = 1 };
  enum : std::size_t { Near = 0, Far = 1 };
  enum : std::size_t { Fam = 0, Acq = 1, Str = 2 };
  enum : std::size_t { PA = 0, SA = 1, FPA = 2, NPA = 3 };
  return StaticEngine(
      inputs(InputVariable(std::string("gender"), T(0), T(1),
                           term("M", Binary<T>(T(0), -inf)),  // Eq. 5
                           term("Fe", Binary<T>(T(1), inf))),
             InputVariable(std::string("distance"), T(0), T(1000),  // Eq. 6, cm
                           term("Near", Sigmoid<T>(p.distance_inflection_cm, p.near_slope)),
                           term("Far", Sigmoid<T>(p.distance_inflection_cm, p.far_slope))),
             InputVariable(std::string("relationship"), T(0), T(1),  // Eq. 7
                           term("Fam", Gaussian<T>(p.means.familiar, p.relationship_sd)),
                           term("Acq", Gaussian<T>(p.means.acquaintance, p.relationship_sd)),
                           term("Str", Gaussian<T>(p.means.stranger, p.relationship_sd)))),
      outputs(OutputVariable(std::string("area"), p.output_minimum, p.output_maximum,
                             Centroid{},  // Eq. 8
                             term("PA", Gaussian<T>(p.pa.mean, p.pa.standard_deviation)),
                             term("SA", Gaussian<T>(p.sa.mean, p.sa.standard_deviation)),
                             term("FPA", Gaussian<T>(p.fpa.mean, p.fpa.standard_deviation)),
                             term("NPA", Gaussian<T>(p.npa.mean, p.npa.standard_deviation)))
                  .with_resolution(p.resolution)
                  .with_default(p.fallback_output)),
      rules(
          rule(is<gender, M>() && is<distance, Near>() && is<relationship, Fam>(), then<0, NPA>()),
          rule(is<gender, M>() && is<distance, Near>() && is<relationship, Acq>(), then<0, FPA>()),
          rule(is<gender, M>() && is<distance, Near>() && is<relationship, Str>(), then<0, SA>()),
          rule(is<gender, M>() && is<distance, Far>() && is<relationship, Fam>(), then<0, NPA>()),
          rule(is<gender, M>() && is<distance, Far>() && is<relationship, Acq>(), then<0, FPA>()),
          rule(is<gender, M>() && is<distance, Far>() && is<relationship, Str>(), then<0, PA>()),
          rule(is<gender, Fe>() && is<distance, Near>() && is<relationship, Fam>(), then<0, FPA>()),
          rule(is<gender, Fe>() && is<distance, Near>() && is<relationship, Acq>(), then<0, SA>()),
          rule(is<gender, Fe>() && is<distance, Near>() && is<relationship, Str>(), then<0, SA>()),
          rule(is<gender, Fe>() && is<distance, Far>() && is<relationship, Fam>(), then<0, FPA>()),
          rule(is<gender, Fe>() && is<distance, Far>() && is<relationship, Acq>(), then<0, PA>()),
          rule(is<gender, Fe>() && is<distance, Far>() && is<relationship, Str>(), then<0, PA>())));
}

}  // namespace detail

/// @brief The paper's fuzzy social-relationship model (Sec. 3.2.1): Mamdani min/min/max with
/// centroid defuzzification, on a compile-time engine (no heap allocation per evaluation).
/// @tparam T scalar type.
///
/// Copyable value; `output` and `sigma_si` are `const` and safe to call from several threads.
template <class T = double>
class RelationshipModel {
 public:
  using Parameters = RelationshipModelParameters<T>;
  using Engine = decltype(detail::make_relationship_engine(std::declval<const Parameters&>()));

  /// @brief The paper's initial estimate (means 0, 0.5, 1) and printed terms.
  RelationshipModel() : RelationshipModel(Parameters{}) {}
  /// @brief Validates `parameters`; throws `std::invalid_argument` naming the bad parameter.
  explicit RelationshipModel(const Parameters& parameters)
      : parameters_((detail::validate(parameters), parameters)),
        engine_(detail::make_relationship_engine(parameters_)) {}

  /// @brief The fuzzy output (the social-area spread in the output universe, default [0, 0.06]).
  /// @param g gender (Eq. 5); @param distance_cm relative distance r_r [cm] (Eq. 6);
  /// @param relationship relationship degree r_i, nominally in [0, 1] (Eq. 7).
  /// @return centroid of the Table 1 rule outputs; `fallback_output` when no rule fires.
  T output(Gender g, T distance_cm, T relationship) const {
    return engine_.evaluate({gender_input(g), distance_cm, relationship})[0];
  }
  /// @brief σ_si [m] = output_to_metres × output() (docs/model.md, "Units").
  T sigma_si(Gender g, T distance_cm, T relationship) const {
    return parameters_.output_to_metres * output(g, distance_cm, relationship);
  }
  /// @brief Each of the 12 Table 1 rules' firing strength for these inputs (rule order as in Table
  /// 1: M Near Fam/Acq/Str, M Far …, Fe Near …, Fe Far …).
  typename Engine::Strengths rule_strengths(Gender g, T distance_cm, T relationship) const {
    typename Engine::Strengths s;
    engine_.evaluate({gender_input(g), distance_cm, relationship}, s);
    return s;
  }
  /// @brief The rule strengths `with_means(means).rule_strengths(g, distance_cm, relationship)`
  /// gives, without building a model: only the three relationship Gaussians (Eq. 7) depend on the
  /// means, so they alone are evaluated with `means`, the other terms and the rules are this
  /// engine's.
  /// @throws std::invalid_argument for means outside [0, 1], as `with_means`.
  typename Engine::Strengths rule_strengths(Gender g, T distance_cm, T relationship,
                                            const RelationshipMeans<T>& means) const {
    detail::validate_means(means);
    return strengths_with(person_memberships(g, distance_cm),
                          relationship_membership(means.familiar, relationship),
                          relationship_membership(means.acquaintance, relationship),
                          relationship_membership(means.stranger, relationship));
  }
  /// @brief σ_si [m] for given rule strengths (from either `rule_strengths`).
  T sigma_si_of(const typename Engine::Strengths& strengths) const {
    return parameters_.output_to_metres * engine_.outputs_of(strengths)[0];
  }
  /// @brief σ_si [m] with other means: `with_means(means).sigma_si(g, distance_cm, relationship)`,
  /// bit for bit, at the cost of one inference instead of a model build (what a learner asks for
  /// every means state it considers).
  /// @throws std::invalid_argument for means outside [0, 1], as `with_means`.
  T sigma_si(Gender g, T distance_cm, T relationship, const RelationshipMeans<T>& means) const {
    return sigma_si_of(rule_strengths(g, distance_cm, relationship, means));
  }
  /// @brief σ_si [m] of one person for each of `means`: `sigma_si(g, distance_cm, relationship,
  /// means[k])` bit for bit, with the gender and distance terms evaluated once and each
  /// relationship Gaussian once per distinct mean value (a learner's grid of means has few).
  /// @throws std::invalid_argument for means outside [0, 1], as `with_means`.
  std::vector<T> sigma_si_for_each(Gender g, T distance_cm, T relationship,
                                   const std::vector<RelationshipMeans<T>>& means) const {
    return sigma_si_for_each(person_terms(g, distance_cm), relationship, means);
  }
  /// @brief The memberships of the gender and distance terms (Eq. 5, 6) as the rules see them:
  /// the relationship terms 0, and a term below the engine's firing tolerance (1e-6) 0 too. A
  /// rule's strength is its weight (1) times a t-norm of its terms, so at most its smallest term:
  /// such a term fires no rule whatever its value. σ_si is a function of these terms, r_i and the
  /// means, so two observations with equal terms give the same σ_si for every means, bit for bit.
  /// Eq. 6's sigmoids make that common: in double precision Near is 1 and Far below the tolerance
  /// for r_r < 195 cm, the other way round above 405 cm (at the default slopes and inflection).
  typename Engine::Memberships person_terms(Gender g, T distance_cm) const {
    typename Engine::Memberships mu = person_memberships(g, distance_cm);
    for (std::size_t k = 0; k < Engine::membership_offset(2); ++k)
      if (mu[k] < fuzzy::tolerance<T>()) mu[k] = T(0);
    return mu;
  }
  /// @brief `sigma_si_for_each` for the person's terms `person` (from `person_terms`).
  /// @throws std::invalid_argument for means outside [0, 1], as `with_means`.
  std::vector<T> sigma_si_for_each(const typename Engine::Memberships& person, T relationship,
                                   const std::vector<RelationshipMeans<T>>& means) const {
    std::vector<T> values;  // the distinct mean values, and each means' three by number
    std::vector<std::array<std::size_t, 3>> index;
    index.reserve(means.size());
    const auto number = [&](T v) {
      for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] == v) return i;
      values.push_back(v);
      return values.size() - 1;
    };
    for (const RelationshipMeans<T>& m : means) {
      detail::validate_means(m);
      index.push_back({number(m.familiar), number(m.acquaintance), number(m.stranger)});
    }
    std::vector<T> sigma;
    std::vector<std::uint32_t> class_of;
    sigma_si_classes(person, relationship, values, index, sigma, class_of);
    std::vector<T> each(means.size());
    for (std::size_t k = 0; k < means.size(); ++k) each[k] = sigma[class_of[k]];
    return each;
  }
  /// @brief The degrees of the output's terms that fix its aggregate (Engine::term_degrees).
  using TermDegrees = typename Engine::template TermDegrees<0>;

 private:
  // The person's terms that the rules see (the gender and distance memberships).
  static constexpr std::size_t person_entries = Engine::membership_offset(2);
  // by_classes' key to a partition: for each person term, how many of the numbers that decide
  // the classes lie below it and how many equal it; the order of each pair of terms; r_i's bits
  // (which fix g).
  using TermsOrder = std::array<std::uint64_t, person_entries + 2>;

 public:
  /// @brief σ_si already inferred, by the degrees of the output's terms: a cache that
  /// `sigma_si_classes` reads and extends, so that a person seen again (a walker whose distance
  /// terms change at every step, whose other degrees do not) costs few inferences. It holds at
  /// most `capacity` values (then starts again) and belongs to one model: a model of other
  /// parameters clears it before use.
  ///
  /// It also keeps how means fell into classes (at most `partition_capacity` means in all, then
  /// it starts again), by the order of the person's terms among the numbers that decide it: a
  /// person whose terms keep their order (a walker pacing about) has their means' classes found
  /// again from one member each (see by_classes).
  class SigmaMemo {
   public:
    static constexpr std::size_t capacity = 2048;
    static constexpr std::size_t partition_capacity = std::size_t{1} << 16;
    std::size_t size() const { return known_.size(); }
    /// The partitions of means into classes it holds.
    std::size_t partitions() const { return partitions_.size(); }
    void clear() {
      known_.clear();
      clear_partitions();
    }

   private:
    friend class RelationshipModel;
    void clear_partitions() {
      partitions_.clear();
      entries_.clear();
      stored_ = 0;
    }
    struct Partition {
      std::vector<std::uint32_t> class_of;  // as sigma_si_classes writes it
      std::vector<std::uint32_t> first;     // each class's first means
    };
    detail::HashedTable<TermDegrees, T> known_;
    Parameters owner_{};  // the parameters of the model that filled it
    // The means and values the partitions are of, the partitions by TermsOrder, their means in
    // all.
    std::vector<std::array<std::size_t, 3>> index_;
    std::vector<T> values_;
    detail::HashedTable<TermsOrder, std::uint32_t> partitions_;
    std::vector<Partition> entries_;
    std::size_t stored_ = 0;
  };

  /// @brief σ_si [m] of one person for means given by number: means k is (values[index[k][0]],
  /// values[index[k][1]], values[index[k][2]]) (familiar, acquaintance, stranger), e.g. a
  /// learner's grid. Writes one σ_si per class to `sigma` and means k's class to `class_of[k]`:
  /// sigma[class_of[k]] is `sigma_si(g, distance_cm, relationship, means k)` bit for bit. The
  /// means of one class give the same fuzzy aggregate, sample by sample (classes of different
  /// aggregates may still have equal σ_si), and each class costs one inference, unless `memo`
  /// knows it (it learns the others): a grid of 165 means has 9 to 46 classes for one person
  /// (benchmarks/personal.cpp, BM_part_sigma_classes).
  /// @throws std::invalid_argument for a value outside [0, 1] or a number past `values`.
  void sigma_si_classes(const typename Engine::Memberships& person, T relationship,
                        const std::vector<T>& values,
                        const std::vector<std::array<std::size_t, 3>>& index, std::vector<T>& sigma,
                        std::vector<std::uint32_t>& class_of, SigmaMemo* memo = nullptr) const {
    for (const T& v : values) detail::require_in("a means value", v, T(0), T(1));
    for (const std::array<std::size_t, 3>& i : index)
      if (!(i[0] < values.size() && i[1] < values.size() && i[2] < values.size()))
        detail::fail_model("a means index must be below the number of values (" +
                               std::to_string(values.size()) + ")",
                           std::max(i[0], std::max(i[1], i[2])));
    // Eq. 7's Gaussian of each value at r_i (a per-thread array: no allocation once grown).
    thread_local std::vector<T> g;
    g.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      g[i] = relationship_membership(values[i], relationship);
    sigma.clear();
    class_of.clear();
    class_of.reserve(index.size());
    const auto by_engine = [&] {
      for (const std::array<std::size_t, 3>& i : index) {
        class_of.push_back(static_cast<std::uint32_t>(sigma.size()));
        sigma.push_back(sigma_si_of(strengths_with(person, g[i[0]], g[i[1]], g[i[2]])));
      }
    };
    // The engine's own path for scalar types other than the built-in floating-point ones (the
    // classes are found by hashing bits) and for a NaN (not ordered as the classes assume).
    if constexpr (!std::is_floating_point_v<T>) {
      by_engine();
    } else {
      bool finite = proxemics::detail::is_finite(relationship);
      for (const T& v : person) finite = finite && !proxemics::detail::is_nan(v);
      if (finite) {
        if (memo && !detail::same_parameters(memo->owner_, parameters_)) {
          memo->clear();
          memo->owner_ = parameters_;
        }
        by_classes(person, relationship, values, g, index, sigma, class_of, memo);
      } else {
        by_engine();
      }
    }
  }

 private:
  using Degrees = TermDegrees;

  // sigma_si_classes for finite floating-point inputs.
  //
  // Every rule of Table 1 is (gender ∧ distance ∧ one relationship term) under min, weight 1: its
  // strength is min(p_r, G_t), p_r its person part and G_t its relationship term t (Eq. 7). So an
  // output term's degree is max_t min(P[t][k], G_t), P[t][k] the largest fired p_r of the rules of
  // term k and relationship term t (min and max distribute exactly; a rule whose p_r does not fire
  // fires with no G_t). P comes from the engine, one relationship term at 1 and the others at 0.
  // The degrees are then put in a form with the same aggregate (DegreeOrder) and looked up in an
  // open-addressing table.
  //
  // Every comparison made on the way (the engine's min and max and firing test, the rows' min,
  // firing test and cap, the max of three rows, drop_dominated's tests, the classes' equality)
  // is between two numbers of the person's terms (the gender and distance memberships), the
  // relationship Gaussians g, the output terms' peaks and floors, the firing tolerance, 0 and 1.
  // The order of the person's terms among those numbers and among themselves (TermsOrder) fixes
  // every outcome, hence the classes: with a memo that knows a TermsOrder for these means, each
  // class's degrees are computed from its first member alone.
  void by_classes(const typename Engine::Memberships& person, T relationship,
                  const std::vector<T>& values_in, const std::vector<T>& g,
                  const std::vector<std::array<std::size_t, 3>>& index, std::vector<T>& sigma,
                  std::vector<std::uint32_t>& class_of, SigmaMemo* memo) const {
    constexpr std::size_t terms = std::tuple_size_v<Degrees>;
    std::array<Degrees, 3> bound;
    for (std::size_t t = 0; t < 3; ++t) {
      std::array<T, 3> unit{};
      unit[t] = T(1);
      bound[t] =
          engine_.template term_degrees<0>(strengths_with(person, unit[0], unit[1], unit[2]));
    }
    // rows[t · values + v]: the degrees a relationship term t of value g[v] gives, each fired
    // one only, capped at its term's peak (DegreeOrder::cap). A means' degrees are the largest of
    // its three rows, term by term (the firing test and the cap commute with max).
    const std::size_t values = g.size();
    thread_local std::vector<Degrees> rows;  // per thread: no allocation once grown
    rows.resize(3 * values);
    for (std::size_t t = 0; t < 3; ++t)
      for (std::size_t v = 0; v < values; ++v) {
        Degrees& r = rows[t * values + v];
        for (std::size_t k = 0; k < terms; ++k) {
          const T y = bound[t][k] < g[v] ? bound[t][k] : g[v];
          r[k] = fuzzy::detail::fl_gt(y, T(0)) ? y : T(0);
        }
        order_.cap(r);
      }
    // Means i's degrees, in the form with the same aggregate.
    const auto degrees_of = [&](const std::array<std::size_t, 3>& i) {
      const Degrees& a = rows[i[0]];
      const Degrees& b = rows[values + i[1]];
      const Degrees& c = rows[2 * values + i[2]];
      Degrees d;
      for (std::size_t k = 0; k < terms; ++k) {
        const T x = a[k] < b[k] ? b[k] : a[k];
        d[k] = x < c[k] ? c[k] : x;
      }
      order_.drop_dominated(d);
      return d;
    };
    // A new class's σ_si: from the memo, else one inference (which the memo learns).
    const auto add_class = [&](const Degrees& d, std::uint64_t h) {
      const T* remembered = memo ? memo->known_.find(d, h) : nullptr;
      if (remembered) {
        sigma.push_back(*remembered);
        return;
      }
      sigma.push_back(parameters_.output_to_metres * engine_.template output_of_degrees<0>(d));
      if (memo) {
        if (memo->known_.size() >= SigmaMemo::capacity) memo->known_.clear();
        memo->known_.insert(d, h, sigma.back());
      }
    };
    sigma.reserve(64);
    TermsOrder key{};
    std::uint64_t key_hash = 0;
    if (memo) {
      if (memo->index_.size() != index.size() || memo->values_ != values_in ||
          (!index.empty() &&
           std::memcmp(memo->index_.data(), index.data(), index.size() * sizeof(index[0])) != 0)) {
        memo->clear_partitions();
        memo->index_ = index;
        memo->values_ = values_in;
      }
      key = order_of(person, relationship, g);
      key_hash = hash_order(key);
      if (const std::uint32_t* e = memo->partitions_.find(key, key_hash)) {
        const typename SigmaMemo::Partition& p = memo->entries_[*e];
        class_of = p.class_of;
        for (const std::uint32_t first : p.first) {
          const Degrees d = degrees_of(index[first]);
          add_class(d, DegreeOrder::hash(d));
        }
        return;
      }
    }
    thread_local detail::HashedTable<Degrees, std::uint32_t> classes;  // degrees -> class
    thread_local std::vector<std::uint32_t> first;                     // each class's first means
    classes.clear();
    first.clear();
    class_of.resize(index.size());
    std::uint32_t* out = class_of.data();
    for (std::size_t m = 0; m < index.size(); ++m) {
      const Degrees d = degrees_of(index[m]);
      const std::uint64_t h = DegreeOrder::hash(d);
      if (const std::uint32_t* known = classes.find(d, h)) {
        *out++ = *known;
        continue;
      }
      const auto k = static_cast<std::uint32_t>(sigma.size());
      classes.insert(d, h, k);
      *out++ = k;
      first.push_back(static_cast<std::uint32_t>(m));
      add_class(d, h);
    }
    if (memo && index.size() <= SigmaMemo::partition_capacity) {
      if (memo->stored_ + index.size() > SigmaMemo::partition_capacity) memo->clear_partitions();
      memo->partitions_.insert(key, key_hash, static_cast<std::uint32_t>(memo->entries_.size()));
      memo->entries_.push_back({class_of, first});
      memo->stored_ += index.size();
    }
  }

  TermsOrder order_of(const typename Engine::Memberships& person, T relationship,
                      const std::vector<T>& g) const {
    static_assert(person_entries * (person_entries - 1) <= 64, "two bits per pair of terms");
    TermsOrder key{};
    const auto place = [&](T x) {
      std::uint64_t below = 0, equal = 0;
      const auto count = [&](T c) {
        below += c < x ? 1u : 0u;
        equal += c == x ? 1u : 0u;
      };
      for (const T& v : g) count(v);
      for (std::size_t k = 0; k < DegreeOrder::terms; ++k) {
        count(order_.peak[k]);
        count(order_.floor[k]);
      }
      count(fuzzy::tolerance<T>());
      count(T(0));
      count(T(1));
      return below | equal << 32;
    };
    std::uint64_t pairs = 0;
    for (std::size_t i = 0; i < person_entries; ++i) {
      key[i] = place(person[i]);
      for (std::size_t j = i + 1; j < person_entries; ++j)
        pairs = pairs << 2 | (person[i] < person[j] ? 1u : 0u) | (person[j] < person[i] ? 2u : 0u);
    }
    key[person_entries] = pairs;
    std::memcpy(&key[person_entries + 1], &relationship,
                sizeof(T) < sizeof(std::uint64_t) ? sizeof(T) : sizeof(std::uint64_t));
    return key;
  }
  static std::uint64_t hash_order(const TermsOrder& key) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (const std::uint64_t w : key) h = (h ^ w) * 0xBF58476D1CE4E5B9ull;
    return h ^ (h >> 31);
  }

 public:
  /// @brief A copy with new relationship means (what the learner changes).
  RelationshipModel with_means(const RelationshipMeans<T>& means) const {
    Parameters p = parameters_;
    p.means = means;
    return RelationshipModel(p, order_);  // the output terms, so their order, are this model's
  }
  const RelationshipMeans<T>& means() const { return parameters_.means; }
  const Parameters& parameters() const { return parameters_; }
  /// @brief The underlying compile-time engine (inputs gender 0/1, distance [cm], relationship).
  const Engine& engine() const { return engine_; }

 private:
  static T gender_input(Gender g) {
    return g == Gender::male ? T(0) : T(1);
  }  // Eq. 5's M = 0, Fe = 1

  // The memberships of Eq. 5 and 6 (gender, r_r); the relationship terms are left to
  // strengths_with.
  typename Engine::Memberships person_memberships(Gender g, T distance_cm) const {
    typename Engine::Memberships mu{};
    std::get<0>(engine_.inputs())
        .memberships(gender_input(g), mu.data() + Engine::membership_offset(0));
    std::get<1>(engine_.inputs())
        .memberships(distance_cm, mu.data() + Engine::membership_offset(1));
    return mu;
  }
  // Eq. 7's Gaussian of mean `mean` at r_i: the relationship term make_relationship_engine builds.
  T relationship_membership(T mean, T relationship) const {
    return fuzzy::Gaussian<T>(mean, parameters_.relationship_sd)(relationship);
  }
  // The rule strengths with the relationship terms Fam, Acq, Str (input 2) at the given
  // memberships.
  typename Engine::Strengths strengths_with(typename Engine::Memberships mu, T fam, T acq,
                                            T str) const {
    T* rel = mu.data() + Engine::membership_offset(2);
    rel[0] = fam;
    rel[1] = acq;
    rel[2] = str;
    typename Engine::Strengths s;
    engine_.rule_strengths(mu, s);
    return s;
  }

  // When two degree vectors of the output give the same aggregate (min implication, max
  // aggregation), from the output terms' samples.
  struct DegreeOrder {
    static constexpr std::size_t terms = std::tuple_size_v<Degrees>;
    Degrees peak{}, floor{};  // each term's largest and smallest sample
    // The tests drop_dominated makes: term k against term j (bit j of tests[k]) is
    // d_k ≤ min(d_j, limit[k][j]) (limit: +∞ where term k lies below term j, else j's floor). A
    // pair whose limit is below every live degree can never drop k and is left out.
    std::array<unsigned, terms> tests{};
    std::array<std::array<T, terms>, terms> limit{};
    explicit DegreeOrder(const Engine& engine) {
      std::array<std::array<bool, terms>, terms> below{};  // term k ≤ term j everywhere
      const auto& out = std::get<0>(engine.outputs());
      const std::size_t n = out.resolution();
      for (std::size_t k = 0; k < terms; ++k) {
        const T* s = out.samples(k);
        peak[k] = floor[k] = s[0];
        for (std::size_t i = 1; i < n; ++i) {
          if (peak[k] < s[i]) peak[k] = s[i];
          if (s[i] < floor[k]) floor[k] = s[i];
        }
        for (std::size_t j = 0; j < terms; ++j) {
          const T* o = out.samples(j);
          bool all = true;
          for (std::size_t i = 0; i < n && all; ++i) all = s[i] <= o[i];
          below[k][j] = all;
        }
      }
      // A live degree passed fuzzy::detail::fl_gt(y, 0) (so y ≥ the tolerance), then the cap.
      T least_live = fuzzy::tolerance<T>();
      for (std::size_t k = 0; k < terms; ++k)
        if (peak[k] < least_live) least_live = peak[k];
      static_assert(terms <= 8 * sizeof(unsigned), "one bit per term");
      for (std::size_t k = 0; k < terms; ++k)
        for (std::size_t j = 0; j < terms; ++j) {
          if (j == k || (!below[k][j] && floor[j] < least_live)) continue;
          tests[k] |= 1u << j;
          limit[k][j] = below[k][j] ? std::numeric_limits<T>::infinity() : floor[j];
        }
    }
    // A degree vector with the same aggregate: min(d, s_i) = s_i for every sample when d ≥ the
    // term's peak, so d is capped there (cap); a term whose min(d_k, s_k) is at most another live
    // term's at every sample adds nothing to the max, so it is dropped (one at a time, each
    // with a live term above it: what is dropped stays below what is left; drop_dominated).
    void cap(Degrees& d) const {
      for (std::size_t k = 0; k < terms; ++k)
        if (peak[k] < d[k]) d[k] = peak[k];
    }
    // Term k is dropped when some live term j has d_k ≤ d_j and either k lies below j or d_k ≤
    // j's floor (then min(d_k, s_k) ≤ d_k ≤ min(d_j, s_j) at every sample).
    void drop_dominated(Degrees& d) const {
      for (std::size_t k = 0; k < terms; ++k) {
        if (!(d[k] > T(0))) continue;
        for (std::size_t j = 0; j < terms; ++j) {
          if (!(tests[k] >> j & 1u)) continue;
          const T dj = d[j], lim = limit[k][j];
          if (dj > T(0) && d[k] <= (dj < lim ? dj : lim)) {
            d[k] = T(0);
            break;
          }
        }
      }
    }
    // The bits of each degree times its own odd constant, summed (independent products), mixed.
    static std::uint64_t hash(const Degrees& d) {
      constexpr std::uint64_t odd[4] = {0x9E3779B97F4A7C15ull, 0xBF58476D1CE4E5B9ull,
                                        0x94D049BB133111EBull, 0xD6E8FEB86659FD93ull};
      std::uint64_t h = 0;
      for (std::size_t k = 0; k < terms; ++k) {
        std::uint64_t b = 0;
        std::memcpy(&b, &d[k], sizeof(T) < sizeof(b) ? sizeof(T) : sizeof(b));
        h += b * (odd[k % 4] + 2 * (k / 4));
      }
      return h ^ (h >> 31);
    }
  };

  RelationshipModel(const Parameters& parameters, const DegreeOrder& order)
      : parameters_((detail::validate(parameters), parameters)),
        engine_(detail::make_relationship_engine(parameters_)),
        order_(order) {}

  Parameters parameters_;
  Engine engine_;
  DegreeOrder order_{engine_};
};

using RelationshipModeld = RelationshipModel<double>;

}  // namespace proxemics::social
