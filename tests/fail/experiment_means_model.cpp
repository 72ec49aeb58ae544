// A relationship model whose with_means takes an array, not social::RelationshipMeans<double>,
// does not model MeansModel: the robot rejects it with a static_assert naming docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the relationship model must be copyable and have `Model with_means
#include <proxemics/experiment/experiment.hpp>

#include <array>
#include <cstddef>

namespace {
struct ArrayMeansModel {
  ArrayMeansModel with_means(const std::array<double, 3>&) const { return *this; }
  double sigma_si(proxemics::social::Gender, double, double) const { return 0.4; }
};
}  // namespace

std::size_t robot_size() {
  namespace ex = proxemics::experiment;
#ifdef PROXEMICS_FAIL_TEST
  return sizeof(ex::Robot<ArrayMeansModel, ex::StraightLegs>);
#else
  (void)ArrayMeansModel{}.with_means({});
  return sizeof(ex::Robot<proxemics::social::RelationshipModel<double>, ex::StraightLegs>);
#endif
}
