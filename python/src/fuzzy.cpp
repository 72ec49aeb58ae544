// proxemics.fuzzy: the run-time Mamdani engine read from FLL text or a file, evaluated on a dict
// or on arrays; the paper's social-relationship model (Sec. 3.2.1) and its means.

#include <proxemics/fuzzy/fll.hpp>
#include <proxemics/fuzzy/runtime_engine.hpp>
#include <proxemics/social/relationship_model.hpp>

#include "common.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace proxemics::python {

namespace {

using Engine = fuzzy::RuntimeEngine<double>;
using Model = social::RelationshipModel<double>;
using Means = social::RelationshipMeans<double>;

Engine read_file(const std::string& path) {
  try {
    return fuzzy::read_fll_file<double>(path);
  } catch (const std::invalid_argument&) {
    throw;  // FllError: the contents (InputError)
  } catch (const std::runtime_error& e) {
    throw FileFailure(e.what());  // missing, a directory, unreadable, too large
  }
}

std::vector<std::string> names(const Engine& e, bool inputs) {
  std::vector<std::string> out;
  if (inputs)
    for (const auto& v : e.inputs()) out.push_back(v.name);
  else
    for (const auto& v : e.outputs()) out.push_back(v.name);
  return out;
}

void check_value(double v, const std::string& where) {
  if (std::isnan(v)) fail_input("proxemics.fuzzy.Engine.evaluate: " + where + " is NaN");
}

py::object evaluate(const Engine& e, const py::object& inputs) {
  const std::size_t n_in = e.inputs().size();
  const std::size_t n_out = e.outputs().size();
  if (py::isinstance<py::dict>(inputs)) {
    const py::dict d = inputs.cast<py::dict>();
    std::vector<double> in(n_in);
    for (std::size_t v = 0; v < n_in; ++v) {
      const std::string& name = e.inputs()[v].name;
      if (!d.contains(name))
        fail_input("proxemics.fuzzy.Engine.evaluate: missing input variable '" + name + "'");
      in[v] = number_of(d[name.c_str()], "input '" + name + "'");
      check_value(in[v], "input '" + name + "'");
    }
    for (const auto& item : d) {
      const std::string key = py::str(item.first);
      if (e.find_input(key) == Engine::npos)
        fail_input("proxemics.fuzzy.Engine.evaluate: unknown input variable '" + key + "'");
    }
    std::vector<double> out(n_out);
    auto ws = e.make_workspace();
    e.evaluate(in.data(), out.data(), ws);
    py::dict result;
    for (std::size_t o = 0; o < n_out; ++o) result[e.outputs()[o].name.c_str()] = out[o];
    return std::move(result);
  }
  py::array a = py::array::ensure(inputs);
  if (!a) fail_type("proxemics.fuzzy.Engine.evaluate: inputs must be a dict or an array");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    fail_type("proxemics.fuzzy.Engine.evaluate: inputs must hold real numbers, got dtype " +
              std::string(py::str(a.dtype())));
  const auto rows = py::array_t<double, py::array::forcecast>::ensure(a);
  const bool single = rows.ndim() == 1;
  if (!(rows.ndim() == 1 || rows.ndim() == 2) ||
      static_cast<std::size_t>(rows.shape(rows.ndim() - 1)) != n_in)
    fail_input("proxemics.fuzzy.Engine.evaluate: inputs must have shape (" + std::to_string(n_in) +
               ",) or (N, " + std::to_string(n_in) + ") (one column per input variable), got " +
               std::to_string(rows.ndim()) + " dimensions");
  const py::ssize_t n = single ? 1 : rows.shape(0);
  const py::ssize_t rs = single ? 0 : rows.strides(0);
  const py::ssize_t cs = rows.strides(rows.ndim() - 1);
  const char* base = reinterpret_cast<const char*>(rows.data());
  py::array_t<double> result = single ? py::array_t<double>(static_cast<py::ssize_t>(n_out))
                                      : py::array_t<double>({n, static_cast<py::ssize_t>(n_out)});
  double* w = result.mutable_data();
  {
    py::gil_scoped_release release;
    std::vector<double> in(n_in);
    auto ws = e.make_workspace();  // one workspace: lock_previous carries from row to row
    for (py::ssize_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < n_in; ++c) {
        in[c] = *reinterpret_cast<const double*>(base + r * rs + static_cast<py::ssize_t>(c) * cs);
        if (std::isnan(in[c]))
          fail_input("proxemics.fuzzy.Engine.evaluate: row " + std::to_string(r) + ", input '" +
                     e.inputs()[c].name + "' is NaN");
      }
      e.evaluate(in.data(), w + static_cast<std::size_t>(r) * n_out, ws);
    }
  }
  return std::move(result);
}

