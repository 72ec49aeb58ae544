// fis_eval ENGINE.fll < rows.txt
//
// Evaluates a fuzzy engine read from an FLL file on whitespace-separated rows of input values,
// one value per enabled input variable in the file's order (disabled inputs get NaN). Blank
// lines, lines starting with '#' and a first line of variable names are skipped. Prints one line
// per row: each output variable's value in the file's order, with 17 significant digits, "nan"
// where the default NaN applies. Errors go to stderr ("stdin:LINE: ..." for a bad row) with exit
// status 1; a bad command line exits with 2.
#include <proxemics/fuzzy/fll.hpp>

#include "common/cli.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace cli = proxemics::examples::cli;

const cli::Program program{
    "fis_eval", "usage: fis_eval ENGINE.fll < rows.txt\n",
    "  ENGINE.fll  a fuzzy engine in fuzzylite's FLL format (docs/fll.md)\n"
    "  stdin       rows of input values, one per enabled input variable; '#' comments, blank "
    "lines\n"
    "              and a first line of variable names are skipped; nan and inf are values\n"
    "  stdout      one line per row: the output variables' values, 17 significant digits\n"
    "  --help, -h  this text\n"};

// A first line is a header of variable names when every token is a name as FLL writes them and
// at least one is not a number ("nan" and "inf" are both): "1e400 150 0.5" is a row (whose first
// value is out of range), not a header.
bool is_header(const std::vector<std::string>& tokens) {
  bool all_numbers = true;
  for (const auto& t : tokens) {
    if (!proxemics::fuzzy::detail::fll_valid_name(t)) return false;
    double v = 0.0;
    all_numbers = all_numbers && proxemics::fuzzy::detail::parse_number(t, v);
  }
  return !all_numbers;
}

void print_value(double v) {
  if (std::isnan(v)) {
    std::fputs("nan", stdout);
  } else if (std::isinf(v)) {
    std::fputs(v > 0 ? "inf" : "-inf", stdout);
  } else {
    std::printf("%.17g", v);
  }
}

int evaluate(int argc, char** argv) {
  std::string fll;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.positional() && fll.empty())
      fll = args.current();
    else
      args.unknown();
  }
  if (fll.empty()) throw cli::UsageError("", "no engine file given");

  const auto engine = proxemics::fuzzy::read_fll_file<double>(fll);
  std::vector<std::size_t> enabled;  // indices of the enabled input variables
  for (std::size_t i = 0; i < engine.inputs().size(); ++i)
    if (engine.inputs()[i].enabled) enabled.push_back(i);
  auto ws = engine.make_workspace();
  std::vector<double> in(engine.inputs().size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<double> out(engine.outputs().size());
  std::string line;
  std::size_t line_number = 0;
  bool first_data_line = true;
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("stdin:" + std::to_string(line_number) + ": " + what);
  };
  while (std::getline(std::cin, line)) {
    ++line_number;
    std::istringstream ls(line);
    std::vector<std::string> tokens;
    for (std::string t; ls >> t;) tokens.push_back(t);
    if (tokens.empty() || tokens.front()[0] == '#') continue;
    if (first_data_line && is_header(tokens)) {
      first_data_line = false;
      continue;
    }
    first_data_line = false;
    std::vector<double> values(tokens.size());
    for (std::size_t k = 0; k < tokens.size(); ++k) {
      if (!proxemics::fuzzy::detail::parse_number(tokens[k], values[k])) {
        const bool digits = tokens[k].find_first_of("0123456789") != std::string::npos;
        fail("expected numbers, got '" + tokens[k] + "'" +
             (digits ? " (not a number, or out of the range of double)" : ""));
      }
    }
    if (values.size() != enabled.size())
      fail("expected " + std::to_string(enabled.size()) +
           " values (one per enabled input variable), got " + std::to_string(values.size()));
    for (std::size_t k = 0; k < enabled.size(); ++k) in[enabled[k]] = values[k];
    engine.evaluate(in.data(), out.data(), ws);
    for (std::size_t o = 0; o < out.size(); ++o) {
      if (o) std::fputc(' ', stdout);
      print_value(out[o]);
    }
    std::fputc('\n', stdout);
  }
  cli::check_stdin();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return evaluate(argc, argv); });
}
