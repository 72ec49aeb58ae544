#pragma once
/// @file
/// @brief A Mamdani engine whose variables, terms, norms and rules are types known at compile time,
/// so that the compiler sees the whole system: no virtual call, no heap allocation per evaluation.
///
/// Inference, per evaluation (fuzzylite 6 semantics, activation General):
/// 1. every input term's membership is computed once (inputs are not bounded to their ranges);
/// 2. each rule's strength = weight × antecedent, `and` = conjunction, `or` = disjunction, hedges
///    on the propositions; a rule fires when its strength exceeds 0 by more than fuzzylite's 1e-6;
/// 3. each fired consequent adds implication(term, strength) to its output's aggregate, combined by
///    the aggregation s-norm; the output terms are sampled once, at construction, at the
///    defuzzifier's `resolution` midpoints, so an evaluation only combines arrays of samples;
/// 4. the aggregate is defuzzified from its samples; an output with no fired rule, or whose
///    defuzzified value is NaN, gets its default value (NaN unless set).
///
/// Example (the rule "if distance is Near and relationship is very Fam then area is NPA with 0.5"):
///
///     using namespace proxemics::fuzzy;
///     StaticEngine engine(
///         inputs(InputVariable("distance", 0.0, 1000.0, term("Near", Sigmoid<>(300, -0.35)),
///                              term("Far", Sigmoid<>(300, 0.35))),
///                InputVariable("relationship", 0.0, 1.0, term("Fam", Gaussian<>(0, 0.15)))),
///         outputs(OutputVariable("area", 0.0, 0.06, Centroid{},
///                                term("NPA", Gaussian<>(0.0035, 0.065)))),
///         rules(rule(is<0, 0>() && very(is<1, 0>()), then<0, 0>()).with(0.5)));
///     std::array<double, 1> area = engine.evaluate({250.0, 0.1});
///
/// The norms are template parameters: `StaticEngine<Norms<Minimum, Maximum, Minimum, Maximum>,
/// ...>` (conjunction, disjunction, implication, aggregation), deduced as Mamdani min/max/min/max
/// unless given via `make_static_engine<Norms<...>>(...)`.
///
/// Thread safety: `evaluate` is `const` and touches only the stack; one engine may be shared by
/// several threads.

#include <proxemics/fuzzy/defuzzifiers.hpp>
#include <proxemics/fuzzy/detail/scalar.hpp>
#include <proxemics/fuzzy/hedges.hpp>
#include <proxemics/fuzzy/membership.hpp>
#include <proxemics/fuzzy/norms.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::fuzzy {

/// @brief Largest resolution of a StaticEngine output (its aggregate lives on the stack).
inline constexpr std::size_t static_engine_max_resolution = 1024;

namespace detail {
/// Checks a variable's name, range and term names: one function per scalar type, not one per
/// variable type (StaticEngine's variables differ in their terms alone).
template <class T>
[[gnu::cold]] void validate_variable(const char* kind, const std::string& name, T minimum,
                                     T maximum, const std::string* names, std::size_t count) {
  const std::string where = std::string(kind) + " '" + name + "'";
  if (name.empty()) fail_message(kind, "the name must not be empty");
  if (!is_finite(minimum) || !is_finite(maximum) || !(minimum < maximum))
    fail(where, "range minimum must be < maximum (" + format_value(maximum) + "), both finite",
         minimum);
  for (std::size_t i = 0; i < count; ++i) {
    if (names[i].empty()) fail_message(where, "term " + std::to_string(i) + " has an empty name");
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j]) fail_message(where, "duplicate term name '" + names[i] + "'");
  }
}

/// Throws for the first name of `names[0 .. count)` that repeats an earlier one.
inline void require_distinct_variables(const std::string* const* names, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (*names[i] == *names[j])
        fail_message("StaticEngine", "duplicate variable name '" + *names[i] + "'");
}
}  // namespace detail

/// @brief A membership function with its linguistic name (e.g. "Near").
template <class F>
struct NamedTerm {
  std::string name;
  F function;
};

/// @brief Names a membership function: `term("Near", Sigmoid<>(300, -0.35))`.
template <class F>
NamedTerm<F> term(std::string name, F function) {
  return NamedTerm<F>{std::move(name), std::move(function)};
}
/// @brief The same for a name given as a C string, built in place (one string, not two).
template <class F>
NamedTerm<F> term(const char* name, F function) {
  return NamedTerm<F>{std::string(name), std::move(function)};
}

