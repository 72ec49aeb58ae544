// proxemics.planning: T-RRT over a social field or a cost grid, its settings and results, and the
// path cost functionals.

#include <proxemics/planning/grid_cost_field.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/trrt.hpp>
#include <proxemics/social/field.hpp>

#include "common.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <variant>
#include <vector>

namespace proxemics::python {

namespace {

using planning::Box;
using planning::GridCostField;
using planning::GridObstacles;
using planning::TrrtSettings;
using Field = social::SocialField<double>;
using FieldPlanner = planning::Trrt<Field, 2>;
using GridPlanner = planning::Trrt<GridCostField, 2, GridObstacles>;
using Result = planning::PlanResult<2>;

// Test hook (python/tests/test_gil.py): when `target` > 0, every solve waits, without the GIL,
// until `target` solves are inside at once: only possible if solve releases the GIL.
struct Rendezvous {
  std::mutex mutex;
  std::condition_variable changed;
  int target = 0;
  int inside = 0;
  int met = 0;  // solves that saw `target` solves inside
};
Rendezvous& rendezvous() {
  static Rendezvous r;
  return r;
}
void meet() {
  Rendezvous& r = rendezvous();
  std::unique_lock<std::mutex> lock(r.mutex);
  if (r.target <= 0) return;
  ++r.inside;
  r.changed.notify_all();
  if (r.changed.wait_for(lock, std::chrono::seconds(60), [&] { return r.inside >= r.target; }))
    ++r.met;
}

class Planner {
 public:
  Planner(const py::object& field, const py::object& bounds, const TrrtSettings& settings)
      : planner_(make(field, bounds, settings)) {}

  Result solve(const py::object& start, const py::object& goal,
               std::optional<std::uint64_t> seed) const {
    const Eigen::Vector2d s = vector2(start, "start", true);
    const Eigen::Vector2d g = vector2(goal, "goal", true);
    py::gil_scoped_release release;
    meet();
    return std::visit(
        [&](const auto& p) {
          if (!seed) return p.solve(s, g);
          std::mt19937_64 rng(*seed);
          return p.solve(s, g, rng);
        },
        planner_);
  }

  const TrrtSettings& settings() const {
    return std::visit([](const auto& p) -> const TrrtSettings& { return p.settings(); }, planner_);
  }
  void set_settings(const TrrtSettings& s) {
    std::visit([&](auto& p) { p.set_settings(s); }, planner_);
  }
  Box<2> bounds() const {
    return std::visit([](const auto& p) { return p.bounds(); }, planner_);
  }

  static Box<2> box_of(const py::object& o) {
    if (py::isinstance<Box<2>>(o)) return o.cast<Box<2>>();
    const py::sequence s = o.cast<py::sequence>();
    if (py::len(s) != 2)
      fail_input("proxemics.planning: bounds must be a Box or ((x0, y0), (x1, y1))");
    Box<2> b{vector2(s[0], "bounds[0]", true), vector2(s[1], "bounds[1]", true)};
    b.validate();
    return b;
  }

