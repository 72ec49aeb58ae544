// libFuzzer target: scenario JSON text -> the examples' scenario readers (field_eval's and the
// experiment's), then the field built from it and evaluated at a few points. Any crash, leak, hang
// or sanitizer report is a bug; ScenarioError and std::invalid_argument (a malformed file, a bad
// value, named) are the expected outcome of malformed input.
#include "../../examples/common/experiment_json.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json doc;
  try {
    doc = proxemics::examples::parse_json_text(text, "fuzz.json");
  } catch (const proxemics::examples::ScenarioError&) {
    return 0;
  }
  try {
    const auto s = proxemics::examples::parse_scenario(doc, "fuzz.json");
    const auto field = proxemics::examples::make_field(s);
    const Eigen::Vector2d probes[] = {{0.0, 0.0}, s.robot, {1e300, -1e300}};
    for (const auto& p : probes) (void)field.cost(p);
  } catch (const proxemics::examples::ScenarioError&) {
  } catch (const std::invalid_argument&) {
  }
  try {
    (void)proxemics_examples::parse_experiment_scenario(doc, "fuzz.json");
  } catch (const proxemics::examples::ScenarioError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
