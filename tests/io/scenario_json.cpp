// proxemics::io's scenario readers: every class of error is an io::Error whose file, key path and
// reason are fields (what() is "file: key: reason"), for the scene and the experiment's scenario.
#include <proxemics/io/scenario_json.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <string>

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using proxemics::io::Error;
using proxemics::io::parse_scenario;
using proxemics::io::parse_scene;

namespace {
const std::string kScene = R"({
  "field": {"amplitude": 1, "sigma_f0": 0.5, "gamma_f": 1, "frontal_law": "paper"},
  "robot": {"position": [0, -3]},
  "people": [
    {"id": "a", "position": [0, 0], "facing": 0, "gender": "M", "relationship": 0.8},
    {"position": [2, 0], "velocity": [0.5, 0], "facing": 3.14, "gender": "Fe", "relationship": 0.4,
     "sigma_si": 0.5}
  ],
  "map": {"origin": [-1, -4], "size": [4, 5]}
})";

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
const std::string kPeople4 =
    text_of(std::string(PROXEMICS_SOURCE_DIR) + "/examples/scenarios/people4.json");

// `text` with its first `from` replaced by `to` (which must occur).
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The Error that parsing `text` as a scene (or, with experiment, a scenario) throws.
Error error_of(const std::string& text, bool experiment = false) {
  try {
    if (experiment)
      (void)parse_scenario(text, "s.json");
    else
      (void)parse_scene(text, "s.json");
  } catch (const Error& e) {
    return e;
  }
  FAIL("no error for:\n" << text);
  return Error("", "", "");
}

void check_error(const Error& e, const std::string& key, const std::string& reason) {
  CHECK(e.file() == "s.json");
  CHECK(e.key() == key);
  CHECK_THAT(e.reason(), StartsWith(reason));
  CHECK(std::string(e.what()) == "s.json: " + (key.empty() ? "" : key + ": ") + e.reason());
}
}  // namespace

TEST_CASE("a scene: field, robot, people and the map extent", "[io][scenario]") {
  const auto s = parse_scene(kScene, "s.json");
  CHECK(s.file == "s.json");
  CHECK(s.frontal_law == proxemics::experiment::FrontalLaw::paper);
  CHECK(s.robot == Eigen::Vector2d(0, -3));
  REQUIRE(s.people.size() == 2);
  CHECK(s.people[0].id == "a");
  CHECK(s.people[0].velocity.norm() == 0.0);  // standing still without a velocity
  CHECK(s.people[1].gender == proxemics::social::Gender::female);
  CHECK(s.people[1].velocity.x() == 0.5);
  CHECK(*s.people[1].sigma_si == 0.5);
  REQUIRE(s.map);
  CHECK(s.map->size == Eigen::Vector2d(4, 5));
  CHECK(proxemics::io::social_field(s).size() == 2);
  const auto growing = parse_scene(with(kScene, "\"paper\"", "\"growing\""), "s.json");
  CHECK(growing.frontal_law == proxemics::experiment::FrontalLaw::growing);
}

TEST_CASE("scene errors: syntax, duplicates, unknown and missing keys, types, bounds",
          "[io][scenario]") {
  check_error(error_of("{\"field\": {\n  \"amplitude\": 1,,\n}}"), "line 2, column 18",
              "not valid JSON: syntax error");
  check_error(error_of(with(kScene, "\"facing\": 0,", "\"facing\": 0, \"facing\": 1,")),
              "people[0].facing", "key given twice in one object");
  check_error(error_of(with(kScene, "\"facing\": 0,", "\"facng\": 0,")), "people[0].facng",
              "is not a known key");
  check_error(error_of(with(kScene, "\"robot\"", "\"robut\"")), "robut",
              "is not a known key (allowed: field, robot");
  check_error(error_of(with(kScene, "\"sigma_f0\": 0.5, ", "")), "field.sigma_f0", "is missing");
  check_error(error_of(with(kScene, "\"gender\": \"M\"", "\"gender\": \"X\"")), "people[0].gender",
              "must be \"M\" or \"Fe\"");
  check_error(error_of(with(kScene, "[0, -3]", "[0]")), "robot.position",
              "must be an array [x, y]");
  check_error(error_of(with(kScene, "[0, -3]", "[0, \"3\"]")), "robot.position[1]",
              "must be a number");
  check_error(error_of(with(kScene, "\"relationship\": 0.8", "\"relationship\": 1.5")),
              "people[0].relationship", "must be in [0, 1]");
  check_error(error_of(with(kScene, "[4, 5]", "[4, 0]")), "map.size", "must be positive");
  check_error(error_of(with(kScene, "\"frontal_law\": \"paper\"",
                            "\"frontal_law\": \"paper\", \"combination\": \"min\"")),
              "field.combination", "must be \"sum\" or \"max\"");
  check_error(error_of("{\"field\": 1e400}"), "", "not valid JSON: number overflow");
}

