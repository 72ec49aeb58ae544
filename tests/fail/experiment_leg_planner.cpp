// A leg planner without the seed argument does not model LegPlanner: the experiment rejects it
// with a static_assert naming docs/concepts.md.
// PROXEMICS_FAIL_EXPECT: the leg planner must be callable as `LegResult legs
#include <proxemics/experiment/experiment.hpp>

#include <cstddef>

namespace {
namespace ex = proxemics::experiment;
struct SeedlessLegs {
  ex::LegResult operator()(const proxemics::social::SocialField<double>&, const ex::Point& from,
                           const ex::Point& to) const {
    return ex::LegResult{{from, to}, true};
  }
};
}  // namespace

std::size_t experiment_size() {
  using Model = proxemics::social::RelationshipModel<double>;
#ifdef PROXEMICS_FAIL_TEST
  return sizeof(ex::Experiment<Model, SeedlessLegs>);
#else
  (void)&SeedlessLegs::operator();
  return sizeof(ex::Experiment<Model, ex::StraightLegs>);
#endif
}