/// @brief An input linguistic variable: a name, a range and named terms (any MembershipFunction).
template <class T, class... Terms>
class InputVariable {
  static_assert(sizeof...(Terms) > 0, "proxemics::fuzzy::InputVariable needs at least one term");
  static_assert((is_membership_function_v<Terms, T> && ...),
                "proxemics::fuzzy::InputVariable: every term must be a membership function with "
                "`T operator()(T x) const` (see docs/concepts.md, \"Membership function\")");

 public:
  using scalar_type = T;
  static constexpr std::size_t term_count = sizeof...(Terms);

  /// @pre minimum < maximum (both finite); distinct, non-empty term names.
  InputVariable(std::string name, T minimum, T maximum, NamedTerm<Terms>... terms)
      : name_(std::move(name)),
        minimum_(minimum),
        maximum_(maximum),
        terms_(std::move(terms.function)...),
        term_names_{std::move(terms.name)...} {
    detail::validate_variable("InputVariable", name_, minimum_, maximum_, term_names_.data(),
                              term_count);
  }
  const std::string& name() const { return name_; }
  T minimum() const { return minimum_; }
  T maximum() const { return maximum_; }
  const std::tuple<Terms...>& terms() const { return terms_; }
  const std::array<std::string, term_count>& term_names() const { return term_names_; }

  /// @brief Writes the membership of `x` in every term to `out[0 .. term_count)`.
  void memberships(T x, T* out) const { fill(x, out, std::index_sequence_for<Terms...>{}); }

 private:
  template <std::size_t... K>
  void fill(T x, T* out, std::index_sequence<K...>) const {
    ((out[K] = static_cast<T>(std::get<K>(terms_)(x))), ...);
  }
  std::string name_;
  T minimum_, maximum_;
  std::tuple<Terms...> terms_;
  std::array<std::string, term_count> term_names_;
};

template <class T, class... Terms>
InputVariable(std::string, T, T, NamedTerm<Terms>...) -> InputVariable<T, Terms...>;

/// @brief An output linguistic variable of a Mamdani engine: a name, a range, an integral
/// defuzzifier with its resolution, a default value and named terms.
template <class T, class Defuzzifier, class... Terms>
class OutputVariable {
  static_assert(sizeof...(Terms) > 0, "proxemics::fuzzy::OutputVariable needs at least one term");
  static_assert(
      is_integral_defuzzifier_v<Defuzzifier, T>,
      "proxemics::fuzzy::OutputVariable: the defuzzifier needs `T from_samples(const T* mu, "
      "std::size_t resolution, T minimum, T maximum) const` (see docs/concepts.md, "
      "\"Defuzzifier\")");
  static_assert((is_membership_function_v<Terms, T> && ...),
                "proxemics::fuzzy::OutputVariable: every term must be a membership function with "
                "`T operator()(T x) const` (see docs/concepts.md, \"Membership function\")");

 public:
  using scalar_type = T;
  using defuzzifier_type = Defuzzifier;
  static constexpr std::size_t term_count = sizeof...(Terms);

  /// @pre minimum < maximum (both finite); distinct, non-empty term names.
  OutputVariable(std::string name, T minimum, T maximum, Defuzzifier defuzzifier,
                 NamedTerm<Terms>... terms)
      : name_(std::move(name)),
        minimum_(minimum),
        maximum_(maximum),
        defuzzifier_(defuzzifier),
        terms_(std::move(terms.function)...),
        term_names_{std::move(terms.name)...} {
    detail::validate_variable("OutputVariable", name_, minimum_, maximum_, term_names_.data(),
                              term_count);
    resample();
  }
  /// @brief A copy with `resolution` samples (default 100).
  /// @pre 1 ≤ resolution ≤ static_engine_max_resolution.
  OutputVariable with_resolution(std::size_t resolution) const {
    if (resolution < 1 || resolution > static_engine_max_resolution)
      detail::fail(
          "OutputVariable '" + name_ + "'",
          "resolution must be in [1, " + std::to_string(static_engine_max_resolution) + "]",
          resolution);
    OutputVariable copy = *this;
    copy.resolution_ = resolution;
    copy.resample();
    return copy;
  }
  /// @brief A copy whose value is `value` when no rule fires (or the defuzzified value is NaN).
  OutputVariable with_default(T value) const {
    OutputVariable copy = *this;
    copy.default_ = value;
    return copy;
  }
  const std::string& name() const { return name_; }
  T minimum() const { return minimum_; }
  T maximum() const { return maximum_; }
  std::size_t resolution() const { return resolution_; }
  T default_value() const { return default_; }
  const Defuzzifier& defuzzifier() const { return defuzzifier_; }
  const std::tuple<Terms...>& terms() const { return terms_; }
  const std::array<std::string, term_count>& term_names() const { return term_names_; }
  /// @brief Samples of term `k` at the resolution midpoints (resolution values).
  const T* samples(std::size_t k) const { return samples_.data() + k * resolution_; }

