// proxemics.social: Person, FieldParameters, SocialField (cost, gradient, rasterize, boundaries),
// Grid.

#include <proxemics/personal/memory.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/export.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/grid.hpp>

#include "common.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace proxemics::python {

namespace {

using social::Gender;
using Person = social::Person<double>;
using Field = social::SocialField<double>;
using FieldParameters = social::FieldParameters<double>;
using Grid = social::Grid<double>;
using social::GridArray;

py::array_t<double> vector_array(const Eigen::Vector2d& v) {
  py::array_t<double> out(2);
  out.mutable_at(0) = v.x();
  out.mutable_at(1) = v.y();
  return out;
}

// The lateral spread a field is built with (Python side): the paper's model (None), a
// RelationshipModel, a fixed σ_si in metres, a personal.Memory or any callable(person, robot).
Field make_field(std::vector<Person> people, const FieldParameters& parameters,
                 const py::object& robot_object, const py::object& spread,
                 const std::string& frontal) {
  const Eigen::Vector2d robot = vector2(robot_object, "robot", true);
  const auto build = [&](const auto& lateral) {
    if (frontal == "paper")
      return Field(std::move(people), parameters, robot, lateral, social::PaperFrontalLaw{});
    if (frontal == "growing")
      return Field(std::move(people), parameters, robot, lateral, social::GrowingFrontalLaw{});
    fail_input(
        "frontal_law must be 'paper' (sigma_f0 / (1 + gamma_f v)) or 'growing' "
        "(sigma_f0 (1 + gamma_f v)), got '" +
        frontal + "'");
  };
  if (spread.is_none()) return build(social::PaperLateralSpread<double>{});
  if (py::isinstance<social::RelationshipModel<double>>(spread))
    return build(
        social::PaperLateralSpread<double>(spread.cast<social::RelationshipModel<double>>()));
  if (py::isinstance<personal::PersonalMemory>(spread))
    return build(spread.cast<const personal::PersonalMemory&>().lateral_spread());
  if (py::isinstance<py::float_>(spread) || py::isinstance<py::int_>(spread))
    return build(social::FixedLateralSpread<double>{spread.cast<double>()});
  if (PyCallable_Check(spread.ptr()))
    return build([&spread](const Person& p, const Eigen::Vector2d& r) {
      return spread(p, vector_array(r)).cast<double>();
    });
  fail_type(
      "lateral_spread must be None (the paper's model), a fuzzy.RelationshipModel, a number "
      "(sigma_si in metres), a personal.Memory or a callable(person, robot) -> sigma_si");
}

std::size_t index_of(const Field& f, py::ssize_t i) {
  if (i < 0) i += static_cast<py::ssize_t>(f.size());
  if (i < 0 || static_cast<std::size_t>(i) >= f.size())
    throw std::out_of_range("proxemics.social.SocialField: person index " + std::to_string(i) +
                            " out of range for " + std::to_string(f.size()) + " people");
  return static_cast<std::size_t>(i);
}

social::RasterOptions<double> raster_options(const py::object& cutoff_epsilon, unsigned threads) {
  social::RasterOptions<double> o;
  o.threads = threads;
  if (!cutoff_epsilon.is_none()) {
    o.cutoff = true;
    o.cutoff_epsilon = cutoff_epsilon.cast<double>();
  }
  return o;
}

// The largest raster and polygon made from Python: checked before allocating.
constexpr Eigen::Index max_cells = Eigen::Index(1) << 28;  // 2 GiB of float64
constexpr std::size_t max_vertices = std::size_t(1) << 20;

void check_size(const Grid& grid) {
  grid.validate();
  if (grid.cols > 0 && grid.rows > max_cells / grid.cols)
    fail_input("proxemics.social.SocialField.rasterize: the grid has " + std::to_string(grid.rows) +
               " x " + std::to_string(grid.cols) + " cells, more than the " +
               std::to_string(max_cells) + " accepted");
}

std::size_t checked_vertices(std::size_t vertices) {
  if (vertices > max_vertices)
    fail_input("proxemics.social.SocialField: 'vertices' must be at most " +
               std::to_string(max_vertices) + ", got " + std::to_string(vertices));
  return vertices;
}

py::array_t<double> raster_array(GridArray<double>&& values) {
  const auto rows = static_cast<py::ssize_t>(values.rows());
  const auto cols = static_cast<py::ssize_t>(values.cols());
  return owning_array(std::move(values), {rows, cols});
}

}  // namespace

