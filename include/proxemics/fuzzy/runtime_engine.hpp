#pragma once
/// @file
/// @brief A Mamdani / Takagi–Sugeno engine whose variables, terms, norms, defuzzifiers and rules
/// are known only at run time (e.g. read from an FLL file), with fuzzylite 6 semantics.
///
/// Inference, per evaluation (as fuzzylite's `Engine::process` with activation General):
/// 1. each input value is bounded to its range when `lock_range` is set;
/// 2. for every rule of every enabled block: strength = weight × antecedent, the antecedent being
///    the conjunction/disjunction tree of hedged term memberships (hedges right to left; a
///    disabled variable's proposition is 0; `any` is 1);
/// 3. a rule whose strength exceeds 0 by more than fuzzylite's 1e-6 fires: each consequent gets
///    the strength, hedged (a consequent's hedges also change the degree passed to the following
///    consequents, as in fuzzylite), and adds `implication(term, degree)` to its output;
/// 4. each output is defuzzified: integral defuzzifiers over the aggregate sampled at the
///    `resolution` midpoints of its range (the output terms' samples are computed once, at
///    construction); WeightedAverage / WeightedSum over the fired (degree, term value) pairs;
/// 5. an output no rule fired gets its previous value (`lock_previous`, kept in the workspace) or
///    its default (NaN unless set); `lock_range` bounds the result to the range.
///
/// Evaluation is `const`: all mutable state lives in a caller-provided `Workspace`, so one engine
/// can be shared by several threads, each with its own workspace.

#include <proxemics/fuzzy/detail/runtime_ops.hpp>
#include <proxemics/fuzzy/membership.hpp>
#include <proxemics/fuzzy/rule_parser.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

namespace proxemics::fuzzy {

/// @brief Takagi–Sugeno linear term: c0·x0 + c1·x1 + … + c(n-1)·x(n-1) + cn over all the engine's
/// input variables in order (n + 1 coefficients, the last one the constant), as fuzzylite's Linear.
template <class T = double>
class Linear {
 public:
  using scalar_type = T;
  static constexpr const char* fll_name = "Linear";
  /// @pre every coefficient finite.
  explicit Linear(std::vector<T> coefficients) : coefficients_(std::move(coefficients)) {
    for (const T& c : coefficients_)
      if (!std::isfinite(static_cast<double>(c)))
        throw std::invalid_argument("Linear: every coefficient must be finite");
  }
  /// @brief The coefficients, the constant last.
  [[nodiscard]] const std::vector<T>& coefficients() const noexcept { return coefficients_; }
  /// @brief Σ c_i x_i + c_n for `inputs` (one value per input variable).
  /// @pre `inputs.size() + 1 == coefficients().size()`.
  [[nodiscard]] T value(const T* inputs) const {
    T result = coefficients_.back();
    for (std::size_t i = 0; i + 1 < coefficients_.size(); ++i)
      result += coefficients_[i] * inputs[i];
    return result;
  }

