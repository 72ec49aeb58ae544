#pragma once
/// @file
/// @brief Any proxemics CostField as an OMPL optimization objective (mechanical work).
///
/// OMPL's TRRT and BiTRRT run their transition test on `OptimizationObjective::stateCost`, and
/// score motions with the mechanical-work rule (positive cost increase + ε·length). This header
/// gives them a proxemics field as that state cost. See docs/ompl.md.

#include <proxemics/planning/cost_field.hpp>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace proxemics::ompl {

/// @brief The point type the adapter hands to fields and checkers: a fixed-size double vector.
template <int Dim>
using Point = Eigen::Matrix<double, Dim, 1>;

namespace detail {

/// Throws unless `si` is a `Dim`-dimensional `RealVectorStateSpace`, the only space the adapter
/// reads.
inline void require_real_vector_space(const ::ompl::base::SpaceInformation& si, int dim,
                                      const char* who) {
  const auto* space =
      dynamic_cast<const ::ompl::base::RealVectorStateSpace*>(si.getStateSpace().get());
  if (space == nullptr || static_cast<int>(space->getDimension()) != dim) {
    throw std::invalid_argument(std::string("proxemics::ompl::") + who +
                                ": the space information must hold a RealVectorStateSpace of "
                                "dimension " +
                                std::to_string(dim));
  }
}

/// Reads an OMPL real-vector state as a point. @pre the state belongs to a `Dim`-D real-vector
/// space.
template <int Dim>
Point<Dim> to_point(const ::ompl::base::State* state) {
  const double* values = state->as<::ompl::base::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Point<Dim>>(values);
}

}  // namespace detail

/// @brief A CostField as OMPL's mechanical-work objective: `stateCost(s)` is the field at `s`.
///
/// Motion cost is OMPL's mechanical work, max(0, F(s2) − F(s1)) + ε·‖s2 − s1‖, which is what
/// TRRT/BiTRRT expect; path cost is its sum. Holds a copy of the field; `stateCost` is const and
/// as thread-safe as the field's own const evaluation.
/// @tparam Field a type modelling CostField over `Point<Dim>` (see docs/concepts.md, "CostField").
/// @tparam Dim the dimension of the real-vector state space.
template <class Field, int Dim = 2>
class CostFieldObjective final : public ::ompl::base::MechanicalWorkOptimizationObjective {
  static_assert(Dim >= 1, "proxemics::ompl::CostFieldObjective: Dim must be at least 1");
  static_assert(planning::is_cost_field_v<Field, Point<Dim>>,
                "proxemics::ompl::CostFieldObjective: Field does not model CostField over "
                "Eigen::Matrix<double, Dim, 1>: it needs `cost(const Point&) const` or a const "
                "`operator()(const Point&)` returning an arithmetic type (see docs/concepts.md, "
                "\"CostField\")");

 public:
  /// @brief Wraps `field` for the space of `si`.
  /// @param si the OMPL space information (a `Dim`-D `RealVectorStateSpace`).
  /// @param field the cost field, copied. Must be finite on the space's bounds.
  /// @param path_length_weight ε, the weight of length in the mechanical work (OMPL's default
  /// 1e-5).
  /// @pre `path_length_weight` ≥ 0 and finite; otherwise `std::invalid_argument`.
  CostFieldObjective(const ::ompl::base::SpaceInformationPtr& si, Field field,
                     double path_length_weight = 1e-5)
      : ::ompl::base::MechanicalWorkOptimizationObjective(si, path_length_weight),
        field_(std::move(field)) {
    if (!si) {
      throw std::invalid_argument("proxemics::ompl::CostFieldObjective: si is null");
    }
    detail::require_real_vector_space(*si, Dim, "CostFieldObjective");
    if (!(path_length_weight >= 0.0) || !std::isfinite(path_length_weight)) {
      throw std::invalid_argument(
          "proxemics::ompl::CostFieldObjective: path_length_weight must be finite and >= 0, got " +
          std::to_string(path_length_weight));
    }
    this->description_ = "proxemics cost field (mechanical work)";
  }

  /// @brief The field's value at the state.
  ::ompl::base::Cost stateCost(const ::ompl::base::State* s) const override {
    return ::ompl::base::Cost(
        static_cast<double>(planning::evaluate_cost(field_, detail::to_point<Dim>(s))));
  }

  /// @brief The wrapped field.
  const Field& field() const noexcept { return field_; }

 private:
  Field field_;
};

/// @brief Makes a shared CostFieldObjective, the form OMPL's ProblemDefinition takes.
/// @tparam Dim the state-space dimension (2 by default).
/// @param si the OMPL space information (a `Dim`-D `RealVectorStateSpace`).
/// @param field the cost field, copied.
/// @param path_length_weight ε of the mechanical work, ≥ 0.
template <int Dim = 2, class Field>
std::shared_ptr<CostFieldObjective<Field, Dim>> make_cost_field_objective(
    const ::ompl::base::SpaceInformationPtr& si, Field field, double path_length_weight = 1e-5) {
  return std::make_shared<CostFieldObjective<Field, Dim>>(si, std::move(field), path_length_weight);
}

}  // namespace proxemics::ompl
