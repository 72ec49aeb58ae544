// The experiment's scenario files: the five shipped scenarios load, and every malformed file is a
// clear error naming the key.
#include <proxemics/io/scenario_json.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

using Catch::Matchers::Contains;
using proxemics::io::read_scenario;

namespace {
const std::string kScenarios = std::string(PROXEMICS_SOURCE_DIR) + "/examples/scenarios/";

// Writes `text` to a temporary file of its own and loads it. CTest runs the test cases of this
// file as separate processes at once, so the name is unique per process and call.
proxemics::experiment::Scenario load_text(const std::string& text) {
  static int calls = 0;
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::string path = std::string(PROXEMICS_BINARY_DIR) + "/scenario_under_test_" +
                           std::to_string(stamp) + "_" + std::to_string(++calls) + ".json";
  std::ofstream(path) << text;
  struct Remove {
    std::string path;
    ~Remove() { std::remove(path.c_str()); }
  } remove_after{path};
  return read_scenario(path);
}

// people4.json with one substitution applied (the file must contain `from`).
std::string people4_with(const std::string& from, const std::string& to) {
  std::ifstream in(kScenarios + "people4.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("the five paper scenarios load with the geometry of docs/reproduction.md",
          "[experiment][scenario]") {
  const auto s3 = read_scenario(kScenarios + "people3.json");
  CHECK(s3.people.size() == 3);
  CHECK(s3.name == "3 people");
  CHECK_THAT(s3.people[0].position.y(), Catch::Matchers::WithinAbs(3.9 - 1.6, 1e-6));  // at -90°
  CHECK(s3.truth.means[0] == 0.2);
  CHECK(s3.protocol.means.initial[2] == 1.0);
  CHECK(s3.protocol.learning.iterations == 20000);
  CHECK(read_scenario(kScenarios + "people5.json").people.size() == 5);
  const auto in = read_scenario(kScenarios + "people4_facing_in.json");
  const auto out = read_scenario(kScenarios + "people4_facing_out.json");
  for (std::size_t i = 0; i < 4; ++i) {
    const double d = std::remainder(in.people[i].facing - out.people[i].facing, 2 * proxemics::pi);
    CHECK_THAT(std::abs(d), Catch::Matchers::WithinAbs(proxemics::pi, 1e-6));
  }
}

TEST_CASE("the field, robot and people are read by the scene reader", "[experiment][scenario]") {
  SECTION("a standing person needs no velocity") {
    const auto s =
        load_text(people4_with("\"velocity\": [\n        0.0,\n        0.0\n      ],", ""));
    CHECK(s.people[0].velocity.norm() == 0.0);
  }
  SECTION("a walking person's velocity is read") {
    const auto s =
        load_text(people4_with("\"velocity\": [\n        0.0,", "\"velocity\": [\n        0.3,"));
    CHECK(s.people[0].velocity.x() == 0.3);
  }
  SECTION(
      "field_eval's optional map extent is not an experiment key (the experiment has its room)") {
    CHECK_THROWS_WITH(load_text(people4_with(
                          "\"experiment\": {",
                          "\"map\": {\"origin\": [0, 0], \"size\": [1, 1]}, \"experiment\": {")),
                      Contains("map: is not a known key"));
  }
  SECTION("the field's combination is read") {
    const auto s = load_text(people4_with("\"frontal_law\": \"paper\"",
                                          "\"frontal_law\": \"paper\", \"combination\": \"max\""));
    CHECK(s.field.combination == proxemics::social::Combination::max);
  }
}

TEST_CASE("malformed scenario files are errors naming the key", "[experiment][scenario]") {
  SECTION("a missing file, invalid JSON") {
    CHECK_THROWS_WITH(read_scenario(kScenarios + "no_such_file.json"), Contains("cannot open"));
    CHECK_THROWS_WITH(load_text("{\"people\": ["), Contains("not valid JSON"));
  }
  SECTION("a missing key") {
    // The key is removed (a renamed key would be refused as unknown first).
    CHECK_THROWS_WITH(load_text(people4_with("\"gender\": \"M\",\n      \"relationship\": 0.8",
                                             "\"gender\": \"M\"")),
                      Contains("people[0].relationship: is missing"));
    CHECK_THROWS_WITH(load_text(people4_with("\"sigma_f0\": 0.5,", "")),
                      Contains("field.sigma_f0: is missing"));
    CHECK_THROWS_WITH(
        load_text(people4_with(
            "\"robot\": {\n    \"position\": [\n      3.75,\n      0.5\n    ]\n  },", "")),
        Contains("robot: is missing"));
  }
  SECTION("unknown keys, at every level") {
    CHECK_THROWS_WITH(load_text(people4_with("\"robot\"", "\"robut\"")),
                      Contains("robut: is not a known key"));
    CHECK_THROWS_WITH(load_text(people4_with("\"relationship\": 0.8", "\"relation\": 0.8")),
                      Contains("people[0].relation: is not a known key"));
    CHECK_THROWS_WITH(
        load_text(people4_with("\"experiment\": {", "\"experiment\": {\"colour\": 1, ")),
        Contains("experiment.colour") && Contains("not a known key"));
    CHECK_THROWS_WITH(load_text(people4_with("\"alpha\": 0.5", "\"alpha\": 0.5, \"gamma\": 1")),
                      Contains("experiment.learning.gamma"));
    CHECK_THROWS_WITH(load_text(people4_with("\"cell\": 0.05", "\"cell\": 0.05, \"depth\": 3")),
                      Contains("experiment.room.depth"));
  }
  SECTION("wrong types") {
    CHECK_THROWS_WITH(load_text(people4_with("\"alpha\": 0.5", "\"alpha\": \"half\"")),
                      Contains("experiment.learning.alpha") && Contains("number"));
    CHECK_THROWS_WITH(load_text(people4_with("\"ground_truth\": [", "\"ground_truth\": [0.1, ")),
                      Contains("experiment.means.ground_truth"));
    CHECK_THROWS_WITH(load_text(people4_with("\"gender\": \"M\"", "\"gender\": \"X\"")),
                      Contains("gender"));
    CHECK_THROWS_WITH(load_text(people4_with("\"iterations\": 20000", "\"iterations\": 0")),
                      Contains("experiment.learning.iterations"));
    CHECK_THROWS_WITH(
        load_text(people4_with("\"transition\": \"devaurs\"", "\"transition\": \"fast\"")),
        Contains("experiment.planner.transition"));
    CHECK_THROWS_WITH(load_text(people4_with("\"ties\": \"stay\"", "\"ties\": \"first\"")),
                      Contains("experiment.learning.ties"));
    CHECK_THROWS_WITH(load_text(people4_with("\"strict_order\": true", "\"strict_order\": 1")),
                      Contains("experiment.learning.strict_order"));
    CHECK_THROWS_WITH(load_text(people4_with("\"band_quadrature\": \"integral\"",
                                             "\"band_quadrature\": \"simpson\"")),
                      Contains("experiment.feedback.band_quadrature"));
  }
  SECTION("out-of-range values") {
    CHECK_THROWS_WITH(load_text(people4_with("\"initial\": [\n        0.0,\n        0.5",
                                             "\"initial\": [\n        0.5,\n        0.5")),
                      Contains("must be strictly increasing (learning.strict_order)"));
    CHECK_THROWS_WITH(load_text(people4_with("\"cell\": 0.05", "\"cell\": -0.05")),
                      Contains("experiment.room.cell"));
    CHECK_THROWS_WITH(load_text(people4_with("\"alpha\": 0.5", "\"alpha\": 1.5")),
                      Contains("experiment.learning.alpha"));
    CHECK_THROWS_WITH(
        load_text(people4_with("\"initial\": [\n        0.0", "\"initial\": [\n        0.05")),
        Contains("experiment.means.initial"));
    CHECK_THROWS_WITH(load_text(people4_with("\"ground_truth\": [\n        0.2",
                                             "\"ground_truth\": [\n        1.2")),
                      Contains("experiment.means.ground_truth"));
    CHECK_THROWS_WITH(
        load_text(people4_with("\"interaction_exponent\": 3.0", "\"interaction_exponent\": 1.0")),
        Contains("experiment.feedback.interaction_exponent"));
    CHECK_THROWS_WITH(load_text(people4_with("\"c_per_person\": 3.0", "\"c_per_person\": 0")),
                      Contains("experiment.feedback.c_per_person"));
    CHECK_THROWS_WITH(
        load_text(people4_with("\"side_angle_deg\": 45.0", "\"side_angle_deg\": 200")),
        Contains("experiment.visit.side_angle_deg"));
    CHECK_THROWS_WITH(load_text(people4_with("\"relationship\": 0.8", "\"relationship\": 1.5")),
                      Contains("people[0].relationship"));
    CHECK_THROWS_WITH(load_text(people4_with("\"width\": 7.5", "\"width\": 2.0")),
                      Contains("inside the room"));
    CHECK_THROWS_WITH(load_text(people4_with("\"relationship\": 0.8",
                                             "\"relationship\": 0.8, \"sigma_si\": 0.3")),
                      Contains("sigma_si"));
  }
}
