// The order in which the robot visits people: reads lines "x y" from stdin (the first line is
// the robot's start, the others the people), and prints the genetic algorithm's order and the
// exact (Held–Karp) order, people numbered from 1 in input order, Euclidean costs.
//
//   visit_order [--closed] [--seed S] [--population N] [--generations N] < points.txt
//
// Blank lines and lines starting with '#' are skipped. With more than 16 people the exact line
// is replaced by a note on stderr.
#include <proxemics/planning/visit_order.hpp>

#include "common/number.hpp"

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

std::size_t parse_count(const std::string& flag, const char* text) {
  if (const auto v = proxemics::examples::whole_count(text, std::numeric_limits<std::size_t>::max()))
    return static_cast<std::size_t>(*v);
  throw std::invalid_argument(flag + ": not a non-negative integer: " + text);
}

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
      throw std::invalid_argument("line " + std::to_string(number) + ": expected \"x y\", got \"" +
                                  line + "\"");
    }
    xy.push_back(x);
    xy.push_back(y);
  }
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

}  // namespace

int main(int argc, char** argv) {
  namespace pp = proxemics::planning;
  try {
    pp::VisitOrderParameters params;
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--closed") {
        params.closed = true;
      } else if (i + 1 < argc && flag == "--seed") {
        params.seed = parse_count(flag, argv[++i]);
      } else if (i + 1 < argc && flag == "--population") {
        params.population = parse_count(flag, argv[++i]);
      } else if (i + 1 < argc && flag == "--generations") {
        params.generations = parse_count(flag, argv[++i]);
      } else {
        throw std::invalid_argument("unknown option or missing value: " + flag);
      }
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
  } catch (const std::exception& e) {
    std::cerr << "visit_order: " << e.what() << '\n';
    return 2;
  }
}