 private:
  std::vector<T> coefficients_;
};

namespace detail {
template <class Tuple, class... Extra>
struct tuple_to_variant;
template <class... Ts, class... Extra>
struct tuple_to_variant<std::tuple<Ts...>, Extra...> {
  using type = std::variant<Ts..., Extra...>;
};
}  // namespace detail

/// @brief A run-time term: any built-in membership function, or Linear (Takagi–Sugeno outputs).
template <class T = double>
using RuntimeTerm = typename detail::tuple_to_variant<BuiltinTerms<T>, Linear<T>>::type;

namespace detail {
template <class T, std::size_t... I>
std::optional<RuntimeTerm<T>> make_builtin_term(std::string_view type,
                                                const std::vector<T>& parameters,
                                                std::string_view term_name,
                                                std::index_sequence<I...>) {
  std::optional<RuntimeTerm<T>> out;
  (void)((std::string_view(std::tuple_element_t<I, BuiltinTerms<T>>::fll_name) == type &&
          (out.emplace(
               std::in_place_index<I>,
               std::tuple_element_t<I, BuiltinTerms<T>>::from_parameters(parameters, term_name)),
           true)) ||
         ...);
  return out;
}
}  // namespace detail

/// @brief Builds a run-time term from its FLL type name and parameters.
/// @param type e.g. "Triangle"; @param parameters FLL parameters; @param term_name for messages.
/// @param input_count number of input variables (the arity of Linear is input_count + 1).
/// @throws std::invalid_argument for an unknown type or bad parameters.
template <class T = double>
[[nodiscard]] RuntimeTerm<T> make_runtime_term(std::string_view type,
                                               const std::vector<T>& parameters,
                                               std::string_view term_name,
                                               std::size_t input_count) {
  if (type == Linear<T>::fll_name) {
    if (parameters.size() != input_count + 1)
      throw std::invalid_argument("term '" + std::string(term_name) + "': Linear: expected " +
                                  std::to_string(input_count + 1) +
                                  " coefficients (one per input variable + a constant), got " +
                                  std::to_string(parameters.size()));
    return Linear<T>(parameters);
  }
  auto out = detail::make_builtin_term<T>(
      type, parameters, term_name, std::make_index_sequence<std::tuple_size_v<BuiltinTerms<T>>>{});
  if (!out)
    throw std::invalid_argument("term '" + std::string(term_name) + "': unknown term type '" +
                                std::string(type) + "'");
  return std::move(*out);
}

/// @brief The run-time engine (see the file comment for the inference).
/// @tparam T scalar type (float or double).
///
/// Build it by adding every input variable, then the output variables, then rule blocks and
/// their rules; every `add_*` validates its argument and throws `std::invalid_argument` (or
/// `RuleError` for a rule) naming the offending variable, term or token.
template <class T = double>
class RuntimeEngine {
 public:
  using scalar_type = T;
  using Term = RuntimeTerm<T>;
  using TNorm = RuntimeTNorm;
  using SNorm = RuntimeSNorm;

  /// @brief A named linguistic term.
  struct NamedTerm {
    std::string name;
    Term term;
  };

  /// @brief An input variable (fuzzylite's InputVariable).
  struct InputVariable {
    std::string name;
    T minimum = -std::numeric_limits<T>::infinity();
    T maximum = std::numeric_limits<T>::infinity();
    bool enabled = true;
    bool lock_range = false;  ///< bound input values to [minimum, maximum]
    std::vector<NamedTerm> terms;
  };

  /// @brief An output variable (fuzzylite's OutputVariable).
  struct OutputVariable {
    std::string name;
    T minimum = T(0);
    T maximum = T(1);
    bool enabled = true;
    bool lock_range = false;           ///< bound the defuzzified value to [minimum, maximum]
    std::optional<SNorm> aggregation;  ///< required by integral defuzzifiers
    RuntimeDefuzzifier defuzzifier{};  ///< kind and resolution
    T default_value = std::numeric_limits<T>::quiet_NaN();  ///< when no rule fires
    bool lock_previous = false;  ///< when no rule fires, keep the last finite value
    std::vector<NamedTerm> terms;
  };

  /// @brief A rule block's operators (its rules are added with add_rule).
  struct RuleBlock {
    std::string name;
    bool enabled = true;
    std::optional<TNorm> conjunction;  ///< required by rules using `and`
    std::optional<SNorm> disjunction;  ///< required by rules using `or`
    std::optional<TNorm> implication;  ///< required by consequents on integral outputs
  };

  /// @brief Mutable state of one evaluation: rule strengths, aggregates, previous values.
  /// One per thread; reusable across evaluations (no allocation after the first).
  class Workspace {
   public:
    Workspace() = default;
    /// @brief Strength (weight × antecedent) of every rule, in the order added, after the last
    /// evaluation; 0 for rules of disabled blocks.
    [[nodiscard]] const std::vector<T>& firing_strengths() const noexcept { return strengths_; }
    /// @brief Forgets the previous values kept for `lock_previous` outputs.
    void reset_previous() {
      std::fill(previous_.begin(), previous_.end(), std::numeric_limits<T>::quiet_NaN());
    }

   private:
    friend class RuntimeEngine;
    std::vector<T> inputs_, degrees_, stack_, strengths_, aggregate_, weights_, values_, previous_;
    std::vector<std::size_t> fired_;
  };

  RuntimeEngine() = default;

