// Every malformed FLL input is rejected with an FllError naming the line and what was expected.
#include <proxemics/fuzzy/fll.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using namespace proxemics::fuzzy;
using Catch::Matchers::Contains;

namespace {

// A small valid engine; each test replaces one line (1-based) or appends lines.
const std::string base_lines[] = {
    "Engine: e",                       // 1
    "InputVariable: x",                // 2
    "  enabled: true",                 // 3
    "  range: 0 1",                    // 4
    "  term: lo Ramp 1 0",             // 5
    "  term: hi Ramp 0 1",             // 6
    "OutputVariable: y",               // 7
    "  range: 0 1",                    // 8
    "  aggregation: Maximum",          // 9
    "  defuzzifier: Centroid 100",     // 10
    "  default: nan",                  // 11
    "  term: a Triangle 0 0.25 0.5",   // 12
    "  term: b Triangle 0.5 0.75 1",   // 13
    "RuleBlock: r",                    // 14
    "  conjunction: Minimum",          // 15
    "  disjunction: Maximum",          // 16
    "  implication: Minimum",          // 17
    "  activation: General",           // 18
    "  rule: if x is lo then y is a",  // 19
};

std::string with_line(std::size_t line, const std::string& replacement) {
  std::string s;
  std::size_t n = 0;
  for (const std::string& l : base_lines) s += (++n == line ? replacement : l) + "\n";
  return s;
}

struct Failure {
  std::size_t line = 0;
  std::string message;
};

Failure failure(const std::string& text) {
  try {
    (void)read_fll<double>(text);
  } catch (const FllError& e) {
    return {e.line(), e.what()};
  }
  return {0, "(no error)"};
}

void check_error(std::size_t line, const std::string& replacement, std::size_t expected_line,
                 const std::string& expected_text) {
  const Failure f = failure(with_line(line, replacement));
  INFO("replacing line " << line << " by '" << replacement << "': " << f.message);
  CHECK(f.line == expected_line);
  CHECK_THAT(f.message, Contains("FLL line " + std::to_string(expected_line) + ":") &&
                            Contains(expected_text));
}

}  // namespace

TEST_CASE("FLL: the base engine of the error tests is valid", "[fuzzy][fll]") {
  CHECK(failure(with_line(0, "")).message == "(no error)");
  const auto e = read_fll<double>(with_line(0, ""));
  CHECK(e.inputs().size() == 1);
  CHECK(e.rule_count() == 1);
}

TEST_CASE("FLL errors: line syntax", "[fuzzy][fll][errors]") {
  check_error(4, "  range 0 1", 4, "expected 'key: value'");
  check_error(1, "  term: lo Ramp 1 0", 1, "expected a section");
  check_error(3, "  enabled: yes", 3, "expected 'true' or 'false'");
  check_error(3, "  colour: blue", 3, "unknown key 'colour'");
  check_error(15, "  conjuction: Minimum", 15, "unknown key 'conjuction'");
  check_error(4, "  range: 0", 4, "two numbers");
  check_error(4, "  range: 0 one", 4, "expected a number for the range maximum, got 'one'");
  check_error(4, "  range: 1 0", 4, "MINIMUM <= MAXIMUM");
  check_error(11, "  default: maybe", 11, "expected a number");
  check_error(2, "InputVariable: 2x", 2, "variable name");
  check_error(1, "Engine: e\nEngine: f", 2, "duplicate 'Engine:'");
  check_error(5, "  term: lo", 5, "expected 'term: NAME TYPE PARAMETERS...'");
  check_error(19, "  rule:", 19, "rule text");
}

TEST_CASE("FLL errors: terms", "[fuzzy][fll][errors]") {
  check_error(5, "  term: lo Wiggle 1 0", 5, "unknown term type 'Wiggle'");
  check_error(12, "  term: a Triangle 0 0.25", 12, "expected 3 parameters");
  check_error(12, "  term: a Triangle 0 0.25 0.5 1 2", 12, "expected 3 parameters");
  check_error(5, "  term: lo Gaussian 0.5 -1", 5, "standard deviation");
  check_error(5, "  term: lo Ramp 1 zero", 5,
              "expected a number for a parameter of term 'lo', got 'zero'");
  check_error(6, "  term: lo Ramp 0 1", 6, "duplicate term name 'lo'");
  check_error(5, "  term: lo Function x*x", 5, "'Function' is not supported");
  check_error(5, "  term: lo Linear 1 0", 5, "Linear terms are for Takagi-Sugeno outputs only");
  check_error(12, "  term: a Linear 1 0", 7, "Linear needs WeightedAverage or WeightedSum");
}