 private:
  using Variant = std::variant<FieldPlanner, GridPlanner>;
  static Variant make(const py::object& field, const py::object& bounds,
                      const TrrtSettings& settings) {
    if (py::isinstance<Field>(field)) {
      if (bounds.is_none())
        fail_input("proxemics.planning.Trrt: a SocialField needs bounds ((x0, y0), (x1, y1))");
      return FieldPlanner(field.cast<Field>(), box_of(bounds), settings);
    }
    if (py::isinstance<GridCostField>(field)) {
      const auto& grid = field.cast<const GridCostField&>();
      return GridPlanner(grid, bounds.is_none() ? grid.bounds() : box_of(bounds), settings,
                         GridObstacles(grid));
    }
    fail_type(
        "proxemics.planning.Trrt: field must be a social.SocialField or a "
        "planning.GridCostField");
  }
  Variant planner_;
};

planning::PathCosts path_costs(const py::object& field, const py::object& path, double spacing,
                               double length_weight) {
  const std::vector<Eigen::Vector2d> p = Points(path, "path").vector();
  planning::PathCostSettings settings;
  settings.spacing = spacing;
  settings.length_weight = length_weight;
  if (py::isinstance<Field>(field)) {
    const Field& f = field.cast<const Field&>();
    py::gil_scoped_release release;
    return planning::evaluate_path(f, p, settings);
  }
  if (py::isinstance<GridCostField>(field)) {
    const GridCostField& f = field.cast<const GridCostField&>();
    py::gil_scoped_release release;
    return planning::evaluate_path(f, p, settings);
  }
  fail_type(
      "proxemics.planning.evaluate_path: field must be a social.SocialField or a "
      "planning.GridCostField");
}

}  // namespace

void bind_planning(py::module_& m) {
  py::enum_<planning::TransitionTest>(m, "TransitionTest", "The transition test of uphill moves.")
      .value("jaillet", planning::TransitionTest::jaillet)
      .value("devaurs", planning::TransitionTest::devaurs, "OMPL's TRRT (the default)")
      .value("none", planning::TransitionTest::none, "plain RRT");
  py::enum_<planning::PlanStatus>(m, "PlanStatus", "Outcome of a planning query.")
      .value("solved", planning::PlanStatus::solved)
      .value("no_solution", planning::PlanStatus::no_solution)
      .value("start_invalid", planning::PlanStatus::start_invalid)
      .value("goal_invalid", planning::PlanStatus::goal_invalid);

  py::class_<TrrtSettings> settings(
      m, "TrrtSettings",
      "Every setting of the T-RRT planner (docs/model.md, Planner); TrrtSettings(step=0.25, "
      "seed=3, ...) sets any of them by name. Validated when a planner is built or given them "
      "(InputError naming the setting).");
  settings
      .def(py::init([](const py::kwargs& kwargs) {
        py::object self = py::cast(TrrtSettings{});
        for (const auto& item : kwargs) {
          const std::string key = py::str(item.first);
          if (!py::hasattr(self, key.c_str()) || key.rfind('_', 0) == 0)
            fail_input("proxemics.planning.TrrtSettings: unknown setting '" + key + "'");
          py::setattr(self, key.c_str(), item.second);
        }
        TrrtSettings s = self.cast<TrrtSettings>();
        s.validate();
        return s;
      }))
      .def_readwrite("step", &TrrtSettings::step)
      .def_readwrite("goal_tolerance", &TrrtSettings::goal_tolerance)
      .def_readwrite("goal_bias", &TrrtSettings::goal_bias)
      .def_readwrite("max_iterations", &TrrtSettings::max_iterations)
      .def_readwrite("max_time", &TrrtSettings::max_time)
      .def_readwrite("seed", &TrrtSettings::seed)
      .def_readwrite("transition", &TrrtSettings::transition)
      .def_readwrite("initial_temperature", &TrrtSettings::initial_temperature)
      .def_readwrite("temperature_factor", &TrrtSettings::temperature_factor)
      .def_readwrite("max_failures", &TrrtSettings::max_failures)
      .def_readwrite("divide_by_step_length", &TrrtSettings::divide_by_step_length)
      .def_readwrite("initial_temperature_devaurs", &TrrtSettings::initial_temperature_devaurs)
      .def_readwrite("temp_change_factor", &TrrtSettings::temp_change_factor)
      .def_readwrite("path_length_weight", &TrrtSettings::path_length_weight)
      .def_readwrite("cost_max", &TrrtSettings::cost_max)
      .def_readwrite("frontier_threshold", &TrrtSettings::frontier_threshold)
      .def_readwrite("refinement_ratio", &TrrtSettings::refinement_ratio)
      .def_readwrite("ancestor_parents", &TrrtSettings::ancestor_parents)
      .def_readwrite("ancestor_reach", &TrrtSettings::ancestor_reach)
      .def_readwrite("collision_resolution", &TrrtSettings::collision_resolution)
      .def_readwrite("append_goal", &TrrtSettings::append_goal)
      .def("validate", &TrrtSettings::validate, "Raises InputError naming a setting out of range.");

  py::class_<Box<2>>(m, "Box", "The axis-aligned box the planner samples in (borders included).")
      .def(py::init([](const py::object& lower, const py::object& upper) {
             Box<2> b{vector2(lower, "lower", true), vector2(upper, "upper", true)};
             b.validate();
             return b;
           }),
           py::arg("lower"), py::arg("upper"))
      .def_property_readonly("lower",
                             [](const Box<2>& b) { return points_array({b.lower}).reshape({2}); })
      .def_property_readonly("upper",
                             [](const Box<2>& b) { return points_array({b.upper}).reshape({2}); });

  py::class_<planning::PlanStatistics>(m, "PlanStatistics", "Counters of one planning query.")
      .def_readonly("iterations", &planning::PlanStatistics::iterations)
      .def_readonly("nodes", &planning::PlanStatistics::nodes)
      .def_readonly("time_seconds", &planning::PlanStatistics::time_seconds)
      .def_readonly("final_temperature", &planning::PlanStatistics::final_temperature)
      .def_readonly("cost_normalization", &planning::PlanStatistics::cost_normalization)
      .def_readonly("transition_rejections", &planning::PlanStatistics::transition_rejections)
      .def_readonly("expansion_rejections", &planning::PlanStatistics::expansion_rejections)
      .def_readonly("invalid_rejections", &planning::PlanStatistics::invalid_rejections)
      .def_readonly("cost_evaluations", &planning::PlanStatistics::cost_evaluations);

  py::class_<Result>(m, "PlanResult",
                     "The outcome of solve(): status (PlanStatus), reason, path ((M, 2) float64, "
                     "start first; empty (0, 2) unless solved), goal_distance, stats.")
      .def_readonly("status", &Result::status)
      .def_readonly("reason", &Result::reason)
      .def_property_readonly("path", [](const Result& r) { return points_array(r.path); })
      .def_readonly("goal_distance", &Result::goal_distance)
      .def_readonly("stats", &Result::stats)
      .def_property_readonly("solved", &Result::solved)
      .def("__bool__", &Result::solved)
      .def("__repr__", [](const Result& r) {
        return std::string("PlanResult(status=") + planning::to_string(r.status) + ", reason='" +
               r.reason + "', waypoints=" + std::to_string(r.path.size()) + ")";
      });

  py::class_<GridCostField>(
      m, "GridCostField",
      "A cost field sampled on a grid, bilinear between cell centres (row k at y0 + (k + 0.5) "
      "res, as social.Grid and map_server). NaN cells are obstacles for the planner.")
      .def(py::init([](const py::array_t<double, py::array::forcecast>& values, double resolution,
                       const py::object& origin) {
             if (values.ndim() != 2)
               fail_input(
                   "proxemics.planning.GridCostField: values must be a 2-D array (rows "
                   "along y, columns along x), got " +
                   std::to_string(values.ndim()) + " dimensions");
             // The C++ field owns its storage: one copy, made here.
             planning::GridValues v(values.shape(0), values.shape(1));
             const auto r = values.unchecked<2>();
             for (py::ssize_t k = 0; k < values.shape(0); ++k)
               for (py::ssize_t j = 0; j < values.shape(1); ++j) v(k, j) = r(k, j);
             return GridCostField(std::move(v), resolution, vector2(origin, "origin", true));
           }),
           py::arg("values"), py::arg("resolution"), py::arg("origin") = py::make_tuple(0.0, 0.0),
           "values: (rows, cols) numbers, copied once into the field (converted to float64).")
      .def(
          "cost",
          [](const GridCostField& f, const py::object& points) {
            return map_points(Points(points, "points", false, true),
                              [&f](const Eigen::Vector2d& p) { return f.cost(p); });
          },
          py::arg("points"), "The interpolated cost: (N, 2) -> (N,), (2,) -> float.")
      .def_property_readonly("resolution", &GridCostField::resolution)
      .def_property_readonly(
          "origin", [](const GridCostField& f) { return points_array({f.origin()}).reshape({2}); })
      .def_property_readonly("bounds", &GridCostField::bounds)
      .def_property_readonly(
          "values",
          [](const py::object& self) {
            const GridCostField& f = self.cast<const GridCostField&>();
            const planning::GridValues& v = f.values();
            py::array_t<double> a({v.rows(), v.cols()}, v.data(), self);  // a view, no copy
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          "A read-only (rows, cols) view of the field's values.");

  py::class_<Planner>(m, "Trrt",
                      "T-RRT (Jaillet et al. 2010; OMPL's Devaurs variant by default) over a "
                      "social.SocialField (bounds required) or a GridCostField (bounds default: "
                      "the grid's extent; NaN cells are obstacles). Deterministic for a seed "
                      "under the iteration budget.")
      .def(py::init<const py::object&, const py::object&, const TrrtSettings&>(), py::arg("field"),
           py::arg("bounds") = py::none(), py::arg("settings") = TrrtSettings{})
      .def("solve", &Planner::solve, py::arg("start"), py::arg("goal"),
           py::arg("seed") = py::none(),
           "Plans from start to goal (x, y). seed: the generator's seed (default settings.seed). "
           "Returns a PlanResult; an unsolved query is a status, not an exception. Releases the "
           "GIL.")
      .def_property("settings", &Planner::settings, &Planner::set_settings)
      .def_property_readonly("bounds", &Planner::bounds);

  py::class_<planning::PathCosts>(m, "PathCosts", "The costs of one path.")
      .def_readonly("length", &planning::PathCosts::length)
      .def_readonly("mechanical_work", &planning::PathCosts::mechanical_work)
      .def_readonly("integral_cost", &planning::PathCosts::integral_cost)
      .def_readonly("max_cost", &planning::PathCosts::max_cost)
      .def("__repr__", [](const planning::PathCosts& c) {
        return "PathCosts(length=" + std::to_string(c.length) +
               ", mechanical_work=" + std::to_string(c.mechanical_work) +
               ", integral_cost=" + std::to_string(c.integral_cost) +
               ", max_cost=" + std::to_string(c.max_cost) + ")";
      });
  m.def("evaluate_path", &path_costs, py::arg("field"), py::arg("path"),
        py::arg("spacing") = planning::PathCostSettings{}.spacing,
        py::arg("length_weight") = planning::PathCostSettings{}.length_weight,
        "The path functionals of path ((M, 2)) over a SocialField or GridCostField, on the path "
        "resampled at `spacing`: PathCosts(length, mechanical_work, integral_cost, max_cost).");
  m.def(
      "resample_path",
      [](const py::object& path, double spacing) {
        return points_array(planning::resample_path(Points(path, "path").vector(), spacing));
      },
      py::arg("path"), py::arg("spacing"),
      "Every segment cut into equal pieces no longer than spacing: (K, 2) float64.");

  m.def(
      "_set_rendezvous",
      [](int target) {
        std::lock_guard<std::mutex> lock(rendezvous().mutex);
        rendezvous().target = target;
        rendezvous().inside = 0;
        rendezvous().met = 0;
      },
      "Test hook: every solve waits (GIL released) until `target` solves are inside at once.");
  m.def("_rendezvous_met", [] {
    std::lock_guard<std::mutex> lock(rendezvous().mutex);
    return rendezvous().met;
  });
}

}  // namespace proxemics::python
