// The C++ side of the Python tests' bit-for-bit comparisons: reads a scenario as whitespace-
// separated numbers (hexadecimal floats, as Python's float.hex writes them) on stdin, computes it
// with the library and prints every double with %a. Usage: proxemics_python_reference COMMAND
// [ARGS], COMMAND one of field, sigma_si, fll FILE, plan, plan_grid, memory IN OUT.

#include <proxemics/fuzzy/fll.hpp>
#include <proxemics/io/memory_json.hpp>
#include <proxemics/planning/grid_cost_field.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/trrt.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/grid.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace proxemics;
using Eigen::Vector2d;

class Input {
 public:
  Input() {
    std::string token;
    while (std::cin >> token) tokens_.push_back(token);
  }
  double number() {
    if (next_ >= tokens_.size()) throw std::runtime_error("input ends early");
    const std::string& t = tokens_[next_++];
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') throw std::runtime_error("not a number: " + t);
    return v;
  }
  std::size_t count() { return static_cast<std::size_t>(number()); }
  Vector2d point() {
    const double x = number();
    return {x, number()};
  }
  std::string word() {
    if (next_ >= tokens_.size()) throw std::runtime_error("input ends early");
    return tokens_[next_++];
  }

 private:
  std::vector<std::string> tokens_;
  std::size_t next_ = 0;
};

void print(double v) { std::printf("%a\n", v); }
void print(const Vector2d& p) { std::printf("%a %a\n", p.x(), p.y()); }

social::Gender gender(double g) { return g == 0.0 ? social::Gender::male : social::Gender::female; }

// n; n x (x y facing gender r vx vy sigma_si|nan); robot x y; A sigma_f0 gamma_f combination.
social::SocialField<double> read_field(Input& in) {
  std::vector<social::Person<double>> people(in.count());
  for (auto& p : people) {
    p.position = in.point();
    p.facing = in.number();
    p.gender = gender(in.number());
    p.relationship = in.number();
    p.velocity = in.point();
    const double s = in.number();
    if (!std::isnan(s)) p.sigma_si = s;
  }
  const Vector2d robot = in.point();
  social::FieldParameters<double> parameters;
  parameters.amplitude = in.number();
  parameters.sigma_f0 = in.number();
  parameters.gamma_f = in.number();
  parameters.combination = in.number() == 0.0 ? social::Combination::sum : social::Combination::max;
  return social::SocialField<double>(people, parameters, robot);
}

// field; m; m points; grid origin x y, resolution, rows, cols -> costs, gradients, spreads, B_p
// and B_i of person 0 (72 vertices), the raster.
void field(Input& in) {
  const auto f = read_field(in);
  std::vector<Vector2d> points(in.count());
  for (auto& p : points) p = in.point();
  social::Grid<double> grid;
  grid.origin = in.point();
  grid.resolution = in.number();
  grid.rows = static_cast<Eigen::Index>(in.count());
  grid.cols = static_cast<Eigen::Index>(in.count());
  for (const auto& p : points) print(f.cost(p));
  for (const auto& p : points) print(f.gradient(p));
  for (const auto& t : f.terms()) {
    print(t.sigma_front);
    print(t.sigma_behind);
    print(t.sigma_si);
  }
  for (const auto& p : social::private_area_boundary(f, 0)) print(p);
  for (const auto& p : social::interaction_boundary(f, 0)) print(p);
  const social::GridArray<double> raster = social::rasterize(f, grid);
  for (Eigen::Index r = 0; r < raster.rows(); ++r)
    for (Eigen::Index c = 0; c < raster.cols(); ++c) print(raster(r, c));
}

// k; k x (gender distance_cm relationship familiar acquaintance stranger) -> sigma_si with the
// paper's means, then with the row's means.
void sigma_si(Input& in) {
  const social::RelationshipModel<double> model;
  const std::size_t k = in.count();
  for (std::size_t i = 0; i < k; ++i) {
    const social::Gender g = gender(in.number());
    const double d = in.number();
    const double r = in.number();
    social::RelationshipMeans<double> m{};
    m.familiar = in.number();
    m.acquaintance = in.number();
    m.stranger = in.number();
    print(model.sigma_si(g, d, r));
    print(model.sigma_si(g, d, r, m));
  }
}