TEST_CASE("a value the social field refuses is named by the part it belongs to", "[io][scenario]") {
  const auto field_error = [](const std::string& text) {
    try {
      (void)proxemics::io::social_field(parse_scene(text, "s.json"));
    } catch (const Error& e) {
      return e;
    }
    FAIL("no error for:\n" << text);
    return Error("", "", "");
  };
  // σ_f0 ≤ 0: the field parameters; γ_f = −4 makes 1 + γ_f v ≤ 0 for the walking person 1 only.
  const Error field = field_error(with(kScene, "\"sigma_f0\": 0.5", "\"sigma_f0\": -0.5"));
  CHECK(field.key() == "field");
  CHECK_THAT(field.reason(), Contains("sigma_f0"));
  CHECK(field_error(with(kScene, "\"gamma_f\": 1", "\"gamma_f\": -4")).key() == "people[1]");
}

TEST_CASE(
    "the experiment's scenario: sections, the reader's bounds and the library's checks by key",
    "[io][scenario]") {
  const auto s = parse_scenario(kPeople4, "s.json");
  CHECK(s.people.size() == 4);
  struct Case {
    const char* from;
    const char* to;
    const char* key;
    const char* reason;
  };
  const Case cases[] = {
      // The scene's map is not an experiment key (the experiment has its room).
      {"\"experiment\": {", "\"map\": {}, \"experiment\": {", "map", "is not a known key"},
      {"\"alpha\": 0.5", "\"alpha\": 0.5, \"gamma\": 1", "experiment.learning.gamma",
       "is not a known key"},
      {"\"alpha\": 0.5", "\"alpha\": \"half\"", "experiment.learning.alpha", "must be a number"},
      {"\"iterations\": 20000", "\"iterations\": 0", "experiment.learning.iterations",
       "must be an integer in [1, 10000000]"},
      {"\"k1\": 1.0", "\"k1\": 1e308", "experiment.feedback.k1",
       "must be in [1e-06, 1e+06] (the reader's bound)"},
      // Refused by the protocol's own checks (experiment/protocol.hpp), named by the key read.
      {"\"cell\": 0.05", "\"cell\": -0.05", "experiment.room.cell",
       "proxemics::experiment: room.cell must be > 0"},
      {"\"alpha\": 0.5", "\"alpha\": 1.5", "experiment.learning.alpha",
       "proxemics::experiment: learning.alpha must be in (0, 1]"},
      {"\"interaction_exponent\": 3.0", "\"interaction_exponent\": 1.0",
       "experiment.feedback.interaction_exponent",
       "proxemics::experiment: feedback.interaction_exponent"},
      {"\"epsilon_min\": 0.005", "\"epsilon_min\": 0.5", "experiment.learning.epsilon_min",
       "proxemics::experiment: learning.epsilon_min"},
      {"\"ground_truth\": [\n        0.2", "\"ground_truth\": [\n        1.2",
       "experiment.means.ground_truth", "proxemics::experiment: means.ground_truth"},
      {"\"initial\": [\n        0.0,\n        0.5", "\"initial\": [\n        0.5,\n        0.5",
       "experiment.means.initial",
       "proxemics::experiment: means.initial must be strictly increasing"},
      // The reader's checks of the whole scenario.
      {"\"width\": 7.5", "\"width\": 2.0", "robot.position", "must lie inside the room"},
      {"\"relationship\": 0.8", "\"relationship\": 0.8, \"sigma_si\": 0.3", "people[0].sigma_si",
       "must not be set"},
      {"\"amplitude\": 1.0", "\"amplitude\": 1e-300", "field.amplitude",
       "must be in (0.0497871, 1e6]"},
  };
  for (const Case& c : cases) {
    INFO(c.from << " -> " << c.to);
    check_error(error_of(with(kPeople4, c.from, c.to), true), c.key, c.reason);
  }
  // Values the protocol accepts together are read, whatever each would give with the defaults
  // (epsilon_start 0.001 with the default epsilon_min 0.005 would be refused).
  const auto low =
      parse_scenario(with(with(kPeople4, "\"epsilon_start\": 0.1", "\"epsilon_start\": 0.001"),
                          "\"epsilon_min\": 0.005", "\"epsilon_min\": 0.0005"),
                     "s.json");
  CHECK(low.protocol.learning.epsilon_start == 0.001);
}

TEST_CASE("a scene: a gender in any spelling the project reads", "[io][scenario]") {
  for (const char* female : {"\"female\"", "\"f\"", "\"FE\""}) {
    const auto s = parse_scene(
        with(kScene, "\"gender\": \"M\"", std::string("\"gender\": ") + female), "s.json");
    CHECK(s.people[0].gender == proxemics::social::Gender::female);
  }
  const auto s = parse_scene(with(kScene, "\"gender\": \"Fe\"", "\"gender\": \"male\""), "s.json");
  CHECK(s.people[1].gender == proxemics::social::Gender::male);
}
