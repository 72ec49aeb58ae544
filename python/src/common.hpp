#pragma once
// What the binding's translation units share: the exception types, the conversion of numpy
// arrays of points (no copy for float64 of any strides) and of results (no copy: the array owns
// the C++ buffer through a capsule).

#include <proxemics/social/gender.hpp>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::python {

namespace py = pybind11;

/// The exception classes of module.cpp (set when the module is imported).
struct Exceptions {
  py::handle error;      // proxemics.Error (Exception)
  py::handle input;      // proxemics.InputError (Error, ValueError)
  py::handle file;       // proxemics.FileError (Error, OSError)
  py::handle not_found;  // proxemics.NotFoundError (Error, LookupError)
  py::handle state;      // proxemics.StateError (Error, RuntimeError)
};
Exceptions& exceptions();

/// A file that cannot be read (a std::runtime_error of the library that names a file):
/// proxemics.FileError (an OSError) in Python.
class FileFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A std::invalid_argument with `message`: proxemics.InputError (a ValueError) in Python.
[[noreturn]] void fail_input(const std::string& message);
/// A TypeError with `message`.
[[noreturn]] void fail_type(const std::string& message);

/// A read-only view of an (N, 2) array of float64 (any strides: no copy) or of another real dtype
/// (converted to float64 once). Refuses bool, complex, object and string arrays (TypeError), other
/// shapes and, unless `allow_nonfinite`, non-finite values (ValueError naming the row).
class Points {
 public:
  Points(const py::handle& object, const char* name, bool allow_nonfinite = false,
         bool allow_single = false);
  std::size_t size() const { return rows_; }
  bool single() const { return single_; }
  Eigen::Vector2d operator[](std::size_t i) const {
    const auto* row = base_ + static_cast<py::ssize_t>(i) * row_stride_;
    return {*reinterpret_cast<const double*>(row),
            *reinterpret_cast<const double*>(row + col_stride_)};
  }
  std::vector<Eigen::Vector2d> vector() const;

 private:
  py::array array_;
  const char* base_ = nullptr;
  py::ssize_t row_stride_ = 0, col_stride_ = 0;
  std::size_t rows_ = 0;
  bool single_ = false;
};

/// A float64 array of `shape` owning `values` (moved in, no copy).
template <class Container>
py::array_t<double> owning_array(Container&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new Container(std::forward<Container>(values));
  py::capsule free(owned, [](void* p) { delete static_cast<Container*>(p); });
  return py::array_t<double>(std::move(shape), owned->data(), free);
}

/// An (M, 2) float64 array of points.
py::array_t<double> points_array(const std::vector<Eigen::Vector2d>& points);

/// A 2-vector from a sequence or array of two numbers (finite unless allowed).
Eigen::Vector2d vector2(const py::handle& object, const char* name, bool allow_nonfinite = false);

/// A real number (a Python or numpy number, not a string): TypeError naming `what` otherwise.
double number_of(const py::handle& object, const std::string& what);

/// A gender from a social.Gender or a string social::parse_gender reads ("male", "Fe", "m", ...).
social::Gender gender_of(const py::handle& object);

/// An (N,) float64 result, or a float when the points were one point of shape (2,).
template <class F>
py::object map_points(const Points& points, F&& f) {
  if (points.single()) return py::float_(f(points[0]));
  py::array_t<double> out(static_cast<py::ssize_t>(points.size()));
  double* w = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < points.size(); ++i) w[i] = f(points[i]);
  }
  return std::move(out);
}

void bind_social(py::module_& m);
void bind_fuzzy(py::module_& m);
void bind_personal(py::module_& m);
void bind_planning(py::module_& m);

}  // namespace proxemics::python