 private:
  void resample() {
    samples_.assign(term_count * resolution_, T(0));
    resample_terms(std::index_sequence_for<Terms...>{});
  }
  template <std::size_t... K>
  void resample_terms(std::index_sequence<K...>) {
    (sample_term(std::get<K>(terms_), samples_.data() + K * resolution_), ...);
  }
  template <class F>
  void sample_term(const F& f, T* out) const {
    for (std::size_t i = 0; i < resolution_; ++i)
      out[i] = static_cast<T>(f(sample_point(minimum_, maximum_, resolution_, i)));
  }
  std::string name_;
  T minimum_, maximum_;
  Defuzzifier defuzzifier_;
  std::tuple<Terms...> terms_;
  std::array<std::string, term_count> term_names_;
  std::size_t resolution_ = default_resolution;
  T default_ = detail::quiet_nan<T>();
  std::vector<T> samples_;  // term_count × resolution_, computed once
};

template <class T, class D, class... Terms>
OutputVariable(std::string, T, T, D, NamedTerm<Terms>...) -> OutputVariable<T, D, Terms...>;

// ------------------------------------------------------------------------------- rule expressions

/// @brief Base of the rule expressions (Is, IsAny, Hedged, AndExpr, OrExpr): what lets `&&`, `||`
/// and the hedges take them, and nothing else.
struct ExpressionTag {};
namespace detail {
template <class E>
inline constexpr bool is_expression_v = std::is_base_of_v<ExpressionTag, E>;
}  // namespace detail

/// @brief The proposition "input `Input` is term `Term`" (indices in declaration order).
template <std::size_t Input, std::size_t Term>
struct Is : ExpressionTag {
  template <class Ctx>
  static auto eval(const Ctx& c) {
    return c.membership(Input, Term);
  }
  template <class Engine>
  static constexpr void check() {
    Engine::template check_proposition<Input, Term>();
  }
};

/// @brief "input `Input` is any": 1 whatever the input value.
template <std::size_t Input>
struct IsAny : ExpressionTag {
  template <class Ctx>
  static auto eval(const Ctx& /*context*/) {
    using T = typename Ctx::scalar_type;
    return T(1);
  }
  template <class Engine>
  static constexpr void check() {
    Engine::template check_proposition<Input, 0>();
  }
};

/// @brief A hedge applied to an expression.
template <class Hedge, class E>
struct Hedged : ExpressionTag {
  template <class Ctx>
  static auto eval(const Ctx& c) {
    return Hedge{}(E::eval(c));
  }
  template <class Engine>
  static constexpr void check() {
    E::template check<Engine>();
  }
};

/// @brief Conjunction of two expressions (the engine's t-norm).
template <class L, class R>
struct AndExpr : ExpressionTag {
  template <class Ctx>
  static auto eval(const Ctx& c) {
    return c.conjunction(L::eval(c), R::eval(c));
  }
  template <class Engine>
  static constexpr void check() {
    L::template check<Engine>();
    R::template check<Engine>();
  }
};

/// @brief Disjunction of two expressions (the engine's s-norm).
template <class L, class R>
struct OrExpr : ExpressionTag {
  template <class Ctx>
  static auto eval(const Ctx& c) {
    return c.disjunction(L::eval(c), R::eval(c));
  }
  template <class Engine>
  static constexpr void check() {
    L::template check<Engine>();
    R::template check<Engine>();
  }
};

/// @brief `is<I, K>()`: input I is its term K.
template <std::size_t Input, std::size_t Term>
constexpr Is<Input, Term> is() {
  return {};
}
/// @brief `is_any<I>()`: input I is any.
template <std::size_t Input>
constexpr IsAny<Input> is_any() {
  return {};
}
template <class L, class R,
          class = std::enable_if_t<detail::is_expression_v<L> && detail::is_expression_v<R>>>
