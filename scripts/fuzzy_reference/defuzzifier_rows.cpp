// Prints tests/fuzzy/fl_defuzzifier_rows.inc with fuzzylite 6 (libfuzzylite-dev): each integral
// defuzzifier at resolutions 100 and 7 on a Mamdani engine whose three rules fire A (Triangle 1 3
// 5) with a, B (Trapezoid 4 6 7 9) with b and C (Rectangle 8.2 8.8) with b² ("very"), Minimum
// implication, Maximum aggregation, output range [0, 10]. Built and run by
// scripts/fuzzy_reference.sh; the library never links fuzzylite.
#include <fl/Headers.h>

#include <cstdio>
#include <memory>
#include <string>
#include <utility>

int main() {
  const char* const defuzzifiers[] = {"Centroid", "Bisector", "MeanOfMaximum", "SmallestOfMaximum",
                                      "LargestOfMaximum"};
  const int resolutions[] = {100, 7};
  const std::pair<double, double> inputs[] = {{0.5, 0.5}, {0.2, 0.9},  {0.9, 0.2},
                                              {1.0, 1.0}, {0.0, 0.3},  {0.3, 0.0},
                                              {0.7, 0.7}, {0.6, 0.61}, {1.0, 0.95}};
  for (const char* defuzzifier : defuzzifiers) {
    for (const int resolution : resolutions) {
      const std::string fll = std::string() +
                              "Engine: defuzzifiers\n"
                              "InputVariable: a\n  enabled: true\n  range: 0 1\n"
                              "  term: high Ramp 0 1\n"
                              "InputVariable: b\n  enabled: true\n  range: 0 1\n"
                              "  term: high Ramp 0 1\n"
                              "OutputVariable: y\n  enabled: true\n  range: 0 10\n"
                              "  aggregation: Maximum\n  defuzzifier: " +
                              defuzzifier + " " + std::to_string(resolution) +
                              "\n  default: nan\n  lock-previous: false\n"
                              "  term: A Triangle 1 3 5\n  term: B Trapezoid 4 6 7 9\n"
                              "  term: C Rectangle 8.2 8.8\n"
                              "RuleBlock: rules\n  enabled: true\n  conjunction: none\n"
                              "  disjunction: none\n  implication: Minimum\n"
                              "  activation: General\n"
                              "  rule: if a is high then y is A\n"
                              "  rule: if b is high then y is B\n"
                              "  rule: if b is very high then y is C\n";
      const std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
      std::string status;
      if (!engine->isReady(&status)) {
        std::fprintf(stderr, "defuzzifier_rows: the engine is not ready: %s\n", status.c_str());
        return 1;
      }
      for (const auto& [a, b] : inputs) {
        engine->setInputValue("a", a);
        engine->setInputValue("b", b);
        engine->process();
        std::printf("      {\"%s\", %d, %.12f, %.12f, %.12f},\n", defuzzifier, resolution, a, b,
                    engine->getOutputValue("y"));
      }
    }
  }
  return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
}