  /// @brief Adds an input variable.
  /// @pre no output variable added yet (Linear terms depend on the number of inputs); unique
  /// names; no Linear term.
  std::size_t add_input(InputVariable variable) {
    if (!outputs_.empty())
      throw std::invalid_argument("input variable '" + variable.name +
                                  "': add every input variable before the output variables");
    check_variable(variable.name, variable.minimum, variable.maximum, variable.terms);
    for (const NamedTerm& t : variable.terms)
      if (std::holds_alternative<Linear<T>>(t.term))
        throw std::invalid_argument("input variable '" + variable.name + "', term '" + t.name +
                                    "': Linear terms are for Takagi-Sugeno outputs only");
    input_degree_offset_.push_back(degree_count_);
    degree_count_ += variable.terms.size();
    inputs_.push_back(std::move(variable));
    return inputs_.size() - 1;
  }

  /// @brief Adds an output variable and precomputes its terms' samples.
  /// @pre integral defuzzifier: finite range, an aggregation, no Linear term; weighted
  /// defuzzifier: only Constant and Linear terms.
  std::size_t add_output(OutputVariable variable) {
    check_variable(variable.name, variable.minimum, variable.maximum, variable.terms);
    const std::string where = "output variable '" + variable.name + "'";
    CompiledOutput c;
    c.integral = is_integral(variable.defuzzifier.kind);
    if (c.integral) {
      if (!(std::isfinite(static_cast<double>(variable.minimum)) &&
            std::isfinite(static_cast<double>(variable.maximum))))
        throw std::invalid_argument(where + ": an integral defuzzifier needs a finite range");
      if (variable.defuzzifier.resolution < 1 || variable.defuzzifier.resolution > max_resolution)
        throw std::invalid_argument(where + ": resolution must be in [1, " +
                                    std::to_string(max_resolution) + "], got " +
                                    std::to_string(variable.defuzzifier.resolution));
      if (!variable.aggregation)
        throw std::invalid_argument(where + ": the defuzzifier " +
                                    std::string(defuzzifier_name(variable.defuzzifier.kind)) +
                                    " needs an aggregation operator (not none)");
      const std::size_t n = variable.defuzzifier.resolution;
      if (variable.terms.size() * n > max_samples - std::min(max_samples, samples_.size()))
        throw std::invalid_argument(where +
                                    ": too many samples (terms x resolution over all outputs > " +
                                    std::to_string(max_samples) + "); lower the resolution");
      c.sample_offset = samples_.size();
      c.aggregate_offset = aggregate_count_;
      aggregate_count_ += n;
      const T dx = (variable.maximum - variable.minimum) / static_cast<T>(n);
      for (const NamedTerm& t : variable.terms) {
        if (std::holds_alternative<Linear<T>>(t.term))
          throw std::invalid_argument(where + ", term '" + t.name +
                                      "': Linear needs WeightedAverage or WeightedSum");
        for (std::size_t i = 0; i < n; ++i) {
          const T x =
              variable.minimum + (static_cast<T>(i) + T(0.5)) * dx;  // fuzzylite's midpoints
          samples_.push_back(
              std::visit([&](const auto& f) { return term_value(f, x, nullptr); }, t.term));
        }
      }
    } else {
      for (const NamedTerm& t : variable.terms)
        if (!std::holds_alternative<Linear<T>>(t.term) &&
            !std::holds_alternative<Constant<T>>(t.term))
          throw std::invalid_argument(where + ", term '" + t.name + "': " +
                                      std::string(defuzzifier_name(variable.defuzzifier.kind)) +
                                      " supports Constant and Linear terms only (Takagi-Sugeno)");
    }
    compiled_outputs_.push_back(c);
    weighted_capacity_.push_back(0);
    weighted_offset_.push_back(weighted_count_);
    outputs_.push_back(std::move(variable));
    return outputs_.size() - 1;
  }

  /// @brief Adds a rule block (its operators); returns its index for add_rule.
  std::size_t add_rule_block(RuleBlock block) {
    blocks_.push_back(std::move(block));
    return blocks_.size() - 1;
  }