constexpr AndExpr<L, R> operator&&(L, R) {
  return {};
}
template <class L, class R,
          class = std::enable_if_t<detail::is_expression_v<L> && detail::is_expression_v<R>>>
constexpr OrExpr<L, R> operator||(L, R) {
  return {};
}
/// @brief not: 1 − μ.
template <class E, class = std::enable_if_t<detail::is_expression_v<E>>>
constexpr Hedged<Not, E> operator!(E) {
  return {};
}
template <class E>
constexpr Hedged<Very, E> very(E) {
  return {};
}
template <class E>
constexpr Hedged<Somewhat, E> somewhat(E) {
  return {};
}
template <class E>
constexpr Hedged<Extremely, E> extremely(E) {
  return {};
}
template <class E>
constexpr Hedged<Seldom, E> seldom(E) {
  return {};
}

/// @brief The consequent "output `Output` is term `Term`".
template <std::size_t Output, std::size_t Term>
struct Then {
  static constexpr std::size_t output = Output;
  static constexpr std::size_t term = Term;
};
template <std::size_t Output, std::size_t Term>
constexpr Then<Output, Term> then() {
  return {};
}

/// @brief A rule: antecedent expression, one or more consequents, a weight in [0, 1].
template <class Antecedent, class... Consequents>
class Rule {
  static_assert(detail::is_expression_v<Antecedent>,
                "proxemics::fuzzy::rule: the antecedent must be built from is<I, K>(), "
                "is_any<I>(), hedges, !, && and ||");
  static_assert(sizeof...(Consequents) > 0,
                "proxemics::fuzzy::rule needs at least one consequent then<O, K>()");

 public:
  using antecedent_type = Antecedent;
  using consequents = std::tuple<Consequents...>;
  /// @brief A copy with weight `w`. @pre 0 ≤ w ≤ 1.
  Rule with(double w) const {
    if (!(w >= 0.0 && w <= 1.0)) detail::fail("Rule", "weight must be in [0, 1]", w);
    Rule copy = *this;
    copy.weight_ = w;
    return copy;
  }
  double weight() const { return weight_; }

 private:
  double weight_ = 1.0;
};

/// @brief `rule(antecedent, then<O, K>()...)`.
template <class Antecedent, class... Consequents>
Rule<Antecedent, Consequents...> rule(Antecedent, Consequents...) {
  return {};
}

/// @brief Groups input variables, output variables or rules for StaticEngine.
template <class... Xs>
std::tuple<Xs...> inputs(Xs... xs) {
  return std::tuple<Xs...>(std::move(xs)...);
}
template <class... Xs>
std::tuple<Xs...> outputs(Xs... xs) {
  return std::tuple<Xs...>(std::move(xs)...);
}
template <class... Xs>
std::tuple<Xs...> rules(Xs... xs) {
  return std::tuple<Xs...>(std::move(xs)...);
}

/// @brief The four norms of a rule block: conjunction and implication are t-norms, disjunction and
/// aggregation s-norms.
template <class Conjunction = Minimum, class Disjunction = Maximum, class Implication = Minimum,
          class Aggregation = Maximum>
struct Norms {
  using conjunction = Conjunction;
  using disjunction = Disjunction;
  using implication = Implication;
  using aggregation = Aggregation;
};

/// @brief Mamdani's choice (and the paper's): min, max, min, max.
using MamdaniNorms = Norms<>;

