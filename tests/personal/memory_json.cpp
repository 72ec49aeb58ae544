#include <proxemics/io/memory_json.hpp>
#include <proxemics/personal.hpp>

#include "common.hpp"

#include <catch2/catch.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using Catch::Matchers::Contains;
using proxemics::io::Error;
using proxemics::io::load_memory;
using proxemics::io::save_memory;
using proxemics::personal::Acceptable;
using proxemics::personal::MemoryParameters;
using proxemics::personal::Observation;
using proxemics::personal::PersonalMemory;
using proxemics::personal::Reward;
using proxemics::social::Gender;
using test_personal::robot;
using test_personal::slurp;

namespace {
std::string temp_path(const std::string& name) {
  return std::string(PROXEMICS_BINARY_DIR) + "/tests/personal_" + name + "_" +
         std::to_string(::getpid()) + ".json";
}

// The temporary files of saves to `path` in its directory (".<name>.tmp.XXXXXX").
std::size_t save_temporaries(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string prefix = "." + p.filename().string() + ".tmp.";
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) ++n;
  return n;
}

void cleanup(const std::string& path) {
  std::remove(path.c_str());
  std::remove((path + ".lock").c_str());
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<Observation> cast() {
  std::vector<Observation> people(3);
  const double r[3] = {0.15, 0.58, 0.9};
  for (std::size_t i = 0; i < 3; ++i) {
    people[i].id = "person " + std::to_string(i);
    people[i].gender = i == 1 ? Gender::female : Gender::male;
    people[i].relationship = r[i];
    people[i].position =
        Eigen::Vector2d(1.5 + 2.0 * static_cast<double>(i), 3.0 + 0.4 * static_cast<double>(i));
    people[i].facing = -1.0 + static_cast<double>(i);
  }
  return people;
}

// One trial for everyone: propose, answer (a reward peaked 0.8 m away, or yes/no for person 2).
void trial(PersonalMemory& m, std::vector<double>& log) {
  for (const auto& o : cast()) {
    const auto& p = m.propose(o, robot);
    log.push_back(p.approach_distance);
    log.push_back(p.sigma_si);
    log.push_back(static_cast<double>(p.state));
    if (o.id == "person 2")
      m.feedback(o.id, Acceptable{p.approach_distance > 0.75 && p.approach_distance < 0.85});
    else
      m.feedback(o.id, Reward{1.0 - std::abs(p.approach_distance - 0.8) / 0.1});
  }
}
}  // namespace

TEST_CASE(
    "memory file: a memory saved after k trials and loaded resumes exactly like one that never "
    "stopped",
    "[personal][io]") {
  const std::string path = temp_path("resume");
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{17}}) {
    PersonalMemory straight(MemoryParameters{}, 42);
    std::vector<double> a;
    for (int t = 0; t < 40; ++t) trial(straight, a);

    std::vector<double> b;
    {
      PersonalMemory first(MemoryParameters{}, 42);
      for (std::size_t t = 0; t < k; ++t) trial(first, b);
      save_memory(first, path);
    }
    PersonalMemory resumed = load_memory(path);
    for (std::size_t t = k; t < 40; ++t) trial(resumed, b);
    CHECK(a == b);  // bit for bit
    for (const auto& o : cast()) CHECK(straight.best_state(o.id) == resumed.best_state(o.id));
  }
  cleanup(path);
}

TEST_CASE("memory file: a pending proposal survives a restart", "[personal][io]") {
  const std::string path = temp_path("pending");
  PersonalMemory m(MemoryParameters{}, 5);
  std::vector<double> log;
  for (int t = 0; t < 5; ++t) trial(m, log);
  const auto o = cast()[0];
  const auto p = m.propose(o, robot);
  save_memory(m, path);
  PersonalMemory r = load_memory(path);
  REQUIRE(r.pending(o.id) != nullptr);
  CHECK(r.pending(o.id)->state == p.state);
  CHECK(r.pending(o.id)->approach_distance == p.approach_distance);
  m.feedback(o.id, Reward{0.5});
  r.feedback(o.id, Reward{0.5});
  CHECK(m.propose(o, robot).state == r.propose(o, robot).state);
  // Parameters round-trip too.
  MemoryParameters q;
  q.learner.optimism = 0.5;
  q.geometry.approach_angle = 0.5;
  save_memory(PersonalMemory(q, 9), path);
  const PersonalMemory back = load_memory(path);
  CHECK(back.parameters().learner.optimism == 0.5);
  CHECK(back.parameters().geometry.approach_angle == 0.5);
  CHECK(back.seed() == 9);
  cleanup(path);
}

