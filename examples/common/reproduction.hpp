#pragma once
// What table2 and table3 (common/tables.cpp) and reward_landscape share: run scenarios over seeds
// (threads across seeds), print the paper's numbers beside ours, write the --json summary and the
// data files the figures are drawn from (--data DIR).

#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/personal_run.hpp>
#include <proxemics/experiment/summary.hpp>
#include <proxemics/experiment/trrt_legs.hpp>
#include <proxemics/io/scenario_json.hpp>
#include <proxemics/social/relationship_model.hpp>

#include "cli.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace proxemics::examples {

namespace ex = proxemics::experiment;
using Model = proxemics::social::RelationshipModel<double>;
using LegPlanner = ex::TrrtLegs;
using PaperExperiment = ex::Experiment<Model, LegPlanner>;

/// The paper's printed numbers (Tables 2, 3; the paper's own units).
struct PaperRow {
  double id_initial, id_after, ud_initial, ud_after, map_error_initial, map_error_after;
};

inline std::optional<PaperRow> paper_row(const std::string& name) {
  static const std::map<std::string, PaperRow> rows{
      {"3 people", {5.6804, 5.7923, 0.9742, 0.2528, 0.0243, 0}},
      {"4 people", {5.5695, 7.6095, 1.8829, 0.2321, 0.0587, 0}},
      {"5 people", {5.2651, 6.6644, 3.4072, 0.9995, 0.0560, 0}},
      {"4 people, facing into the centre", {5.5787, 7.1985, 1.74589, 0.2129, 0.0501, 0}},
      {"4 people, facing out of the centre", {5.5695, 7.6095, 1.8829, 0.2321, 0.0587, 0}}};
  const auto it = rows.find(name);
  if (it == rows.end()) return std::nullopt;
  return it->second;
}

struct Options {
  std::size_t seeds =
      100;  // the README's: over 20 seeds a fraction has a standard error of 0.05-0.07
  std::size_t tours = 300;  // personal runs: tours per seed
  std::optional<std::size_t> iterations;
  std::vector<std::string> scenarios;
  std::string json_path;
  std::string data_dir;
  unsigned threads = 0;  // 0: hardware threads
};

/// The command line's limits: a run keeps every iteration's record, so --seeds × iterations is
/// capped by the memory the records take (checked per scenario, before any run starts).
inline constexpr unsigned long long max_seeds = 100000;
inline constexpr unsigned long long max_iterations = 10000000;
inline constexpr unsigned long long max_threads = 256;
inline constexpr unsigned long long max_tours = 1000000;
inline constexpr unsigned long long max_record_megabytes = 2048;

inline cli::Program table_program(const char* name) {
  return {name,
          name == std::string("table2") ? "usage: table2 [--seeds N] [--tours N] [--iterations N] "
                                          "[--scenario FILE]... [--json FILE] [--data DIR]\n"
                                          "              [--threads N]\n"
                                        : "usage: table3 [--seeds N] [--tours N] [--iterations N] "
                                          "[--scenario FILE]... [--json FILE] [--data DIR]\n"
                                          "              [--threads N]\n",
          "  --seeds N        learning seeds per scenario (default 100, at most 100000)\n"
          "  --tours N        tours per seed of the personal memory's runs (default 300, at most "
          "1000000)\n"
          "  --iterations N   learning iterations per run (default: the scenario's "
          "experiment.learning.iterations;\n"
          "                   at most 10000000; seeds x iterations is limited by the records' "
          "memory, 2048 MB)\n"
          "  --scenario FILE  a scenario file (repeatable; default: the paper's scenarios)\n"
          "  --json FILE      write the summary as JSON\n"
          "  --data DIR       write curves_<name>.csv, personal_curves_<name>.csv and "
          "maps_<name>.json for the\n"
          "                   figures (DIR must exist)\n"
          "  --threads N      seeds run at once (default: the hardware threads, at most 256)\n"
          "  --help, -h       this text\n"};
}

