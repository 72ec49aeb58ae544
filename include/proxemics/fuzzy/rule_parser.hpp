#pragma once
/// @file
/// @brief The rule-text grammar of fuzzylite: `if A then C [with W]`, parsed into a syntax tree.
///
/// Grammar (keywords are lower case; tokens are separated by blanks, parentheses stand alone):
///
///     rule        := "if" antecedent "then" consequent ["with" NUMBER]
///     antecedent  := conjunction ("or" conjunction)*          -- `and` binds tighter than `or`
///     conjunction := primary ("and" primary)*
///     primary     := proposition | "(" antecedent ")"
///     proposition := VARIABLE "is" HEDGE* TERM  |  VARIABLE "is" HEDGE* "any"
///     consequent  := VARIABLE "is" HEDGE* TERM ("and" VARIABLE "is" HEDGE* TERM)*
///     HEDGE       := "not" | "very" | "somewhat" | "extremely" | "seldom"
///                    ("any" ends a proposition)
///
/// Hedges apply right to left: `not very Near` is not(very(Near)). Chains of one operator
/// associate to the left, `a or b or c` = (a or b) or c, as in fuzzylite. Names (variables, terms)
/// are resolved by the engine that receives the tree; this header only checks the syntax.

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace proxemics::fuzzy {

/// @brief A syntax or name error in a rule's text; `what()` names the position, the token and
/// what was expected.
class RuleError : public std::invalid_argument {
 public:
  /// @param message full message; @param position 0-based character offset of the bad token.
  RuleError(const std::string& message, std::size_t position)
      : std::invalid_argument(message), position_(position) {}
  /// @brief 0-based character offset of the offending token in the rule text.
  [[nodiscard]] std::size_t position() const noexcept { return position_; }

 private:
  std::size_t position_;
};

/// @brief The linguistic hedges of fuzzylite, in the order they are written.
enum class HedgeKind { Not, Very, Somewhat, Extremely, Seldom, Any };

/// @brief The keyword of a hedge, as written in rules and FLL files.
[[nodiscard]] inline const char* hedge_keyword(HedgeKind h) noexcept {
  switch (h) {
    case HedgeKind::Not: return "not";
    case HedgeKind::Very: return "very";
    case HedgeKind::Somewhat: return "somewhat";
    case HedgeKind::Extremely: return "extremely";
    case HedgeKind::Seldom: return "seldom";
    case HedgeKind::Any: return "any";
  }
  return "?";
}

/// @brief `variable is hedges... term` as written; positions are 0-based offsets into the text.
struct PropositionSyntax {
  std::string variable;
  std::size_t variable_position = 0;
  std::vector<HedgeKind> hedges;  ///< in written order (applied right to left)
  std::string term;               ///< empty when the proposition ends with the hedge `any`
  std::size_t term_position = 0;
};

/// @brief One node of an antecedent tree: a proposition (leaf) or `and`/`or` of two nodes.
struct AntecedentNode {
  enum class Kind { Proposition, And, Or };
  Kind kind = Kind::Proposition;
  std::size_t proposition = 0;  ///< index into RuleSyntax::propositions (leaf)
  std::size_t left = 0;         ///< index into RuleSyntax::nodes (operator)
  std::size_t right = 0;        ///< index into RuleSyntax::nodes (operator)
};

/// @brief A parsed rule: antecedent tree (nodes in post-order, root last), consequents, weight.
struct RuleSyntax {
  std::string text;
  std::vector<PropositionSyntax> propositions;  ///< antecedent leaves in written order
  std::vector<AntecedentNode> nodes;            ///< post-order: children before parents
  std::vector<PropositionSyntax> consequents;   ///< in written order
  double weight = 1.0;
  bool has_weight = false;
};

/// @brief Limits that keep parsing bounded on hostile input.
struct RuleParserLimits {
  std::size_t max_nesting = 64;     ///< maximum depth of parentheses
  std::size_t max_tokens = 100000;  ///< maximum tokens in one rule
};

namespace detail {

struct RuleToken {
  std::string_view text;
  std::size_t position;
};

inline bool is_rule_keyword(std::string_view t) noexcept {
  return t == "if" || t == "then" || t == "with" || t == "and" || t == "or" || t == "is" ||
         t == "(" || t == ")";
}

inline bool parse_hedge(std::string_view t, HedgeKind& out) noexcept {
  if (t == "not") {
    out = HedgeKind::Not;
    return true;
  }
  if (t == "very") {
    out = HedgeKind::Very;
    return true;
  }
  if (t == "somewhat") {
    out = HedgeKind::Somewhat;
    return true;
  }
  if (t == "extremely") {
    out = HedgeKind::Extremely;
    return true;
  }
  if (t == "seldom") {
    out = HedgeKind::Seldom;
    return true;
  }
  if (t == "any") {
    out = HedgeKind::Any;
    return true;
  }
  return false;
}

/// Parses a whole token as a number (fuzzylite spellings: 1, -2.5e-3, +1, nan, inf, -inf).
inline bool parse_number(std::string_view t, double& out) noexcept {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty() || t.front() == '+') return false;
  const char* first = t.data();
  const char* last = t.data() + t.size();
  const auto r = std::from_chars(first, last, out);
  return r.ec == std::errc() && r.ptr == last;
}

// A template (of nothing) so that only a file that parses a rule compiles the parser: a
// non-template inline class is compiled in every file that includes it (docs/benchmarks.md,
// "A user's program").
template <class = void>
class RuleParser {
 public:
  RuleParser(std::string_view text, const RuleParserLimits& limits) : text_(text), limits_(limits) {
    tokenize();
  }

  RuleSyntax parse() {
    RuleSyntax rule;
    rule.text = std::string(text_);
    expect_keyword("if", "the keyword 'if' at the start of the rule");
    parse_disjunction(rule, 0);
    expect_keyword("then", "'and', 'or', ')' or 'then'");
    for (;;) {
      rule.consequents.push_back(parse_proposition(false));
      if (at_end()) break;
      if (peek().text == "and") {
        ++pos_;
        continue;
      }
      if (peek().text == "with") {
        ++pos_;
        if (at_end()) fail("a rule weight after 'with'");
        const RuleToken& w = next();
        double value = 0.0;
        if (!parse_number(w.text, value) || !std::isfinite(value))
          fail_at(w, "a finite number as the rule weight after 'with'");
        rule.weight = value;
        rule.has_weight = true;
        if (!at_end()) fail_at(peek(), "the end of the rule after the weight");
        break;
      }
      fail_at(peek(), "'and' (another consequent), 'with' (a weight) or the end of the rule");
    }
    return rule;
  }

 private:
  void tokenize() {
    std::size_t i = 0;
    while (i < text_.size()) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      if (tokens_.size() >= limits_.max_tokens)
        throw RuleError("rule at position " + std::to_string(i) + ": more than " +
                            std::to_string(limits_.max_tokens) + " tokens",
                        i);
      if (c == '(' || c == ')') {
        tokens_.push_back({text_.substr(i, 1), i});
        ++i;
        continue;
      }
      const std::size_t start = i;
      while (i < text_.size() && !std::isspace(static_cast<unsigned char>(text_[i])) &&
             text_[i] != '(' && text_[i] != ')')
        ++i;
      tokens_.push_back({text_.substr(start, i - start), start});
    }
  }

  [[nodiscard]] bool at_end() const noexcept { return pos_ >= tokens_.size(); }
  [[nodiscard]] const RuleToken& peek() const { return tokens_[pos_]; }
  const RuleToken& next() { return tokens_[pos_++]; }

  [[noreturn]] void fail(const std::string& expected) const {
    throw RuleError("rule '" + std::string(text_) + "': at position " +
                        std::to_string(text_.size()) + " (end of rule): expected " + expected,
                    text_.size());
  }
  [[noreturn]] void fail_at(const RuleToken& t, const std::string& expected) const {
    throw RuleError("rule '" + std::string(text_) + "': at position " + std::to_string(t.position) +
                        ", token '" + std::string(t.text) + "': expected " + expected,
                    t.position);
  }

  void expect_keyword(std::string_view keyword, const std::string& expected) {
    if (at_end()) fail(expected);
    if (peek().text != keyword) fail_at(peek(), expected);
    ++pos_;
  }

  std::size_t add_node(RuleSyntax& rule, AntecedentNode node) {
    rule.nodes.push_back(node);
    return rule.nodes.size() - 1;
  }

  /// A left-associative chain of `next`'s operands joined by `keyword` (nodes of `kind`).
  template <class Next>
  std::size_t parse_chain(RuleSyntax& rule, std::size_t depth, std::string_view keyword,
                          AntecedentNode::Kind kind, Next next) {
    std::size_t left = next(rule, depth);
    while (!at_end() && peek().text == keyword) {
      ++pos_;
      const std::size_t right = next(rule, depth);
      left = add_node(rule, {kind, 0, left, right});
    }
    return left;
  }

  // 'or' binds less tightly than 'and'.
  std::size_t parse_disjunction(RuleSyntax& rule, std::size_t depth) {
    return parse_chain(rule, depth, "or", AntecedentNode::Kind::Or,
                       [this](RuleSyntax& r, std::size_t d) { return parse_conjunction(r, d); });
  }

  std::size_t parse_conjunction(RuleSyntax& rule, std::size_t depth) {
    return parse_chain(rule, depth, "and", AntecedentNode::Kind::And,
                       [this](RuleSyntax& r, std::size_t d) { return parse_primary(r, d); });
  }

  std::size_t parse_primary(RuleSyntax& rule, std::size_t depth) {
    if (at_end()) fail("a proposition 'VARIABLE is [HEDGE...] TERM' or '('");
    if (peek().text == "(") {
      if (depth + 1 > limits_.max_nesting)
        fail_at(peek(), "at most " + std::to_string(limits_.max_nesting) +
                            " nested parentheses (nesting too deep)");
      ++pos_;
      const std::size_t inner = parse_disjunction(rule, depth + 1);
      if (at_end()) fail("')'");
      if (peek().text != ")") fail_at(peek(), "'and', 'or' or ')'");
      ++pos_;
      return inner;
    }
    rule.propositions.push_back(parse_proposition(true));
    return add_node(rule, {AntecedentNode::Kind::Proposition, rule.propositions.size() - 1, 0, 0});
  }

  PropositionSyntax parse_proposition(bool antecedent) {
    PropositionSyntax p;
    const char* what = antecedent ? "a proposition 'VARIABLE is [HEDGE...] TERM' or '('"
                                  : "a consequent 'VARIABLE is [HEDGE...] TERM'";
    if (at_end()) fail(antecedent ? what : "a consequent 'VARIABLE is [HEDGE...] TERM'");
    const RuleToken& var = next();
    HedgeKind h{};
    if (is_rule_keyword(var.text) || parse_hedge(var.text, h))
      fail_at(var, std::string("a variable name in ") + what);
    p.variable = std::string(var.text);
    p.variable_position = var.position;
    expect_keyword("is", "'is' after the variable '" + p.variable + "'");
    for (;;) {
      if (at_end()) fail("a hedge or a term of '" + p.variable + "'");
      const RuleToken& t = next();
      if (parse_hedge(t.text, h)) {
        if (h == HedgeKind::Any && !antecedent)
          fail_at(t, "a hedge other than 'any' or a term (a consequent needs a term)");
        p.hedges.push_back(h);
        if (h == HedgeKind::Any) {
          p.term_position = t.position;
          return p;  // `any` stands for the whole universe: no term follows
        }
        continue;
      }
      if (is_rule_keyword(t.text)) fail_at(t, "a hedge or a term of '" + p.variable + "'");
      p.term = std::string(t.text);
      p.term_position = t.position;
      return p;
    }
  }

  std::string_view text_;
  RuleParserLimits limits_;
  std::vector<RuleToken> tokens_;
  std::size_t pos_ = 0;
};

}  // namespace detail

/// @brief Parses the text of one rule (syntax only; names are resolved by the engine).
/// @param text e.g. `if gender is Fe and distance is very Near then area is FPA with 0.5`.
/// @param limits bounds on nesting depth and length.
/// @throws RuleError naming the position, the token and what was expected.
template <class Unused = void>
[[nodiscard]] RuleSyntax parse_rule(std::string_view text, const RuleParserLimits& limits = {}) {
  return detail::RuleParser<Unused>(text, limits).parse();
}

}  // namespace proxemics::fuzzy