  /// @brief Parses a rule and adds it to block `block`.
  /// @throws RuleError for syntax errors, unknown variables/terms, or an operator the block lacks.
  std::size_t add_rule(std::size_t block, std::string_view text,
                       const RuleParserLimits& limits = {}) {
    if (block >= blocks_.size())
      detail::fail("RuntimeEngine::add_rule",
                   "block must be below " + std::to_string(blocks_.size()), block);
    RuleSyntax syntax = parse_rule(text, limits);
    CompiledRule rule;
    rule.block = block;
    rule.weight = static_cast<T>(syntax.weight);
    const RuleBlock& b = blocks_[block];
    auto fail = [&](std::size_t position, const std::string& message) -> void {
      throw RuleError(
          "rule '" + syntax.text + "': at position " + std::to_string(position) + ": " + message,
          position);
    };
    for (const PropositionSyntax& p : syntax.propositions) {
      const std::size_t v = find_input(p.variable);
      if (v == npos) {
        if (find_output(p.variable) != npos)
          fail(p.variable_position,
               "output variable '" + p.variable + "' in an antecedent is not supported");
        fail(p.variable_position, "unknown input variable '" + p.variable + "'");
      }
      CompiledProposition cp;
      cp.variable = v;
      cp.hedges = p.hedges;
      cp.any = !p.hedges.empty() && p.hedges.back() == HedgeKind::Any;
      if (!cp.any) {
        const std::size_t t = find_term(inputs_[v].terms, p.term);
        if (t == npos)
          fail(p.term_position,
               "unknown term '" + p.term + "' of input variable '" + p.variable + "'");
        cp.degree = input_degree_offset_[v] + t;
        rule.uses_degree.push_back(cp.degree);
      }
      rule.propositions.push_back(std::move(cp));
    }
    std::size_t depth = 0;
    for (const AntecedentNode& n : syntax.nodes) {
      if (n.kind == AntecedentNode::Kind::Proposition) {
        rule.program.push_back({Op::Push, n.proposition});
        rule.stack_size = std::max(rule.stack_size, ++depth);
      } else {
        const bool is_and = n.kind == AntecedentNode::Kind::And;
        if (is_and && !b.conjunction)
          fail(0, "uses 'and' but rule block '" + b.name + "' has no conjunction operator (none)");
        if (!is_and && !b.disjunction)
          fail(0, "uses 'or' but rule block '" + b.name + "' has no disjunction operator (none)");
        rule.program.push_back({is_and ? Op::And : Op::Or, 0});
        --depth;
      }
    }
    for (const PropositionSyntax& p : syntax.consequents) {
      const std::size_t o = find_output(p.variable);
      if (o == npos) fail(p.variable_position, "unknown output variable '" + p.variable + "'");
      const std::size_t t = find_term(outputs_[o].terms, p.term);
      if (t == npos)
        fail(p.term_position,
             "unknown term '" + p.term + "' of output variable '" + p.variable + "'");
      if (compiled_outputs_[o].integral && !b.implication)
        fail(p.variable_position, "output variable '" + p.variable +
                                      "' needs an implication operator but rule block '" + b.name +
                                      "' has none");
      rule.consequents.push_back({o, t, p.hedges});
    }
    for (const CompiledConsequent& c : rule.consequents)
      if (!compiled_outputs_[c.output].integral) ++weighted_capacity_[c.output];
    weighted_count_ = 0;
    for (std::size_t o = 0; o < outputs_.size(); ++o) {
      weighted_offset_[o] = weighted_count_;
      weighted_count_ += weighted_capacity_[o];
    }
    rule.text = std::move(syntax.text);
    stack_size_ = std::max(stack_size_, rule.stack_size);
    for (std::size_t d : rule.uses_degree) {
      if (degree_used_.size() <= d) degree_used_.resize(d + 1, false);
      degree_used_[d] = true;
    }
    rules_.push_back(std::move(rule));
    return rules_.size() - 1;
  }

  /// @brief A fresh workspace sized for this engine.
  [[nodiscard]] Workspace make_workspace() const {
    Workspace ws;
    prepare(ws);
    return ws;
  }

