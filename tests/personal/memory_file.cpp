// The memory file under faults: old versions, random memories, bad ids, crashes mid-save, a full
// disk, a read-only directory, two writers, symlinks and modes (docs/formats.md, "The memory
// file"). PROXEMICS_LONG_TESTS=1 runs the larger variants (CI's second tier): 1,000 kills, 500
// saves by each of the two writers, 40 random memories.
#include <proxemics/io/memory_json.hpp>
#include <proxemics/personal.hpp>

#include "common.hpp"

#include <catch2/catch.hpp>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using Catch::Matchers::Contains;
using proxemics::io::Error;
using proxemics::io::load_memory;
using proxemics::io::load_memory_if_exists;
using proxemics::io::memory_to_text;
using proxemics::io::save_memory;
using proxemics::personal::MemoryParameters;
using proxemics::personal::Observation;
using proxemics::personal::PersonalMemory;
using proxemics::personal::PersonRecord;
using proxemics::personal::Reward;
namespace fs = std::filesystem;
using test_personal::robot;
using test_personal::slurp;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool sanitized = true;
#else
constexpr bool sanitized = false;
#endif

bool long_tests() {
  const char* v = std::getenv("PROXEMICS_LONG_TESTS");
  return v != nullptr && std::string(v) == "1";
}

