// Prints tests/fuzzy/fl_norm_rows.inc with fuzzylite 6 (libfuzzylite-dev): the norms at the
// edges of fuzzylite's 1e-6 tolerance, as check_norm calls of tests/fuzzy/norms.cpp. Built and
// run by scripts/fuzzy_reference.sh; the library never links fuzzylite.
#include <fl/Headers.h>

#include <cstdio>
#include <memory>
#include <string>

namespace {
struct Case {
  const char* norm;
  double a, b;
};
// A C++ double literal of v, shortest first ("1.0", not "1": both arguments deduce one type).
std::string literal(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  std::string s = text;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

int main() {
  const Case cases[] = {{"DrasticProduct", 0.9999995, 0.4},
                        {"NilpotentMinimum", 0.5000003, 0.5},
                        {"NilpotentMaximum", 0.4999997, 0.5},
                        {"DrasticSum", 0.0000003, 0.4},
                        {"HamacherSum", 0.9999999, 1.0}};
  for (const Case& c : cases) {
    const std::string name = c.norm;
    fl::FactoryManager& factories = *fl::FactoryManager::instance();
    std::unique_ptr<fl::Norm> norm;
    if (factories.tnorm()->hasConstructor(name))
      norm.reset(factories.tnorm()->constructObject(name));
    else if (factories.snorm()->hasConstructor(name))
      norm.reset(factories.snorm()->constructObject(name));
    if (!norm) {
      std::fprintf(stderr, "norm_rows: fuzzylite has no norm '%s'\n", c.norm);
      return 1;
    }
    std::printf("check_norm<fz::%s>(%s, %s, %.12f);\n", c.norm, literal(c.a).c_str(),
                literal(c.b).c_str(), norm->compute(c.a, c.b));
  }
  return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
}
