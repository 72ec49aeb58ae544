#pragma once
/// @file
/// @brief The line grammar of fuzzylite's FLL format, read into a plain description (names,
/// numbers and rule texts; nothing resolved yet).

#include <proxemics/fuzzy/rule_parser.hpp>

#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace proxemics::fuzzy {

/// @brief A malformed FLL file; `what()` starts with "FLL line N:" and says what was expected.
class FllError : public std::invalid_argument {
 public:
  /// @param line 1-based line number (0 when the error concerns the whole file).
  FllError(std::size_t line, const std::string& message)
      : std::invalid_argument(line == 0 ? "FLL: " + message
                                        : "FLL line " + std::to_string(line) + ": " + message),
        line_(line),
        message_(message) {}
  /// @brief The same error in a named file: `what()` is "FILE:N: message" ("FILE: message" for line
  /// 0).
  FllError(const std::string& file, std::size_t line, const std::string& message)
      : std::invalid_argument(file + (line == 0 ? std::string() : ":" + std::to_string(line)) +
                              ": " + message),
        line_(line),
        message_(message) {}
  /// @brief 1-based line number of the error (0: the whole file).
  [[nodiscard]] std::size_t line() const noexcept { return line_; }
  /// @brief What was expected, without the file and line.
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::size_t line_;
  std::string message_;
};

/// @brief `term: NAME TYPE PARAMETERS...` as written.
struct FllTermDescription {
  std::string name;
  std::string type;
  std::vector<double> parameters;
  std::size_t line = 0;
};

/// @brief `InputVariable:` or `OutputVariable:` and its properties, as written.
struct FllVariableDescription {
  std::string name;
  std::size_t line = 0;
  bool enabled = true;
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  bool lock_range = false;
  // Output variables only.
  std::string aggregation;  ///< empty or "none": no aggregation
  std::size_t aggregation_line = 0;
  std::string defuzzifier;                         ///< empty or "none": no defuzzifier
  std::vector<std::string> defuzzifier_arguments;  ///< resolution or weighted type
  std::size_t defuzzifier_line = 0;
  double default_value = std::numeric_limits<double>::quiet_NaN();
  bool lock_previous = false;
  std::size_t lock_previous_line = 0;
  std::vector<FllTermDescription> terms;
};

/// @brief `rule: TEXT` with its line.
struct FllRuleDescription {
  std::string text;
  std::size_t line = 0;
};

/// @brief `RuleBlock:` and its properties, as written ("" or "none" for an absent norm).
struct FllRuleBlockDescription {
  std::string name;
  std::size_t line = 0;
  bool enabled = true;
  std::string conjunction, disjunction, implication, activation;
  std::size_t conjunction_line = 0, disjunction_line = 0, implication_line = 0, activation_line = 0;
  std::vector<FllRuleDescription> rules;
};

/// @brief A whole FLL file, as written.
struct FllDescription {
  std::string name;
  std::vector<FllVariableDescription> inputs;
  std::vector<FllVariableDescription> outputs;
  std::vector<FllRuleBlockDescription> rule_blocks;
};

namespace detail {

/// Names as fuzzylite writes them: letters, digits, '_' and '.', not starting with a digit.
inline bool fll_valid_name(std::string_view s) noexcept {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s.front()))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  return true;
}

// A template (of nothing), as detail::RuleParser, so that only a file that reads FLL compiles it.
template <class = void>
class FllSyntaxReader {
 public:
  explicit FllSyntaxReader(std::string_view text) : text_(text) {}

  FllDescription read() {
    std::size_t begin = 0;
    while (begin <= text_.size()) {
      const auto end = text_.find('\n', begin);
      const std::string_view raw =
          text_.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
      ++line_;
      handle(raw);
      if (end == std::string_view::npos) break;
      begin = end + 1;
    }
    return std::move(fll_);
  }

 private:
  static std::string_view fll_trim(std::string_view s) noexcept {
    const char* ws = " \t\r\f\v";
    const auto b = s.find_first_not_of(ws);
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(ws);
    return s.substr(b, e - b + 1);
  }

