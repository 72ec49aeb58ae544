// personal_robot: a simulated robot meets the people of a scenario, trial after trial, and keeps
// what it learns of each person in a memory file, so the next run of the program starts from it.
// Each trial is a tour: the memory proposes every person's means, the robot builds the social
// field of all of them with those means (PersonalMemory::lateral_spread), plans a T-RRT leg to
// each person's approach pose on that field, and the simulated person answers (the memory is
// told nothing else). The memory file is saved, atomically, after every answer.
//
//   personal_robot --memory FILE [--scenario FILE] [--trials N] [--answer yes-no|reward|reaction]
//                  [--flip P] [--noise X] [--seed S]
#include <proxemics/experiment/personal_study.hpp>
#include <proxemics/experiment/trrt_legs.hpp>
#include <proxemics/io/memory_json.hpp>
#include <proxemics/io/scenario_json.hpp>
#include <proxemics/social/boundary.hpp>

#include "common/cli.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace ex = proxemics::experiment;
namespace pe = proxemics::personal;

namespace {

namespace cli = proxemics::examples::cli;

const cli::Program program{
    "personal_robot",
    "usage: personal_robot --memory FILE [--scenario FILE] [--trials N] [--answer "
    "yes-no|reward|reaction]\n"
    "                      [--flip P] [--noise X] [--seed S]\n",
    "  --memory FILE    the memory of the people met (JSON), loaded if it exists, else created;\n"
    "                   saved after every answer\n"
    "  --scenario FILE  the people and the room (default examples/scenarios/people5.json)\n"
    "  --trials N       trials (tours meeting every person once) in this run, 1 to 100000, default "
    "40\n"
    "  --answer KIND    what the simulated people say: yes-no (default, like the paper's robot\n"
    "                   study), reward (Eq. 11-13) or reaction (\"too close\" inside B_p)\n"
    "  --flip P         probability that a yes/no answer is flipped, in [0, 0.5], default 0\n"
    "  --noise X        Gaussian noise on the reward, as a fraction of its range, in [0, 10], "
    "default 0\n"
    "  --seed S         the seed of a new memory and of the answers' noise, default 1\n"
    "  --help, -h       this text\n"};

// Every line of the report goes through here: a failed write is an error, not a lost line.
void out(const char* format, ...) __attribute__((format(printf, 1, 2)));
void out(const char* format, ...) {
  va_list args;
  va_start(args, format);
  const int n = std::vprintf(format, args);
  va_end(args);
  if (n < 0) throw cli::OutputError("standard output", errno);
}

int tour(int argc, char** argv) {
  std::string memory_file;
  std::string scenario_file =
      std::string(PROXEMICS_SOURCE_DIR) + "/examples/scenarios/people5.json";
  std::size_t trials = 40;
  std::uint64_t seed = 1;
  ex::Answer kind = ex::Answer::yes_no;
  ex::AnswerNoise noise;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--memory"))
      memory_file = args.path();
    else if (args.is("--scenario"))
      scenario_file = args.path();
    else if (args.is("--trials"))
      trials = static_cast<std::size_t>(args.count(1, 100000));
    else if (args.is("--answer"))
      kind = std::array{ex::Answer::yes_no, ex::Answer::reward,
                        ex::Answer::reaction}[args.choice({"yes-no", "reward", "reaction"})];
    else if (args.is("--flip"))
      noise.flip = args.number(0.0, 0.5);
    else if (args.is("--noise"))
      noise.reward_sd = args.number(0.0, 10.0);
    else if (args.is("--seed"))
      seed = args.count(0, ~0ULL);
    else
      args.unknown();
  }
  if (memory_file.empty()) throw cli::UsageError("", "--memory FILE is required");

  ex::Scenario s = proxemics::io::read_scenario(scenario_file);
  for (std::size_t i = 0; i < s.people.size(); ++i)
    if (s.people[i].id.empty()) s.people[i].id = "p" + std::to_string(i + 1);

  // The memory: what earlier runs learned, or a new one. A file that exists but cannot be read
  // is an error (io::Error names the file and the key), never replaced by a new memory.
  // (Only "does not exist" is a new memory: io::load_memory_if_exists.)
  std::optional<pe::PersonalMemory> loaded = proxemics::io::load_memory_if_exists(memory_file);
  const bool resume = loaded.has_value();
  pe::PersonalMemory memory = resume ? std::move(*loaded) : pe::PersonalMemory({}, seed);
  if (resume) {
    std::uint64_t lo = ~std::uint64_t{0}, hi = 0;
    for (const auto& [id, r] : memory.people()) {
      lo = std::min(lo, r.trials);
      hi = std::max(hi, r.trials);
    }
    if (memory.size() == 0) lo = 0;
    if (lo == hi)
      out("loaded %zu people, %llu trials each from %s\n", memory.size(),
          static_cast<unsigned long long>(lo), memory_file.c_str());
    else
      out("loaded %zu people, %llu to %llu trials each from %s\n", memory.size(),
          static_cast<unsigned long long>(lo), static_cast<unsigned long long>(hi),
          memory_file.c_str());
    out("resuming: the first trial of this run uses what the earlier runs learned\n");
  } else {
    out("new memory %s (the file did not exist): every person starts from the means (%.1f, %.1f, "
        "%.1f)\n",
        memory_file.c_str(), memory.parameters().initial.familiar,
        memory.parameters().initial.acquaintance, memory.parameters().initial.stranger);
  }

