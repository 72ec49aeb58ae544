// The program table2 and table3 share (common/tables.hpp), compiled once for both.
#include "tables.hpp"

#include "reproduction.hpp"

namespace proxemics::examples {

int main_for(int argc, char** argv, const char* name,
             const std::vector<std::string>& default_scenarios, const char* title) {
  const cli::Program program = table_program(name);
  return cli::run(program, [&] {
    const Options o = parse_options(argc, argv, default_scenarios);
    check_outputs(o);
    std::cout << title << "\n";
    nlohmann::json all{{"scenarios", nlohmann::json::array()}};
    for (const auto& file : o.scenarios) {
      const ex::Scenario s = proxemics::io::read_scenario(file);
      check_record_memory(o, o.iterations.value_or(s.protocol.learning.iterations), file);
      const ex::VisitPlan ga = ex::ga_visit_plan_for(s), exact = ex::exact_visit_plan_for(s);
      const PaperExperiment e(s, relationship_model_for(s),
                              LegPlanner(s.protocol.room, s.protocol.planner), ga);
      ScenarioResult r =
          run_scenario(e, s.name.empty() ? stem_of(file) : s.name, s.people.size(), o);
      r.stem = stem_of(file);
      r.visit_cost_ga = ga.cost;
      r.visit_cost_exact = exact.cost;
      all["scenarios"].push_back(report(r));
      if (!o.data_dir.empty()) {
        write_curves(o.data_dir + "/curves_" + r.stem + ".csv", r);
        write_personal_curves(o.data_dir + "/personal_curves_" + r.stem + ".csv", r);
        write_maps(o.data_dir + "/maps_" + r.stem + ".json", e, s, r);
      }
    }
    if (!o.json_path.empty())
      cli::write_file(o.json_path, [&](std::ostream& out) { out << all.dump(2) << "\n"; });
    return 0;
  });
}

}  // namespace proxemics::examples
