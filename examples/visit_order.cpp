// The order in which the robot visits people: reads lines "x y" from stdin (the first line is
// the robot's start, the others the people), and prints the genetic algorithm's order and the
// exact (Held–Karp) order, people numbered from 1 in input order, Euclidean costs.
//
//   visit_order [--closed] [--seed S] [--population N] [--generations N] < points.txt
//
// Blank lines and lines starting with '#' are skipped. With more than 16 people the exact line
// is replaced by a note on stderr.
#include <proxemics/planning/visit_order.hpp>

#include "common/cli.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace cli = proxemics::examples::cli;

const cli::Program program{
    "visit_order",
    "usage: visit_order [--closed] [--seed S] [--population N] [--generations N] < points.txt\n",
    "  stdin           lines \"x y\" (metres): the robot's start, then the people (at most 1000)\n"
    "  --closed        the tour returns to the start\n"
    "  --seed S        the genetic algorithm's seed, 0 to 2^64 - 1\n"
    "  --population N  individuals per generation, 2 to 10000 (default 200)\n"
    "  --generations N generations, 1 to 1000000 (default 200)\n"
    "  --help, -h      this text\n"};

constexpr std::size_t max_points = 1001;  // the start and 1000 people (an n x n cost matrix)

Eigen::MatrixX2d read_points(std::istream& in) {
  std::vector<double> xy;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    std::istringstream fields(line);
    double x = 0.0;
    double y = 0.0;
    std::string rest;
    if (!(fields >> x >> y) || (fields >> rest) || !std::isfinite(x) || !std::isfinite(y)) {
      throw std::invalid_argument("stdin:" + std::to_string(number) +
                                  ": expected \"x y\" (two finite numbers), got \"" + line + "\"");
    }
    if (xy.size() / 2 >= max_points) {
      throw std::invalid_argument("stdin:" + std::to_string(number) + ": more than " +
                                  std::to_string(max_points) + " points");
    }
    xy.push_back(x);
    xy.push_back(y);
  }
  cli::check_stdin();
  if (xy.empty()) {
    throw std::invalid_argument("no input: expected the robot's start \"x y\" on the first line");
  }
  Eigen::MatrixX2d points(static_cast<Eigen::Index>(xy.size() / 2), 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    points(i, 0) = xy[static_cast<std::size_t>(2 * i)];
    points(i, 1) = xy[static_cast<std::size_t>(2 * i + 1)];
  }
  return points;
}

void print(const char* name, const proxemics::planning::VisitOrderResult& r) {
  std::cout << name << " order=";
  for (std::size_t k = 0; k < r.order.size(); ++k) {
    std::cout << (k ? " " : "") << r.order[k];
  }
  char cost[64];
  std::snprintf(cost, sizeof cost, "%.6f", r.cost);
  std::cout << " cost=" << cost << '\n';
}

int plan(int argc, char** argv) {
  namespace pp = proxemics::planning;
  pp::VisitOrderParameters params;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--closed"))
      params.closed = true;
    else if (args.is("--seed"))
      params.seed = args.count(0, ~0ULL);
    else if (args.is("--population"))
      params.population = static_cast<std::size_t>(args.count(2, 10000));
    else if (args.is("--generations"))
      params.generations = static_cast<std::size_t>(args.count(1, 1000000));
    else
      args.unknown();
  }
  params.validate();
  const Eigen::MatrixXd cost = pp::euclidean_cost_matrix(read_points(std::cin));
  print("ga", pp::visit_order_genetic(cost, params));
  const auto people = static_cast<std::size_t>(cost.rows()) - 1;
  if (people <= pp::held_karp_max_people) {
    print("exact", pp::visit_order_held_karp(cost, params.closed));
  } else {
    std::cerr << "visit_order: no exact order for " << people << " people (at most "
              << pp::held_karp_max_people << ")\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return plan(argc, argv); });
}