  static std::vector<std::string_view> fll_split(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      const std::size_t b = i;
      while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i > b) out.push_back(s.substr(b, i - b));
    }
    return out;
  }

  enum class Section { None, Engine, Input, Output, RuleBlock };

  [[noreturn]] void fail(const std::string& message) const { throw FllError(line_, message); }

  bool parse_bool(std::string_view key, std::string_view v) const {
    if (v == "true") return true;
    if (v == "false") return false;
    fail("expected 'true' or 'false' after '" + std::string(key) + ":', got '" + std::string(v) +
         "'");
  }

  double parse_number(std::string_view what, std::string_view v) const {
    double x = 0.0;
    if (!detail::parse_number(v, x))
      fail("expected a number for " + std::string(what) + ", got '" + std::string(v) + "'");
    return x;
  }

  std::string parse_name(std::string_view what, std::string_view v) const {
    if (!fll_valid_name(v))
      fail("expected " + std::string(what) +
           " (letters, digits, '_' or '.', not starting with a digit), got '" + std::string(v) +
           "'");
    return std::string(v);
  }

  // One operator name or "none" (normalised to "").
  std::string parse_operator(std::string_view key, std::string_view value) const {
    const auto words = fll_split(value);
    if (words.size() != 1)
      fail("expected one operator name (or 'none') after '" + std::string(key) + ":'");
    return words[0] == "none" ? std::string() : std::string(words[0]);
  }

  FllVariableDescription& variable() {
    return section_ == Section::Input ? fll_.inputs.back() : fll_.outputs.back();
  }

  void handle(std::string_view raw) {
    const auto hash = raw.find('#');
    std::string_view line = fll_trim(raw.substr(0, hash));
    if (line.empty()) return;
    const auto colon = line.find(':');
    if (colon == std::string_view::npos)
      fail("expected 'key: value', got '" + std::string(line) + "'");
    const std::string_view key = fll_trim(line.substr(0, colon));
    const std::string_view value = fll_trim(line.substr(colon + 1));

    if (key == "Engine" || key == "InputVariable" || key == "OutputVariable" || key == "RuleBlock")
      section_keys_.clear();
    if (key == "Engine") {
      if (seen_engine_) fail("duplicate 'Engine:' section");
      seen_engine_ = true;
      section_ = Section::Engine;
      if (!value.empty()) fll_.name = parse_name("an engine name", value);
      return;
    }
    if (key == "InputVariable" || key == "OutputVariable") {
      FllVariableDescription v;
      v.name = parse_name("a variable name after '" + std::string(key) + ":'", value);
      v.line = line_;
      if (key == "InputVariable") {
        fll_.inputs.push_back(std::move(v));
        section_ = Section::Input;
      } else {
        fll_.outputs.push_back(std::move(v));
        section_ = Section::Output;
      }
      return;
    }
    if (key == "RuleBlock") {
      FllRuleBlockDescription b;
      if (!value.empty()) b.name = parse_name("a rule block name", value);
      b.line = line_;
      fll_.rule_blocks.push_back(std::move(b));
      section_ = Section::RuleBlock;
      return;
    }
    if (key == "description") {
      if (section_ == Section::None) fail("'description:' outside a section");
      return;  // free text, ignored
    }
    switch (section_) {
      case Section::None:
        fail(
            "expected a section ('Engine:', 'InputVariable:', 'OutputVariable:' or 'RuleBlock:') "
            "before '" +
            std::string(key) + ":'");
      case Section::Engine:
        fail("unknown key '" + std::string(key) +
             "' in 'Engine:' (expected 'description:' or a section)");
      case Section::Input:
      case Section::Output: handle_variable(key, value); return;
      case Section::RuleBlock: handle_rule_block(key, value); return;
    }
  }

  // A property given twice in one section would silently replace the first: refused (terms and
  // rules repeat by design). `property` is the canonical name of an aliased key.
  void once(std::string_view property, std::string_view key) {
    const std::string name(property);
    const auto [it, fresh] = section_keys_.emplace(name, line_);
    if (!fresh)
      fail("duplicate key '" + std::string(key) + ":' in this section (first given on line " +
           std::to_string(it->second) + ")");
  }

  void handle_variable(std::string_view key, std::string_view value) {
    FllVariableDescription& v = variable();
    const bool output = section_ == Section::Output;
    if (key != "term") {
      if (key == "accumulation")
        once("aggregation", key);
      else if (key == "lock-valid")
        once("lock-previous", key);
      else
        once(key, key);
    }
    if (key == "enabled") {
      v.enabled = parse_bool(key, value);
      return;
    }
    if (key == "lock-range") {
      v.lock_range = parse_bool(key, value);
      return;
    }
    if (key == "range") {
      const auto w = fll_split(value);
      if (w.size() != 2) fail("expected two numbers 'MINIMUM MAXIMUM' after 'range:'");
      v.minimum = parse_number("the range minimum", w[0]);
      v.maximum = parse_number("the range maximum", w[1]);
      if (std::isnan(v.minimum) || std::isnan(v.maximum) || v.minimum > v.maximum)
        fail("expected 'range: MINIMUM MAXIMUM' with MINIMUM <= MAXIMUM (not nan)");
      return;
    }
    if (key == "term") {
      const auto w = fll_split(value);
      if (w.size() < 2) fail("expected 'term: NAME TYPE PARAMETERS...'");
      FllTermDescription t;
      t.name = parse_name("a term name", w[0]);
      t.type = std::string(w[1]);
      t.line = line_;
      if (t.type == "Function")
        fail("term '" + t.name + "': type 'Function' is not supported (use Linear or Constant)");
      for (std::size_t i = 2; i < w.size(); ++i)
        t.parameters.push_back(parse_number("a parameter of term '" + t.name + "'", w[i]));
      v.terms.push_back(std::move(t));
      return;
    }
    if (output) {
      if (key == "aggregation" || key == "accumulation") {
        v.aggregation = parse_operator(key, value);
        v.aggregation_line = line_;
        return;
      }
      if (key == "defuzzifier") {
        const auto w = fll_split(value);
        if (w.empty() || w.size() > 2)
          fail("expected 'defuzzifier: NAME [RESOLUTION|TYPE]' (or 'none')");
        v.defuzzifier = w[0] == "none" ? std::string() : std::string(w[0]);
        v.defuzzifier_arguments.clear();
        for (std::size_t i = 1; i < w.size(); ++i) v.defuzzifier_arguments.emplace_back(w[i]);
        v.defuzzifier_line = line_;
        return;
      }
      if (key == "default") {
        const auto w = fll_split(value);
        if (w.size() != 1) fail("expected one number (or nan) after 'default:'");
        v.default_value = parse_number("'default:'", w[0]);
        return;
      }
      if (key == "lock-previous" || key == "lock-valid") {
        v.lock_previous = parse_bool(key, value);
        v.lock_previous_line = line_;
        return;
      }
    }
    fail("unknown key '" + std::string(key) + "' in '" +
         (output ? "OutputVariable" : "InputVariable") + ": " + v.name +
         "' (expected enabled, range, lock-range, term" +
         (output ? ", aggregation, defuzzifier, default, lock-previous)" : ")"));
  }

  void handle_rule_block(std::string_view key, std::string_view value) {
    FllRuleBlockDescription& b = fll_.rule_blocks.back();
    if (key != "rule") once(key, key);
    if (key == "enabled") {
      b.enabled = parse_bool(key, value);
      return;
    }
    if (key == "conjunction") {
      b.conjunction = parse_operator(key, value);
      b.conjunction_line = line_;
      return;
    }
    if (key == "disjunction") {
      b.disjunction = parse_operator(key, value);
      b.disjunction_line = line_;
      return;
    }
    if (key == "implication") {
      b.implication = parse_operator(key, value);
      b.implication_line = line_;
      return;
    }
    if (key == "activation") {
      b.activation = parse_operator(key, value);
      b.activation_line = line_;
      return;
    }
    if (key == "rule") {
      if (value.empty()) fail("expected the rule text after 'rule:'");
      b.rules.push_back({std::string(value), line_});
      return;
    }
    fail("unknown key '" + std::string(key) +
         "' in 'RuleBlock:' (expected enabled, conjunction, "
         "disjunction, implication, activation or rule)");
  }

  std::string_view text_;
  std::size_t line_ = 0;
  Section section_ = Section::None;
  bool seen_engine_ = false;
  std::map<std::string, std::size_t> section_keys_;  // single-valued keys of the section -> line
  FllDescription fll_;
};

}  // namespace detail

/// @brief Reads the FLL text into a description (syntax only: names, numbers, rule texts).
/// @throws FllError naming the line and what was expected.
template <class Unused = void>
[[nodiscard]] FllDescription read_fll_description(std::string_view text) {
  return detail::FllSyntaxReader<Unused>(text).read();
}

}  // namespace proxemics::fuzzy
