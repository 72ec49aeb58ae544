// The robot-facing cost of personal proxemics (docs/benchmarks.md, "Personal memory"): one
// learning step (propose + feedback) per person in a memory of 20 people, for people standing
// still (the approach chain cached) and moving (the chain rebuilt every trial); saving and loading
// memories of 1,000 and 10,000 people with 50 answers each (with file and heap bytes per person,
// and the deep copy a saver on another thread takes under its lock),
// side by side with nlohmann::json building, dumping and parsing the same document; and, for
// scale, one T-RRT leg of the experiment on the 5-person room over the field the memory
// estimates. The ratios (step / leg, ours / nlohmann) go to stderr (stdout is Google
// Benchmark's, so --benchmark_format=json stays JSON).
//
//   build/release/benchmarks/personal --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true

#include <proxemics/experiment/personal_study.hpp>
#include <proxemics/experiment/trrt_legs.hpp>
#include <proxemics/io/memory_json.hpp>
#include <proxemics/io/scenario_json.hpp>
#include <proxemics/social/boundary.hpp>

#include <benchmark/benchmark.h>
#include <malloc.h>  // mallinfo2
#include <unistd.h>  // isatty

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {
namespace ex = proxemics::experiment;
namespace pe = proxemics::personal;

constexpr std::size_t trained_trials = 50;  // answers per person before anything is timed

// n people at random in the 7.5 m room, each with a simulated person (the referee) who answers
// yes inside their band [B_p, B_i]; the referee's work is set up here, not timed.
struct Cast {
  ex::Scenario scenario;
  std::vector<ex::PersonReferee> referees;
  explicit Cast(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> at(0.8, 6.7), angle(-3.14159, 3.14159), unit(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      proxemics::social::Person<double> p;
      p.id = "person " + std::to_string(i);
      p.position = ex::Point(at(rng), at(rng));
      p.facing = angle(rng);
      p.gender =
          unit(rng) < 0.5 ? proxemics::social::Gender::male : proxemics::social::Gender::female;
      p.relationship = unit(rng);
      scenario.people.push_back(p);
    }
    const pe::MemoryParameters mp;
    for (std::size_t i = 0; i < n; ++i) referees.emplace_back(scenario, i, mp);
  }
  // Person i at trial t: standing still, or walking (0.3 m/s) round a circle of 0.25 m, so that
  // the distance to the robot and the speed change every trial and the chain is rebuilt.
  pe::Observation observation(std::size_t i, std::uint64_t t, bool moving) const {
    pe::Observation o = referees[i].observation();
    if (moving) {
      const double phase = 0.7 * static_cast<double>(t) + static_cast<double>(i);
      o.position += 0.25 * ex::Point(std::cos(phase), std::sin(phase));
      o.velocity =
          (0.3 + 0.01 * static_cast<double>(t % 7)) * ex::Point(-std::sin(phase), std::cos(phase));
    }
    return o;
  }
  // Where the robot stands for person i: the scenario's robot, or (near) 1.5 m from the centre
  // of the person's circle, where Eq. 6's distance terms stay saturated as they walk.
  ex::Point robot(std::size_t i, bool near) const {
    return near ? referees[i].observation().position + ex::Point(1.5, 0.0) : referees[i].robot();
  }
  // One learning step of person i: the proposal and the person's yes/no answer.
  void step(pe::PersonalMemory& memory, std::size_t i, std::uint64_t t, bool moving,
            bool near = false) const {
    const pe::Proposal& p = memory.propose(observation(i, t, moving), robot(i, near));
    const bool yes = referees[i].in_band_distance(p.approach_distance);
    memory.feedback(referees[i].observation().id, pe::Acceptable{yes});
  }
  pe::PersonalMemory trained(bool moving, bool near = false) const {
    pe::PersonalMemory memory;
    for (std::uint64_t t = 0; t < trained_trials; ++t)
      for (std::size_t i = 0; i < referees.size(); ++i) step(memory, i, t, moving, near);
    return memory;
  }
  // The share of a walker's steps whose σ_si are those of their previous step (the same
  // ApproachGeometry::sigma_key: the memory then keeps the chain's order and recomputes only the
  // approach distances), over 50 trials of everyone.
  double same_order_share(bool near) const {
    const pe::ApproachGeometry g = pe::MemoryParameters{}.geometry;
    std::size_t same = 0, steps = 0;
    for (std::uint64_t t = trained_trials; t < 2 * trained_trials; ++t)
      for (std::size_t i = 0; i < referees.size(); ++i, ++steps)
        same += g.sigma_key(observation(i, t, true), robot(i, near)) ==
                g.sigma_key(observation(i, t - 1, true), robot(i, near));
    return static_cast<double>(same) / static_cast<double>(steps);
  }
};

// The parts of a step, on person 0 of the trained 20: one σ_si of the fuzzy model for given means
// (Eq. 5-8; ApproachGeometry::sigma_si, which re-evaluates the relationship terms on the base
// model's engine), the same with a model built for the means first (with_means, what it did
// before), the approach chain of an observation (σ_si and the approach distance of every means
// state: what a moving person costs), and the chain's values from the person's answers (every
// propose).
const Cast& cast_20() {
  static const Cast cast(20, 1);
  return cast;
}
void BM_part_sigma_si(benchmark::State& state) {
  const pe::ApproachGeometry g;
  const pe::Observation o = cast_20().observation(0, 0, false);
  double m = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        g.sigma_si({0.1, 0.4 + 1e-3 * m, 0.9}, o, cast_20().referees[0].robot()));
    m = m < 50.0 ? m + 1.0 : 0.0;
  }
}
// The same σ_si through with_means: a model (its engine, the output samples) built for each means.
void BM_part_sigma_si_with_means(benchmark::State& state) {
  const pe::ApproachGeometry g;
  const pe::Observation o = cast_20().observation(0, 0, false);
  const double r_r = pe::ApproachGeometry::distance_cm(o.position, cast_20().referees[0].robot());
  double m = 0.0;
  for (auto _ : state) {
    const auto model = g.model.with_means({0.1, 0.4 + 1e-3 * m, 0.9});
    benchmark::DoNotOptimize(model.sigma_si(o.gender, r_r, o.relationship));
    m = m < 50.0 ? m + 1.0 : 0.0;
  }
}
// The same σ_si with the model for those means built once (what the fuzzy inference itself costs).
void BM_part_sigma_si_model_built(benchmark::State& state) {
  const pe::ApproachGeometry g;
  const pe::Observation o = cast_20().observation(0, 0, false);
  const auto model = g.model.with_means({0.1, 0.4, 0.9});
  const double r_r = 100.0 * (o.position - cast_20().referees[0].robot()).norm();
  double m = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.sigma_si(o.gender, r_r + 1e-3 * m, o.relationship));
    m = m < 50.0 ? m + 1.0 : 0.0;
  }
}
// The approach distance of a σ_si (ApproachGeometry::approach_distance, closed form).
void BM_part_approach_distance(benchmark::State& state) {
  const pe::ApproachGeometry g;
  const pe::Observation o = cast_20().observation(0, 0, false);
  double m = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(g.approach_distance(0.3 + 1e-4 * m, o));
    m = m < 50.0 ? m + 1.0 : 0.0;
  }
}
// The same distance on a one-person field given a trivial lateral spread (approach_distance leaves
// the field's default, the paper's relationship model, which is built although σ_si is set).
void BM_part_approach_distance_given_spread(benchmark::State& state) {
  const pe::ApproachGeometry g;
  const pe::Observation o = cast_20().observation(0, 0, false);
  const auto spread = [](const proxemics::social::Person<double>& p, const Eigen::Vector2d&) {
    return *p.sigma_si;
  };
  double m = 0.0;
  for (auto _ : state) {
    proxemics::social::Person<double> p;
    p.position = o.position;
    p.facing = o.facing;
    p.gender = o.gender;
    p.relationship = o.relationship;
    p.sigma_si = 0.3 + 1e-4 * m;
    const proxemics::social::SocialField<double> f({p}, g.field, Eigen::Vector2d::Zero(), spread);
    benchmark::DoNotOptimize(
        proxemics::social::level_set_distance(f, 0, g.approach_angle, g.private_level));
    m = m < 50.0 ? m + 1.0 : 0.0;
  }
}
void BM_part_chain_build(benchmark::State& state) {
  const pe::ApproachGeometry g;
  const pe::Observation o = cast_20().observation(0, 0, false);
  std::size_t nodes = 0;
  for (auto _ : state) {
    const pe::ApproachChain chain(g, o, cast_20().referees[0].robot());
    nodes = chain.nodes().size();
    benchmark::DoNotOptimize(chain.nodes().data());
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}
// The classes of a walker's 165 means (RelationshipModel::sigma_si_classes), for each of the 20
// people walking 30 steps where Eq. 6's distance terms change at every step, one memo for all:
// pacing between 1.96 and 4.04 m from the robot (argument 0), or straight from 4.05 to 1.95 m in
// steps of 5 cm, 42 steps (argument 1). Time per step; counters the fewest and most classes of a
// step, the share of classes the memo already knew (a walker's degrees mostly repeat) and the
// share of steps whose partition into classes it knew (SigmaMemo::partitions).
void BM_part_sigma_classes(benchmark::State& state) {
  const bool straight = state.range(0) == 1;
  const int walk = straight ? 42 : 30;
  const pe::ApproachGeometry g;
  const pe::MeansLattice lattice = g.lattice();
  std::vector<double> values(lattice.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = lattice.value_of(i);
  const auto& index = lattice.increasing_states().index;
  std::vector<double> sigma;
  std::vector<std::uint32_t> class_of;
  std::size_t fewest = index.size(), most = 0, classes = 0, known = 0, steps = 0, found = 0;
  for (auto _ : state) {
    pe::ApproachChain::SigmaMemo memo;
    for (std::size_t i = 0; i < cast_20().referees.size(); ++i) {
      const pe::Observation o = cast_20().observation(i, 0, false);
      for (int t = 0; t < walk; ++t, ++steps) {
        const double d =
            straight ? 405.0 - 5.0 * t : 300.0 + 104.0 * std::sin(0.7 * t + static_cast<double>(i));
        const std::size_t before = memo.size(), partitions = memo.partitions();
        g.model.sigma_si_classes(g.model.person_terms(o.gender, d), o.relationship, values, index,
                                 sigma, class_of, &memo);
        fewest = std::min(fewest, sigma.size());
        most = std::max(most, sigma.size());
        classes += sigma.size();
        known += sigma.size() - (memo.size() - before);
        found += memo.partitions() == partitions ? 1 : 0;
      }
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(steps));
  state.counters["classes_min"] = static_cast<double>(fewest);
  state.counters["classes_max"] = static_cast<double>(most);
  state.counters["known"] = static_cast<double>(known) / static_cast<double>(classes);
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(steps);
}
void BM_part_plan_chain(benchmark::State& state) {
  const pe::PersonalMemory memory = cast_20().trained(false);
  const pe::PersonRecord& r = memory.person(cast_20().referees[0].observation().id);
  const pe::ApproachChain chain(memory.parameters().geometry, r.last_observation, r.last_robot);
  std::vector<double> mean;
  std::vector<std::uint32_t> answers;
  r.dense_tables(memory.lattice().valid_states(), mean, answers);
  for (auto _ : state) {
    const pe::ChainValues v = pe::plan_chain(chain, mean, answers, memory.parameters().learner);
    benchmark::DoNotOptimize(v.gain);
  }
}

// propose + feedback, one person per iteration, cycling through the 20.
void personal_step(benchmark::State& state, bool moving, bool near = false) {
  const Cast& cast = cast_20();
  static const pe::PersonalMemory still = cast.trained(false), walking = cast.trained(true),
                                  walking_near = cast.trained(true, true);
  // trained once: each run starts alike
  pe::PersonalMemory memory = !moving ? still : near ? walking_near : walking;
  std::uint64_t t = trained_trials;
  std::size_t i = 0;
  for (auto _ : state) {
    cast.step(memory, i, t, moving, near);
    if (++i == cast.referees.size()) i = 0, ++t;
  }
  state.SetItemsProcessed(state.iterations());
  if (moving) state.counters["same_order"] = cast.same_order_share(near);
}
void BM_personal_step_still(benchmark::State& state) { personal_step(state, false); }
void BM_personal_step_moving(benchmark::State& state) { personal_step(state, true); }
void BM_personal_step_moving_near(benchmark::State& state) { personal_step(state, true, true); }

// A memory of 1,000 people (ten random casts of 100), 50 answers each, every person trained in
// turn (so that each trial finds their chain in the memory's cache); built once.
const pe::PersonalMemory& memory_1000() {
  static const pe::PersonalMemory memory = [] {
    pe::PersonalMemory m;
    for (std::uint64_t c = 0; c < 10; ++c) {
      const Cast cast(100, 100 + c);
      for (std::size_t i = 0; i < cast.referees.size(); ++i)
        for (std::uint64_t t = 0; t < trained_trials; ++t) {
          pe::Observation o = cast.observation(i, t, false);
          o.id = "cast " + std::to_string(c) + " " + o.id;
          o.time = 1.7e9 + static_cast<double>(t);
          const pe::Proposal& p = m.propose(o, cast.referees[i].robot());
          m.feedback(o.id, pe::Acceptable{cast.referees[i].in_band_distance(p.approach_distance)});
        }
    }
    return m;
  }();
  return memory;
}

// n people (a multiple of 1,000): the records of memory_1000 under n / 1,000 prefixes, put back
// as a load does (no approach chain cached: a memory at rest).
pe::PersonalMemory memory_of(std::size_t n) {
  const pe::PersonalMemory& base = memory_1000();
  pe::PersonalMemory m(base.parameters(), base.seed());
  for (std::size_t k = 0; k < n / 1000; ++k)
    for (const auto& [id, r] : base.people()) m.restore(std::to_string(k) + "/" + id, r);
  return m;
}
const pe::PersonalMemory& memory_n(std::size_t n) {
  static std::map<std::size_t, pe::PersonalMemory> memories;
  auto it = memories.find(n);
  if (it == memories.end()) it = memories.emplace(n, memory_of(n)).first;
  return it->second;
}

const std::string& memory_path() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / "proxemics_bench_memory.json").string();
  return path;
}

// The peer of the save: the same document built as an nlohmann::json tree (as version 1 of the
// file was) and written with nlohmann::json::dump, then the same durable replace.
nlohmann::json peer_json(const pe::PersonalMemory& memory) {
  nlohmann::json people = nlohmann::json::array();
  for (const auto& [id, r] : memory.people()) {
    nlohmann::json answers = nlohmann::json::array();
    for (const pe::PersonRecord::Tried& t : r.tried)
      answers.push_back({memory.lattice().valid_state(t.index), t.answers, t.mean});
    const pe::Observation& o = r.last_observation;
    people.push_back({{"id", id},
                      {"last_seen",
                       {{"time", o.time},
                        {"gender", proxemics::social::gender_name(o.gender)},
                        {"relationship", o.relationship},
                        {"position", {o.position.x(), o.position.y()}},
                        {"facing", o.facing},
                        {"velocity", {o.velocity.x(), o.velocity.y()}}}},
                      {"last_robot", {r.last_robot.x(), r.last_robot.y()}},
                      {"state", r.state},
                      {"trials", r.trials},
                      {"next_trial", r.next_trial},
                      {"rng_state", std::to_string(r.rng_state)},
                      {"answers", answers},
                      {"pending", nullptr}});
  }
  return {{"format", proxemics::io::memory_format},
          {"version", proxemics::io::memory_version},
          {"seed", std::to_string(memory.seed())},
          {"parameters", proxemics::io::detail::parameters_json(memory.parameters())},
          {"people", people}};
}

// Heap bytes in use (glibc's mallinfo2).
std::size_t heap_in_use() { return mallinfo2().uordblks; }

// io::save_memory: the memory checked, its text, a temporary file written and fsync'd, renamed
// over the old one, the directory fsync'd, under the lock. Counters: file and heap bytes per
// person at rest (the heap a memory of n people holds, measured by building one more).
void BM_save(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const pe::PersonalMemory& m = memory_n(n);
  for (auto _ : state) proxemics::io::save_memory(m, memory_path());
  const double bytes = static_cast<double>(std::filesystem::file_size(memory_path()));
  const std::size_t before = heap_in_use();
  const pe::PersonalMemory again = memory_of(n);
  const std::size_t heap = heap_in_use() - before;
  state.counters["file_B_per_person"] = bytes / static_cast<double>(n);
  state.counters["heap_B_per_person"] =
      static_cast<double>(heap) / static_cast<double>(again.size());
  state.counters["people"] = static_cast<double>(m.size());
}
// A deep copy of the memory: what a caller that saves on another thread (the ROS node: a copy
// under its lock, the write outside it) holds its hot loop for.
// Training N newcomers, one after another, 3 reward answers each (people at random in the 7.5 m
// room): a newcomer's population prior pools at most PersonalMemory::population_pool people, so
// the time is linear in N (docs/benchmarks.md, "Training N newcomers").
void BM_train_newcomers(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    pe::PersonalMemory memory;
    for (std::size_t i = 0; i < n; ++i) {
      pe::Observation o;
      o.id = "newcomer " + std::to_string(i);
      o.relationship = static_cast<double>(i % 11) / 10.0;
      o.gender = i % 2 ? proxemics::social::Gender::female : proxemics::social::Gender::male;
      o.position = ex::Point(0.8 + static_cast<double>(i % 59) * 0.1,
                             0.8 + static_cast<double>(i % 53) * 0.11);
      o.facing = 0.1 * static_cast<double>(i % 63);
      for (int a = 0; a < 3; ++a) {
        const pe::Proposal& p = memory.propose(o, ex::Point(0.5, 0.5));
        memory.feedback(o.id, pe::Reward{-std::abs(p.approach_distance - 0.6)});
      }
    }
    benchmark::DoNotOptimize(memory.size());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void BM_copy(benchmark::State& state) {
  const pe::PersonalMemory& m = memory_n(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const pe::PersonalMemory copy(m);
    benchmark::DoNotOptimize(copy.size());
  }
}
// The peer: nlohmann::json built and dumped, the same durable replace.
void BM_save_nlohmann(benchmark::State& state) {
  const pe::PersonalMemory& m = memory_n(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state)
    proxemics::io::detail::write_atomically(memory_path(), peer_json(m).dump() + "\n");
}

// The text alone (no file, no sync): what of the save is the library's.
void BM_serialize(benchmark::State& state) {
  const pe::PersonalMemory& m = memory_n(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(proxemics::io::memory_to_text(m));
}
void BM_serialize_nlohmann(benchmark::State& state) {
  const pe::PersonalMemory& m = memory_n(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(peer_json(m).dump());
}

// io::load_memory: read, checked, every person restored.
void BM_load(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  proxemics::io::save_memory(memory_n(n), memory_path());
  std::size_t people = 0;
  for (auto _ : state) {
    const pe::PersonalMemory m = proxemics::io::load_memory(memory_path());
    people = m.size();  // (the load reads a file: nothing to keep from the optimizer)
  }
  if (people != n) state.SkipWithError("the loaded memory does not hold every person");
}
// The peer: the same file read and parsed by nlohmann::json::parse (a DOM only: no checks, no
// memory built, so a lower bound for a loader on nlohmann).
void BM_load_nlohmann(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  proxemics::io::save_memory(memory_n(n), memory_path());
  for (auto _ : state) {
    std::ifstream in(memory_path(), std::ios::binary);
    const nlohmann::json j = nlohmann::json::parse(in);
    benchmark::DoNotOptimize(j.size());
  }
}

// One leg of the experiment (experiment::TrrtLegs: T-RRT with the scenario's planner settings,
// then shortcutting) on examples/scenarios/people5.json, over the field the memory estimates
// (each person at their proposed means): the legs of a tour, start → the pre-approach points on
// the approach rays, one leg per iteration, the seed changing every iteration.
void BM_trrt_leg(benchmark::State& state) {
  ex::Scenario s = proxemics::io::read_scenario(std::string(PROXEMICS_SOURCE_DIR) +
                                                "/examples/scenarios/people5.json");
  pe::PersonalMemory memory;
  std::vector<ex::Point> stops{s.robot_start};
  for (std::size_t i = 0; i < s.people.size(); ++i) {
    s.people[i].id = "p" + std::to_string(i + 1);
    pe::Observation o;
    o.id = s.people[i].id;
    o.gender = s.people[i].gender;
    o.relationship = s.people[i].relationship;
    o.position = s.people[i].position;
    o.facing = s.people[i].facing;
    memory.propose(o, s.robot_start);
  }
  const proxemics::social::SocialField<double> field(s.people, memory.parameters().geometry.field,
                                                     s.robot_start, memory.lateral_spread());
  for (std::size_t i = 0; i < s.people.size(); ++i) {
    const double a = s.people[i].facing + memory.parameters().geometry.approach_angle;
    stops.push_back(s.people[i].position +
                    s.protocol.visit.pre_approach_distance * ex::Point(std::cos(a), std::sin(a)));
  }
  const ex::TrrtLegs legs(s.protocol.room, s.protocol.planner);
  std::uint64_t seed = 0;
  std::size_t reached = 0, planned = 0;
  for (auto _ : state) {
    const std::size_t k = seed % (stops.size() - 1);
    const ex::LegResult r = legs(field, stops[k], stops[k + 1], seed++);
    reached += r.reached ? 1 : 0;
    ++planned;
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["reached"] = static_cast<double>(reached) / static_cast<double>(planned);
}

// Forwards to the reporter --benchmark_format asks for and keeps each benchmark's CPU and real
// time per iteration (the median when repeated) for the ratios.
class RecordingReporter : public benchmark::BenchmarkReporter {
 public:
  explicit RecordingReporter(std::unique_ptr<benchmark::BenchmarkReporter> display)
      : display_(std::move(display)) {}
  bool ReportContext(const Context& c) override { return display_->ReportContext(c); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.error_occurred) continue;
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      // In seconds (GetAdjusted*Time are in the benchmark's display unit).
      const double unit = benchmark::GetTimeUnitMultiplier(run.time_unit);
      times_[run.run_name.str()] = {run.GetAdjustedCPUTime() / unit,
                                    run.GetAdjustedRealTime() / unit};
    }
    display_->ReportRuns(runs);
  }
  void Finalize() override { display_->Finalize(); }

  void print_ratios() const {
    for (const char* n : {"1000", "10000"})
      for (const char* op : {"save", "serialize", "load"}) {
        const auto ours = times_.find(std::string("BM_") + op + "/" + n);
        const auto peer = times_.find(std::string("BM_") + op + "_nlohmann/" + n);
        if (ours == times_.end() || peer == times_.end()) continue;
        std::fprintf(stderr,
                     "%-9s %5s people: %8.2f ms, nlohmann %8.2f ms: %.2fx the peer's real time\n",
                     op, n, 1e3 * ours->second.second, 1e3 * peer->second.second,
                     ours->second.second / peer->second.second);
      }
    const auto leg = times_.find("BM_trrt_leg");
    if (leg == times_.end()) return;
    bool header = false;
    for (const char* name :
         {"BM_personal_step_still", "BM_personal_step_moving", "BM_personal_step_moving_near"}) {
      const auto step = times_.find(name);
      if (step == times_.end()) continue;
      if (!header)
        std::fprintf(stderr,
                     "\nlearning step / one T-RRT leg of the 5-person room (target < 1 %%):\n");
      header = true;
      const double cpu = step->second.first / leg->second.first,
                   real = step->second.second / leg->second.second;
      std::fprintf(
          stderr,
          "  %-24s %8.2f us / %8.2f us = %6.3f %% of CPU time (%6.3f %% of real time): %s\n", name,
          1e6 * step->second.first, 1e6 * leg->second.first, 100.0 * cpu, 100.0 * real,
          cpu < 0.01 ? "met" : "MISSED");
    }
  }

 private:
  std::unique_ptr<benchmark::BenchmarkReporter> display_;
  std::map<std::string, std::pair<double, double>> times_;  // CPU, real seconds per iteration
};

// The display reporter of --benchmark_format=<console|json> (read before Initialize consumes
// it), coloured as --benchmark_color says (auto: on a terminal); nullptr for another format.
std::unique_ptr<benchmark::BenchmarkReporter> display_reporter(int argc, char** argv) {
  std::string format = "console", color = "auto";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--benchmark_format=", 19) == 0) format = argv[i] + 19;
    if (std::strncmp(argv[i], "--benchmark_color=", 18) == 0) color = argv[i] + 18;
  }
  if (format == "json") return std::make_unique<benchmark::JSONReporter>();
  if (format == "console") {
    const bool on = color == "auto" ? isatty(fileno(stdout)) != 0
                                    : color == "true" || color == "yes" || color == "1";
    return std::make_unique<benchmark::ConsoleReporter>(on ? benchmark::ConsoleReporter::OO_Color
                                                           : benchmark::ConsoleReporter::OO_None);
  }
  std::fprintf(stderr, "personal: --benchmark_format must be console or json here, got '%s'\n",
               format.c_str());
  return nullptr;
}

}  // namespace

BENCHMARK(BM_personal_step_still)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_personal_step_moving)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_personal_step_moving_near)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_sigma_si)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_sigma_si_with_means)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_sigma_si_model_built)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_approach_distance)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_approach_distance_given_spread)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_chain_build)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_plan_chain)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_sigma_classes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_save)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_copy)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_train_newcomers)->Arg(1000)->Arg(4000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_save_nlohmann)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_serialize)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_serialize_nlohmann)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_load)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_load_nlohmann)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_trrt_leg)->Unit(benchmark::kMillisecond);

