// proxemics::io's map readers: the PGM and YAML formats, and one case per class of bad input,
// each naming the file, the line and the key.
#include <proxemics/io/cost_grid.hpp>
#include <proxemics/io/occupancy_map.hpp>
#include <proxemics/social/export.hpp>
#include <proxemics/social/grid.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

using namespace proxemics::io;
using Catch::Matchers::Contains;

TEST_CASE("PGM images: P2 and P5, 8 and 16 bits, comments") {
  const PgmImage text = parse_pgm("P2\n# a comment\n3 2\n# another\n9\n0 1 2\n3 4 9\n", "a.pgm");
  CHECK(text.width == 3);
  CHECK(text.height == 2);
  CHECK(text.maxval == 9);
  CHECK(text.at(0, 2) == 2);
  CHECK(text.at(1, 2) == 9);
  const std::string binary8 = std::string("P5 2 1 255\n") + char(7) + char(255);
  CHECK(parse_pgm(binary8, "b.pgm").at(0, 1) == 255);
  const std::string binary16 =
      std::string("P5 1 1 1000\n") + char(3) + char(232);  // big-endian 1000
  CHECK(parse_pgm(binary16, "c.pgm").at(0, 0) == 1000);
}

TEST_CASE("PGM errors name the file, the line and the key") {
  CHECK_THROWS_WITH(parse_pgm("P6\n1 1 255\n", "m.pgm"),
                    Contains("m.pgm: line 1, magic number: must be P2 or P5"));
  CHECK_THROWS_WITH(
      parse_pgm("P2\n2\nx 255\n", "m.pgm"),
      Contains("m.pgm: line 3, height: must be an integer from 1 to 100000, got 'x'"));
  CHECK_THROWS_WITH(parse_pgm("P2\n2 2\n", "m.pgm"),
                    Contains("m.pgm: line 3, maxval: missing: the file ends early"));
  CHECK_THROWS_WITH(parse_pgm("P2 1 1 70000 0", "m.pgm"),
                    Contains("maxval: must be an integer from 1 to 65535"));
  // Sizes are checked before anything is allocated (no std::bad_alloc).
  CHECK_THROWS_WITH(
      parse_pgm("P5\n100000 100000\n255\n", "m.pgm"),
      Contains("m.pgm: line 2, size: 100000 x 100000 pixels exceeds the limit of 25000000 cells"));
  CHECK_THROWS_WITH(parse_pgm("P5 100001 1 255\n", "m.pgm"),
                    Contains("width: must be an integer from 1 to 100000"));
  MapLimits small;
  small.max_cells = 4;
  CHECK_THROWS_WITH(parse_pgm("P2 3 2 9 0 0 0 0 0 0", "m.pgm", small),
                    Contains("exceeds the limit of 4 cells"));
  CHECK_THROWS_WITH(parse_pgm("P5 4 4 255\nabc", "m.pgm"),
                    Contains("m.pgm: line 1, pixels: truncated: the header claims 16 pixels of 1 "
                             "byte(s), the file holds 3"));
  CHECK_THROWS_WITH(parse_pgm("P2 2 1 9\n0\n", "m.pgm"),
                    Contains("m.pgm: line 3, pixels: missing: the file ends early"));
  // A pixel above maxval (it gave a negative occupancy, hence a negative integral cost).
  CHECK_THROWS_WITH(parse_pgm("P2 2 1 9\n0\n10\n", "m.pgm"),
                    Contains("m.pgm: line 3, pixel (row 0, column 1): must be an integer from 0 to "
                             "maxval 9, got '10'"));
  CHECK_THROWS_WITH(parse_pgm("P2 1 1 1\n5\n", "m.pgm"),  // a digit above a one-digit maxval
                    Contains("m.pgm: line 2, pixel (row 0, column 0): must be an integer from 0 to "
                             "maxval 1, got '5'"));
  CHECK(parse_pgm("P2 2 1 1\n1 0\n", "m.pgm").at(0, 0) == 1);
  CHECK_THROWS_WITH(parse_pgm(std::string("P5 2 1 200\n") + char(0) + char(201), "m.pgm"),
                    Contains("m.pgm: pixel (row 0, column 1): 201 is above maxval 200"));
  CHECK_THROWS_WITH(read_pgm("/nonexistent/m.pgm"), Contains("/nonexistent/m.pgm: cannot open"));
}