  // The memory keys people by id, and scenario files name them p1, p2, …: a memory from another
  // scenario would carry one person's answers over to another. Say so when the social factors
  // differ.
  for (const auto& person : s.people)
    if (memory.contains(person.id)) {
      const pe::Observation& seen = memory.person(person.id).last_observation;
      if (seen.gender != person.gender || seen.relationship != person.relationship)
        std::fprintf(stderr,
                     "%s: warning: '%s' in %s had another gender or relationship degree (%g) than "
                     "in %s (%g): "
                     "a different person under the same id?\n",
                     program.name, person.id.c_str(), memory_file.c_str(), seen.relationship,
                     scenario_file.c_str(), person.relationship);
    }

  const pe::MemoryParameters& mp = memory.parameters();
  std::vector<ex::PersonReferee> people;
  for (std::size_t i = 0; i < s.people.size(); ++i) people.emplace_back(s, i, mp);
  const std::size_t n = people.size();
  const ex::TrrtLegs legs(s.protocol.room, s.protocol.planner);
  // The answers' noise: a new stream per run (seeded by the answers the memory already holds).
  std::uint64_t answered = 0;
  for (const auto& r : memory.people()) answered += r.second.trials;
  std::mt19937_64 rng(seed ^ (0x9E3779B97F4A7C15ull * (answered + 1)));

  out("scenario '%s' (%s): %zu people, %zu trials, answers %s\n", s.name.c_str(),
      scenario_file.c_str(), n, trials,
      kind == ex::Answer::yes_no   ? "yes-no"
      : kind == ex::Answer::reward ? "reward"
                                   : "reaction");
  out("approach distance [m] per person and trial ('<' inside B_p, '>' beyond B_i):\n%-6s",
      "trial");
  for (const auto& r : people) out(" %8s", r.observation().id.c_str());
  out("\n");

  // Per person, this run's trial numbers and whether each approach was inside [B_p, B_i].
  std::vector<std::vector<std::uint64_t>> trial_of(n);
  std::vector<std::vector<bool>> inside(n);
  std::size_t legs_planned = 0, legs_reached = 0;
  for (std::size_t t = 0; t < trials; ++t) {
    std::vector<pe::Proposal> proposals;
    for (const auto& r : people) proposals.push_back(memory.propose(r.observation(), r.robot()));
    // The robot's map: every person with the proposed means (the pending ones), seen from its
    // start.
    const ex::Point start = s.robot_start;
    const proxemics::social::SocialField<double> field(s.people, mp.geometry.field, start,
                                                       memory.lateral_spread());
    ex::Point from = start;
    const std::uint64_t row = proposals.front().trial + 1;
    const bool same_row = std::all_of(proposals.begin(), proposals.end(),
                                      [&](const pe::Proposal& p) { return p.trial + 1 == row; });
    if (same_row)
      out("%-6llu", static_cast<unsigned long long>(row));
    else
      out("+%-5zu", t + 1);
    for (std::size_t i = 0; i < n; ++i) {
      const pe::Proposal& p = proposals[i];
      const ex::Point goal = proxemics::social::approach_pose(field, i, mp.geometry.approach_angle,
                                                              mp.geometry.private_level)
                                 .position;
      // The pose on the shared map is where the memory's proposal stops: the same σ_si and level.
      if (std::abs((goal - s.people[i].position).norm() - p.approach_distance) >
          1e-9 * (1.0 + p.approach_distance))
        throw std::logic_error("the approach pose of " + s.people[i].id +
                               " is not at the proposed distance");
      // As in the paper (Sec. 3.3): T-RRT to the pre-approach point on the approach ray, then
      // straight along the ray to the pose and back (the simulated person judges that approach).
      const ex::Point ray = (goal - s.people[i].position).normalized();
      const ex::Point pre = s.people[i].position + ray * s.protocol.visit.pre_approach_distance;
      const ex::LegResult leg = legs(field, from, pre, seed ^ (p.trial << 8) ^ i);
      ++legs_planned;
      legs_reached += leg.reached ? 1 : 0;
      from = pre;  // back out along the ray to the pre-approach point
      const double d = p.approach_distance;
      const bool ok = people[i].in_band_distance(d);
      trial_of[i].push_back(p.trial + 1);
      inside[i].push_back(ok);
      out(" %7.3f%c", d, ok ? ' ' : d < people[i].private_distance() ? '<' : '>');
      people[i].answer(memory, d, kind, noise, rng);
      proxemics::io::save_memory(memory, memory_file);
    }
    out("\n");
  }
  proxemics::io::save_memory(memory, memory_file);

  out("\n%-6s %8s %8s  %s\n", "person", "B_p [m]", "B_i [m]", "inside [B_p, B_i]");
  std::size_t first_inside = 0, total_inside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t from_k = inside[i].size();
    while (from_k > 0 && inside[i][from_k - 1]) --from_k;
    const auto count =
        static_cast<std::size_t>(std::count(inside[i].begin(), inside[i].end(), true));
    first_inside += inside[i].front() ? 1 : 0;
    total_inside += count;
    out("%-6s %8.3f %8.3f  ", people[i].observation().id.c_str(), people[i].private_distance(),
        people[i].interaction_distance());
    if (from_k == inside[i].size())
      out("not at the last trial (%zu of %zu trials inside)\n", count, inside[i].size());
    else
      out("from trial %llu on (%zu of %zu trials inside)\n",
          static_cast<unsigned long long>(trial_of[i][from_k]), count, inside[i].size());
  }
  out("inside at this run's first trial: %zu of %zu people; over the run: %zu of %zu approaches\n",
      first_inside, n, total_inside, n * trials);
  out("T-RRT legs reaching the pre-approach point: %zu of %zu\n", legs_reached, legs_planned);
  out("saved %zu people to %s\n", memory.size(), memory_file.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return tour(argc, argv); });
}