namespace detail {
/// Plain min/max for the inner loops (the samples and fired degrees are never NaN, so fuzzylite's
/// NaN handling is not needed there, and the branch-free form vectorizes).
template <class N>
struct Kernel {
  using type = N;
};
struct FastMin {
  template <class T>
  T operator()(T a, T b) const {
    return b < a ? b : a;
  }
};
struct FastMax {
  template <class T>
  T operator()(T a, T b) const {
    return a < b ? b : a;
  }
};
template <>
struct Kernel<Minimum> {
  using type = FastMin;
};
template <>
struct Kernel<Maximum> {
  using type = FastMax;
};
/// Aggregation Maximum over implication Minimum or AlgebraicProduct commutes with merging the
/// degrees of rules that share a consequent term: max_r min(s, d_r) = min(s, max_r d_r) exactly
/// (min/max pick one of their arguments; a product by s ≥ 0 is monotone under rounding). One pass
/// per term then replaces one pass per rule.
template <class Implication, class Aggregation>
inline constexpr bool merges_degrees_v = std::is_same_v<Aggregation, Maximum> &&
                                         (std::is_same_v<Implication, Minimum> ||
                                          std::is_same_v<Implication, AlgebraicProduct>);

template <class Tuple>
struct TermCounts;
template <class... Vs>
struct TermCounts<std::tuple<Vs...>> {
  static constexpr std::array<std::size_t, sizeof...(Vs)> counts{Vs::term_count...};
  static constexpr std::size_t total = (std::size_t{0} + ... + Vs::term_count);
  static constexpr std::array<std::size_t, sizeof...(Vs)> offsets() {
    std::array<std::size_t, sizeof...(Vs)> o{};
    std::size_t acc = 0;
    for (std::size_t i = 0; i < sizeof...(Vs); ++i) {
      o[i] = acc;
      acc += counts[i];
    }
    return o;
  }
};
}  // namespace detail

/// @brief The compile-time Mamdani engine.
/// @tparam T scalar; @tparam NormSet a `Norms<...>`; @tparam Inputs, Outputs, Rules tuples of
/// InputVariable, OutputVariable and Rule.
template <class T, class NormSet, class Inputs, class Outputs, class Rules>
class StaticEngine;

template <class T, class NormSet, class... Ins, class... Outs, class... Rs>
class StaticEngine<T, NormSet, std::tuple<Ins...>, std::tuple<Outs...>, std::tuple<Rs...>> {
  using Conjunction = typename NormSet::conjunction;
  using Disjunction = typename NormSet::disjunction;
  using Implication = typename NormSet::implication;
  using Aggregation = typename NormSet::aggregation;
  static_assert(is_tnorm_v<Conjunction, T>,
                "proxemics::fuzzy::StaticEngine: the conjunction must be a t-norm `T operator()(T "
                "a, T b) const` "
                "(see docs/concepts.md, \"Norm (t-norm, s-norm)\")");
  static_assert(is_snorm_v<Disjunction, T>,
                "proxemics::fuzzy::StaticEngine: the disjunction must be an s-norm `T operator()(T "
                "a, T b) const` "
                "(see docs/concepts.md, \"Norm (t-norm, s-norm)\")");
  static_assert(is_tnorm_v<Implication, T>,
                "proxemics::fuzzy::StaticEngine: the implication must be a t-norm `T operator()(T "
                "a, T b) const` "
                "(see docs/concepts.md, \"Norm (t-norm, s-norm)\")");
  static_assert(is_snorm_v<Aggregation, T>,
                "proxemics::fuzzy::StaticEngine: the aggregation must be an s-norm `T operator()(T "
                "a, T b) const` "
                "(see docs/concepts.md, \"Norm (t-norm, s-norm)\")");
  static_assert(sizeof...(Ins) > 0 && sizeof...(Outs) > 0,
                "proxemics::fuzzy::StaticEngine needs inputs and outputs");
  static_assert((std::is_same_v<typename Ins::scalar_type, T> && ...) &&
                    (std::is_same_v<typename Outs::scalar_type, T> && ...),
                "proxemics::fuzzy::StaticEngine: every variable must use the engine's scalar type");

  using InputCounts = detail::TermCounts<std::tuple<Ins...>>;
  using OutputCounts = detail::TermCounts<std::tuple<Outs...>>;

 public:
  using scalar_type = T;
  static constexpr std::size_t input_count = sizeof...(Ins);
  static constexpr std::size_t output_count = sizeof...(Outs);
  static constexpr std::size_t rule_count = sizeof...(Rs);
  using InputRow = std::array<T, input_count>;
  using OutputRow = std::array<T, output_count>;
  using Strengths = std::array<T, rule_count>;

  /// Compile-time check of a proposition's indices (used by the rule expressions).
  template <std::size_t Input, std::size_t Term>
  static constexpr void check_proposition() {
    static_assert(
        Input < input_count,
        "proxemics::fuzzy::StaticEngine: a rule names an input index >= the number of inputs");
    if constexpr (Input < input_count) {
      static_assert(Term < InputCounts::counts[Input],
                    "proxemics::fuzzy::StaticEngine: a rule names a term index >= that input's "
                    "number of terms");
    }
  }