// k; k rows of one value per input variable -> one value per output variable.
void fll(Input& in, const std::string& path) {
  const auto engine = fuzzy::read_fll_file<double>(path);
  const std::size_t k = in.count();
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(k),
                       static_cast<Eigen::Index>(engine.inputs().size()));
  for (Eigen::Index r = 0; r < rows.rows(); ++r)
    for (Eigen::Index c = 0; c < rows.cols(); ++c) rows(r, c) = in.number();
  const Eigen::MatrixXd out = engine.evaluate_batch(rows);
  for (Eigen::Index r = 0; r < out.rows(); ++r)
    for (Eigen::Index c = 0; c < out.cols(); ++c) print(out(r, c));
}

template <class Planner, class Field>
void solve(Input& in, const Planner& planner, const Field& f) {
  const Vector2d start = in.point();
  const Vector2d goal = in.point();
  const auto result = planner.solve(start, goal);
  std::printf("%s %zu\n", planning::to_string(result.status), result.path.size());
  for (const auto& p : result.path) print(p);
  const planning::PathCosts c = planning::evaluate_path(f, result.path);
  print(c.length);
  print(c.mechanical_work);
  print(c.integral_cost);
  print(c.max_cost);
}

planning::TrrtSettings settings(Input& in) {
  planning::TrrtSettings s;
  s.seed = static_cast<std::uint64_t>(in.number());
  s.max_iterations = in.count();
  return s;
}

// field; box lower upper; seed; max_iterations; start; goal -> status, path, path costs.
void plan(Input& in) {
  const auto f = read_field(in);
  const planning::Box<2> box{in.point(), in.point()};
  const auto s = settings(in);
  solve(in, planning::Trrt(f, box, s), f);
}

// rows cols resolution origin values; seed; max_iterations; start; goal -> as plan.
void plan_grid(Input& in) {
  // Read in order (the order in which arguments are evaluated is unspecified).
  const auto rows = static_cast<Eigen::Index>(in.count());
  const auto cols = static_cast<Eigen::Index>(in.count());
  planning::GridValues v(rows, cols);
  const double resolution = in.number();
  const Vector2d origin = in.point();
  for (Eigen::Index r = 0; r < v.rows(); ++r)
    for (Eigen::Index c = 0; c < v.cols(); ++c) v(r, c) = in.number();
  const planning::GridCostField f(std::move(v), resolution, origin);
  const auto s = settings(in);
  solve(in,
        planning::Trrt<planning::GridCostField, 2, planning::GridObstacles>(
            f, f.bounds(), s, planning::GridObstacles(f)),
        f);
}

// memory IN OUT; id x y facing gender relationship robot_x robot_y reward: loads IN, one
// proposal and its reward, saves OUT; prints the proposal.
void memory(Input& in, const std::string& from, const std::string& to) {
  personal::PersonalMemory m = io::load_memory(from);
  personal::Observation o;
  o.id = in.word();
  o.position = in.point();
  o.facing = in.number();
  o.gender = gender(in.number());
  o.relationship = in.number();
  const Vector2d robot = in.point();
  const personal::Proposal p = m.propose(o, robot);
  m.feedback(o.id, personal::Reward{in.number()});
  io::save_memory(m, to);
  print(p.means.familiar);
  print(p.means.acquaintance);
  print(p.means.stranger);
  print(p.sigma_si);
  print(p.approach_distance);
  std::printf("%zu\n", p.state);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "--help" || argc < 2) {
    std::printf(
        "usage: %s field|sigma_si|plan|plan_grid < numbers\n"
        "       %s fll FILE < numbers\n       %s memory IN OUT < numbers\n",
        argv[0], argv[0], argv[0]);
    return argc < 2 ? 2 : 0;
  }
  try {
    Input in;
    if (command == "field")
      field(in);
    else if (command == "sigma_si")
      sigma_si(in);
    else if (command == "fll" && argc == 3)
      fll(in, argv[2]);
    else if (command == "plan")
      plan(in);
    else if (command == "plan_grid")
      plan_grid(in);
    else if (command == "memory" && argc == 4)
      memory(in, argv[2], argv[3]);
    else {
      std::fprintf(stderr, "%s: unknown command or arguments (see --help)\n", argv[0]);
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
}
