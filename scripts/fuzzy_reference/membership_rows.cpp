// Prints tests/fuzzy/fl_membership_rows.inc with fuzzylite 6 (libfuzzylite-dev): the membership
// degree of each term (its FLL type and parameters, the height last when given) at the listed
// points, as tests/fuzzy/membership.cpp probes them. Built and run by scripts/fuzzy_reference.sh;
// the library never links fuzzylite.
#include <fl/Headers.h>

#include <cstdio>
#include <memory>
#include <vector>

namespace {
struct Case {
  const char* type;
  const char* parameters;
  std::vector<double> x;
};
}  // namespace

int main() {
  const Case cases[] = {
      {"Triangle", "0 1 2", {-1, 0, 0.5, 1, 1.5, 2, 3}},
      {"Triangle", "0 1 2 0.5", {0.5, 1}},
      {"Trapezoid", "0 1 2 3", {-1, 0, 0.5, 1, 1.5, 2, 2.5, 3, 4}},
      {"Rectangle", "0 1", {-0.1, 0, 0.5, 1, 1.1}},
      {"Rectangle", "0 1 0.5", {0.5}},
      {"Gaussian", "0 1", {0, 1, 2}},
      {"Gaussian", "0 1 0.5", {0, 1}},
      {"GaussianProduct", "0 1 2 0.5", {-1, 0, 1, 2, 3}},
      {"GaussianProduct", "2 1 0 0.5", {-1, 0, 1, 2}},
      {"Bell", "0 2 3", {0, 1, 2, 4}},
      {"Bell", "0 2 3 0.5", {0, 1}},
      {"Cosine", "0 2", {-1.5, -1, -0.5, 0, 0.5, 1, 1.5}},
      {"Spike", "0 2", {-1, 0, 0.5, 1}},
      {"PiShape", "0 1 2 4", {-1, 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5}},
      {"Sigmoid", "1 2", {0, 1, 2}},
      {"SigmoidDifference", "0 2 3 4", {-1, 0, 2, 4, 6}},
      {"SigmoidDifference", "4 3 2 0", {-1, 2}},
      {"SigmoidProduct", "0 2 -3 4", {-1, 0, 2, 4, 6}},
      {"SShape", "0 2", {-1, 0, 0.5, 1, 1.5, 2, 3}},
      {"ZShape", "0 2", {-1, 0, 0.5, 1, 1.5, 2, 3}},
      {"Ramp", "0 2", {-1, 0, 0.5, 2, 3}},
      {"Ramp", "0 2 0.5", {1, 3}},
      {"Concave", "0 2", {-5, -1, 0, 1, 2, 3}},
      {"Concave", "0 2 0.5", {0, 3}},
      {"Binary", "1 5", {0, 1, 2}},
      {"Binary", "1 0.5", {0, 1, 2}},
      {"Binary", "1 0.5 0.5", {0, 2}},
      {"Constant", "0.3", {0, 1}},
      {"Discrete", "0 0.2 1 1 2 0.5", {-1, 0, 0.5, 1, 1.5, 2, 3}},
      {"Discrete", "0 0.2 1 1 2 0.5 0.5", {-1, 0.5, 1, 1.5, 3}},
      {"Discrete", "0 1", {-1, 0, 1}},
  };
  for (const Case& c : cases) {
    const std::unique_ptr<fl::Term> term(
        fl::FactoryManager::instance()->term()->constructObject(c.type));
    if (!term) {
      std::fprintf(stderr, "membership_rows: fuzzylite has no term '%s'\n", c.type);
      return 1;
    }
    term->configure(c.parameters);
    for (const double x : c.x)
      std::printf("      {\"%s\", \"%s\", %.12f, %.12f},\n", c.type, c.parameters, x,
                  term->membership(x));
  }
  return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
}