// A fresh directory for one test.
std::string temp_dir(const std::string& name) {
  const std::string d = std::string(PROXEMICS_BINARY_DIR) + "/tests/memory_file_" + name + "_" +
                        std::to_string(::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t temporaries(const std::string& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) ++n;
  return n;
}

// Every saved member of two memories equal (doubles bit for bit).
void check_same(const PersonalMemory& a, const PersonalMemory& b) {
  REQUIRE(a.size() == b.size());
  CHECK(a.seed() == b.seed());
  CHECK(a.ids() == b.ids());
  for (const auto& [id, r] : a.people()) {
    const PersonRecord& s = b.person(id);
    CHECK(r.last_observation.time == s.last_observation.time);
    CHECK(r.last_observation.gender == s.last_observation.gender);
    CHECK(r.last_observation.relationship == s.last_observation.relationship);
    CHECK(r.last_observation.position == s.last_observation.position);
    CHECK(r.last_observation.facing == s.last_observation.facing);
    CHECK(r.last_observation.velocity == s.last_observation.velocity);
    CHECK(r.last_robot == s.last_robot);
    CHECK(r.state == s.state);
    CHECK(r.tried == s.tried);
    CHECK(r.belief == s.belief);
    CHECK(r.trials == s.trials);
    CHECK(r.next_trial == s.next_trial);
    CHECK(r.rng_state == s.rng_state);
    REQUIRE(r.pending.has_value() == s.pending.has_value());
    if (r.pending) {
      CHECK(r.pending->state == s.pending->state);
      CHECK(r.pending->trial == s.pending->trial);
      CHECK(r.pending->sigma_si == s.pending->sigma_si);
      CHECK(r.pending->approach_distance == s.pending->approach_distance);
      CHECK(r.pending_action == s.pending_action);
    }
  }
}

// An id of random bytes that form valid UTF-8: ASCII with quotes, backslashes and control
// characters, 2- to 4-byte sequences, sometimes long.
std::string odd_id(std::mt19937_64& rng, std::size_t k) {
  static const std::vector<std::string> pieces{"\"",
                                               "\\",
                                               "/",
                                               "\n",
                                               "\t",
                                               std::string(1, '\0'),
                                               "\x01",
                                               "\x1f",
                                               " ",
                                               "{",
                                               "}",
                                               "[",
                                               ",",
                                               "é",
                                               "Ω",
                                               "中",
                                               "😀",
                                               "\xe2\x80\xa8",
                                               "\xef\xbf\xbf",
                                               "a",
                                               "Z",
                                               "0",
                                               "person"};
  std::string id = std::to_string(k) + ":";  // unique
  const std::size_t n = rng() % 12 == 0 ? 300 : rng() % 8;
  for (std::size_t i = 0; i < n; ++i) id += pieces[rng() % pieces.size()];
  return id;
}

// A random memory: n people with odd ids, random times, positions, extreme rewards, some
// pending, some withdrawn. Records are put back with restore (as a loaded file does), so the
// rewards can be anywhere in [-reward_limit, reward_limit] and as small as denormals.
PersonalMemory random_memory(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PersonalMemory m(MemoryParameters{}, rng());
  const auto& l = m.lattice();
  const std::vector<double> extremes{PersonalMemory::reward_limit,
                                     -PersonalMemory::reward_limit,
                                     4.9e-324,
                                     -2.2250738585072014e-308,
                                     1e-300,
                                     0.1,
                                     -0.0,
                                     1.0 / 3.0,
                                     123456789.123456789};
  for (std::size_t k = 0; k < n; ++k) {
    PersonRecord r;
    r.last_observation.gender =
        rng() % 2 ? proxemics::social::Gender::male : proxemics::social::Gender::female;
    r.last_observation.relationship = u(rng);
    r.last_observation.position = Eigen::Vector2d(20 * u(rng) - 10, 1e6 * u(rng));
    r.last_observation.facing = 7 * u(rng) - 3.5;
    r.last_observation.velocity = Eigen::Vector2d(u(rng), -u(rng));
    r.last_observation.time = rng() % 4 == 0 ? 1.7e9 + u(rng) : -1e300 * u(rng);
    r.last_robot = Eigen::Vector2d(u(rng), 1e-310);
    std::vector<PersonRecord::Tried> tried(l.valid_states());
    for (std::size_t a = rng() % 60; a > 0; --a) {
      const std::size_t v = rng() % l.valid_states();
      tried[v].answers = rng() % 3 == 0 ? std::numeric_limits<std::uint32_t>::max()
                                        : static_cast<std::uint32_t>(1 + rng() % 100);
      tried[v].mean = rng() % 2 ? extremes[rng() % extremes.size()] : 2 * u(rng) - 1;
    }
    for (std::size_t v = 0; v < tried.size(); ++v)
      if (tried[v].answers > 0)
        r.tried.push_back({static_cast<std::uint32_t>(v), tried[v].answers, tried[v].mean});
    // A posterior of random weight codes (any code from 0 to the floor), for some.
    if (rng() % 2 == 0) {
      r.structured = true;
      r.belief.resize(l.valid_states() * proxemics::personal::band_widths);
      for (auto& q : r.belief)
        q = rng() % 4 == 0 ? proxemics::personal::floor_code
                           : static_cast<proxemics::personal::WeightCode>(
                                 rng() % (proxemics::personal::floor_code + 1u));
    }
    r.state = l.valid_state(rng() % l.valid_states());
    r.trials = rng() % 3 == 0 ? std::numeric_limits<std::uint64_t>::max() - 10 : rng() % 1000;
    r.next_trial = r.trials + rng() % 5 + 1;
    r.rng_state = rng();
    if (rng() % 3 == 0) {
      proxemics::personal::Proposal q;
      q.state = l.valid_state(rng() % l.valid_states());
      q.trial = r.next_trial - 1;
      q.sigma_si = u(rng);
      q.approach_distance = 1e-3 + u(rng);
      r.pending = q;
      r.pending_action = rng() % proxemics::personal::approach_moves;
    }
    m.restore(odd_id(rng, k), std::move(r));
  }
  return m;
}

// The memory of the cast of the crash test: `n` people with a few answers each.
PersonalMemory learned_memory(std::size_t n) {
  PersonalMemory m(MemoryParameters{}, 11);
  Observation o;
  for (std::size_t k = 0; k < n; ++k) {
    o.id = "visitor " + std::to_string(k);
    o.relationship = static_cast<double>(k % 10) / 10.0;
    o.position = Eigen::Vector2d(1.0 + static_cast<double>(k % 7), 3.0);
    o.time = static_cast<double>(k);
    for (int t = 0; t < 3; ++t) {
      const auto& p = m.propose(o, robot);
      m.feedback(o.id, Reward{1.0 - std::abs(p.approach_distance - 0.8) / 0.1});
    }
  }
  return m;
}
}  // namespace

