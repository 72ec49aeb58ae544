// Prints tests/fuzzy/fl_hedge_rows.inc with fuzzylite 6 (libfuzzylite-dev): each hedge at the
// degrees tests/fuzzy/norms.cpp probes, as its check_hedge calls. Built and run by
// scripts/fuzzy_reference.sh; the library never links fuzzylite.
#include <fl/Headers.h>

#include <cstdio>
#include <memory>
#include <vector>

namespace {
struct Case {
  const char* fll_name;
  const char* type;
  std::vector<double> mu;
};
}  // namespace

int main() {
  const Case cases[] = {{"not", "Not", {0.3}},
                        {"very", "Very", {0.3}},
                        {"somewhat", "Somewhat", {0.3}},
                        {"extremely", "Extremely", {0.3, 0.7, 0.5}},
                        {"seldom", "Seldom", {0.1, 0.7, 0.5}},
                        {"any", "Any", {0, 0.3}}};
  for (const Case& c : cases) {
    const std::unique_ptr<fl::Hedge> hedge(
        fl::FactoryManager::instance()->hedge()->constructObject(c.fll_name));
    if (!hedge) {
      std::fprintf(stderr, "hedge_rows: fuzzylite has no hedge '%s'\n", c.fll_name);
      return 1;
    }
    for (const double mu : c.mu)
      std::printf("check_hedge<fz::%s>(T(%.10g), %.12f);\n", c.type, mu, hedge->hedge(mu));
  }
  return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
}
