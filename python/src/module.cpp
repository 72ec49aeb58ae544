// The module proxemics._core: the exception classes, their translation from the library's C++
// exceptions, the shared array conversions and the four submodules (social, fuzzy, personal,
// planning), each bound in its own translation unit.

#include <proxemics/io/error.hpp>
#include <proxemics/version.hpp>

#include "common.hpp"

#include <cmath>
#include <stdexcept>

namespace proxemics::python {

Exceptions& exceptions() {
  static Exceptions e;
  return e;
}

void fail_input(const std::string& message) { throw std::invalid_argument(message); }
void fail_type(const std::string& message) { throw py::type_error(message); }

namespace {

// A new exception class proxemics.<name> deriving from every class of `bases`.
py::handle new_exception(py::module_& m, const char* name, const char* doc, py::tuple bases) {
  const std::string qualified = std::string("proxemics.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module holds the reference
  return py::handle(type);
}

void translate(std::exception_ptr p) {
  const Exceptions& e = exceptions();
  try {
    std::rethrow_exception(p);
  } catch (const py::error_already_set&) {
    throw;
  } catch (const py::builtin_exception&) {
    throw;  // pybind11's own (TypeError, ...): its translator
  } catch (const io::Error& x) {
    PyErr_SetString(e.file.ptr(), x.what());
  } catch (const FileFailure& x) {
    PyErr_SetString(e.file.ptr(), x.what());
  } catch (const std::invalid_argument& x) {
    PyErr_SetString(e.input.ptr(), x.what());
  } catch (const std::out_of_range& x) {
    PyErr_SetString(e.not_found.ptr(), x.what());
  } catch (const std::logic_error& x) {
    PyErr_SetString(e.state.ptr(), x.what());
  } catch (const std::runtime_error& x) {
    PyErr_SetString(e.error.ptr(), x.what());
  }
}

}  // namespace

Points::Points(const py::handle& object, const char* name, bool allow_nonfinite,
               bool allow_single) {
  py::array a = py::array::ensure(object);
  if (!a) fail_type(std::string("'") + name + "' must be an array of numbers");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    fail_type(std::string("'") + name +
              "' must hold real numbers (float64 is used as is), got dtype " +
              std::string(py::str(a.dtype())));
  if (kind != 'f' || a.itemsize() != sizeof(double))
    a = py::array_t<double, py::array::forcecast>::ensure(a);  // one conversion to float64
  const auto shape = [&] {
    std::string s = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
    return s + (a.ndim() == 1 ? ",)" : ")");
  };
  if (a.ndim() == 1 && allow_single && a.shape(0) == 2) {
    single_ = true;
    rows_ = 1;
    row_stride_ = 0;
    col_stride_ = a.strides(0);
  } else if (a.ndim() == 2 && a.shape(1) == 2) {
    rows_ = static_cast<std::size_t>(a.shape(0));
    row_stride_ = a.strides(0);
    col_stride_ = a.strides(1);
  } else {
    fail_input(std::string("'") + name + "' must have shape (N, 2)" +
               (allow_single ? " or (2,)" : "") + ", got " + shape());
  }
  array_ = std::move(a);
  base_ = static_cast<const char*>(array_.data());
  if (!allow_nonfinite)
    for (std::size_t i = 0; i < rows_; ++i) {
      const Eigen::Vector2d p = (*this)[i];
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        fail_input(std::string("'") + name + "': row " + std::to_string(i) + " is not finite: (" +
                   std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")");
    }
}

double number_of(const py::handle& object, const std::string& what) {
  if (!PyNumber_Check(object.ptr()) || PyComplex_Check(object.ptr()))
    fail_type(what + " must be a real number, got " +
              std::string(py::str(py::type::handle_of(object))));
  const double v = PyFloat_AsDouble(object.ptr());
  if (v == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  return v;
}

social::Gender gender_of(const py::handle& object) {
  if (py::isinstance<social::Gender>(object)) return object.cast<social::Gender>();
  if (py::isinstance<py::str>(object)) {
    const std::string s = object.cast<std::string>();
    if (const auto g = social::parse_gender(s)) return *g;
    fail_input("gender must be 'male' or 'female' (or 'M'/'Fe', 'm'/'f'), got '" + s + "'");
  }
  fail_type("gender must be a proxemics.social.Gender or a string such as 'male', got " +
            std::string(py::str(py::type::handle_of(object))));
}

std::vector<Eigen::Vector2d> Points::vector() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(rows_);
  for (std::size_t i = 0; i < rows_; ++i) out.push_back((*this)[i]);
  return out;
}

py::array_t<double> points_array(const std::vector<Eigen::Vector2d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t(2)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = points[i].x();
    w(static_cast<py::ssize_t>(i), 1) = points[i].y();
  }
  return out;
}

Eigen::Vector2d vector2(const py::handle& object, const char* name, bool allow_nonfinite) {
  const Points p(object, name, allow_nonfinite, true);
  if (!p.single()) fail_input(std::string("'") + name + "' must be two numbers (x, y)");
  return p[0];
}

}  // namespace proxemics::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace proxemics::python;
  m.doc() =
      "proxemics: the social field, the fuzzy social-relationship model, the personal memory and "
      "the T-RRT planner of the C++ library (docs/python.md).";
  m.attr("__version__") = std::to_string(PROXEMICS_VERSION_MAJOR) + "." +
                          std::to_string(PROXEMICS_VERSION_MINOR) + "." +
                          std::to_string(PROXEMICS_VERSION_PATCH);
  Exceptions& e = exceptions();
  e.error = new_exception(m, "Error", "Base class of every error the proxemics library raises.",
                          py::make_tuple(py::handle(PyExc_Exception)));
  e.input =
      new_exception(m, "InputError", "A bad argument, parameter or file content (a ValueError).",
                    py::make_tuple(e.error, py::handle(PyExc_ValueError)));
  e.file =
      new_exception(m, "FileError", "A file that cannot be read, written or parsed (an OSError).",
                    py::make_tuple(e.error, py::handle(PyExc_OSError)));
  e.not_found = new_exception(m, "NotFoundError", "An unknown person id or index (a LookupError).",
                              py::make_tuple(e.error, py::handle(PyExc_LookupError)));
  e.state = new_exception(m, "StateError",
                          "A call out of order, e.g. feedback without a pending proposal (a "
                          "RuntimeError).",
                          py::make_tuple(e.error, py::handle(PyExc_RuntimeError)));
  py::register_exception_translator(&translate);

  py::module_ social =
      m.def_submodule("social", "The social field (Eq. 1, 2, 4, 9), its grid and boundaries.");
  py::module_ fuzzy = m.def_submodule(
      "fuzzy", "The fuzzy engine read from FLL and the paper's relationship model.");
  py::module_ personal =
      m.def_submodule("personal", "The personal memory: one learner per person.");
  py::module_ planning =
      m.def_submodule("planning", "T-RRT over a social field or a cost grid; path costs.");
  bind_social(social);  // first: Gender, used by the other areas
  bind_fuzzy(fuzzy);
  bind_personal(personal);
  bind_planning(planning);
  social.attr("RelationshipModel") = fuzzy.attr("RelationshipModel");
  social.attr("RelationshipMeans") = fuzzy.attr("RelationshipMeans");
}
