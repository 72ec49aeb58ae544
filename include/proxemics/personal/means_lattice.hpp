#pragma once
/// @file
/// @brief The lattice of membership means the learners move on: μ_Fam, μ_Acq, μ_Str each on
/// 0, step, …, 1 (the paper's grid of 0.1, Sec. 3.2.2; docs/model.md, "Learning"). One definition
/// of the grid for the personal memory (ApproachGeometry) and the experiment (MeansGrid).

#include <proxemics/learning/grid_space.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <cmath>
#include <cstddef>

namespace proxemics::personal {

/// @brief Three axes of size() values from 0 by `step`; a grid point (indices) is a means state.
struct MeansLattice {
  double step = 0.1;  ///< grid step on [0, 1]; 1/step is an integer (checked by the owners)

  /// Values per mean (11 for a step of 0.1).
  std::size_t size() const { return static_cast<std::size_t>(std::lround(1.0 / step)) + 1; }
  /// The state space of the three means.
  learning::GridSpace space() const {
    return learning::GridSpace::uniform(3, learning::GridAxis{0.0, step, size()});
  }
  /// The value of grid index i: step · i.
  double value_of(std::size_t index) const { return step * static_cast<double>(index); }
  /// The means at grid indices `p` (three indices).
  social::RelationshipMeans<double> means_of(const learning::GridPoint& p) const {
    return {value_of(p.at(0)), value_of(p.at(1)), value_of(p.at(2))};
  }
};

}  // namespace proxemics::personal