TEST_CASE(
    "memory file: a version 1 file (the fixture) loads and resumes like a memory that never "
    "stopped",
    "[personal][io]") {
  // tests/data/memory_v1.json: 3 people, 17 trials each, seed 42, person 0 pending, written by
  // the library before version 2 (the cast and answers of memory_json.cpp's trial()).
  const std::string fixture = std::string(PROXEMICS_SOURCE_DIR) + "/tests/data/memory_v1.json";
  REQUIRE(slurp(fixture).find("\"version\": 1") != std::string::npos);
  PersonalMemory loaded = load_memory(fixture);
  CHECK(loaded.size() == 3);
  CHECK(loaded.seed() == 42);
  CHECK(loaded.person("person 1").trials == 17);
  CHECK(loaded.last_seen("person 1") == 0.0);  // version 1 kept no time
  REQUIRE(loaded.pending("person 0") != nullptr);
  CHECK(loaded.pending("person 0")->trial == 17);
  CHECK(loaded.person("person 0").next_trial == 18);
  CHECK(loaded.person("person 1").next_trial == 17);

  // It goes on as the same memory saved as version 2 and loaded back does: the migration loses
  // nothing that version 2 keeps. (A run straight through from trial 0 is no longer the
  // reference: the learner that wrote the fixture has since gained the band posterior and the
  // population prior, so the same answers now lead elsewhere; version 1 kept no posterior, and
  // person 2, who answered yes/no, restarts theirs from the default prior.)
  std::vector<Observation> cast(3);
  const double r[3] = {0.15, 0.58, 0.9};
  for (std::size_t i = 0; i < 3; ++i) {
    cast[i].id = "person " + std::to_string(i);
    cast[i].gender = i == 1 ? proxemics::social::Gender::female : proxemics::social::Gender::male;
    cast[i].relationship = r[i];
    cast[i].position =
        Eigen::Vector2d(1.5 + 2.0 * static_cast<double>(i), 3.0 + 0.4 * static_cast<double>(i));
    cast[i].facing = -1.0 + static_cast<double>(i);
  }
  const auto trial = [&](PersonalMemory& m, std::vector<double>& log) {
    for (const auto& o : cast) {
      const auto& p = m.propose(o, robot);
      log.push_back(p.approach_distance);
      log.push_back(static_cast<double>(p.state));
      if (o.id == "person 2")
        m.feedback(o.id, proxemics::personal::Acceptable{p.approach_distance > 0.75 &&
                                                         p.approach_distance < 0.85});
      else
        m.feedback(o.id, Reward{1.0 - std::abs(p.approach_distance - 0.8) / 0.1});
    }
  };
  {
    const std::string dir = temp_dir("v1_resume");
    save_memory(loaded, dir + "/m.json");
    PersonalMemory again = load_memory(dir + "/m.json");
    std::vector<double> a, b;
    for (int t = 17; t < 40; ++t) trial(loaded, a);
    for (int t = 17; t < 40; ++t) trial(again, b);
    CHECK(a.size() == 23 * 6);
    CHECK(a == b);  // bit for bit
    fs::remove_all(dir);
  }

  // Saved again it is the current version, and loads back the same.
  const std::string dir = temp_dir("v1");
  save_memory(load_memory(fixture), dir + "/m.json");
  CHECK(slurp(dir + "/m.json").find("\"version\": 3") != std::string::npos);
  check_same(load_memory(fixture), load_memory(dir + "/m.json"));
  fs::remove_all(dir);
}

