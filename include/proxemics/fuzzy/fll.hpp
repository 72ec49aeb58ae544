#pragma once
/// @file
/// @brief Reader for fuzzylite's FLL text format into a RuntimeEngine (see docs/fll.md for the
/// subset read and the differences from fuzzylite).
///
///     auto engine =
///         proxemics::fuzzy::read_fll_file("examples/data/paper_social_relationship.fll");
///     auto ws = engine.make_workspace();
///     engine.evaluate(inputs, outputs, ws);

#include <proxemics/fuzzy/detail/fll_syntax.hpp>
#include <proxemics/fuzzy/runtime_engine.hpp>

#include <cerrno>
#include <charconv>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace proxemics::fuzzy {

namespace detail {

template <class T>
std::vector<typename RuntimeEngine<T>::NamedTerm> fll_terms(const FllVariableDescription& v,
                                                            std::size_t input_count, bool input) {
  std::vector<typename RuntimeEngine<T>::NamedTerm> terms;
  for (const FllTermDescription& t : v.terms) {
    for (const auto& previous : terms)
      if (previous.name == t.name)
        throw FllError(t.line, "duplicate term name '" + t.name + "' in variable '" + v.name + "'");
    if (input && t.type == Linear<T>::fll_name)
      throw FllError(t.line, "input variable '" + v.name + "', term '" + t.name +
                                 "': Linear terms are for Takagi-Sugeno outputs only");
    std::vector<T> p(t.parameters.begin(), t.parameters.end());
    try {
      terms.push_back({t.name, make_runtime_term<T>(t.type, p, t.name, input_count)});
    } catch (const FllError&) {
      throw;
    } catch (const std::invalid_argument& e) {
      throw FllError(t.line, std::string("variable '") + v.name + "', " + e.what());
    }
  }
  return terms;
}

// The properties input and output variables share.
template <class Variable>
void fll_common(const FllVariableDescription& v, Variable& out) {
  using T = decltype(out.minimum);
  out.name = v.name;
  out.minimum = static_cast<T>(v.minimum);
  out.maximum = static_cast<T>(v.maximum);
  out.enabled = v.enabled;
  out.lock_range = v.lock_range;
}

// A template (of the engine's scalar type) so that only a file that reads FLL compiles it.
template <class T>
RuntimeDefuzzifier fll_defuzzifier(const FllVariableDescription& v, std::size_t max_resolution) {
  const std::size_t line = v.defuzzifier_line ? v.defuzzifier_line : v.line;
  if (v.defuzzifier.empty())
    throw FllError(
        line, "output variable '" + v.name +
                  "' needs a defuzzifier (expected 'defuzzifier: NAME [RESOLUTION]', not none)");
  const auto kind = defuzzifier_by_name(v.defuzzifier);
  if (!kind)
    throw FllError(line, "unknown defuzzifier '" + v.defuzzifier +
                             "' (expected Centroid, Bisector, MeanOfMaximum, SmallestOfMaximum, "
                             "LargestOfMaximum, WeightedAverage or WeightedSum)");
  RuntimeDefuzzifier d;
  d.kind = *kind;
  if (v.defuzzifier_arguments.empty()) return d;
  const std::string& arg = v.defuzzifier_arguments.front();
  if (is_integral(d.kind)) {
    unsigned long long r = 0;
    const auto res = std::from_chars(arg.data(), arg.data() + arg.size(), r);
    if (res.ec == std::errc::result_out_of_range ||
        (res.ec == std::errc() && res.ptr == arg.data() + arg.size() &&
         (r < 1 || r > max_resolution)))
      throw FllError(line, "defuzzifier resolution must be an integer in [1, " +
                               std::to_string(max_resolution) + "], got '" + arg + "'");
    if (res.ec != std::errc() || res.ptr != arg.data() + arg.size())
      throw FllError(
          line, "expected an integer resolution after '" + v.defuzzifier + "', got '" + arg + "'");
    d.resolution = static_cast<std::size_t>(r);
  } else if (arg == "Tsukamoto") {
    throw FllError(
        line, "defuzzifier '" + v.defuzzifier + " Tsukamoto' is not supported (only TakagiSugeno)");
  } else if (arg != "TakagiSugeno" && arg != "Automatic") {
    throw FllError(line, "expected 'TakagiSugeno' or 'Automatic' after '" + v.defuzzifier +
                             "', got '" + arg + "'");
  }
  return d;
}

}  // namespace detail

