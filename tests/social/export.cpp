// The map_server export: the cost mapping, the PGM layout, the YAML keys.
#include <proxemics/social/export.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

using Catch::Matchers::Contains;
using proxemics::social::costmap_costs;
using proxemics::social::CostmapOptions;
using proxemics::social::Grid;
using proxemics::social::GridArray;
using proxemics::social::map_yaml;
using proxemics::social::pgm_image;
using proxemics::social::write_ros_map;

TEST_CASE("costs are 254·F/F_lethal, clamped to 0..254", "[social][export]") {
  GridArray<double> values(2, 3);
  values << 0.0, 0.5, 1.0, 2.0, -0.1, 0.25;
  const auto costs = costmap_costs(values, 1.0);
  REQUIRE(costs.size() == 6);
  CHECK(int(costs[0]) == 0);
  CHECK(int(costs[1]) == 127);
  CHECK(int(costs[2]) == 254);
  CHECK(int(costs[3]) == 254);  // above the lethal value: lethal
  CHECK(int(costs[4]) == 0);
  CHECK(int(costs[5]) == 64);  // round(63.5)
  CHECK_THROWS_WITH(costmap_costs(values, 0.0), Contains("'lethal_value'"));
}

TEST_CASE("the PGM puts the highest row first and inverts the costs", "[social][export]") {
  const std::vector<std::uint8_t> costs{0, 10, 20, 254, 100, 5};  // 2 rows × 3 cols
  const std::string pgm = pgm_image(costs, 2, 3);
  const std::string header = "P5\n3 2\n255\n";
  REQUIRE(pgm.size() == header.size() + 6);
  CHECK(pgm.substr(0, header.size()) == header);
  const auto px = [&](std::size_t k) {
    return int(static_cast<unsigned char>(pgm[header.size() + k]));
  };
  CHECK(px(0) == 1);  // row 1, col 0: cost 254
  CHECK(px(1) == 155);
  CHECK(px(2) == 250);
  CHECK(px(3) == 255);  // row 0, col 0: cost 0 → white (free)
  CHECK(px(5) == 235);
  CHECK_THROWS_AS(pgm_image(costs, 3, 3), std::invalid_argument);
}

TEST_CASE("the YAML carries what map_server reads", "[social][export]") {
  Grid<double> g;
  g.origin = {-1.5, 2.25};
  g.resolution = 0.05;
  const std::string yaml = map_yaml("room.pgm", g);
  CHECK_THAT(yaml, Contains("image: room.pgm\n"));
  CHECK_THAT(yaml, Contains("resolution: 0.05"));
  CHECK_THAT(yaml, Contains("origin: [-1.5, 2.25, 0.0]"));
  CHECK_THAT(yaml, Contains("negate: 0\n"));
  CHECK_THAT(yaml, Contains("occupied_thresh: 0.994"));
  CHECK_THAT(yaml, Contains("free_thresh: 0.002"));
  CHECK_THAT(yaml, Contains("mode: scale"));
}

TEST_CASE("write_ros_map writes both files; the map maximum is lethal by default",
          "[social][export]") {
  Grid<double> g;
  g.resolution = 0.1;
  g.rows = 2;
  g.cols = 2;
  GridArray<double> values(2, 2);
  values << 0.0, 0.1, 0.2, 0.4;
  const std::string base = std::string(PROXEMICS_BINARY_DIR) + "/social_export_test";
  write_ros_map(base, values, g);
  std::ifstream pgm(base + ".pgm", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(pgm)), std::istreambuf_iterator<char>());
  REQUIRE(bytes.size() == std::string("P5\n2 2\n255\n").size() + 4);
  // The top image row is grid row 1: F = 0.2 (cost 127 of the maximum 0.4), then 0.4 (lethal).
  CHECK(int(static_cast<unsigned char>(bytes[bytes.size() - 4])) == 255 - 127);
  CHECK(int(static_cast<unsigned char>(bytes[bytes.size() - 3])) == 1);
  CHECK(int(static_cast<unsigned char>(bytes[bytes.size() - 2])) == 255);
  std::ifstream yaml(base + ".yaml");
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Contains("image: social_export_test.pgm"));
  CHECK_THROWS_AS(write_ros_map(base, GridArray<double>(3, 2), g), std::invalid_argument);
  CHECK_THROWS_AS(write_ros_map("/nonexistent-dir/x", values, g), std::runtime_error);
  std::remove((base + ".pgm").c_str());
  std::remove((base + ".yaml").c_str());
}