  /// @brief Evaluates the engine on one row.
  /// @param inputs one value per input variable (disabled ones included), in order.
  /// @param outputs receives one value per output variable, in order (NaN for disabled ones).
  /// @param ws this thread's workspace (sized on first use).
  void evaluate(const T* inputs, T* outputs, Workspace& ws) const {
    prepare(ws);
    for (std::size_t v = 0; v < inputs_.size(); ++v) {
      const InputVariable& var = inputs_[v];
      ws.inputs_[v] =
          var.lock_range ? detail::fl_bound(inputs[v], var.minimum, var.maximum) : inputs[v];
    }
    // Memberships of the input terms some rule uses, once per evaluation.
    for (std::size_t v = 0; v < inputs_.size(); ++v) {
      const std::size_t base = input_degree_offset_[v];
      for (std::size_t t = 0; t < inputs_[v].terms.size(); ++t)
        if (base + t < degree_used_.size() && degree_used_[base + t])
          ws.degrees_[base + t] =
              std::visit([&](const auto& f) { return term_value(f, ws.inputs_[v], nullptr); },
                         inputs_[v].terms[t].term);
    }
    std::fill(ws.aggregate_.begin(), ws.aggregate_.end(), T(0));
    std::fill(ws.fired_.begin(), ws.fired_.end(), std::size_t(0));
    for (std::size_t r = 0; r < rules_.size(); ++r) {
      const CompiledRule& rule = rules_[r];
      const RuleBlock& b = blocks_[rule.block];
      if (!b.enabled) {
        ws.strengths_[r] = T(0);
        continue;
      }
      const T strength = rule.weight * antecedent(rule, b, ws);
      ws.strengths_[r] = strength;
      if (!detail::fl_is_gt(strength, T(0))) continue;  // fuzzylite fires above 1e-6 only
      T degree = strength;
      for (const CompiledConsequent& c : rule.consequents) {
        // The hedged degree carries over to the following consequents, as in fuzzylite.
        for (auto h = c.hedges.rbegin(); h != c.hedges.rend(); ++h)
          degree = apply_hedge<T>(*h, degree);
        if (!outputs_[c.output].enabled) continue;
        activate(c, degree, b.implication ? &*b.implication : nullptr, ws);
      }
    }
    for (std::size_t o = 0; o < outputs_.size(); ++o) outputs[o] = defuzzify(o, ws);
  }

  /// @brief Evaluates one row given as a vector; allocates the result and a workspace.
  [[nodiscard]] std::vector<T> evaluate(const std::vector<T>& inputs) const {
    if (inputs.size() != inputs_.size())
      detail::fail("RuntimeEngine::evaluate",
                   "expected " + std::to_string(inputs_.size()) + " input values", inputs.size());
    Workspace ws = make_workspace();
    std::vector<T> out(outputs_.size());
    evaluate(inputs.data(), out.data(), ws);
    return out;
  }

  /// @brief Evaluates every row of `rows` (one column per input variable), in order, with one
  /// workspace (so `lock_previous` carries from row to row, as fuzzylite's FLD export).
  /// @return rows × output-variable matrix.
  template <class Derived>
  [[nodiscard]] Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> evaluate_batch(
      const Eigen::MatrixBase<Derived>& rows) const {
    if (static_cast<std::size_t>(rows.cols()) != inputs_.size())
      detail::fail("RuntimeEngine::evaluate_batch",
                   "expected " + std::to_string(inputs_.size()) + " columns", rows.cols());
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> result(
        rows.rows(), static_cast<Eigen::Index>(outputs_.size()));
    Workspace ws = make_workspace();
    std::vector<T> in(inputs_.size()), out(outputs_.size());
    for (Eigen::Index r = 0; r < rows.rows(); ++r) {
      for (std::size_t c = 0; c < in.size(); ++c)
        in[c] = static_cast<T>(rows(r, static_cast<Eigen::Index>(c)));
      evaluate(in.data(), out.data(), ws);
      for (std::size_t c = 0; c < out.size(); ++c) result(r, static_cast<Eigen::Index>(c)) = out[c];
    }
    return result;
  }

