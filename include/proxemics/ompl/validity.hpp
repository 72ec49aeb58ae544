#pragma once
/// @file
/// @brief A proxemics ValidityChecker (obstacles) as an OMPL StateValidityChecker.

#include <proxemics/ompl/objective.hpp>
#include <proxemics/planning/cost_field.hpp>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <memory>
#include <stdexcept>
#include <utility>

namespace proxemics::ompl {

/// @brief OMPL validity from a proxemics ValidityChecker: a state is valid when it lies within the
/// space's bounds and the checker accepts its point.
///
/// Holds a copy of the checker and a non-owning pointer to the space information (OMPL's own
/// convention, which avoids a reference cycle: the space information owns this checker).
/// @tparam Checker a type modelling ValidityChecker over `Point<Dim>` (docs/concepts.md).
/// @tparam Dim the dimension of the real-vector state space.
template <class Checker, int Dim = 2>
class ValidityCheckerAdapter final : public ::ompl::base::StateValidityChecker {
  static_assert(planning::is_validity_checker_v<Checker, Point<Dim>>,
                "proxemics::ompl::ValidityCheckerAdapter: Checker does not model ValidityChecker "
                "over Eigen::Matrix<double, Dim, 1>: it needs `bool is_valid(const Point&) const` "
                "or a const `operator()(const Point&)` returning bool (see docs/concepts.md, "
                "\"ValidityChecker\")");

 public:
  using ::ompl::base::StateValidityChecker::isValid;

  /// @brief Wraps `checker` for the space of `si`.
  /// @param si the OMPL space information (a `Dim`-D `RealVectorStateSpace`), not owned; it must
  ///        outlive this checker (it does when it owns it).
  /// @param checker the obstacle test, copied.
  /// @pre `si` is not null; otherwise `std::invalid_argument`.
  ValidityCheckerAdapter(::ompl::base::SpaceInformation* si, Checker checker)
      : ::ompl::base::StateValidityChecker(si), checker_(std::move(checker)) {
    if (si == nullptr) {
      throw std::invalid_argument("proxemics::ompl::ValidityCheckerAdapter: si is null");
    }
    detail::require_real_vector_space(*si, Dim, "ValidityCheckerAdapter");
  }

  /// @brief True if the state is inside the bounds and the checker accepts it.
  bool isValid(const ::ompl::base::State* state) const override {
    return si_->satisfiesBounds(state) &&
           planning::check_validity(checker_, detail::to_point<Dim>(state));
  }

  /// @brief The wrapped checker.
  const Checker& checker() const noexcept { return checker_; }

 private:
  Checker checker_;
};

/// @brief Makes a shared ValidityCheckerAdapter for `si`, ready for `setStateValidityChecker`.
/// @tparam Dim the state-space dimension (2 by default).
template <int Dim = 2, class Checker>
std::shared_ptr<ValidityCheckerAdapter<Checker, Dim>> make_validity_checker(
    ::ompl::base::SpaceInformation* si, Checker checker) {
  return std::make_shared<ValidityCheckerAdapter<Checker, Dim>>(si, std::move(checker));
}

}  // namespace proxemics::ompl