inline Options parse_options(int argc, char** argv, std::vector<std::string> default_scenarios) {
  Options o;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--seeds"))
      o.seeds = static_cast<std::size_t>(args.count(1, max_seeds));
    else if (args.is("--iterations"))
      o.iterations = static_cast<std::size_t>(args.count(1, max_iterations));
    else if (args.is("--tours"))
      o.tours = static_cast<std::size_t>(args.count(1, max_tours));
    else if (args.is("--scenario"))
      o.scenarios.push_back(args.text());
    else if (args.is("--json"))
      o.json_path = args.text();
    else if (args.is("--data"))
      o.data_dir = args.text();
    else if (args.is("--threads"))
      o.threads = static_cast<unsigned>(args.count(1, max_threads));
    else
      args.unknown();
  }
  if (o.scenarios.empty())
    for (auto& s : default_scenarios)
      o.scenarios.push_back(std::string(PROXEMICS_SOURCE_DIR) + "/" + s);
  return o;
}

/// Refuses a run whose iteration records would not fit the memory limit (before allocating).
inline void check_record_memory(const Options& o, std::size_t iterations,
                                const std::string& scenario) {
  const double megabytes = 3.0 * static_cast<double>(o.seeds) * static_cast<double>(iterations) *
                           static_cast<double>(sizeof(ex::IterationRecord)) / (1024.0 * 1024.0);
  if (megabytes > static_cast<double>(max_record_megabytes))
    throw cli::UsageError("--seeds",
                          std::to_string(o.seeds) + " seeds x " + std::to_string(iterations) +
                              " iterations (" + scenario + ") need " +
                              std::to_string(static_cast<unsigned long long>(megabytes)) +
                              " MB of run records, more than the limit of " +
                              std::to_string(max_record_megabytes) + " MB");
}

/// Output files are checked before the (long) runs: --data must be a directory, --json writable.
inline void check_outputs(const Options& o) {
  if (!o.data_dir.empty()) {
    const std::string probe = o.data_dir + "/.proxemics_write_test";
    cli::write_file(probe, [](std::ostream&) {});
    std::remove(probe.c_str());
  }
  if (!o.json_path.empty()) {
    errno = 0;
    std::ofstream out(o.json_path, std::ios::app);
    if (!out) throw cli::OutputError(o.json_path, errno);
  }
}

/// All runs of one scenario.
struct ScenarioResult {
  std::string name;
  std::string stem;
  std::size_t people = 0;
  std::vector<ex::RunRecord>
      personal;  // the default: one learner per person (personal::PersonalMemory)
  std::vector<ex::RunRecord> learned, fixed,
      literal;  // one shared model: factored learner, fixed, literal
  ex::PersonalRunOptions personal_options;
  std::optional<ex::MeansIndex> target;
  double seconds = 0.0;
  double visit_cost_ga = 0.0,
         visit_cost_exact = 0.0;  // open tour through the pre-approach points, m
};

inline std::string stem_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string f = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = f.find_last_of('.');
  return dot == std::string::npos ? f : f.substr(0, dot);
}

/// Runs personal (the default), learned (one shared model), fixed and literal over the seeds,
/// `threads` seeds at once.
inline ScenarioResult run_scenario(const PaperExperiment& e, const std::string& name,
                                   std::size_t people, const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  ScenarioResult r;
  r.name = name;
  r.people = people;
  r.target = e.target();
  r.personal.resize(o.seeds);
  r.personal_options.tours = o.tours;
  const proxemics::personal::MemoryParameters mp = ex::memory_parameters_for(e.scenario());
  const std::vector<ex::PersonReferee> referees = ex::referees_for(e.scenario(), mp);
  r.learned.resize(o.seeds);
  r.fixed.resize(o.seeds);
  r.literal.resize(o.seeds);
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::string error;
  const auto worker = [&] {
    for (std::size_t k; (k = next++) < o.seeds;) {
      try {
        r.personal[k] = ex::run_personal(e, referees, mp, k + 1, r.personal_options);
        r.learned[k] = e.run(ex::Reading::band, true, k, o.iterations);
        r.fixed[k] = e.run(ex::Reading::band, false, k, o.iterations);
        r.literal[k] = e.run(ex::Reading::literal, true, k, o.iterations);
      } catch (const std::exception& ex_) {
        std::lock_guard<std::mutex> lock(error_mutex);
        error = ex_.what();
      }
    }
  };
  unsigned n = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  n = static_cast<unsigned>(std::min<std::size_t>(n, o.seeds));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < n; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

inline nlohmann::json model_json(const ex::ModelSummary& m) {
  return {{"id_initial", m.id_initial.mean},
          {"id_after", m.id_after.mean},
          {"ud_initial", m.ud_initial.mean},
          {"ud_after", m.ud_after.mean},
          {"map_error_initial", m.map_error_initial.mean},
          {"map_error_after", m.map_error_after.mean}};
}

inline std::string pm(const ex::MeanSd& v, int precision = 4) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v.mean << " ± " << v.sd;
  return s.str();
}