  /// @brief The input variables, in order.
  [[nodiscard]] const std::vector<InputVariable>& inputs() const noexcept { return inputs_; }
  /// @brief The output variables, in order.
  [[nodiscard]] const std::vector<OutputVariable>& outputs() const noexcept { return outputs_; }
  /// @brief The rule blocks, in order.
  [[nodiscard]] const std::vector<RuleBlock>& rule_blocks() const noexcept { return blocks_; }
  /// @brief Number of rules (over all blocks).
  [[nodiscard]] std::size_t rule_count() const noexcept { return rules_.size(); }
  /// @brief The text of rule `r`.
  [[nodiscard]] const std::string& rule_text(std::size_t r) const { return rules_.at(r).text; }
  /// @brief Index of the input variable `name`, or npos.
  [[nodiscard]] std::size_t find_input(std::string_view name) const noexcept {
    return find_named(inputs_, name);
  }
  /// @brief Index of the output variable `name`, or npos.
  [[nodiscard]] std::size_t find_output(std::string_view name) const noexcept {
    return find_named(outputs_, name);
  }

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  /// @brief Largest accepted resolution of an integral defuzzifier.
  static constexpr std::size_t max_resolution = 100000;
  /// @brief Largest accepted total of precomputed output samples (terms × resolution, all outputs).
  static constexpr std::size_t max_samples = 10000000;

 private:
  enum class Op { Push, And, Or };
  struct Instruction {
    Op op;
    std::size_t proposition;
  };
  struct CompiledProposition {
    std::size_t variable = 0;
    std::size_t degree = 0;  // index into the per-evaluation membership degrees
    bool any = false;
    std::vector<HedgeKind> hedges;
  };
  struct CompiledConsequent {
    std::size_t output;
    std::size_t term;
    std::vector<HedgeKind> hedges;
  };
  struct CompiledRule {
    std::size_t block = 0;
    T weight = T(1);
    std::vector<CompiledProposition> propositions;
    std::vector<Instruction> program;  // post-order
    std::vector<CompiledConsequent> consequents;
    std::vector<std::size_t> uses_degree;
    std::size_t stack_size = 0;
    std::string text;
  };
  struct CompiledOutput {
    bool integral = true;
    std::size_t sample_offset = 0;     // samples_[sample_offset + term * resolution + i]
    std::size_t aggregate_offset = 0;  // ws.aggregate_[aggregate_offset + i]
  };

  template <class F>
  static T term_value(const F& f, T x, const T* inputs) {
    if constexpr (std::is_same_v<F, Linear<T>>) {
      return inputs ? f.value(inputs) : std::numeric_limits<T>::quiet_NaN();
    } else {
      (void)inputs;
      return f(x);
    }
  }

