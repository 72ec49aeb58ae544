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

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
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
void require_in(const char* name, T value, T lo, T hi) {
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
void validate(const RelationshipModelParameters<T>& p) {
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
    const typename Engine::Memberships& mu = person;
    std::vector<std::pair<T, T>> seen;  // (mean, its Gaussian at r_i)
    const auto membership = [&](const char* name, T mean) {
      for (const auto& [m, v] : seen)
        if (m == mean) return v;
      detail::require_in(name, mean, T(0), T(1));  // as validate_means (a value seen has passed)
      seen.emplace_back(mean, relationship_membership(mean, relationship));
      return seen.back().second;
    };
    std::vector<T> sigma;
    sigma.reserve(means.size());
    for (const RelationshipMeans<T>& m : means) {
      const T fam = membership("means.familiar", m.familiar);
      const T acq = membership("means.acquaintance", m.acquaintance);
      const T str = membership("means.stranger", m.stranger);
      sigma.push_back(sigma_si_of(strengths_with(mu, fam, acq, str)));
    }
    return sigma;
  }
  /// @brief A copy with new relationship means (what the learner changes).
  RelationshipModel with_means(const RelationshipMeans<T>& means) const {
    Parameters p = parameters_;
    p.means = means;
    return RelationshipModel(p);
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

  Parameters parameters_;
  Engine engine_;
};

using RelationshipModeld = RelationshipModel<double>;

}  // namespace proxemics::social