inline std::string num(double v, int precision = 4) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

/// Prints one scenario's table and returns its JSON entry.
inline nlohmann::json report(const ScenarioResult& r) {
  const auto personal = ex::summarize(r.personal, ex::Reading::band, r.people);
  const auto learned = ex::summarize(r.learned, ex::Reading::band, r.people);
  const auto learned_lit = ex::summarize(r.learned, ex::Reading::literal, r.people);
  const auto fixed = ex::summarize(r.fixed, ex::Reading::band, r.people);
  const auto literal = ex::summarize(r.literal, ex::Reading::literal, r.people);
  const double conv = ex::converged_fraction(r.learned, r.target);
  const double conv_lit = ex::converged_fraction(r.literal, r.target);
  const auto hit = ex::first_hit_median(r.learned);
  const auto personal_hit = ex::first_hit_median(r.personal);
  std::size_t all_best = 0, people_best = 0;
  for (const auto& run : r.personal) {
    all_best += run.all_best ? 1 : 0;
    people_best += run.people_best;
  }
  const double personal_best =
      r.personal.empty() ? 0.0
                         : static_cast<double>(all_best) / static_cast<double>(r.personal.size());
  const double person_best =
      r.personal.empty()
          ? 0.0
          : static_cast<double>(people_best) / static_cast<double>(r.personal.size() * r.people);
  const auto paper = paper_row(r.name);

  std::cout << "\n== " << r.name << " (" << r.people << " people, " << r.learned.size()
            << " seeds, " << (r.learned.empty() ? 0 : r.learned.front().iterations.size())
            << " iterations (personal: " << r.personal_options.tours << " tours), "
            << num(r.seconds, 1) << " s)\n";
  std::cout << "   visit order: GA tour " << num(r.visit_cost_ga, 3) << " m, exact "
            << num(r.visit_cost_exact, 3) << " m (through the pre-approach points)\n";
  std::cout << "   per person; ours: mean ± sd over seeds; 'after' = at the final greedy means\n";
  std::cout << "   model                     | ID initial       | ID after         | UD initial    "
               "   | UD after         "
               "| map error initial  | map error after\n";
  const auto row = [](const std::string& label, const ex::ModelSummary& m) {
    std::cout << "   " << label << std::string(label.size() < 26 ? 26 - label.size() : 0, ' ')
              << "| " << pm(m.id_initial) << " | " << pm(m.id_after) << " | " << pm(m.ud_initial)
              << " | " << pm(m.ud_after) << " | " << pm(m.map_error_initial, 5) << " | "
              << pm(m.map_error_after, 5) << "\n";
  };
  if (paper)
    std::cout << "   paper (its own units)     | " << num(paper->id_initial) << "           | "
              << num(paper->id_after) << "           | " << num(paper->ud_initial)
              << "           | " << num(paper->ud_after) << "           | "
              << num(paper->map_error_initial) << "             | " << num(paper->map_error_after)
              << "\n";
  row("learned, personal memory", personal);
  row("learned, one shared model", learned);
  row("  same runs, literal ID/UD", learned_lit);
  row("fixed parameters", fixed);
  row("literal protocol", literal);
  std::cout << "   personal memory: every person's final means a best state (reward tie or "
               "approach within "
            << num(r.personal_options.tolerance * 1000, 0)
            << " mm of a best one): " << num(personal_best, 2) << " of seeds, "
            << num(person_best, 2) << " of people; median first tour with every proposal best: "
            << (personal_hit ? num(*personal_hit, 0) : std::string("never")) << "\n";
  std::cout << "   one shared model: converged (final greedy means = ground truth): learned "
            << num(conv, 2) << ", literal " << num(conv_lit, 2)
            << "; median first hit (learned): " << (hit ? num(*hit, 0) : std::string("never"))
            << "\n";
  // Where the learned runs end, most frequent first (grid indices: mean = index × grid step).
  std::map<std::string, std::size_t> finals;
  for (const auto& run : r.learned) {
    const auto& g = run.final_greedy;
    ++finals[std::to_string(g.at(0)) + "," + std::to_string(g.at(1)) + "," +
             std::to_string(g.at(2))];
  }
  std::vector<std::pair<std::string, std::size_t>> by_count(finals.begin(), finals.end());
  std::stable_sort(by_count.begin(), by_count.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::cout << "   final greedy means of the shared-model runs (grid indices, runs):";
  for (const auto& [state, count] : by_count) std::cout << " (" << state << ") " << count;
  std::cout << "\n";

  // The trends the paper reports, checked plainly.
  const auto says = [](bool ok, const std::string& what) {
    std::cout << "   " << (ok ? "holds:        " : "DOES NOT HOLD:") << " " << what << "\n";
  };
  says(personal.id_after.mean > personal.id_initial.mean, "personal: ID after > ID initial");
  says(personal.ud_after.mean < personal.ud_initial.mean ||
           (personal.ud_initial.mean == 0 && personal.ud_after.mean == 0),
       "personal: UD after < UD initial");
  says(personal.map_error_after.mean <= 0.1 * personal.map_error_initial.mean,
       "personal: map error after <= 10% of initial");
  says(personal_best >= 0.95, "personal: every person at a best state in >= 95% of seeds");
  says(learned.id_after.mean > learned.id_initial.mean, "shared: ID after > ID initial");
  says(learned.ud_after.mean < learned.ud_initial.mean ||
           (learned.ud_initial.mean == 0 && learned.ud_after.mean == 0),
       "shared: UD after < UD initial");
  says(learned.map_error_after.mean <= 0.1 * learned.map_error_initial.mean,
       "shared: map error after <= 10% of initial");
  says(fixed.id_after.mean == fixed.id_initial.mean &&
           fixed.map_error_after.mean == fixed.map_error_initial.mean,
       "fixed: flat (after = initial)");
  says(conv >= 0.9, "shared: converged fraction >= 0.9");
  says(literal.id_after.mean > literal.id_initial.mean, "literal protocol: ID after > ID initial");
  says(literal.ud_after.mean < literal.ud_initial.mean, "literal protocol: UD after < UD initial");
  says(literal.map_error_after.mean <= 0.1 * literal.map_error_initial.mean,
       "literal protocol: map error after <= 10% of initial");

  nlohmann::json j{{"name", r.name},
                   {"people", r.people},
                   {"seeds", r.learned.size()},
                   {"personal_all_best_fraction", personal_best},
                   {"personal_person_best_fraction", person_best},
                   {"personal_first_all_best_median",
                    personal_hit ? nlohmann::json(*personal_hit) : nlohmann::json(nullptr)},
                   {"personal_tours", r.personal_options.tours},
                   {"personal", model_json(personal)},
                   {"converged_fraction", conv},
                   {"literal_converged_fraction", conv_lit},
                   {"learned_final_states", finals},
                   {"first_hit_median", hit ? nlohmann::json(*hit) : nlohmann::json(nullptr)},
                   {"learned", model_json(learned)},
                   {"fixed", model_json(fixed)},
                   {"literal", model_json(literal)}};
  return j;
}

/// The most frequent final greedy means of the learned runs (the "learned" map of Figs. 5–7).
inline ex::MeansIndex modal_final(const std::vector<ex::RunRecord>& runs) {
  std::map<ex::MeansIndex, int> count;
  for (const auto& r : runs) ++count[r.final_greedy];
  return std::max_element(count.begin(), count.end(),
                          [](auto& a, auto& b) { return a.second < b.second; })
      ->first;
}

inline void write_curves(const std::string& path, const ScenarioResult& r) {
  cli::write_file(path, [&](std::ostream& out) {
    const std::size_t stride = 20;
    const auto l = ex::mean_curves(r.learned, ex::Reading::band, r.people, stride);
    const auto f = ex::mean_curves(r.fixed, ex::Reading::band, r.people, stride);
    const auto q = ex::mean_curves(r.literal, ex::Reading::literal, r.people, stride);
    out << "iteration,shared_map_error,shared_id,shared_ud,shared_reward,fixed_map_error,fixed_id,"
           "fixed_ud,"
           "literal_map_error,literal_id,literal_ud\n";
    out.precision(9);
    for (std::size_t k = 0; k < l.iteration.size(); ++k)
      out << l.iteration[k] << ',' << l.map_error[k] << ',' << l.id[k] << ',' << l.ud[k] << ','
          << l.reward[k] << ',' << f.map_error[k] << ',' << f.id[k] << ',' << f.ud[k] << ','
          << q.map_error[k] << ',' << q.id[k] << ',' << q.ud[k] << '\n';
  });
}

/// The personal runs' curves, per tour (the first tour its own window, then windows of 5 tours).
inline void write_personal_curves(const std::string& path, const ScenarioResult& r) {
  cli::write_file(path, [&](std::ostream& out) {
    const auto c = ex::mean_curves(r.personal, ex::Reading::band, r.people, 5);
    out << "tour,personal_map_error,personal_id,personal_ud,personal_reward\n";
    out.precision(9);
    for (std::size_t k = 0; k < c.iteration.size(); ++k)
      out << c.iteration[k] << ',' << c.map_error[k] << ',' << c.id[k] << ',' << c.ud[k] << ','
          << c.reward[k] << '\n';
  });
}

/// Maps (ground truth, initial, learned: the personal memory's final means of the first seed), the
/// max-combined per-person maps for the boundaries, the people, the tours with the initial and the
/// learned means, the membership means (learned: the shared model's most frequent final means).
inline void write_maps(const std::string& path, const PaperExperiment& e, const ex::Scenario& s,
                       const ScenarioResult& r) {
  const ex::MeansIndex learned = modal_final(r.learned);
  const proxemics::personal::MemoryParameters mp = ex::memory_parameters_for(s);
  const auto& g = e.grid();
  const auto grid_json = [](const proxemics::social::GridArray<double>& a) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index k = 0; k < a.cols(); ++k) row.push_back(std::round(a(i, k) * 1e6) / 1e6);
      rows.push_back(row);
    }
    return rows;
  };
  const auto max_map = [&](const proxemics::social::SocialField<double>& f) {
    proxemics::social::GridArray<double> m = proxemics::social::rasterize_person(f, 0, g);
    for (std::size_t i = 1; i < f.size(); ++i)
      m = m.max(proxemics::social::rasterize_person(f, i, g));
    return m;
  };
  const auto tour_json = [](const ex::Tour& t) {
    nlohmann::json p = nlohmann::json::array();
    for (const auto& q : t.path) p.push_back({q.x(), q.y()});
    nlohmann::json goals = nlohmann::json::array();
    for (const auto& a : t.approaches) goals.push_back({a.goal.x(), a.goal.y()});
    return nlohmann::json{{"path", p}, {"goals", goals}};
  };
  const auto means = [&](const ex::MeansIndex& m) {
    const auto v = s.protocol.means.means_of(m);
    return nlohmann::json{v.familiar, v.acquaintance, v.stranger};
  };
  const auto est0 = e.robot().estimate(e.initial_state());
  const auto est1 = ex::personal_estimate(e, r.personal.at(0).final_personal, mp);
  nlohmann::json personal_means = nlohmann::json::array();
  for (const auto& m : r.personal.at(0).final_personal) personal_means.push_back(means(m));
  nlohmann::json people = nlohmann::json::array();
  for (const auto& p : s.people)
    people.push_back({{"position", {p.position.x(), p.position.y()}},
                      {"facing", p.facing},
                      {"gender", p.gender == proxemics::social::Gender::male ? "M" : "Fe"},
                      {"relationship", p.relationship}});
  nlohmann::json j{
      {"name", s.name},
      {"origin", {g.origin.x(), g.origin.y()}},
      {"resolution", g.resolution},
      {"private_level", s.protocol.feedback.private_level()},
      {"interaction_level", s.protocol.feedback.interaction_level()},
      {"spread", s.protocol.means.spread},
      {"means",
       {{"ground_truth", s.truth.means},
        {"initial", means(e.initial_state())},
        {"learned", means(learned)},
        {"personal", personal_means}}},
      {"people", people},
      {"robot_start", {s.robot_start.x(), s.robot_start.y()}},
      {"map",
       {{"ground_truth", grid_json(e.ground_truth_map())},
        {"initial", grid_json(proxemics::social::rasterize(est0, g))},
        {"learned", grid_json(proxemics::social::rasterize(est1, g))}}},
      {"max_map",
       {{"ground_truth", grid_json(max_map(e.ground_truth_field()))},
        {"initial", grid_json(max_map(est0))},
        {"learned", grid_json(max_map(est1))}}},
      {"tour",
       {{"initial", tour_json(e.tour(e.initial_state()))},
        {"learned", tour_json(e.robot().tour(
                        std::make_shared<const proxemics::social::SocialField<double>>(est1),
                        s.protocol.planner.seed))}}}};
  cli::write_file(path, [&](std::ostream& out) { out << j.dump() << "\n"; });
}

}  // namespace proxemics::examples