TEST_CASE("FLL errors: variables, norms and defuzzifiers", "[fuzzy][fll][errors]") {
  check_error(7, "OutputVariable: x", 7, "duplicate variable name 'x'");
  check_error(9, "  aggregation: Maximal", 9, "unknown aggregation operator 'Maximal'");
  check_error(9, "  aggregation: Minimum", 9,
              "unknown aggregation operator 'Minimum'");  // a t-norm
  check_error(9, "  aggregation: none", 7, "needs an aggregation operator");
  check_error(10, "  defuzzifier: Middle 100", 10, "unknown defuzzifier 'Middle'");
  check_error(10, "  defuzzifier: none", 10, "needs a defuzzifier");
  check_error(10, "  defuzzifier: Centroid 0", 10, "resolution must be an integer in [1, 100000]");
  check_error(10, "  defuzzifier: Centroid 100000000000000000000000", 10,
              "resolution must be an integer");
  check_error(10, "  defuzzifier: Centroid 1e3", 10, "integer resolution");
  check_error(10, "  defuzzifier: Centroid -5", 10, "integer resolution");
  check_error(10, "  defuzzifier: WeightedAverage Tsukamoto", 10, "Tsukamoto' is not supported");
  check_error(10, "  defuzzifier: WeightedAverage Sideways", 10, "'TakagiSugeno' or 'Automatic'");
  check_error(10, "  defuzzifier: WeightedAverage", 7, "supports Constant and Linear terms only");
  check_error(8, "  range: 0 inf", 7, "finite range");
  check_error(15, "  conjunction: Maximum", 15, "unknown conjunction operator 'Maximum'");
  check_error(16, "  disjunction: Minimum", 16, "unknown disjunction operator 'Minimum'");
  check_error(17, "  implication: Clip", 17, "unknown implication operator 'Clip'");
  check_error(18, "  activation: Highest 2", 18, "expected one operator name");
  check_error(18, "  activation: Proportional", 18, "unsupported activation 'Proportional'");
  check_error(14, "RuleBlock: r\nRuleBlock: r", 15, "duplicate rule block name 'r'");
}

TEST_CASE("FLL errors: rules", "[fuzzy][fll][errors]") {
  check_error(19, "  rule: if z is lo then y is a", 19, "unknown input variable 'z'");
  check_error(19, "  rule: if x is mid then y is a", 19,
              "unknown term 'mid' of input variable 'x'");
  check_error(19, "  rule: if x is lo then w is a", 19, "unknown output variable 'w'");
  check_error(19, "  rule: if x is lo then y is c", 19, "unknown term 'c' of output variable 'y'");
  check_error(19, "  rule: if y is a then y is a", 19, "output variable 'y' in an antecedent");
  check_error(19, "  rule: if x is lo y is a", 19, "expected 'and', 'or', ')' or 'then'");
  check_error(19, "  rule: if x is lo then y is a with much", 19,
              "finite number as the rule weight");
  check_error(15, "  conjunction: none\n  rule: if x is lo and x is hi then y is a", 16,
              "no conjunction operator");
  check_error(16, "  disjunction: none\n  rule: if x is lo or x is hi then y is a", 17,
              "uses 'or'");
  CHECK(failure(with_line(16, "  disjunction: none")).message ==
        "(no error)");  // no rule uses 'or'
  check_error(17, "  implication: none", 19, "needs an implication operator");
}

TEST_CASE("FLL errors: bounded work on hostile input", "[fuzzy][fll][errors]") {
  std::string deep = "  rule: if ";
  for (int i = 0; i < 500; ++i) deep += "( ";
  deep += "x is lo";
  for (int i = 0; i < 500; ++i) deep += " )";
  check_error(19, deep + " then y is a", 19, "nesting too deep");
  std::string many = "  defuzzifier: Centroid 100000";
  for (int i = 0; i < 120; ++i) many += "\n  term: c" + std::to_string(i) + " Triangle 0 1 1";
  check_error(10, many, 7, "too many samples");
}

TEST_CASE("FLL errors: read_fll_file names the file", "[fuzzy][fll][errors]") {
  CHECK_THROWS_WITH(read_fll_file<double>("no/such/file.fll"),
                    Contains("cannot open FLL file 'no/such/file.fll'"));
  const std::string dir = PROXEMICS_BINARY_DIR;
  CHECK_THROWS_WITH(read_fll_file<double>(dir),
                    Contains("cannot open FLL file '" + dir + "': it is a directory"));
  // One byte over the 16 MB limit (a sparse file: nothing is written but its size).
  const std::string big = dir + "/fll_errors_too_large.fll";
  std::ofstream(big).close();
  std::filesystem::resize_file(big, fll_file_max_bytes + 1);
  CHECK_THROWS_WITH(read_fll_file<double>(big),
                    Contains("FLL file '" + big + "' is larger than 16 MB"));
  std::filesystem::remove(big);
}
