#include <proxemics/fuzzy/rule_parser.hpp>

#include <catch2/catch.hpp>

#include <string>

using namespace proxemics::fuzzy;
using Catch::Matchers::Contains;

namespace {
// Prints the antecedent tree as a fully parenthesised string, hedges included.
std::string show(const RuleSyntax& r, std::size_t node) {
  const AntecedentNode& n = r.nodes[node];
  if (n.kind == AntecedentNode::Kind::Proposition) {
    const PropositionSyntax& p = r.propositions[n.proposition];
    std::string s = p.variable + " is";
    for (HedgeKind h : p.hedges) s += std::string(" ") + hedge_keyword(h);
    if (!p.term.empty()) s += " " + p.term;
    return s;
  }
  return "(" + show(r, n.left) + (n.kind == AntecedentNode::Kind::And ? " and " : " or ") +
         show(r, n.right) + ")";
}
std::string show(const RuleSyntax& r) { return show(r, r.nodes.size() - 1); }
}  // namespace

TEST_CASE("rule text: the issue's example parses with hedges, parentheses and a weight",
          "[fuzzy][rule]") {
  const RuleSyntax r = parse_rule(
      "if gender is Fe and distance is very Near or (relationship is not Str) then area is FPA "
      "with 0.5");
  CHECK(show(r) == "((gender is Fe and distance is very Near) or relationship is not Str)");
  REQUIRE(r.consequents.size() == 1);
  CHECK(r.consequents[0].variable == "area");
  CHECK(r.consequents[0].term == "FPA");
  CHECK(r.has_weight);
  CHECK(r.weight == 0.5);
  CHECK(r.nodes.size() == 5);  // post-order: 3 leaves + 2 operators, root last
}

TEST_CASE("rule text: 'and' binds tighter than 'or'; chains associate to the left",
          "[fuzzy][rule]") {
  CHECK(show(parse_rule("if a is x or b is y and c is z then o is t")) ==
        "(a is x or (b is y and c is z))");
  CHECK(show(parse_rule("if a is x and b is y or c is z then o is t")) ==
        "((a is x and b is y) or c is z)");
  CHECK(show(parse_rule("if a is x or b is y or c is z then o is t")) ==
        "((a is x or b is y) or c is z)");
  CHECK(show(parse_rule("if a is x and (b is y or c is z) then o is t")) ==
        "(a is x and (b is y or c is z))");
  CHECK(show(parse_rule("if ((a is x)) then o is t")) == "a is x");
  CHECK(show(parse_rule("if(a is x)then o is t")) == "a is x");  // parentheses need no blanks
}

TEST_CASE("rule text: every hedge, in written order, and 'any' ends a proposition",
          "[fuzzy][rule]") {
  const RuleSyntax r =
      parse_rule("if a is not very somewhat extremely seldom x and b is very any then o is t");
  REQUIRE(r.propositions.size() == 2);
  CHECK(r.propositions[0].hedges ==
        std::vector<HedgeKind>{HedgeKind::Not, HedgeKind::Very, HedgeKind::Somewhat,
                               HedgeKind::Extremely, HedgeKind::Seldom});
  CHECK(r.propositions[1].hedges == std::vector<HedgeKind>{HedgeKind::Very, HedgeKind::Any});
  CHECK(r.propositions[1].term.empty());
}

TEST_CASE("rule text: several consequents, with hedges; no weight means 1", "[fuzzy][rule]") {
  const RuleSyntax r = parse_rule("if a is x then o is very t and p is not u");
  REQUIRE(r.consequents.size() == 2);
  CHECK(r.consequents[0].hedges == std::vector<HedgeKind>{HedgeKind::Very});
  CHECK(r.consequents[1].variable == "p");
  CHECK(r.consequents[1].hedges == std::vector<HedgeKind>{HedgeKind::Not});
  CHECK_FALSE(r.has_weight);
  CHECK(r.weight == 1.0);
  CHECK(parse_rule("if a is x then o is t with 1e-1").weight == 0.1);
}

TEST_CASE("rule text: errors name the position, the token and what was expected", "[fuzzy][rule]") {
  auto message = [](const std::string& text) {
    try {
      (void)parse_rule(text);
    } catch (const RuleError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK_THAT(message("when a is x then o is t"),
             Contains("position 0") && Contains("'when'") && Contains("'if'"));
  CHECK_THAT(message("if a x then o is t"),
             Contains("position 5") && Contains("'x'") && Contains("'is'"));
  CHECK_THAT(message("if a is x o is t"), Contains("'o'") && Contains("'then'"));
  CHECK_THAT(message("if a is x then"), Contains("end of rule") && Contains("consequent"));
  CHECK_THAT(message("if a is x then o is t with"), Contains("end of rule") && Contains("weight"));
  CHECK_THAT(message("if a is x then o is t with heavy"),
             Contains("'heavy'") && Contains("finite number"));
  CHECK_THAT(message("if a is x then o is t with 0.5 extra"),
             Contains("'extra'") && Contains("end of the rule"));
  CHECK_THAT(message("if (a is x then o is t"), Contains("'then'") && Contains("')'"));
  CHECK_THAT(message("if a is x) then o is t"), Contains("')'") && Contains("'then'"));
  CHECK_THAT(message("if a is x then o is any"),
             Contains("'any'") && Contains("consequent needs a term"));
  CHECK_THAT(message("if a is x then o is t or p is u"), Contains("'or'"));
  CHECK_THAT(message("if a is very then o is t"), Contains("'then'") && Contains("term"));
  CHECK_THAT(message("if is a x then o is t"), Contains("'is'") && Contains("variable name"));
  CHECK_THAT(message(""), Contains("'if'"));
  CHECK_THAT(message("if a is x and then o is t"), Contains("'then'") && Contains("variable name"));
}

TEST_CASE("rule text: nesting depth is bounded with a clear error", "[fuzzy][rule]") {
  std::string deep = "if ";
  for (int i = 0; i < 1000; ++i) deep += "(";
  deep += "a is x";
  for (int i = 0; i < 1000; ++i) deep += ")";
  deep += " then o is t";
  CHECK_THROWS_WITH(parse_rule(deep), Contains("nesting too deep"));
  RuleParserLimits limits;
  limits.max_nesting = 3;
  CHECK_NOTHROW(parse_rule("if (((a is x))) then o is t", limits));
  CHECK_THROWS_AS(parse_rule("if ((((a is x)))) then o is t", limits), RuleError);
  limits.max_tokens = 5;
  CHECK_THROWS_WITH(parse_rule("if a is x then o is t", limits), Contains("more than 5 tokens"));
}