  /// @pre distinct variable names; indices in rules valid (checked at compile time).
  StaticEngine(std::tuple<Ins...> input_variables, std::tuple<Outs...> output_variables,
               std::tuple<Rs...> rule_set)
      : inputs_(std::move(input_variables)),
        outputs_(std::move(output_variables)),
        weights_(weights_of(rule_set, std::index_sequence_for<Rs...>{})) {
    static_assert(rules_checked());
    const std::array<const std::string*, input_count + output_count> names =
        variable_names(std::index_sequence_for<Ins...>{}, std::index_sequence_for<Outs...>{});
    detail::require_distinct_variables(names.data(), names.size());
  }

  /// @brief Evaluates the engine on one row of input values (one per input, declaration order).
  OutputRow evaluate(const InputRow& x) const {
    Strengths s;
    return evaluate(x, s);
  }
  /// @brief Evaluates and writes each rule's strength (weight × antecedent; < 1e-6 means it did not
  /// fire).
  OutputRow evaluate(const InputRow& x, Strengths& strengths) const {
    Memberships mu;
    fill_memberships(x, mu, std::index_sequence_for<Ins...>{});
    rule_strengths(mu, strengths);
    return outputs_of(strengths);
  }

  /// @brief Every input term's membership, input by input in declaration order (step 1 above);
  /// input i's terms start at `membership_offset(i)`.
  using Memberships = std::array<T, InputCounts::total>;
  /// @brief Where input `input`'s terms start in Memberships.
  static constexpr std::size_t membership_offset(std::size_t input) {
    return input_offsets.at(input);
  }
  /// @brief Step 2 alone: each rule's strength from given memberships, so that a caller who
  /// changes one input's terms (e.g. a learner moving a term's mean) need not rebuild the engine.
  void rule_strengths(const Memberships& mu, Strengths& strengths) const {
    fill_strengths(Context{mu}, strengths, std::index_sequence_for<Rs...>{});
  }
  /// @brief Steps 3–4 alone: the outputs for given rule strengths (`evaluate` is
  /// `outputs_of` of its strengths).
  OutputRow outputs_of(const Strengths& strengths) const {
    OutputRow out;
    fill_outputs(strengths, out, std::index_sequence_for<Outs...>{});
    return out;
  }
  /// @brief One degree per term of output `O`.
  template <std::size_t O>
  using TermDegrees = std::array<T, std::tuple_element_t<O, std::tuple<Outs...>>::term_count>;
  /// @brief Step 3's degrees of output `O`'s terms: each term's largest fired strength, 0 for a
  /// term no rule fired. Only for the norms that merge degrees (aggregation Maximum, implication
  /// Minimum or AlgebraicProduct), where they fix the output: `outputs_of(s)[O]` is
  /// `output_of_degrees<O>(term_degrees<O>(s))`, bit for bit.
  template <std::size_t O>
  TermDegrees<O> term_degrees(const Strengths& s) const {
    static_assert(detail::merges_degrees_v<Implication, Aggregation>,
                  "proxemics::fuzzy::StaticEngine::term_degrees needs aggregation Maximum over "
                  "implication Minimum or AlgebraicProduct");
    TermDegrees<O> degree{};
    for_fired_consequents<O>(s, [&](std::size_t k, T d) {
      if (degree[k] < d) degree[k] = d;
    });
    return degree;
  }
  /// @brief Step 3's aggregate and step 4 of output `O` from its terms' degrees (`term_degrees`);
  /// the output's default when no degree is above 0.
  template <std::size_t O>
  T output_of_degrees(const TermDegrees<O>& degree) const {
    static_assert(detail::merges_degrees_v<Implication, Aggregation>,
                  "proxemics::fuzzy::StaticEngine::output_of_degrees needs aggregation Maximum "
                  "over implication Minimum or AlgebraicProduct");
    const auto& var = std::get<O>(outputs_);
    using Impl = typename detail::Kernel<Implication>::type;
    using Agg = typename detail::Kernel<Aggregation>::type;
    const std::size_t n = var.resolution();
    std::array<T, static_engine_max_resolution> agg;
    for (std::size_t i = 0; i < n; ++i) agg[i] = T(0);
    bool any = false;
    for (std::size_t k = 0; k < degree.size(); ++k) {
      if (!(degree[k] > T(0))) continue;
      any = true;
      const T d = degree[k];
      const T* samples = var.samples(k);
      for (std::size_t i = 0; i < n; ++i) agg[i] = Agg{}(agg[i], Impl{}(samples[i], d));
    }
    if (!any) return var.default_value();
    return defuzzified(var, agg.data());
  }

