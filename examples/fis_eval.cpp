// fis_eval ENGINE.fll < rows.txt
//
// Evaluates a fuzzy engine read from an FLL file on whitespace-separated rows of input values,
// one value per enabled input variable in the file's order (disabled inputs get NaN). Blank
// lines, lines starting with '#' and a first line of variable names are skipped. Prints one line
// per row: each output variable's value in the file's order, with 17 significant digits, "nan"
// where the default NaN applies. Errors go to stderr with exit status 1.
#include <proxemics/fuzzy/fll.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

bool parse_value(const std::string& token, double& out) {
  return proxemics::fuzzy::detail::parse_number(token, out);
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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fis_eval ENGINE.fll < rows.txt\n";
    return 2;
  }
  try {
    const auto engine = proxemics::fuzzy::read_fll_file<double>(argv[1]);
    std::vector<std::size_t> enabled;  // indices of the enabled input variables
    for (std::size_t i = 0; i < engine.inputs().size(); ++i)
      if (engine.inputs()[i].enabled) enabled.push_back(i);
    auto ws = engine.make_workspace();
    std::vector<double> in(engine.inputs().size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<double> out(engine.outputs().size());
    std::string line;
    std::size_t line_number = 0;
    bool first_data_line = true;
    while (std::getline(std::cin, line)) {
      ++line_number;
      std::istringstream ls(line);
      std::vector<std::string> tokens;
      for (std::string t; ls >> t;) tokens.push_back(t);
      if (tokens.empty() || tokens.front()[0] == '#') continue;
      std::vector<double> values(tokens.size());
      bool numeric = true;
      for (std::size_t k = 0; k < tokens.size(); ++k) numeric = numeric && parse_value(tokens[k], values[k]);
      if (!numeric && first_data_line) {  // the header of variable names
        first_data_line = false;
        continue;
      }
      first_data_line = false;
      if (!numeric) {
        std::cerr << "fis_eval: line " << line_number << ": expected numbers, got '" << line << "'\n";
        return 1;
      }
      if (values.size() != enabled.size()) {
        std::cerr << "fis_eval: line " << line_number << ": expected " << enabled.size()
                  << " values (one per enabled input variable), got " << values.size() << "\n";
        return 1;
      }
      for (std::size_t k = 0; k < enabled.size(); ++k) in[enabled[k]] = values[k];
      engine.evaluate(in.data(), out.data(), ws);
      for (std::size_t o = 0; o < out.size(); ++o) {
        if (o) std::fputc(' ', stdout);
        print_value(out[o]);
      }
      std::fputc('\n', stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "fis_eval: " << e.what() << "\n";
    return 1;
  }
}