TEST_CASE("map YAML: keys, defaults and checks") {
  const MapMetadata m = parse_map_yaml(
      "image: \"room #1.pgm\"   # the image\nresolution: 0.05\norigin: [-1.5, 2, 0.0]\nnegate: 1\n"
      "occupied_thresh: 0.7\nfree_thresh: 0.2\nmode: trinary\n",
      "m.yaml");
  CHECK(m.image == "room #1.pgm");
  CHECK(m.resolution == 0.05);
  CHECK(m.origin_x == -1.5);
  CHECK(m.origin_y == 2.0);
  CHECK(m.negate);
  CHECK(m.occupied_thresh == 0.7);
  CHECK(m.free_thresh == 0.2);
  const std::string base = "image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  CHECK(parse_map_yaml(base, "m.yaml").occupied_thresh == 0.65);
  CHECK_THROWS_WITH(parse_map_yaml(base + "resolution: 0.1\n", "m.yaml"),
                    Contains("m.yaml: line 4, resolution: given twice"));
  CHECK_THROWS_WITH(
      parse_map_yaml(base + "occupied_thresh: 1.5\n", "m.yaml"),
      Contains("m.yaml: line 4, occupied_thresh: must be a number in [0, 1], got '1.5'"));
  CHECK_THROWS_WITH(parse_map_yaml(base + "occupied_thresh: 0.2\nfree_thresh: 0.3\n", "m.yaml"),
                    Contains("m.yaml: line 5, free_thresh: must be below occupied_thresh"));
  CHECK_THROWS_WITH(parse_map_yaml(base + "free_thresh: nan\n", "m.yaml"),
                    Contains("m.yaml: line 4, free_thresh: must be a number in [0, 1], got 'nan'"));
  CHECK_THROWS_WITH(parse_map_yaml(base + "negate: 2\n", "m.yaml"),
                    Contains("m.yaml: line 4, negate: must be 0 or 1"));
  CHECK_THROWS_WITH(parse_map_yaml(base + "mode: raw\n", "m.yaml"),
                    Contains("m.yaml: line 4, mode: must be trinary or scale"));
  CHECK_THROWS_WITH(parse_map_yaml(base + "colour: red\n", "m.yaml"),
                    Contains("m.yaml: line 4, colour: unknown key"));
  CHECK_THROWS_WITH(parse_map_yaml(base + "just text\n", "m.yaml"),
                    Contains("m.yaml: line 4: expected 'key: value'"));
  CHECK_THROWS_WITH(parse_map_yaml("image: a.pgm\norigin: [0, 0, 0]\n", "m.yaml"),
                    Contains("m.yaml: resolution: missing (required)"));
  CHECK_THROWS_WITH(parse_map_yaml("image: a.pgm\nresolution: -1\norigin: [0, 0, 0]\n", "m.yaml"),
                    Contains("m.yaml: line 2, resolution: must be a finite number > 0, got '-1'"));
  CHECK_THROWS_WITH(
      parse_map_yaml("image: a.pgm\nresolution: 1\norigin: [0, 0]\n", "m.yaml"),
      Contains("m.yaml: line 3, origin: must be [x, y, yaw] (three numbers), got '[0, 0]'"));
  CHECK_THROWS_WITH(parse_map_yaml("image: a.pgm\nresolution: 1\norigin: 0 0 0\n", "m.yaml"),
                    Contains("m.yaml: line 3, origin: must be [x, y, yaw], got '0 0 0'"));
}

TEST_CASE("an occupancy map becomes a cost field: bottom row first, obstacles NaN") {
  OccupancyMap map;
  map.metadata.resolution = 0.5;
  map.metadata.origin_x = 1.0;
  map.image = parse_pgm("P2 2 2 100\n0 50\n100 90\n", "m.pgm");  // top row: black, grey
  const proxemics::planning::GridCostField f = occupancy_cost_field(map);
  REQUIRE(f.values().rows() == 2);
  CHECK(f.values()(0, 0) == 0.0);  // bottom row, white: free
  CHECK(std::abs(f.values()(0, 1) - 0.1) < 1e-12);
  CHECK(std::isnan(f.values()(1, 0)));  // black: p = 1 > 0.65
  CHECK(f.values()(1, 1) == 0.5);       // grey: p = 0.5, a cost
  CHECK(f.bounds().lower.x() == 1.0);
  map.metadata.negate = true;
  CHECK(std::isnan(occupancy_cost_field(map).values()(1, 1)) == false);
  CHECK(occupancy_cost_field(map).values()(1, 0) == 0.0);
}

TEST_CASE("map errors carry the file, the place and the reason as fields") {
  try {
    (void)parse_map_yaml("image: a.pgm\nresolution: 0.25m\norigin: [0, 0, 0]\n", "m.yaml");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.file() == "m.yaml");
    CHECK(e.key() == "line 2, resolution");
    CHECK(e.reason() == "must be a finite number > 0, got '0.25m'");
  }
  try {
    (void)read_occupancy_map(PROXEMICS_BINARY_DIR);
    FAIL("a directory was read");
  } catch (const Error& e) {
    CHECK(e.reason() == "is a directory, not a file");
  }
}

TEST_CASE("social::write_ros_map -> read_occupancy_map: the same grid, origin and costs") {
  const proxemics::social::Grid<double> grid = proxemics::social::Grid<double>::covering(
      Eigen::Vector2d(-1.0, 2.0), Eigen::Vector2d(1.0, 3.5), 0.25);
  proxemics::social::GridArray<double> values(grid.rows, grid.cols);
  for (Eigen::Index k = 0; k < grid.rows; ++k)
    for (Eigen::Index j = 0; j < grid.cols; ++j)
      values(k, j) = double(k * grid.cols + j);  // max: the last cell
  const std::string base =
      std::string(PROXEMICS_BINARY_DIR) + "/io_round_trip_" +
      std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  proxemics::social::write_ros_map(base, values, grid);
  const OccupancyMap map = read_occupancy_map(base + ".yaml");
  std::remove((base + ".yaml").c_str());
  std::remove((base + ".pgm").c_str());
  REQUIRE(map.rows() == std::size_t(grid.rows));
  REQUIRE(map.cols() == std::size_t(grid.cols));
  CHECK(map.metadata.resolution == 0.25);
  CHECK(map.metadata.origin_x == -1.0);
  CHECK(map.metadata.origin_y == 2.0);
  const double top = values.maxCoeff();
  for (Eigen::Index k = 0; k < grid.rows; ++k)
    for (Eigen::Index j = 0; j < grid.cols; ++j) {
      // docs/model.md: cost c = round(254 F / F_max), read back as occupancy c / 255.
      const double c = std::round(254.0 * values(k, j) / top);
      CHECK(std::abs(map.occupancy(std::size_t(k), std::size_t(j)) - c / 255.0) < 1e-12);
    }
  // Only the lethal cell (c = 254) is above occupied_thresh: one NaN in the cost field.
  const auto f = occupancy_cost_field(map);
  CHECK((f.values().isNaN()).count() == 1);
  CHECK(std::isnan(f.values()(grid.rows - 1, grid.cols - 1)));
}
