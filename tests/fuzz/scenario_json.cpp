// libFuzzer target: scenario JSON text -> proxemics::io's scenario readers (the scene and the
// experiment's scenario), then the scene's field built and evaluated at a few points. Any crash,
// leak, hang, sanitizer report or exception other than io::Error is a bug; io::Error (a malformed
// file or a refused value, named by file and key) is the expected outcome of malformed input.
#include <proxemics/io/scenario_json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto scene = proxemics::io::parse_scene(text, "fuzz.json");
    const auto field = proxemics::io::social_field(scene);
    const Eigen::Vector2d probes[] = {{0.0, 0.0}, scene.robot, {1e300, -1e300}};
    for (const auto& p : probes) (void)field.cost(p);
  } catch (const proxemics::io::Error&) {
  }
  try {
    (void)proxemics::io::parse_scenario(text, "fuzz.json");
  } catch (const proxemics::io::Error&) {
  }
  return 0;
}