namespace {
// --count-steps=N,KIND (KIND still, moving or near): trains the 20 people of the step benchmarks,
// runs N of their learning steps and exits, for instruction counts that a host's load does not
// change: `valgrind --tool=callgrind personal --count-steps=N,KIND` on a build without
// -march=native (-DPROXEMICS_BENCH_NATIVE=OFF), less the same with N = 0, over N.
constexpr const char* count_steps_flag = "--count-steps=";
int count_steps(const std::string& arg) {
  const std::size_t comma = arg.find(',');
  const std::string count = arg.substr(0, comma),
                    kind = comma == std::string::npos ? "" : arg.substr(comma + 1);
  char* end = nullptr;
  const unsigned long long n = std::strtoull(count.c_str(), &end, 10);
  if (count.empty() || *end != '\0' || n > 10'000'000 || count[0] == '-' ||
      (kind != "still" && kind != "moving" && kind != "near")) {
    std::fprintf(stderr,
                 "personal: --count-steps=N,KIND needs N in [0, 10000000] and KIND still, moving "
                 "or near, got '%s'\n",
                 arg.c_str());
    return 2;
  }
  const bool moving = kind != "still", near = kind == "near";
  const Cast& cast = cast_20();
  pe::PersonalMemory memory = cast.trained(moving, near);
  std::uint64_t t = trained_trials;
  std::size_t i = 0;
  for (unsigned long long k = 0; k < n; ++k) {
    cast.step(memory, i, t, moving, near);
    if (++i == cast.referees.size()) i = 0, ++t;
  }
  std::fprintf(stderr, "personal: %llu %s steps\n", n, kind.c_str());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind(count_steps_flag, 0) == 0)
      return count_steps(a.substr(std::strlen(count_steps_flag)));
    if (a == "--help" || a == "-h")
      std::fprintf(stderr,
                   "personal: also --count-steps=N,KIND (KIND still, moving or near): N learning "
                   "steps and no benchmark, for instruction counts\n");
  }
  auto display = display_reporter(argc, argv);
  if (!display) return 1;
  RecordingReporter reporter(std::move(display));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove(memory_path(), ec);
  return 0;
}