  /// @brief Evaluates every row of `rows` (one column per input); returns one column per output.
  template <class Derived>
  Eigen::Matrix<T, Eigen::Dynamic, static_cast<int>(output_count)> evaluate_rows(
      const Eigen::MatrixBase<Derived>& rows) const {
    if (rows.cols() != static_cast<Eigen::Index>(input_count))
      detail::fail("StaticEngine::evaluate_rows",
                   "rows must have one column per input (" + std::to_string(input_count) + ")",
                   rows.cols());
    Eigen::Matrix<T, Eigen::Dynamic, static_cast<int>(output_count)> result(
        rows.rows(), static_cast<Eigen::Index>(output_count));
    for (Eigen::Index r = 0; r < rows.rows(); ++r) {
      InputRow x;
      for (std::size_t i = 0; i < input_count; ++i)
        x[i] = static_cast<T>(rows(r, static_cast<Eigen::Index>(i)));
      const OutputRow y = evaluate(x);
      for (std::size_t o = 0; o < output_count; ++o) result(r, static_cast<Eigen::Index>(o)) = y[o];
    }
    return result;
  }

  const std::tuple<Ins...>& inputs() const { return inputs_; }
  const std::tuple<Outs...>& outputs() const { return outputs_; }
  /// @brief The rules, with their weights (rebuilt: the engine keeps only the weights).
  std::tuple<Rs...> rules() const { return rules_of(std::index_sequence_for<Rs...>{}); }

 private:
  struct Context {
    using scalar_type = T;
    const Memberships& mu;
    T membership(std::size_t input, std::size_t term) const {
      return mu[input_offsets[input] + term];
    }
    T conjunction(T a, T b) const { return Conjunction{}(a, b); }
    T disjunction(T a, T b) const { return Disjunction{}(a, b); }
  };
  static constexpr std::array<std::size_t, input_count> input_offsets = InputCounts::offsets();

  // The rules' indices, checked at compile time (a constant expression: nothing is compiled for
  // the running program).
  static constexpr bool rules_checked() {
    (Rs::antecedent_type::template check<StaticEngine>(), ...);
    (check_consequents<Rs>(typename std::tuple_size<typename Rs::consequents>::type{}), ...);
    return true;
  }
  template <std::size_t... R>
  static std::array<double, rule_count> weights_of(const std::tuple<Rs...>& rules,
                                                   std::index_sequence<R...>) {
    (void)rules;  // no rules: nothing to read
    return {std::get<R>(rules).weight()...};
  }
  template <std::size_t... R>
  std::tuple<Rs...> rules_of(std::index_sequence<R...>) const {
    return std::tuple<Rs...>(Rs{}.with(weights_[R])...);
  }
  template <std::size_t... I, std::size_t... O>
  std::array<const std::string*, input_count + output_count> variable_names(
      std::index_sequence<I...>, std::index_sequence<O...>) const {
    return {&std::get<I>(inputs_).name()..., &std::get<O>(outputs_).name()...};
  }

  template <class R, std::size_t... C>
  static constexpr void check_consequents_impl(std::index_sequence<C...>) {
    (check_consequent<std::tuple_element_t<C, typename R::consequents>>(), ...);
  }
  template <class R, std::size_t N>
  static constexpr void check_consequents(std::integral_constant<std::size_t, N>) {
    check_consequents_impl<R>(std::make_index_sequence<N>{});
  }
  template <class C>
  static constexpr void check_consequent() {
    static_assert(
        C::output < output_count,
        "proxemics::fuzzy::StaticEngine: a rule names an output index >= the number of outputs");
    if constexpr (C::output < output_count) {
      static_assert(C::term < OutputCounts::counts[C::output],
                    "proxemics::fuzzy::StaticEngine: a rule names an output term index >= that "
                    "output's number of terms");
    }
  }