TEST_CASE(
    "memory file: a version 2 file (the fixture) loads, its log-weights as the nearest weight "
    "codes, and saved again as version 3 loads back the same",
    "[personal][io]") {
  // tests/data/memory_v2.json: six people (rewards only, yes/no, reactions, an informed newcomer
  // with one answer, one pending, one who walked), written by the library at version 2.
  const std::string fixture = std::string(PROXEMICS_SOURCE_DIR) + "/tests/data/memory_v2.json";
  const std::string text = slurp(fixture);
  REQUIRE(text.find("\"version\": 2") != std::string::npos);
  const PersonalMemory loaded = load_memory(fixture);
  CHECK(loaded.size() == 6);
  CHECK(loaded.seed() == 7);
  // The fixture read independently (nlohmann::json): every answer and every log-weight.
  const nlohmann::json j = nlohmann::json::parse(text);
  std::size_t structured = 0, reacts = 0, informed = 0, weights = 0;
  for (const auto& p : j.at("people")) {
    const PersonRecord& r = loaded.person(p.at("id").get<std::string>());
    CHECK(r.trials == p.at("trials").get<std::uint64_t>());
    CHECK(r.next_trial == p.at("next_trial").get<std::uint64_t>());
    CHECK(r.pending.has_value() == !p.at("pending").is_null());
    REQUIRE(r.tried.size() == p.at("answers").size());
    for (const auto& a : p.at("answers")) {
      const std::size_t s = a.at(0).get<std::size_t>();
      CHECK(r.answers_at(loaded.lattice(), s) == a.at(1).get<std::uint32_t>());
      CHECK(r.mean_at(loaded.lattice(), s) == a.at(2).get<double>());
    }
    const auto& b = p.at("belief");
    CHECK(r.structured == b.at("structured").get<bool>());
    CHECK(r.reacts == b.at("reacts").get<bool>());
    CHECK(r.informed == b.at("informed").get<bool>());
    structured += r.structured;
    reacts += r.reacts;
    informed += r.informed;
    // Version 2 listed the log-weights that are not 0; the others are 0 (code 0).
    std::vector<double> w(loaded.lattice().valid_states() * proxemics::personal::band_widths, 0.0);
    for (const auto& e : b.at("log_weights")) w.at(e.at(0).get<std::size_t>()) = e.at(1);
    const std::vector<proxemics::personal::WeightCode> codes =
        r.belief.empty() ? proxemics::personal::default_belief(loaded.lattice().valid_states())
                         : r.belief;
    REQUIRE(codes.size() == w.size());
    for (std::size_t h = 0; h < w.size(); ++h)
      if (std::abs(proxemics::personal::log_weight_of(codes[h]) - w[h]) >
          proxemics::personal::log_step / 2 + 1e-12)
        FAIL("person " << p.at("id") << " hypothesis " << h << ": code " << codes[h]
                       << " for log-weight " << w[h]);
    weights += w.size();
  }
  CHECK(structured == 3);  // yes/no, reactions, the newcomer
  CHECK(reacts == 1);
  CHECK(informed == 5);  // all but the first met
  CHECK(weights == 6 * 1155);
  // Saved again it is version 3, loads back the same, and goes on alike.
  const std::string dir = temp_dir("v2");
  save_memory(loaded, dir + "/m.json");
  CHECK(slurp(dir + "/m.json").find("\"version\": 3") != std::string::npos);
  PersonalMemory a = load_memory(fixture), b = load_memory(dir + "/m.json");
  check_same(a, b);
  for (const char* id : {"yes no", "reacts", "rewards", "pending"}) {
    Observation o = a.person(id).last_observation;
    o.time += 1.0;
    const auto pa = a.propose(o, a.person(id).last_robot);
    const auto pb = b.propose(o, b.person(id).last_robot);
    CHECK(pa.state == pb.state);
    CHECK(pa.approach_distance == pb.approach_distance);
  }
  fs::remove_all(dir);
}

TEST_CASE(
    "memory file: random memories (extreme rewards, odd ids, thousands of people) are the "
    "same after a round trip",
    "[personal][io]") {
  const std::string dir = temp_dir("roundtrip");
  const std::string path = dir + "/m.json";
  const std::size_t rounds = long_tests() ? 40 : 8;
  for (std::uint64_t seed = 1; seed <= rounds; ++seed) {
    const std::size_t n = seed == 1 ? 0 : (seed == 2 ? 3000 : 1 + seed * 37 % 400);
    const PersonalMemory m = random_memory(seed, n);
    save_memory(m, path);
    const PersonalMemory back = load_memory(path);
    check_same(m, back);
    CHECK(memory_to_text(back) == slurp(path));  // and written again, the same bytes
  }
  fs::remove_all(dir);
}

TEST_CASE("memory file: what cannot be read back is refused before anything is written",
          "[personal][io]") {
  const std::string dir = temp_dir("refuse");
  const std::string path = dir + "/m.json";
  PersonalMemory m = learned_memory(3);
  save_memory(m, path);
  const std::string before = slurp(path);
  Observation o;
  o.id = "bad \xff\xfe id";  // not UTF-8
  m.propose(o, robot);
  CHECK_THROWS_AS(save_memory(m, path), Error);
  CHECK_THROWS_WITH(save_memory(m, path), Contains("people[0].id: is not valid UTF-8 (byte 4)"));
  CHECK(slurp(path) == before);
  CHECK(temporaries(dir) == 0);
  CHECK(m.erase(o.id));  // forgetting the person makes the memory savable again
  CHECK_NOTHROW(save_memory(m, path));
  // A reward beyond the limit is refused where it is given: no mean can overflow to infinity.
  o = Observation{};
  o.id = "x";
  m.propose(o, robot);
  CHECK_THROWS_WITH(m.feedback("x", Reward{1e308}), Contains("at most 1e12"));
  CHECK_NOTHROW(m.feedback("x", Reward{-PersonalMemory::reward_limit}));
  CHECK_NOTHROW(save_memory(m, path));
  CHECK(load_memory(path).person("x").mean_at(m.lattice(), m.person("x").state) ==
        -PersonalMemory::reward_limit);
  // A record put back by hand with a mean beyond the limit is refused too.
  PersonRecord r = m.person("x");
  REQUIRE(!r.tried.empty());
  r.tried[0].mean = 1e300;
  CHECK_THROWS_AS(m.restore("x", r), std::invalid_argument);
  fs::remove_all(dir);
}