void bind_social(py::module_& m) {
  py::enum_<Gender>(m, "Gender", "Crisp gender input of Eq. 5: male -> 0, female -> 1.")
      .value("male", Gender::male)
      .value("female", Gender::female);
  py::enum_<social::Combination>(m, "Combination", "How the people's terms combine into F.")
      .value("sum", social::Combination::sum, "Eq. 1: F = sum of f_i")
      .value("max", social::Combination::max, "F = max of f_i (ROS cost-map style)");
  py::enum_<social::Side>(m, "Side", "A side of a person relative to their facing.")
      .value("front", social::Side::front)
      .value("front_left", social::Side::front_left)
      .value("left", social::Side::left)
      .value("back_left", social::Side::back_left)
      .value("back", social::Side::back)
      .value("back_right", social::Side::back_right)
      .value("right", social::Side::right)
      .value("front_right", social::Side::front_right);
  m.attr("PRIVATE_AREA_LEVEL") = social::BoundaryThresholds<double>{}.private_area;
  m.attr("INTERACTION_LEVEL") = social::BoundaryThresholds<double>{}.interaction;

  py::class_<Person>(m, "Person",
                     "One person: position (m), facing (rad, counter-clockwise from +x), gender, "
                     "relationship degree r_i in [0, 1], velocity (m/s), id, and an optional "
                     "sigma_si override (m). Checked when a SocialField is built.")
      .def(py::init([](const py::object& position, double facing, const py::object& gender,
                       double relationship, const py::object& velocity, std::string id,
                       std::optional<double> sigma_si) {
             Person p;
             p.position = vector2(position, "position", true);
             p.velocity = vector2(velocity, "velocity", true);
             p.facing = facing;
             p.gender = gender_of(gender);
             p.relationship = relationship;
             p.id = std::move(id);
             p.sigma_si = sigma_si;
             return p;
           }),
           py::arg("position") = py::make_tuple(0.0, 0.0), py::arg("facing") = 0.0,
           py::arg("gender") = Gender::male, py::arg("relationship") = 0.0,
           py::arg("velocity") = py::make_tuple(0.0, 0.0), py::arg("id") = "",
           py::arg("sigma_si") = py::none())
      .def_property(
          "position", [](const Person& p) { return vector_array(p.position); },
          [](Person& p, const py::object& v) { p.position = vector2(v, "position", true); },
          "(x, y) in metres, a (2,) float64 array (a copy).")
      .def_property(
          "velocity", [](const Person& p) { return vector_array(p.velocity); },
          [](Person& p, const py::object& v) { p.velocity = vector2(v, "velocity", true); },
          "(vx, vy) in m/s, a (2,) float64 array (a copy).")
      .def_readwrite("facing", &Person::facing, "theta_i, radians.")
      .def_property(
          "gender", [](const Person& p) { return p.gender; },
          [](Person& p, const py::object& g) { p.gender = gender_of(g); }, "Gender (Eq. 5).")
      .def_readwrite("relationship", &Person::relationship, "r_i in [0, 1] (Eq. 7).")
      .def_readwrite("id", &Person::id, "Name used by the memory and in error messages.")
      .def_readwrite("sigma_si", &Person::sigma_si, "Lateral spread override in metres, or None.")
      .def_property_readonly("speed", &Person::speed, "v_i = |velocity| (Eq. 3), m/s.")
      .def("__repr__", [](const Person& p) {
        return "Person(id='" + p.id + "', position=(" + std::to_string(p.position.x()) + ", " +
               std::to_string(p.position.y()) + "), facing=" + std::to_string(p.facing) +
               ", gender=" + (p.gender == Gender::male ? "male" : "female") +
               ", relationship=" + std::to_string(p.relationship) + ")";
      });

  py::class_<FieldParameters>(m, "FieldParameters",
                              "The person-independent parameters of the field: amplitude A "
                              "(Eq. 2), sigma_f0 (m) and gamma_f (s/m) of Eq. 4, combination.")
      .def(py::init([](double amplitude, double sigma_f0, double gamma_f,
                       social::Combination combination) {
             FieldParameters p;
             p.amplitude = amplitude;
             p.sigma_f0 = sigma_f0;
             p.gamma_f = gamma_f;
             p.combination = combination;
             return p;
           }),
           py::arg("amplitude") = 1.0, py::arg("sigma_f0") = 0.5, py::arg("gamma_f") = 1.0,
           py::arg("combination") = social::Combination::sum)
      .def_readwrite("amplitude", &FieldParameters::amplitude)
      .def_readwrite("sigma_f0", &FieldParameters::sigma_f0)
      .def_readwrite("gamma_f", &FieldParameters::gamma_f)
      .def_readwrite("combination", &FieldParameters::combination);

  using Terms = social::PersonTerms<double>;
  py::class_<Terms>(m, "PersonTerms",
                    "The spreads (m) and frame of one person, resolved when the field was built.")
      .def_property_readonly("position", [](const Terms& t) { return vector_array(t.position); })
      .def_readonly("sigma_front", &Terms::sigma_front)
      .def_readonly("sigma_behind", &Terms::sigma_behind)
      .def_readonly("sigma_si", &Terms::sigma_si)
      .def_readonly("cos_facing", &Terms::cos_facing)
      .def_readonly("sin_facing", &Terms::sin_facing);

  py::class_<Grid>(m, "Grid",
                   "An axis-aligned grid as ROS map_server lays one out: cell (row, col) covers "
                   "[x0 + col*res, x0 + (col+1)*res) x [y0 + row*res, ...), origin = (x0, y0) the "
                   "lower-left corner, row 0 the lowest y; values at cell centres.")
      .def(py::init([](const py::object& origin, double resolution, Eigen::Index rows,
                       Eigen::Index cols) {
             Grid g;
             g.origin = vector2(origin, "origin", true);
             g.resolution = resolution;
             g.rows = rows;
             g.cols = cols;
             g.validate();
             return g;
           }),
           py::arg("origin"), py::arg("resolution"), py::arg("rows"), py::arg("cols"))
      .def_static(
          "covering",
          [](const py::object& lower, const py::object& upper, double resolution) {
            return Grid::covering(vector2(lower, "lower", true), vector2(upper, "upper", true),
                                  resolution);
          },
          py::arg("lower"), py::arg("upper"), py::arg("resolution"),
          "The grid of cells of side `resolution` covering the box [lower, upper] (m).")
      .def_property_readonly("origin", [](const Grid& g) { return vector_array(g.origin); })
      .def_readonly("resolution", &Grid::resolution)
      .def_readonly("rows", &Grid::rows)
      .def_readonly("cols", &Grid::cols)
      .def_property_readonly(
          "shape", [](const Grid& g) { return py::make_tuple(g.rows, g.cols); }, "(rows, cols)")
      .def_property_readonly(
          "xs",
          [](const Grid& g) {
            py::array_t<double> out(static_cast<py::ssize_t>(g.cols));
            for (Eigen::Index c = 0; c < g.cols; ++c) out.mutable_at(c) = g.x(c);
            return out;
          },
          "x of the cell centres of each column, (cols,) float64.")
      .def_property_readonly(
          "ys",
          [](const Grid& g) {
            py::array_t<double> out(static_cast<py::ssize_t>(g.rows));
            for (Eigen::Index r = 0; r < g.rows; ++r) out.mutable_at(r) = g.y(r);
            return out;
          },
          "y of the cell centres of each row, (rows,) float64.")
      .def_property_readonly(
          "extent",
          [](const Grid& g) {
            return py::make_tuple(
                g.origin.x(), g.origin.x() + static_cast<double>(g.cols) * g.resolution,
                g.origin.y(), g.origin.y() + static_cast<double>(g.rows) * g.resolution);
          },
          "(x_min, x_max, y_min, y_max): matplotlib's imshow(..., origin='lower', extent=...).")
      .def("__repr__", [](const Grid& g) {
        return "Grid(origin=(" + std::to_string(g.origin.x()) + ", " +
               std::to_string(g.origin.y()) + "), resolution=" + std::to_string(g.resolution) +
               ", rows=" + std::to_string(g.rows) + ", cols=" + std::to_string(g.cols) + ")";
      });

  m.def(
      "write_ros_map",
      [](const std::string& basename, const py::array_t<double, py::array::forcecast>& values,
         const Grid& grid, std::optional<double> lethal_value) {
        if (values.ndim() != 2 || values.shape(0) != grid.rows || values.shape(1) != grid.cols)
          fail_input("proxemics.social.write_ros_map: values must have the grid's shape (" +
                     std::to_string(grid.rows) + ", " + std::to_string(grid.cols) + ")");
        GridArray<double> v(grid.rows, grid.cols);  // the C++ writer's own array: one copy
        const auto r = values.unchecked<2>();
        for (py::ssize_t k = 0; k < values.shape(0); ++k)
          for (py::ssize_t j = 0; j < values.shape(1); ++j) v(k, j) = r(k, j);
        social::CostmapOptions<double> options;
        options.lethal_value = lethal_value;
        py::gil_scoped_release release;
        try {
          social::write_ros_map(basename, v, grid, options);
        } catch (const std::invalid_argument&) {
          throw;
        } catch (const std::runtime_error& e) {
          throw FileFailure(e.what());  // a file that cannot be written
        }
      },
      py::arg("basename"), py::arg("values"), py::arg("grid"), py::arg("lethal_value") = py::none(),
      "Writes basename.pgm and basename.yaml (ROS map_server) for a raster of `grid`: cost "
      "round(254 min(F / lethal_value, 1)), lethal_value the map maximum by default. Raises "
      "InputError for a shape mismatch or a bad lethal value, FileError when a file cannot be "
      "written.");

  py::class_<Field>(
      m, "SocialField",
      "The social force field F (Eq. 1) over a list of people: f_i = A exp(-(beta_fr + beta_si)) "
      "(Eq. 2, 4, 9). The spreads are resolved once, at construction, from the robot position.\n\n"
      "lateral_spread: None (the paper's fuzzy relationship model with its initial means), a "
      "fuzzy.RelationshipModel, a number (sigma_si in metres for everyone), a personal.Memory "
      "(each person's learned means, read now) or a callable(person, robot) -> sigma_si.\n"
      "frontal_law: 'paper' (sigma_f0 / (1 + gamma_f v)) or 'growing' (sigma_f0 (1 + gamma_f v)).\n"
      "Raises InputError naming the person and the parameter for bad people or parameters.")
      .def(py::init(&make_field), py::arg("people"), py::arg("parameters") = FieldParameters(),
           py::arg("robot") = py::make_tuple(0.0, 0.0), py::arg("lateral_spread") = py::none(),
           py::arg("frontal_law") = "paper")
      .def(
          "cost",
          [](const Field& f, const py::object& points) {
            return map_points(Points(points, "points", false, true),
                              [&f](const Eigen::Vector2d& p) { return f.cost(p); });
          },
          py::arg("points"),
          "F at each point: points (N, 2) -> (N,) float64, or (2,) -> float. float64 input of any "
          "strides is read in place; other real dtypes are converted once; non-finite points, "
          "other shapes (InputError) and non-real dtypes (TypeError) are refused. Releases the "
          "GIL.")
      .def(
          "__call__",
          [](const Field& f, const py::object& points) {
            return map_points(Points(points, "points", false, true),
                              [&f](const Eigen::Vector2d& p) { return f.cost(p); });
          },
          py::arg("points"), "The same as cost(points).")
      .def(
          "person_cost",
          [](const Field& f, py::ssize_t i, const py::object& points) {
            const std::size_t k = index_of(f, i);
            return map_points(Points(points, "points", false, true),
                              [&f, k](const Eigen::Vector2d& p) { return f.person_cost(k, p); });
          },
          py::arg("i"), py::arg("points"), "f_i (Eq. 2) at each point, as cost().")
      .def(
          "gradient",
          [](const Field& f, const py::object& points) -> py::object {
            const Points pts(points, "points", false, true);
            if (pts.single()) return vector_array(f.gradient(pts[0]));
            py::array_t<double> out({static_cast<py::ssize_t>(pts.size()), py::ssize_t(2)});
            double* w = out.mutable_data();
            {
              py::gil_scoped_release release;
              for (std::size_t i = 0; i < pts.size(); ++i) {
                const Eigen::Vector2d g = f.gradient(pts[i]);
                w[2 * i] = g.x();
                w[2 * i + 1] = g.y();
              }
            }
            return std::move(out);
          },
          py::arg("points"), "The closed-form gradient of F: (N, 2) -> (N, 2), (2,) -> (2,).")
      .def(
          "rasterize",
          [](const Field& f, const Grid& grid, const py::object& cutoff_epsilon, unsigned threads) {
            const auto options = raster_options(cutoff_epsilon, threads);
            check_size(grid);
            GridArray<double> values;
            {
              py::gil_scoped_release release;
              social::rasterize_into(f, grid, values, options);
            }
            return raster_array(std::move(values));
          },
          py::arg("grid"), py::arg("cutoff_epsilon") = py::none(), py::arg("threads") = 1,
          "F at every cell centre: a (rows, cols) float64 C-contiguous array, row 0 the lowest y "
          "(map_server's layout; imshow(values, origin='lower', extent=grid.extent)). The array "
          "owns the C++ buffer (no copy). cutoff_epsilon: skip each person's cells where "
          "f_i < epsilon. threads: rows split among this many threads (0: all cores). Releases "
          "the GIL.")
      .def(
          "rasterize_person",
          [](const Field& f, py::ssize_t i, const Grid& grid, const py::object& cutoff_epsilon) {
            const std::size_t k = index_of(f, i);
            const auto options = raster_options(cutoff_epsilon, 1);
            check_size(grid);
            GridArray<double> values;
            {
              py::gil_scoped_release release;
              values = social::rasterize_person(f, k, grid, options);
            }
            return raster_array(std::move(values));
          },
          py::arg("i"), py::arg("grid"), py::arg("cutoff_epsilon") = py::none(),
          "f_i at every cell centre, as rasterize().")
      .def("__len__", &Field::size)
      .def_property_readonly("people", &Field::people, "The people, as given (copies).")
      .def_property_readonly("parameters", &Field::parameters)
      .def_property_readonly("robot_position",
                             [](const Field& f) { return vector_array(f.robot_position()); })
      .def(
          "terms", [](const Field& f, py::ssize_t i) { return f.terms(index_of(f, i)); },
          py::arg("i"), "The resolved spreads and frame of person i.")
      .def_property_readonly(
          "spreads",
          [](const Field& f) {
            py::array_t<double> out({static_cast<py::ssize_t>(f.size()), py::ssize_t(3)});
            auto w = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < f.size(); ++i) {
              const auto& t = f.terms(i);
              const auto r = static_cast<py::ssize_t>(i);
              w(r, 0) = t.sigma_front;
              w(r, 1) = t.sigma_behind;
              w(r, 2) = t.sigma_si;
            }
            return out;
          },
          "(n, 3) float64: sigma_front, sigma_behind (= sigma_f0), sigma_si of each person, m.")
      .def(
          "level_set_distance",
          [](const Field& f, py::ssize_t i, double angle, double threshold) {
            return social::level_set_distance(f, index_of(f, i), angle, threshold);
          },
          py::arg("i"), py::arg("relative_angle"), py::arg("threshold"),
          "Distance (m) from person i along the direction at relative_angle (rad from their "
          "facing) where f_i = threshold, 0 < threshold < A.")
      .def(
          "level_set_polygon",
          [](const Field& f, py::ssize_t i, double threshold, std::size_t vertices) {
            return points_array(social::level_set_polygon(f, index_of(f, i), threshold,
                                                          checked_vertices(vertices)));
          },
          py::arg("i"), py::arg("threshold"), py::arg("vertices") = 72,
          "The level set f_i = threshold as a closed polygon: (vertices, 2) float64, "
          "counter-clockwise, vertex 0 straight ahead.")
      .def(
          "private_area_boundary",
          [](const Field& f, py::ssize_t i, std::size_t vertices, double threshold) {
            return points_array(social::level_set_polygon(f, index_of(f, i), threshold,
                                                          checked_vertices(vertices)));
          },
          py::arg("i"), py::arg("vertices") = 72,
          py::arg("threshold") = social::BoundaryThresholds<double>{}.private_area,
          "B_p of person i (f_i = e^-2 by default): (vertices, 2) float64.")
      .def(
          "interaction_boundary",
          [](const Field& f, py::ssize_t i, std::size_t vertices, double threshold) {
            return points_array(social::level_set_polygon(f, index_of(f, i), threshold,
                                                          checked_vertices(vertices)));
          },
          py::arg("i"), py::arg("vertices") = 72,
          py::arg("threshold") = social::BoundaryThresholds<double>{}.interaction,
          "B_i of person i (f_i = e^-3 by default): (vertices, 2) float64.")
      .def(
          "approach_pose",
          [](const Field& f, py::ssize_t i, const py::object& side, double threshold) {
            const std::size_t k = index_of(f, i);
            const social::Pose2<double> pose =
                py::isinstance<social::Side>(side)
                    ? social::approach_pose(f, k, side.cast<social::Side>(), threshold)
                    : social::approach_pose(f, k, side.cast<double>(), threshold);
            return py::make_tuple(vector_array(pose.position), pose.heading);
          },
          py::arg("i"), py::arg("side"),
          py::arg("threshold") = social::BoundaryThresholds<double>{}.private_area,
          "Where to stand to interact with person i from `side` (a Side or an angle in rad from "
          "their facing): (position (2,), heading rad), on f_i = threshold (B_p by default).")
      .def(
          "approach_pose_from",
          [](const Field& f, py::ssize_t i, const py::object& from, double threshold) {
            const social::Pose2<double> pose = social::approach_pose_from(
                f, index_of(f, i), vector2(from, "from", true), threshold);
            return py::make_tuple(vector_array(pose.position), pose.heading);
          },
          py::arg("i"), py::arg("from_point"),
          py::arg("threshold") = social::BoundaryThresholds<double>{}.private_area,
          "approach_pose on the ray from person i toward from_point (e.g. the robot).");
}

}  // namespace proxemics::python
