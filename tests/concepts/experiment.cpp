// C++20 concept tests (static_assert only; built when CMAKE_CXX_STANDARD >= 20): the experiment's
// MeansModel, LegPlanner, MeansLearner, MeansEvaluator and PersonField accept the shipped models,
// reject each kind of misuse, agree with their C++17 traits, and work as type constraints.
#include <proxemics/experiment.hpp>

#include <cstdint>
#include <random>

namespace ex = proxemics::experiment;
namespace so = proxemics::social;

namespace {

struct FixedModel {
  FixedModel with_means(const so::RelationshipMeans<double>&) const { return *this; }
  double sigma_si(so::Gender, double, double) const { return 0.3; }
};
struct ModelWithoutMeans {
  double sigma_si(so::Gender, double, double) const { return 0.3; }
};
struct UncopyableModel {
  UncopyableModel() = default;
  UncopyableModel(const UncopyableModel&) = delete;
  UncopyableModel with_means(const so::RelationshipMeans<double>&) const { return {}; }
  double sigma_si(so::Gender, double, double) const { return 0.3; }
};
struct StraightLine {
  ex::LegResult operator()(const so::SocialField<double>&, const ex::Point& from,
                           const ex::Point& to, std::uint64_t) const {
    return {{from, to}, true};
  }
};
struct UnseededLegs {  // the seed is part of the interface
  ex::LegResult operator()(const so::SocialField<double>&, const ex::Point& from,
                           const ex::Point& to) const {
    return {{from, to}, true};
  }
};
struct LearnerWithoutRho {
  ex::MeansIndex s{};
  ex::MeansIndex state() const { return s; }
  template <class Rng>
  ex::MeansIndex propose(Rng&) {
    return s;
  }
  void learn(double) {}
  ex::MeansIndex greedy_state() const { return s; }
};
struct StayLearner : LearnerWithoutRho {
  void set_rho(double) {}
};
struct MinstdOnlyLearner : StayLearner {  // propose takes one generator type only
  ex::MeansIndex propose(std::minstd_rand&) { return s; }
};
struct Evaluator {
  ex::Outcome operator()(const ex::MeansIndex&) { return {}; }
};
struct ScoreEvaluator {  // a number is not an Outcome
  double operator()(const ex::MeansIndex&) { return 0.0; }
};
struct Field {
  double operator()(const ex::Point& p) const { return p.x(); }
};
struct MutableField {
  double operator()(const ex::Point& p) { return p.x(); }
};

template <ex::MeansModel M, ex::LegPlanner L>
constexpr bool robot_parts() {
  return true;
}
template <class M, class L>
constexpr bool robot_parts() {
  return false;
}
template <ex::MeansLearner L>
constexpr bool learns() {
  return true;
}
template <class L>
constexpr bool learns() {
  return false;
}

}  // namespace

static_assert(ex::MeansModel<so::RelationshipModel<double>> && ex::MeansModel<FixedModel>);
static_assert(!ex::MeansModel<ModelWithoutMeans> && !ex::MeansModel<UncopyableModel>);
static_assert(ex::LegPlanner<ex::StraightLegs> && ex::LegPlanner<ex::TrrtLegs>);
static_assert(ex::LegPlanner<StraightLine> && !ex::LegPlanner<UnseededLegs>);
static_assert(ex::MeansLearner<ex::FactoredMeansLearner> &&
              ex::MeansLearner<ex::JointMeansLearner>);
static_assert(ex::MeansLearner<StayLearner> && !ex::MeansLearner<LearnerWithoutRho>);
static_assert(!ex::MeansLearner<MinstdOnlyLearner> &&
              ex::MeansLearner<MinstdOnlyLearner, std::minstd_rand>);
static_assert(ex::MeansEvaluator<Evaluator> && !ex::MeansEvaluator<ScoreEvaluator>);
static_assert(ex::PersonField<ex::PersonTerm> && ex::PersonField<Field>);
static_assert(!ex::PersonField<MutableField> && !ex::PersonField<Evaluator>);

static_assert(ex::MeansModel<UncopyableModel> == ex::is_means_model_v<UncopyableModel>);
static_assert(ex::LegPlanner<UnseededLegs> == ex::is_leg_planner_v<UnseededLegs>);
static_assert(ex::MeansLearner<LearnerWithoutRho> == ex::is_means_learner_v<LearnerWithoutRho>);
static_assert(ex::MeansEvaluator<ScoreEvaluator> == ex::is_means_evaluator_v<ScoreEvaluator>);
static_assert(ex::PersonField<MutableField> == ex::is_person_field_v<MutableField>);

static_assert(robot_parts<FixedModel, StraightLine>() &&
              !robot_parts<ModelWithoutMeans, StraightLine>());
static_assert(!robot_parts<FixedModel, UnseededLegs>());
static_assert(learns<StayLearner>() && !learns<LearnerWithoutRho>());