std::optional<Means> optional_means(const py::object& o) {
  if (o.is_none()) return std::nullopt;
  return o.cast<Means>();
}

// σ_si or the raw output over broadcast arrays of distances and relationship degrees.
py::object model_map(const Model& model, const py::object& gender, const py::object& distance_cm,
                     const py::object& relationship, const py::object& means, bool metres) {
  const social::Gender g = gender_of(gender);
  const std::optional<Means> m = optional_means(means);
  if (m) social::detail::validate_means(*m);
  return py::vectorize([&](double d, double r) {
    if (std::isnan(d) || std::isnan(r))
      fail_input("proxemics.fuzzy.RelationshipModel: distance_cm and relationship must not be NaN");
    const double s = m ? model.sigma_si(g, d, r, *m) : model.sigma_si(g, d, r);
    return metres ? s : s / model.parameters().output_to_metres;
  })(distance_cm, relationship);
}

}  // namespace

void bind_fuzzy(py::module_& m) {
  py::class_<Means>(m, "RelationshipMeans",
                    "The means (mu_Fam, mu_Acq, mu_Str) of the relationship-degree Gaussians "
                    "(Eq. 7), each in [0, 1]. A tuple of three numbers converts to it.")
      .def(py::init([](double familiar, double acquaintance, double stranger) {
             return Means{familiar, acquaintance, stranger};
           }),
           py::arg("familiar"), py::arg("acquaintance"), py::arg("stranger"))
      .def(py::init([](const py::sequence& s) {
        if (py::len(s) != 3)
          fail_input(
              "RelationshipMeans: expected three numbers (familiar, acquaintance, stranger)");
        return Means{s[0].cast<double>(), s[1].cast<double>(), s[2].cast<double>()};
      }))
      .def_readwrite("familiar", &Means::familiar)
      .def_readwrite("acquaintance", &Means::acquaintance)
      .def_readwrite("stranger", &Means::stranger)
      .def("__iter__",
           [](const Means& x) {
             return py::iter(py::make_tuple(x.familiar, x.acquaintance, x.stranger));
           })
      .def("__eq__",
           [](const Means& a, const Means& b) {
             return a.familiar == b.familiar && a.acquaintance == b.acquaintance &&
                    a.stranger == b.stranger;
           })
      .def("__repr__", [](const Means& x) {
        return "RelationshipMeans(" + std::string(py::repr(py::float_(x.familiar))) + ", " +
               std::string(py::repr(py::float_(x.acquaintance))) + ", " +
               std::string(py::repr(py::float_(x.stranger))) + ")";
      });
  py::implicitly_convertible<py::tuple, Means>();
  py::implicitly_convertible<py::list, Means>();
  m.def("paper_initial_means", &social::paper_initial_means<double>,
        "The paper's initial estimate of the means, (0, 0.5, 1).");
  m.def("paper_ground_truth_means", &social::paper_ground_truth_means<double>,
        "Our reading of the paper's ground truth, (0.2, 0.5, 0.8).");

  py::class_<Model>(m, "RelationshipModel",
                    "The paper's fuzzy social-relationship model (Sec. 3.2.1, Eq. 5-8, Table 1): "
                    "gender x relative distance (cm) x relationship degree -> sigma_si (m) = 10 x "
                    "the centroid output over [0, 0.06].")
      .def(py::init([](const py::object& means, double relationship_sd, bool swapped_fpa_npa,
                       std::size_t resolution) {
             auto p = swapped_fpa_npa ? Model::Parameters::swapped_fpa_npa() : Model::Parameters{};
             if (const auto mm = optional_means(means)) p.means = *mm;
             p.relationship_sd = relationship_sd;
             p.resolution = resolution;
             return Model(p);
           }),
           py::arg("means") = py::none(), py::arg("relationship_sd") = 0.15,
           py::arg("swapped_fpa_npa") = false, py::arg("resolution") = 100,
           "means: RelationshipMeans or (fam, acq, str), default the paper's (0, 0.5, 1). Raises "
           "InputError naming a parameter out of range.")
      .def(
          "sigma_si",
          [](const Model& model, const py::object& gender, const py::object& distance_cm,
             const py::object& relationship, const py::object& means) {
            return model_map(model, gender, distance_cm, relationship, means, true);
          },
          py::arg("gender"), py::arg("distance_cm"), py::arg("relationship"),
          py::arg("means") = py::none(),
          "sigma_si in metres. distance_cm and relationship: numbers or arrays (broadcast, "
          "float64 result of their shape). means: evaluate with other means (bit for bit "
          "with_means(means).sigma_si(...)).")
      .def(
          "output",
          [](const Model& model, const py::object& gender, const py::object& distance_cm,
             const py::object& relationship) {
            return model_map(model, gender, distance_cm, relationship, py::none(), false);
          },
          py::arg("gender"), py::arg("distance_cm"), py::arg("relationship"),
          "The fuzzy output (sigma_si / output_to_metres), broadcast as sigma_si.")
      .def("with_means", &Model::with_means, py::arg("means"), "A copy with other means.")
      .def_property_readonly("means", &Model::means);

  py::class_<Engine>(m, "Engine",
                     "A Mamdani / Takagi-Sugeno engine read from fuzzylite's FLL format "
                     "(docs/fll.md), with fuzzylite 6 semantics. Thread-safe to evaluate.")
      .def_static(
          "from_fll", [](const std::string& text) { return fuzzy::read_fll<double>(text); },
          py::arg("text"), "Reads FLL text. Raises InputError naming the line.")
      .def_static("from_file", &read_file, py::arg("path"),
                  "Reads an FLL file. Raises FileError (an OSError) when it cannot be read, "
                  "InputError 'FILE:LINE: message' for its contents.")
      .def_property_readonly(
          "input_names", [](const Engine& e) { return names(e, true); },
          "The input variables, in order (the columns of evaluate's arrays).")
      .def_property_readonly(
          "output_names", [](const Engine& e) { return names(e, false); },
          "The output variables, in order.")
      .def_property_readonly("rule_count", &Engine::rule_count)
      .def_property_readonly(
          "rules",
          [](const Engine& e) {
            std::vector<std::string> out;
            for (std::size_t r = 0; r < e.rule_count(); ++r) out.push_back(e.rule_text(r));
            return out;
          },
          "The rules' text, in order.")
      .def("evaluate", &evaluate, py::arg("inputs"),
           "inputs: a dict {input name: number} -> dict {output name: float}; or an array of "
           "shape (n_inputs,) -> (n_outputs,), or (N, n_inputs) -> (N, n_outputs) float64, one "
           "row per input vector, evaluated in order with one workspace (lock_previous carries "
           "over, as fuzzylite's FLD export). NaN inputs raise InputError. An output no rule "
           "fires is its default (NaN unless set). Releases the GIL for arrays.");
  m.def(
      "read_fll", [](const std::string& text) { return fuzzy::read_fll<double>(text); },
      py::arg("text"), "Engine.from_fll(text).");
  m.def("read_fll_file", &read_file, py::arg("path"), "Engine.from_file(path).");
}

}  // namespace proxemics::python
