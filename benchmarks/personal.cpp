// The robot-facing cost of personal proxemics (docs/benchmarks.md, "Personal memory"): one
// learning step (propose + feedback) per person in a memory of 20 people, for people standing
// still (the approach chain cached) and moving (the chain rebuilt every trial); saving and loading
// a memory of 1,000 people with 50 answers each; and, for scale, one T-RRT leg of the experiment
// on the 5-person room over the field the memory estimates. The ratios step / leg go to stderr
// (stdout is Google Benchmark's, so --benchmark_format=json stays JSON).
//
//   build/release/benchmarks/personal --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true

#include <proxemics/experiment/personal_study.hpp>
#include <proxemics/experiment/trrt_legs.hpp>
#include <proxemics/io/memory_json.hpp>
#include <proxemics/io/scenario_json.hpp>
#include <proxemics/social/boundary.hpp>

#include <benchmark/benchmark.h>
#include <unistd.h>  // isatty

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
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
  // One learning step of person i: the proposal and the person's yes/no answer.
  void step(pe::PersonalMemory& memory, std::size_t i, std::uint64_t t, bool moving) const {
    const pe::Proposal& p = memory.propose(observation(i, t, moving), referees[i].robot());
    const bool yes = referees[i].in_band_distance(p.approach_distance);
    memory.feedback(referees[i].observation().id, pe::Acceptable{yes});
  }
  pe::PersonalMemory trained(bool moving) const {
    pe::PersonalMemory memory;
    for (std::uint64_t t = 0; t < trained_trials; ++t)
      for (std::size_t i = 0; i < referees.size(); ++i) step(memory, i, t, moving);
    return memory;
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
void BM_part_plan_chain(benchmark::State& state) {
  const pe::PersonalMemory memory = cast_20().trained(false);
  const pe::PersonRecord& r = memory.person(cast_20().referees[0].observation().id);
  const pe::ApproachChain chain(memory.parameters().geometry, r.last_observation, r.last_robot);
  for (auto _ : state) {
    const pe::ChainValues v = pe::plan_chain(chain, r.mean, r.answers, memory.parameters().learner);
    benchmark::DoNotOptimize(v.gain);
  }
}

// propose + feedback, one person per iteration, cycling through the 20.
void personal_step(benchmark::State& state, bool moving) {
  const Cast& cast = cast_20();
  static const pe::PersonalMemory still = cast.trained(false), walking = cast.trained(true);
  pe::PersonalMemory memory = moving ? walking : still;  // trained once: each run starts alike
  std::uint64_t t = trained_trials;
  std::size_t i = 0;
  for (auto _ : state) {
    cast.step(memory, i, t, moving);
    if (++i == cast.referees.size()) i = 0, ++t;
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_personal_step_still(benchmark::State& state) { personal_step(state, false); }
void BM_personal_step_moving(benchmark::State& state) { personal_step(state, true); }

// A memory of 1,000 people (ten random casts of 100), 50 answers each; built once.
const pe::PersonalMemory& memory_1000() {
  static const pe::PersonalMemory memory = [] {
    pe::PersonalMemory m;
    for (std::uint64_t c = 0; c < 10; ++c) {
      const Cast cast(100, 100 + c);
      for (std::uint64_t t = 0; t < trained_trials; ++t)
        for (std::size_t i = 0; i < cast.referees.size(); ++i) {
          pe::Observation o = cast.observation(i, t, false);
          o.id = "cast " + std::to_string(c) + " " + o.id;
          const pe::Proposal& p = m.propose(o, cast.referees[i].robot());
          m.feedback(o.id, pe::Acceptable{cast.referees[i].in_band_distance(p.approach_distance)});
        }
    }
    return m;
  }();
  return memory;
}

const std::string& memory_path() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / "proxemics_bench_memory_1000.json").string();
  return path;
}

// io::save_memory: the JSON text, a temporary file written and synced, renamed over the old one.
void BM_save_1000(benchmark::State& state) {
  const pe::PersonalMemory& m = memory_1000();
  for (auto _ : state) proxemics::io::save_memory(m, memory_path());
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(memory_path()));
  state.counters["people"] = static_cast<double>(m.size());
}

// The JSON text alone (no file, no sync): what of the save is the library's.
void BM_serialize_1000(benchmark::State& state) {
  const pe::PersonalMemory& m = memory_1000();
  for (auto _ : state) benchmark::DoNotOptimize(proxemics::io::memory_to_json(m).dump(1));
}

void BM_load_1000(benchmark::State& state) {
  proxemics::io::save_memory(memory_1000(), memory_path());
  std::size_t people = 0;
  for (auto _ : state) {
    const pe::PersonalMemory m = proxemics::io::load_memory(memory_path());
    people = m.size();  // (the load reads a file: nothing to keep from the optimizer)
  }
  if (people != 1000) state.SkipWithError("the loaded memory does not hold 1,000 people");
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
    const auto leg = times_.find("BM_trrt_leg");
    if (leg == times_.end()) return;
    bool header = false;
    for (const char* name : {"BM_personal_step_still", "BM_personal_step_moving"}) {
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
BENCHMARK(BM_part_sigma_si)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_sigma_si_with_means)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_sigma_si_model_built)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_approach_distance)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_approach_distance_given_spread)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_chain_build)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_part_plan_chain)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_save_1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_serialize_1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_load_1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_trrt_leg)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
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