TEST_CASE(
    "memory file: load_memory_if_exists: nothing only for a missing file, an error for "
    "every other failure",
    "[personal][io]") {
  const std::string dir = temp_dir("exists");
  CHECK_FALSE(load_memory_if_exists(dir + "/none.json").has_value());
  CHECK_THROWS_WITH(load_memory(dir + "/none.json"), Contains("cannot open"));
  CHECK_THROWS_WITH(load_memory_if_exists(dir), Contains("is a directory"));
  std::ofstream(dir + "/bad.json") << "{\"format\": ";
  CHECK_THROWS_WITH(load_memory_if_exists(dir + "/bad.json"), Contains("not valid JSON"));
  CHECK_THROWS_WITH(load_memory_if_exists(dir + "/bad.json/x"), Contains("Not a directory"));
  save_memory(learned_memory(2), dir + "/m.json");
  const auto m = load_memory_if_exists(dir + "/m.json");
  REQUIRE(m.has_value());
  CHECK(m->size() == 2);
  // A file this process may not read (as another user when run as root): an error, not "no file".
  ::chmod((dir + "/m.json").c_str(), 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    if (::geteuid() == 0 && ::setuid(65534) != 0) ::_exit(5);
    try {
      load_memory_if_exists(dir + "/m.json");
    } catch (const Error& e) {
      ::_exit(std::string(e.what()).find("Permission denied") != std::string::npos ? 3 : 4);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  fs::remove_all(dir);
}

TEST_CASE("memory file: a save killed at random points leaves the old file or the new one, whole",
          "[personal][io][crash]") {
  const std::string dir = temp_dir("crash");
  const std::string path = dir + "/m.json";
  // Memories of different sizes (1 person to all of them), so that kills land before, during and
  // after the writes.
  std::vector<PersonalMemory> versions;
  // (A new person's prior pools at most PersonalMemory::population_pool people, so training is
  // linear in the people; the sanitizer build trains fewer, the long variant 2,000.)
  const PersonalMemory all = learned_memory(long_tests() ? 2000 : sanitized ? 150 : 600);
  for (const std::size_t n : {1, 20, 600, 5, 300, 60, 2000}) {
    PersonalMemory m = all;
    for (const std::string& id : all.ids())
      if (m.size() > n) m.erase(id);
    versions.push_back(m);
  }
  std::vector<std::string> texts;
  for (const auto& v : versions) texts.push_back(memory_to_text(v));
  save_memory(versions[0], path);
  std::size_t on_disk = 0;
  // How long one save takes here, to spread the kills over it.
  const auto t0 = std::chrono::steady_clock::now();
  save_memory(versions[2], path);
  const double save_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  on_disk = 2;
  std::mt19937_64 rng(2024);
  // Under AddressSanitizer 25 kills look for memory errors on the save path; the Release build of
  // the test command makes the 200, CI's second tier the 1,000.
  const int kills = long_tests() ? 1000 : sanitized ? 25 : 200;
  int old_kept = 0, new_written = 0;
  for (int k = 0; k < kills; ++k) {
    const std::size_t next = (on_disk + 1 + rng() % (versions.size() - 1)) % versions.size();
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      try {
        save_memory(versions[next], path);
      } catch (...) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    const auto delay = std::chrono::microseconds(
        static_cast<long>(std::uniform_real_distribution<double>(0.0, 1.5 * save_us)(rng)));
    std::this_thread::sleep_for(delay);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    CHECK((WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0)));
    const std::string text = slurp(path);
    const bool is_old = text == texts[on_disk], is_new = text == texts[next];
    INFO("kill " << k << ": the file is neither the old nor the new memory");
    REQUIRE((is_old || is_new));
    CHECK(load_memory(path).size() == versions[is_new ? next : on_disk].size());
    (is_new ? new_written : old_kept)++;
    on_disk = is_new ? next : on_disk;
  }
  // A later save removes what killed saves left behind.
  save_memory(versions[0], path);
  CHECK(temporaries(dir) == 0);
  WARN("crash test: " << kills << " kills, " << old_kept << " left the old file, " << new_written
                      << " the new one (one save took " << save_us << " us)");
  fs::remove_all(dir);
}

TEST_CASE(
    "memory file: a full disk (RLIMIT_FSIZE) and a read-only directory leave the old file "
    "whole, with a clear error",
    "[personal][io]") {
  const std::string dir = temp_dir("faults");
  const std::string path = dir + "/m.json";
  const PersonalMemory small = learned_memory(2), big = learned_memory(50);
  save_memory(small, path);
  const std::string before = slurp(path);
  const auto in_child = [&](auto&& what) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      try {
        what();
      } catch (const Error& e) {
        std::fprintf(stderr, "(expected) %s\n", e.what());
        const std::string w = e.what();
        ::_exit(w.find(path) != std::string::npos && w.find("cannot") != std::string::npos ? 3 : 4);
      }
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    REQUIRE(WIFEXITED(status));
    return WEXITSTATUS(status);
  };
  for (const rlim_t limit : {rlim_t{0}, rlim_t{100}, rlim_t{before.size() + 10}}) {
    CHECK(in_child([&] {
            std::signal(SIGXFSZ, SIG_IGN);
            rlimit lim{limit, limit};
            ::setrlimit(RLIMIT_FSIZE, &lim);
            save_memory(big, path);
          }) == 3);
    CHECK(slurp(path) == before);
    CHECK(temporaries(dir) == 0);
  }
  // A directory this process may not write (as another user when run as root).
  ::chmod(dir.c_str(), 0555);
  ::chmod(path.c_str(), 0644);
  CHECK(in_child([&] {
          if (::geteuid() == 0 && ::setuid(65534) != 0) ::_exit(5);
          save_memory(big, path);
        }) == 3);
  ::chmod(dir.c_str(), 0755);
  CHECK(slurp(path) == before);
  CHECK(temporaries(dir) == 0);
  check_same(load_memory(path), small);
  fs::remove_all(dir);
}