  template <std::size_t... I>
  void fill_memberships(const InputRow& x, std::array<T, InputCounts::total>& mu,
                        std::index_sequence<I...>) const {
    (std::get<I>(inputs_).memberships(x[I], mu.data() + input_offsets[I]), ...);
  }
  template <std::size_t... R>
  void fill_strengths(const Context& ctx, Strengths& s, std::index_sequence<R...>) const {
    ((s[R] =
          static_cast<T>(weights_[R]) *
          static_cast<T>(std::tuple_element_t<R, std::tuple<Rs...>>::antecedent_type::eval(ctx))),
     ...);
  }
  static bool fired(T s) { return detail::fl_gt(s, T(0)); }

  template <std::size_t... O>
  void fill_outputs(const Strengths& s, OutputRow& out, std::index_sequence<O...>) const {
    ((out[O] = output_value<O>(s)), ...);
  }

  /// Calls f(rule_index, term_index, strength) for every fired consequent of output O, in rule
  /// order.
  template <std::size_t O, class F>
  static void for_fired_consequents(const Strengths& s, F&& f) {
    for_rules<O>(s, f, std::index_sequence_for<Rs...>{});
  }
  template <std::size_t O, class F, std::size_t... R>
  static void for_rules(const Strengths& s, F& f, std::index_sequence<R...>) {
    (for_consequents<O, R>(s, f,
                           std::make_index_sequence<std::tuple_size_v<typename Rs::consequents>>{}),
     ...);
  }
  template <std::size_t O, std::size_t R, class F, std::size_t... C>
  static void for_consequents(const Strengths& s, F& f, std::index_sequence<C...>) {
    using Cons = typename std::tuple_element_t<R, std::tuple<Rs...>>::consequents;
    (
        [&] {
          using Th = std::tuple_element_t<C, Cons>;
          if constexpr (Th::output == O) {
            if (fired(s[R])) f(Th::term, s[R]);
          }
        }(),
        ...);
  }

  template <std::size_t O>
  T output_value(const Strengths& s) const {
    if constexpr (detail::merges_degrees_v<Implication, Aggregation>) {
      return output_of_degrees<O>(term_degrees<O>(s));
    } else {
      const auto& var = std::get<O>(outputs_);
      const std::size_t n = var.resolution();
      using Impl = typename detail::Kernel<Implication>::type;
      using Agg = typename detail::Kernel<Aggregation>::type;
      std::array<T, static_engine_max_resolution> agg;
      for (std::size_t i = 0; i < n; ++i) agg[i] = T(0);
      bool any_fired = false;
      for_fired_consequents<O>(s, [&](std::size_t k, T d) {
        any_fired = true;
        const T* samples = var.samples(k);
        for (std::size_t i = 0; i < n; ++i) agg[i] = Agg{}(agg[i], Impl{}(samples[i], d));
      });
      if (!any_fired) return var.default_value();
      return defuzzified(var, agg.data());
    }
  }
  // Step 4 of an aggregate; the default for a NaN.
  template <class Var>
  static T defuzzified(const Var& var, const T* agg) {
    const T value =
        var.defuzzifier().from_samples(agg, var.resolution(), var.minimum(), var.maximum());
    return detail::is_nan(value) ? var.default_value() : value;
  }

  std::tuple<Ins...> inputs_;
  std::tuple<Outs...> outputs_;
  std::array<double, rule_count> weights_;  // each rule's weight (the rules are types)
};

template <class... Ins, class... Outs, class... Rs>
StaticEngine(std::tuple<Ins...>, std::tuple<Outs...>, std::tuple<Rs...>)
    -> StaticEngine<typename std::tuple_element_t<0, std::tuple<Ins...>>::scalar_type, MamdaniNorms,
                    std::tuple<Ins...>, std::tuple<Outs...>, std::tuple<Rs...>>;

/// @brief Builds a StaticEngine with the given norms, e.g.
/// `make_static_engine<Norms<AlgebraicProduct, AlgebraicSum, Minimum, Maximum>>(inputs(...),
/// outputs(...), rules(...))`.
template <class NormSet = MamdaniNorms, class... Ins, class... Outs, class... Rs>
auto make_static_engine(std::tuple<Ins...> in, std::tuple<Outs...> out, std::tuple<Rs...> rs) {
  using T = typename std::tuple_element_t<0, std::tuple<Ins...>>::scalar_type;
  return StaticEngine<T, NormSet, std::tuple<Ins...>, std::tuple<Outs...>, std::tuple<Rs...>>(
      std::move(in), std::move(out), std::move(rs));
}

}  // namespace proxemics::fuzzy