TEST_CASE(
    "memory file: a corrupt, truncated or newer file is refused naming the file and key, and left "
    "untouched",
    "[personal][io]") {
  const std::string path = temp_path("bad");
  PersonalMemory m(MemoryParameters{}, 3);
  std::vector<double> log;
  for (int t = 0; t < 3; ++t) trial(m, log);
  save_memory(m, path);
  const std::string good = slurp(path);
  const auto refuse = [&](const std::string& text, const std::string& message) {
    write(path, text);
    CHECK_THROWS_AS(load_memory(path), Error);
    try {
      load_memory(path);
    } catch (const Error& e) {
      CHECK_THAT(e.what(), Contains(path));
      CHECK_THAT(e.what(), Contains(message));
      CHECK(e.file() == path);
    }
    CHECK(slurp(path) == text);  // never written
  };
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  SECTION("truncated") { refuse(good.substr(0, good.size() / 2), "line "); }
  SECTION("empty") { refuse("", "line 1"); }
  SECTION("newer version") {
    refuse(replace("\"version\": 3", "\"version\": 4"), "version: is 4, newer than this library");
  }
  SECTION("wrong format") { refuse(replace("proxemics.personal_memory", "something"), "format:"); }
  SECTION("duplicate key") {
    refuse(replace("\"seed\": \"3\",", "\"seed\": \"3\", \"seed\": \"4\","),
           "seed: key given twice");
  }
  SECTION("unknown key") {
    refuse(replace("\"seed\": \"3\",", "\"seed\": \"3\", \"extra\": 0,"),
           "extra: is not a known key");
  }
  SECTION("wrong type") {
    refuse(replace("\"trials\": 3", "\"trials\": \"three\""),
           "people[0].trials: must be an integer");
  }
  SECTION("band posterior: corrupt codes, codes too many or too few, a v2 key, a wrong flag") {
    // person 2 answers yes/no: their belief holds weight codes (band_posterior.hpp).
    const std::string key = "\"codes\": \"";
    const auto at = good.find(key);
    REQUIRE(at != std::string::npos);
    const auto end = good.find('"', at + key.size());
    const std::string codes = good.substr(at + key.size(), end - at - key.size());
    std::string t = good;
    t.insert(at + key.size(), "!");
    refuse(t, "belief.codes: is not base64 (character '!')");
    // Texts made of the file's bytes (belief_text.hpp): varints, then packed palette numbers.
    const auto text_of = [](const std::string& bytes) {
      std::string out;
      proxemics::io::detail::append_base64(out, bytes);
      return out;
    };
    const auto with_codes = [&](const std::string& text) {
      std::string u = good;
      return u.replace(at + key.size(), codes.size(), text);
    };
    refuse(with_codes(codes + codes), "belief.codes: holds more than 1155 weight codes");
    refuse(with_codes(codes.substr(0, codes.size() / 2)), "belief.codes: ends early");
    refuse(with_codes(text_of(std::string("\x01\x80\x80\x03", 4))),  // one code, 49152
           "belief.codes: holds a weight code above 40960");
    refuse(with_codes(text_of(std::string("\x02\x05\x00", 3) + std::string(145, '\0'))),
           "belief.codes: has a palette that does not ascend");
    // Three codes, 2 bits each, every number 3.
    refuse(with_codes(text_of(std::string("\x03\x00\x01\x01", 4) + std::string(289, '\xff'))),
           "belief.codes: holds a number beyond its palette of 3 codes");
    refuse(with_codes(text_of(std::string("\x00", 1))), "belief.codes: has a palette of 0 codes");
    refuse(replace("\"codes\": ", "\"log_weights\": [], \"codes\": "),
           "belief.log_weights: is not a known key in a version 3 file");
    refuse(replace("\"reacts\": false", "\"reacts\": 0"), "reacts");
    refuse(replace("\"flip\":0.1", "\"flip\":0.7"), "flip");
  }
  SECTION("state off the grid") {
    const auto at = good.find("\"state\": ") + 9;
    std::string t = good;
    t.replace(at, t.find(',', at) - at, "99999");
    refuse(t, "people[0].state: must be <= 1330");
  }
  SECTION("an answer at a state that is not strictly increasing") {
    const auto at = good.find("\"answers\": [[") + 13;
    std::string t = good;
    t.replace(at, t.find(',', at) - at, "0");
    refuse(t, "people[0].answers[0]: state 0 is not strictly increasing");
  }
  SECTION("a mean reward beyond the reward limit") {
    const auto at = good.find("\"answers\": [[") + 13;
    std::string t = good;
    const auto mean = t.find(", ", t.find(", ", at) + 1) + 2;
    t.replace(mean, t.find(']', mean) - mean, "1e300");
    refuse(t, "people[0].answers[0]: the mean reward must be within the reward limit");
  }
  SECTION("a key given twice inside a person, and in the parameters") {
    refuse(replace("\"trials\": 3,", "\"trials\": 3, \"trials\": 4,"),
           "people[0].trials: key given twice");
    refuse(replace("\"optimism\":0.25", "\"optimism\":0.25,\"optimism\":0.5"),
           "parameters.learner.optimism: key given twice");
  }
  SECTION("not UTF-8, a lone surrogate, a control character") {
    refuse(replace("\"person 0\"", "\"person \xff\""), "not valid UTF-8");
    refuse(replace("\"person 0\"", "\"person \\ud800\""), "lone high surrogate");
    refuse(replace("\"person 0\"", "\"person \t\""), "control character");
  }
  SECTION("a version 1 key in version 2, a version 2 key missing") {
    refuse(replace("\"next_trial\": ", "\"next_trail\": "),
           "people[0].next_trail: is not a known key");
    refuse(replace("\"time\": 0, ", ""), "people[0].last_seen.time: is missing");
  }
  SECTION("bad parameter") {
    refuse(replace("\"optimism\":0.25", "\"optimism\":-1.0"), "parameters:");
  }
  SECTION("relationship out of range") {
    refuse(replace("\"relationship\": 0.15", "\"relationship\": 1.5"),
           "people[0].last_seen.relationship: must be in [0, 1]");
  }
  SECTION("missing file and directory") {
    CHECK_THROWS_WITH(load_memory(path + ".missing"), Contains("cannot open"));
    CHECK_THROWS_AS(load_memory(std::string(PROXEMICS_BINARY_DIR)), Error);
    CHECK_THROWS_WITH(load_memory(std::string(PROXEMICS_BINARY_DIR)), Contains("is a directory"));
  }
  cleanup(path);
}

TEST_CASE("memory file: a write that fails (a full disk) throws and leaves the previous file whole",
          "[personal][io]") {
  const std::string path = temp_path("full");
  PersonalMemory m(MemoryParameters{}, 3);
  std::vector<double> log;
  for (int t = 0; t < 2; ++t) trial(m, log);
  save_memory(m, path);
  const std::string before = slurp(path);
  for (int t = 0; t < 30; ++t) trial(m, log);  // a larger document
  // In a child process whose files may not grow past 200 bytes (RLIMIT_FSIZE): the write of the
  // temporary file fails as on a full disk.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{200, 200};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try {
      save_memory(m, path);
    } catch (const Error& e) {
      ::_exit(std::string(e.what()).find("cannot") != std::string::npos ? 3 : 4);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);     // it threw io::Error
  CHECK(slurp(path) == before);        // the previous file is whole
  CHECK(save_temporaries(path) == 0);  // and the temporary file is gone
  CHECK_THROWS_WITH(save_memory(m, "/nonexistent-dir/memory.json"), Contains("cannot create"));
  cleanup(path);
}
