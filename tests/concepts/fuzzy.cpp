// C++20 concept tests (static_assert only; built when CMAKE_CXX_STANDARD >= 20): every concept
// of proxemics/fuzzy/ accepts the shipped models, rejects each kind of misuse, agrees with its
// C++17 trait, and works as a type constraint.
#include <proxemics/fuzzy.hpp>

#include <cstddef>

namespace fz = proxemics::fuzzy;

namespace {

struct Half {  // a user membership function
  double operator()(double x) const { return x / 2; }
};
struct NonConstTerm {  // callable, but not on a const object
  double operator()(double x) { return x; }
};
struct TermWithoutCall {
  double degree(double x) const { return x; }
};
struct PointerTerm {  // returns something that does not convert to double
  const char* operator()(double) const { return "near"; }
};

struct UserTNorm {
  double operator()(double a, double b) const { return a * b; }
};
struct UserSNorm {
  static constexpr bool is_snorm = true;
  double operator()(double a, double b) const { return a + b - a * b; }
};
struct UnaryNorm {
  double operator()(double a) const { return a; }
};

struct UserIntegral {
  double from_samples(const double* mu, std::size_t n, double minimum, double) const {
    return n > 0 ? minimum + mu[0] : minimum;
  }
};
struct UserWeighted {
  double from_weights(const double* w, const double* z, std::size_t n) const {
    return n > 0 ? w[0] * z[0] : 0.0;
  }
};
struct WrongSamples {  // from_samples without the range arguments
  double from_samples(const double* mu, std::size_t) const { return mu[0]; }
};

// The concepts as type constraints: overloads chosen by the concept a type models.
template <fz::MembershipFunction<double> F>
constexpr int kind() {
  return 1;
}
template <fz::Norm<double> N>
constexpr int kind() {
  return 2;
}
template <fz::IntegralDefuzzifier D>
constexpr int kind() {
  return 3;
}
template <fz::WeightedDefuzzifier D>
constexpr int kind() {
  return 4;
}
template <fz::TNorm N>
constexpr bool conjunction() {
  return true;
}
template <fz::SNorm N>
constexpr bool conjunction() {
  return false;
}
template <class T>
concept Classified = requires {
  kind<T>();
};

constexpr auto identity = [](double x) { return x; };

}  // namespace

// Membership function: the built-ins and a user type; each misuse rejected.
static_assert(fz::MembershipFunction<fz::Triangle<double>, double>);
static_assert(fz::MembershipFunction<fz::Gaussian<double>, double>);
static_assert(fz::MembershipFunction<fz::Sigmoid<float>, float>);
static_assert(fz::MembershipFunction<fz::Discrete<double>, double>);
static_assert(fz::MembershipFunction<Half, double>);
static_assert(fz::MembershipFunction<decltype(identity), double>);
static_assert(!fz::MembershipFunction<NonConstTerm, double>);
static_assert(!fz::MembershipFunction<TermWithoutCall, double>);
static_assert(!fz::MembershipFunction<PointerTerm, double>);
static_assert(!fz::MembershipFunction<int, double>);

// Norms: built-in t- and s-norms, user ones, and the is_snorm declaration.
static_assert(fz::Norm<fz::Minimum> && fz::TNorm<fz::Minimum> && !fz::SNorm<fz::Minimum>);
static_assert(fz::TNorm<fz::AlgebraicProduct> && fz::TNorm<fz::NilpotentMinimum>);
static_assert(fz::Norm<fz::Maximum> && fz::SNorm<fz::Maximum> && !fz::TNorm<fz::Maximum>);
static_assert(fz::SNorm<fz::AlgebraicSum> && fz::SNorm<fz::UnboundedSum>);
static_assert(fz::TNorm<UserTNorm> && !fz::SNorm<UserTNorm>);
static_assert(fz::SNorm<UserSNorm> && !fz::TNorm<UserSNorm>);
static_assert(!fz::Norm<UnaryNorm> && !fz::TNorm<UnaryNorm> && !fz::SNorm<UnaryNorm>);
static_assert(!fz::Norm<Half>);
static_assert(fz::TNorm<fz::Minimum, float>);

// Defuzzifiers: the integral ones (CRTP base IntegralDefuzzifierBase) and the weighted ones.
static_assert(fz::IntegralDefuzzifier<fz::Centroid> && fz::IntegralDefuzzifier<fz::Bisector>);
static_assert(fz::IntegralDefuzzifier<fz::MeanOfMaximum, float>);
static_assert(fz::IntegralDefuzzifier<fz::SmallestOfMaximum> &&
              fz::IntegralDefuzzifier<fz::LargestOfMaximum>);
static_assert(!fz::WeightedDefuzzifier<fz::Centroid>);
static_assert(fz::WeightedDefuzzifier<fz::WeightedAverage> &&
              fz::WeightedDefuzzifier<fz::WeightedSum>);
static_assert(!fz::IntegralDefuzzifier<fz::WeightedAverage>);
static_assert(fz::IntegralDefuzzifier<UserIntegral> && fz::Defuzzifier<UserIntegral>);
static_assert(fz::WeightedDefuzzifier<UserWeighted> && fz::Defuzzifier<UserWeighted>);
static_assert(!fz::Defuzzifier<WrongSamples> && !fz::Defuzzifier<Half>);

// Each concept is its C++17 trait.
static_assert(fz::MembershipFunction<Half, double> == fz::is_membership_function_v<Half, double>);
static_assert(fz::MembershipFunction<PointerTerm, double> ==
              fz::is_membership_function_v<PointerTerm, double>);
static_assert(fz::SNorm<UserSNorm> == fz::is_snorm_v<UserSNorm>);
static_assert(fz::TNorm<UnaryNorm> == fz::is_tnorm_v<UnaryNorm>);
static_assert(fz::Defuzzifier<WrongSamples> == fz::is_defuzzifier_v<WrongSamples>);

// As constraints: overload resolution follows the concepts; a type that models none is refused.
static_assert(kind<Half>() == 1 && kind<fz::Gaussian<double>>() == 1);
static_assert(kind<fz::Minimum>() == 2 && kind<UserSNorm>() == 2);
static_assert(kind<fz::Centroid>() == 3 && kind<UserIntegral>() == 3);
static_assert(kind<fz::WeightedSum>() == 4 && kind<UserWeighted>() == 4);
static_assert(!Classified<NonConstTerm> && !Classified<WrongSamples> && !Classified<PointerTerm>);
// A unary callable is a membership function, not a norm.
static_assert(kind<UnaryNorm>() == 1);
static_assert(conjunction<fz::Minimum>() && !conjunction<fz::Maximum>());
static_assert(conjunction<UserTNorm>() && !conjunction<UserSNorm>());