TEST_CASE("memory file: two processes saving one file take turns: every load succeeds",
          "[personal][io]") {
  const std::string dir = temp_dir("two");
  const std::string path = dir + "/m.json";
  // 500 each (the number) in the long variant; 150 in the normal one, as every save
  // waits for fsync (about 12 ms each on the development machine).
  const int saves = long_tests() ? 500 : 150;
  const PersonalMemory a = learned_memory(3), b = learned_memory(40);
  const std::string ta = memory_to_text(a), tb = memory_to_text(b);
  save_memory(a, path);
  const auto writer = [&](const PersonalMemory& m) {
    const pid_t child = ::fork();
    if (child == 0) {
      int bad = 0;
      for (int k = 0; k < saves; ++k) {
        try {
          save_memory(m, path);
          const std::string t = memory_to_text(load_memory(path));
          if (t != ta && t != tb) ++bad;
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s\n", e.what());
          ++bad;
        }
      }
      ::_exit(bad == 0 ? 0 : 1);
    }
    return child;
  };
  const pid_t p1 = writer(a), p2 = writer(b);
  REQUIRE(p1 > 0);
  REQUIRE(p2 > 0);
  for (const pid_t p : {p1, p2}) {
    int status = 0;
    ::waitpid(p, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
  }
  const std::string t = slurp(path);
  CHECK((t == ta || t == tb));
  CHECK(temporaries(dir) == 0);
  fs::remove_all(dir);
}

TEST_CASE(
    "memory file: a symlink is followed (its target replaced), modes are kept, a new file "
    "is 0600",
    "[personal][io]") {
  const std::string dir = temp_dir("links");
  fs::create_directories(dir + "/real");
  const std::string target = dir + "/real/m.json", link = dir + "/m.json";
  save_memory(learned_memory(1), target);
  struct stat st;
  REQUIRE(::stat(target.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  ::chmod(target.c_str(), 0640);
  fs::create_symlink("real/m.json", link);  // relative, as `ln -s` makes them
  save_memory(learned_memory(2), link);
  CHECK(fs::is_symlink(link));
  CHECK(load_memory(target).size() == 2);
  REQUIRE(::stat(target.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0640);
  CHECK(temporaries(dir + "/real") == 0);
  // A dangling link: the save creates its target.
  fs::create_symlink("real/new.json", dir + "/dangling.json");
  CHECK_FALSE(load_memory_if_exists(dir + "/dangling.json").has_value());
  save_memory(learned_memory(3), dir + "/dangling.json");
  CHECK(fs::is_symlink(dir + "/dangling.json"));
  CHECK(load_memory(dir + "/real/new.json").size() == 3);
  fs::remove_all(dir);
}
