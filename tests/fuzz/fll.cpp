// libFuzzer target: FLL text -> FllError or an engine, which is then evaluated on a few rows.
// Any crash, leak, hang or sanitizer report is a bug; exceptions derived from
// std::invalid_argument are the expected outcome of malformed input.
#include <proxemics/fuzzy/fll.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto engine = proxemics::fuzzy::read_fll<double>(text);
    auto ws = engine.make_workspace();
    std::vector<double> in(engine.inputs().size()), out(engine.outputs().size());
    const double probes[] = {0.0,    0.5,   1.0,
                             -1e300, 1e300, std::numeric_limits<double>::quiet_NaN()};
    for (double p : probes) {
      for (std::size_t i = 0; i < in.size(); ++i) in[i] = p * static_cast<double>(i + 1);
      engine.evaluate(in.data(), out.data(), ws);
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
