// C++20 concept tests (static_assert only; built when CMAKE_CXX_STANDARD >= 20): Environment
// accepts a model, rejects each missing or mistyped member, agrees with its C++17 trait, and works
// as a type constraint.
#include <proxemics/learning.hpp>

#include <cstddef>

namespace le = proxemics::learning;

namespace {

struct Chain {
  std::size_t reset() { return 0; }
  std::size_t actions(std::size_t) const { return 2; }
  le::Transition<double> step(std::size_t state, std::size_t action) {
    return {action == 0 ? 1.0 : 0.0, (state + action) % 3};
  }
};
struct OwnTransition {
  float reward;
  int next_state;
};
struct OwnStep {  // any type with reward and next_state serves; integral states convert
  int reset() { return 0; }
  unsigned actions(std::size_t) const { return 1; }
  OwnTransition step(std::size_t, std::size_t) { return {0.5f, 0}; }
};
struct NoReset {
  std::size_t actions(std::size_t) const { return 2; }
  le::Transition<double> step(std::size_t, std::size_t) { return {0.0, 0}; }
};
struct MutableActions {  // actions(state) must be const
  std::size_t reset() { return 0; }
  std::size_t actions(std::size_t) { return 2; }
  le::Transition<double> step(std::size_t, std::size_t) { return {0.0, 0}; }
};
struct RewardOnly {
  double reward;
};
struct StepWithoutState {
  std::size_t reset() { return 0; }
  std::size_t actions(std::size_t) const { return 2; }
  RewardOnly step(std::size_t, std::size_t) { return {0.0}; }
};

template <le::Environment E>
constexpr bool drivable() {
  return true;
}
template <class E>
constexpr bool drivable() {
  return false;
}

}  // namespace

static_assert(le::Environment<Chain> && le::Environment<OwnStep>);
static_assert(!le::Environment<NoReset> && !le::Environment<MutableActions>);
static_assert(!le::Environment<StepWithoutState> && !le::Environment<int>);
static_assert(le::Environment<MutableActions> == le::is_environment_v<MutableActions>);
static_assert(le::Environment<OwnStep> == le::is_environment_v<OwnStep>);
static_assert(drivable<Chain>() && !drivable<NoReset>() && !drivable<StepWithoutState>());
