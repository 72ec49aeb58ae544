// What several tests of the personal memory share (and, in one unity batch, may define once only).
#pragma once

#include <Eigen/Core>

#include <fstream>
#include <sstream>
#include <string>

namespace test_personal {

// Where the robot stands in the tests' scenes.
inline const Eigen::Vector2d robot(3.75, 0.5);

// The bytes of a file.
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace test_personal
