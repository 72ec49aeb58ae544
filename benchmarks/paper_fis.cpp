// The paper's fuzzy social-relationship model (docs/model.md, "Fuzzy social-relationship model";
// Eq. 5–8, Table 1, resolution 100): one evaluation per iteration, cycling through 1024 fixed
// random rows, with the compile-time preset engine and (when libfuzzylite-dev is present)
// fuzzylite 6 on examples/data/paper_social_relationship.fll. At startup every row is checked to
// agree to 1e-9 × the output range; the check prints to stderr, so that stdout is Google
// Benchmark's alone (`--benchmark_format=json` gives JSON).
#include <proxemics/fuzzy/fll.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#ifdef PROXEMICS_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace {

using proxemics::social::Gender;

struct Row {
  Gender gender;
  double distance_cm;
  double relationship;
};

const std::vector<Row>& rows() {
  static const std::vector<Row> r = [] {
    std::mt19937 rng(20190101);
    std::uniform_int_distribution<int> gender(0, 1);
    std::uniform_real_distribution<double> distance(0.0, 700.0), relationship(0.0, 1.0);
    std::vector<Row> v(1024);
    for (Row& x : v) {
      x.gender = gender(rng) == 0 ? Gender::male : Gender::female;
      x.distance_cm = distance(rng);
      x.relationship = relationship(rng);
    }
    return v;
  }();
  return r;
}

const std::string fll_path =
    std::string(PROXEMICS_SOURCE_DIR) + "/examples/data/paper_social_relationship.fll";

void BM_PaperFis_Proxemics(benchmark::State& state) {
  const proxemics::social::RelationshipModeld model;
  const auto& r = rows();
  std::size_t i = 0;
  for (auto _ : state) {
    const Row& x = r[i++ & 1023];
    benchmark::DoNotOptimize(model.output(x.gender, x.distance_cm, x.relationship));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_PaperFis_Proxemics);

// The run-time engine read from the FLL file (rules parsed from text, norms and defuzzifier
// chosen at run time, output terms sampled once at load).
double parsed_output(const proxemics::fuzzy::RuntimeEngine<double>& e,
                     proxemics::fuzzy::RuntimeEngine<double>::Workspace& ws, const Row& x) {
  const double in[3] = {x.gender == Gender::male ? 0.0 : 1.0, x.distance_cm, x.relationship};
  double out = 0.0;
  e.evaluate(in, &out, ws);
  return out;
}

void BM_PaperFis_ProxemicsParsed(benchmark::State& state) {
  const auto engine = proxemics::fuzzy::read_fll_file<double>(fll_path);
  auto ws = engine.make_workspace();
  const auto& r = rows();
  std::size_t i = 0;
  for (auto _ : state) {
    const Row& x = r[i++ & 1023];
    benchmark::DoNotOptimize(parsed_output(engine, ws, x));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_PaperFis_ProxemicsParsed);

/// Every row: the FLL-loaded run-time engine agrees with the compile-time preset to 1e-9 × the
/// output range.
bool parsed_agrees() {
  const proxemics::social::RelationshipModeld model;
  const auto engine = proxemics::fuzzy::read_fll_file<double>(fll_path);
  auto ws = engine.make_workspace();
  const double tol = 1e-9 * (model.parameters().output_maximum - model.parameters().output_minimum);
  double worst = 0;
  for (const Row& x : rows()) {
    const double a = model.output(x.gender, x.distance_cm, x.relationship),
                 b = parsed_output(engine, ws, x);
    const double err = std::fabs(a - b);
    if (!(err <= tol)) {
      std::fprintf(
          stderr,
          "paper_fis: parsed engine differs at (%d, %.17g, %.17g): preset %.17g, parsed %.17g\n",
          x.gender == Gender::male ? 0 : 1, x.distance_cm, x.relationship, a, b);
      return false;
    }
    worst = err > worst ? err : worst;
  }
  std::fprintf(
      stderr,
      "paper_fis: 1024 rows, parsed engine = preset (largest difference %.3g, tolerance %.3g)\n",
      worst, tol);
  return true;
}

#ifdef PROXEMICS_HAVE_FUZZYLITE
std::unique_ptr<fl::Engine> load_fuzzylite() {
  fl::FllImporter importer;
  return std::unique_ptr<fl::Engine>(importer.fromFile(fll_path));
}

double fuzzylite_output(fl::Engine& e, const Row& x) {
  e.getInputVariable(0)->setValue(x.gender == Gender::male ? 0.0 : 1.0);
  e.getInputVariable(1)->setValue(x.distance_cm);
  e.getInputVariable(2)->setValue(x.relationship);
  e.process();
  return e.getOutputVariable(0)->getValue();
}

void BM_PaperFis_Fuzzylite(benchmark::State& state) {
  const auto engine = load_fuzzylite();
  const auto& r = rows();
  std::size_t i = 0;
  for (auto _ : state) {
    const Row& x = r[i++ & 1023];
    benchmark::DoNotOptimize(fuzzylite_output(*engine, x));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_PaperFis_Fuzzylite);

/// Every row: the preset and fuzzylite agree to 1e-9 × the output range.
bool outputs_agree() {
  const proxemics::social::RelationshipModeld model;
  const auto engine = load_fuzzylite();
  const double tol = 1e-9 * (model.parameters().output_maximum - model.parameters().output_minimum);
  double worst = 0;
  for (const Row& x : rows()) {
    const double a = model.output(x.gender, x.distance_cm, x.relationship),
                 b = fuzzylite_output(*engine, x);
    const double err = std::fabs(a - b);
    if (!(err <= tol)) {
      std::fprintf(
          stderr,
          "paper_fis: outputs differ at (%d, %.17g, %.17g): proxemics %.17g, fuzzylite %.17g\n",
          x.gender == Gender::male ? 0 : 1, x.distance_cm, x.relationship, a, b);
      return false;
    }
    worst = err > worst ? err : worst;
  }
  std::fprintf(
      stderr,
      "paper_fis: 1024 rows agree with fuzzylite (largest difference %.3g, tolerance %.3g)\n",
      worst, tol);
  return true;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!parsed_agrees()) return 1;
#ifdef PROXEMICS_HAVE_FUZZYLITE
  if (!outputs_agree()) return 1;
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