/// @brief Builds a run-time engine from an FLL description.
/// @throws FllError naming the line: unknown term types, norms, defuzzifiers or activations,
/// duplicate names, bad parameter counts or values, and rules with unknown variables or terms.
template <class T = double>
[[nodiscard]] RuntimeEngine<T> make_engine(const FllDescription& fll) {
  RuntimeEngine<T> engine;
  auto check_unique = [&](const FllVariableDescription& v) {
    if (engine.find_input(v.name) != RuntimeEngine<T>::npos ||
        engine.find_output(v.name) != RuntimeEngine<T>::npos)
      throw FllError(v.line, "duplicate variable name '" + v.name + "'");
  };
  for (const FllVariableDescription& v : fll.inputs) {
    check_unique(v);
    typename RuntimeEngine<T>::InputVariable in;
    detail::fll_common(v, in);
    in.terms = detail::fll_terms<T>(v, fll.inputs.size(), true);
    try {
      engine.add_input(std::move(in));
    } catch (const std::invalid_argument& e) {
      throw FllError(v.line, e.what());
    }
  }
  for (const FllVariableDescription& v : fll.outputs) {
    check_unique(v);
    typename RuntimeEngine<T>::OutputVariable out;
    detail::fll_common(v, out);
    out.default_value = static_cast<T>(v.default_value);
    out.lock_previous = v.lock_previous;
    if (!v.aggregation.empty()) {
      out.aggregation = make_snorm(v.aggregation);
      if (!out.aggregation)
        throw FllError(v.aggregation_line, "unknown aggregation operator '" + v.aggregation +
                                               "' (expected an s-norm such as Maximum, or none)");
    }
    out.defuzzifier = detail::fll_defuzzifier<T>(v, RuntimeEngine<T>::max_resolution);
    out.terms = detail::fll_terms<T>(v, fll.inputs.size(), false);
    try {
      engine.add_output(std::move(out));
    } catch (const std::invalid_argument& e) {
      throw FllError(v.line, e.what());
    }
  }
  for (std::size_t i = 0; i < fll.rule_blocks.size(); ++i) {
    const FllRuleBlockDescription& b = fll.rule_blocks[i];
    for (std::size_t j = 0; j < i; ++j)
      if (!b.name.empty() && fll.rule_blocks[j].name == b.name)
        throw FllError(b.line, "duplicate rule block name '" + b.name + "'");
    typename RuntimeEngine<T>::RuleBlock block;
    block.name = b.name;
    block.enabled = b.enabled;
    auto tnorm = [&](const std::string& name, std::size_t line,
                     const char* role) -> std::optional<RuntimeTNorm> {
      if (name.empty()) return std::nullopt;
      auto n = make_tnorm(name);
      if (!n)
        throw FllError(line, std::string("unknown ") + role + " operator '" + name +
                                 "' (expected a t-norm such as Minimum, or none)");
      return n;
    };
    block.conjunction = tnorm(b.conjunction, b.conjunction_line, "conjunction");
    block.implication = tnorm(b.implication, b.implication_line, "implication");
    if (!b.disjunction.empty()) {
      block.disjunction = make_snorm(b.disjunction);
      if (!block.disjunction)
        throw FllError(b.disjunction_line, "unknown disjunction operator '" + b.disjunction +
                                               "' (expected an s-norm such as Maximum, or none)");
    }
    if (!b.activation.empty() && b.activation != "General")
      throw FllError(b.activation_line,
                     "unsupported activation '" + b.activation + "' (expected General)");
    const std::size_t index = engine.add_rule_block(std::move(block));
    for (const FllRuleDescription& r : b.rules) {
      try {
        (void)engine.add_rule(index, r.text);
      } catch (const std::invalid_argument& e) {
        throw FllError(r.line, e.what());
      }
    }
  }
  return engine;
}

/// @brief Reads FLL text into a run-time engine.
/// @throws FllError naming the line and what was expected.
template <class T = double>
[[nodiscard]] RuntimeEngine<T> read_fll(std::string_view text) {
  return make_engine<T>(read_fll_description(text));
}

/// @brief The largest FLL file read_fll_file() reads (a rule base, not a data set).
inline constexpr std::size_t fll_file_max_bytes = std::size_t(16) << 20;

/// @brief Reads an FLL file into a run-time engine.
/// @throws std::runtime_error naming the file when it cannot be read (missing, a directory,
/// larger than fll_file_max_bytes); FllError "FILE:LINE: message" for its contents.
template <class T = double>
[[nodiscard]] RuntimeEngine<T> read_fll_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("cannot open FLL file '" + path + "': it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open FLL file '" + path + "': " + std::strerror(errno));
  std::string text;
  try {
    char buffer[1 << 14];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
      text.append(buffer, static_cast<std::size_t>(in.gcount()));
      if (text.size() > fll_file_max_bytes)
        throw std::runtime_error("FLL file '" + path + "' is larger than " +
                                 std::to_string(fll_file_max_bytes >> 20) + " MB");
      if (!in) break;
    }
  } catch (const std::ios_base::failure&) {  // libstdc++ throws on read errors
    in.setstate(std::ios::badbit);
  }
  if (in.bad())
    throw std::runtime_error("cannot read FLL file '" + path + "': " + std::strerror(errno));
  try {
    return read_fll<T>(text);
  } catch (const FllError& e) {
    throw FllError(path, e.line(), e.message());
  }
}

}  // namespace proxemics::fuzzy
