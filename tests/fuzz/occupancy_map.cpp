// libFuzzer target: map_server YAML text and PGM images -> io::Error or a map, whose
// cost grid is then built and probed. The input's first byte picks the reader (even: PGM, odd:
// YAML); the rest is the file. Any crash, leak, hang, std::bad_alloc or sanitizer report is a bug;
// io::Error (naming the file, line and key) is the expected outcome of malformed input.
#include <proxemics/io/cost_grid.hpp>
#include <proxemics/io/occupancy_map.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  proxemics::io::MapLimits limits;  // small enough for the fuzzer's memory limit
  limits.max_side = 4096;
  limits.max_cells = 1 << 20;
  try {
    if (data[0] % 2 == 0) {
      proxemics::io::OccupancyMap map;
      map.metadata.resolution = 0.05;
      map.image = proxemics::io::parse_pgm(text, "fuzz.pgm", limits);
      // What a reader must guarantee: the size it read, and no pixel above maxval (an occupancy
      // outside [0, 1] gave negative costs).
      if (map.image.pixels.size() != map.image.width * map.image.height) __builtin_trap();
      for (const auto pixel : map.image.pixels)
        if (pixel > map.image.maxval) __builtin_trap();
      const auto field = proxemics::io::occupancy_cost_field(map);
      const auto b = field.bounds();
      (void)field.cost(b.lower);
      (void)field.cost(0.5 * (b.lower + b.upper));
      (void)field.cost(b.upper);
    } else {
      const auto m = proxemics::io::parse_map_yaml(text, "fuzz.yaml");
      if (!(m.resolution > 0.0) || !(m.free_thresh < m.occupied_thresh)) __builtin_trap();
    }
  } catch (const proxemics::io::Error&) {
  }
  return 0;
}