  template <class V>
  static std::size_t find_named(const std::vector<V>& v, std::string_view name) noexcept {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].name == name) return i;
    return npos;
  }
  static std::size_t find_term(const std::vector<NamedTerm>& terms,
                               std::string_view name) noexcept {
    return find_named(terms, name);
  }

  void check_variable(const std::string& name, T minimum, T maximum,
                      const std::vector<NamedTerm>& terms) const {
    if (name.empty()) throw std::invalid_argument("a variable needs a name");
    if (find_input(name) != npos || find_output(name) != npos)
      throw std::invalid_argument("duplicate variable name '" + name + "'");
    if (!(minimum <= maximum))
      throw std::invalid_argument("variable '" + name + "': range minimum must be <= maximum");
    for (std::size_t i = 0; i < terms.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (terms[i].name == terms[j].name)
          throw std::invalid_argument("variable '" + name + "': duplicate term name '" +
                                      terms[i].name + "'");
  }

  void prepare(Workspace& ws) const {
    if (ws.strengths_.size() == rules_.size() && ws.degrees_.size() == degree_count_ &&
        ws.aggregate_.size() == aggregate_count_ && ws.previous_.size() == outputs_.size() &&
        ws.stack_.size() == stack_size_ && ws.inputs_.size() == inputs_.size() &&
        ws.weights_.size() == weighted_count_)
      return;
    ws.inputs_.assign(inputs_.size(), T(0));
    ws.degrees_.assign(degree_count_, T(0));
    ws.stack_.assign(stack_size_, T(0));
    ws.strengths_.assign(rules_.size(), T(0));
    ws.aggregate_.assign(aggregate_count_, T(0));
    ws.weights_.assign(weighted_count_, T(0));
    ws.values_.assign(weighted_count_, T(0));
    ws.previous_.assign(outputs_.size(), std::numeric_limits<T>::quiet_NaN());
    ws.fired_.assign(outputs_.size(), 0);
  }

  T proposition_degree(const CompiledProposition& p, const Workspace& ws) const {
    if (!inputs_[p.variable].enabled) return T(0);
    auto h = p.hedges.rbegin();
    T result;
    if (p.any) {
      result = T(1);  // `any` ignores the value
      ++h;
    } else {
      result = ws.degrees_[p.degree];
    }
    for (; h != p.hedges.rend(); ++h) result = apply_hedge<T>(*h, result);
    return result;
  }

  T antecedent(const CompiledRule& rule, const RuleBlock& b, Workspace& ws) const {
    T* stack = ws.stack_.data();
    std::size_t top = 0;
    for (const Instruction& ins : rule.program) {
      switch (ins.op) {
        case Op::Push:
          stack[top++] = proposition_degree(rule.propositions[ins.proposition], ws);
          break;
        case Op::And:
          --top;
          stack[top - 1] = apply_norm(*b.conjunction, stack[top - 1], stack[top]);
          break;
        case Op::Or:
          --top;
          stack[top - 1] = apply_norm(*b.disjunction, stack[top - 1], stack[top]);
          break;
      }
    }
    return stack[0];
  }

  void activate(const CompiledConsequent& c, T degree, const TNorm* implication,
                Workspace& ws) const {
    const OutputVariable& out = outputs_[c.output];
    const CompiledOutput& co = compiled_outputs_[c.output];
    ++ws.fired_[c.output];
    if (!co.integral) {
      const T z = std::visit([&](const auto& f) { return term_value(f, T(0), ws.inputs_.data()); },
                             out.terms[c.term].term);
      const std::size_t k = weighted_offset_[c.output] + ws.fired_[c.output] - 1;
      ws.weights_[k] = degree;
      ws.values_[k] = z;
      return;
    }
    const std::size_t n = out.defuzzifier.resolution;
    const T* s = samples_.data() + co.sample_offset + c.term * n;
    T* a = ws.aggregate_.data() + co.aggregate_offset;
    aggregate_clipped(*implication, *out.aggregation, s, degree, a, n);
  }

  T defuzzify(std::size_t o, Workspace& ws) const {
    const OutputVariable& out = outputs_[o];
    if (!out.enabled) return std::numeric_limits<T>::quiet_NaN();
    T value;
    if (ws.fired_[o] == 0) {
      const T prev = ws.previous_[o];
      value =
          (out.lock_previous && !std::isnan(static_cast<double>(prev))) ? prev : out.default_value;
    } else if (compiled_outputs_[o].integral) {
      value = defuzzify_samples(out.defuzzifier,
                                ws.aggregate_.data() + compiled_outputs_[o].aggregate_offset,
                                out.minimum, out.maximum);
    } else {
      const std::size_t k = weighted_offset_[o];
      value = defuzzify_weighted(out.defuzzifier.kind, ws.weights_.data() + k,
                                 ws.values_.data() + k, ws.fired_[o]);
    }
    if (out.lock_range) value = detail::fl_bound(value, out.minimum, out.maximum);
    if (std::isfinite(static_cast<double>(value))) ws.previous_[o] = value;
    return value;
  }

  std::vector<InputVariable> inputs_;
  std::vector<OutputVariable> outputs_;
  std::vector<RuleBlock> blocks_;
  std::vector<CompiledRule> rules_;
  std::vector<CompiledOutput> compiled_outputs_;
  std::vector<std::size_t> input_degree_offset_;
  std::vector<bool> degree_used_;
  std::vector<T> samples_;
  std::size_t degree_count_ = 0;
  std::size_t aggregate_count_ = 0;
  std::size_t stack_size_ = 0;
  std::vector<std::size_t> weighted_capacity_;  // consequents on each weighted output
  std::vector<std::size_t> weighted_offset_;    // into ws.weights_ / ws.values_
  std::size_t weighted_count_ = 0;
};

}  // namespace proxemics::fuzzy
