// Every bad input of the social field is a std::invalid_argument naming the person and the
// parameter.
#include <proxemics/social/field.hpp>

#include <catch2/catch.hpp>

#include <limits>
#include <vector>

using Catch::Matchers::Contains;
using namespace proxemics::social;

namespace {

template <class T>
std::vector<Person<T>> three_people() {
  std::vector<Person<T>> people(3);
  for (int i = 0; i < 3; ++i) {
    people[std::size_t(i)].position = {T(i), T(0)};
    people[std::size_t(i)].relationship = T(0.5);
  }
  people[1].id = "bob";
  return people;
}

template <class T, class Law = proxemics::social::PaperFrontalLaw>
void build(const std::vector<Person<T>>& people, const FieldParameters<T>& params = {},
           T lateral = T(0.4), Law law = {},
           Eigen::Matrix<T, 2, 1> robot = Eigen::Matrix<T, 2, 1>::Zero()) {
  const SocialField<T> field(people, params, robot, FixedLateralSpread<T>{lateral}, law);
  (void)field;
}

}  // namespace

TEMPLATE_TEST_CASE("bad people are rejected, naming the person and the parameter",
                   "[social][field][errors]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  auto people = three_people<T>();
  REQUIRE_NOTHROW(build<T>(people));
  SECTION("NaN position") {
    people[1].position.x() = nan;
    CHECK_THROWS_AS(build<T>(people), std::invalid_argument);
    CHECK_THROWS_WITH(build<T>(people), Contains("person 1 ('bob')") && Contains("'position'"));
  }
  SECTION("infinite position") {
    people[2].position.y() = -inf;
    CHECK_THROWS_WITH(build<T>(people), Contains("person 2") && Contains("'position'"));
  }
  SECTION("NaN or infinite velocity") {
    people[0].velocity.y() = nan;
    CHECK_THROWS_WITH(build<T>(people), Contains("person 0") && Contains("'velocity'"));
    people[0].velocity.y() = inf;
    CHECK_THROWS_WITH(build<T>(people), Contains("person 0") && Contains("'velocity'"));
  }
  SECTION("NaN facing") {
    people[2].facing = nan;
    CHECK_THROWS_WITH(build<T>(people), Contains("person 2") && Contains("'facing'"));
  }
  SECTION("relationship outside [0, 1] or NaN") {
    people[1].relationship = T(1.5);
    CHECK_THROWS_WITH(build<T>(people), Contains("person 1 ('bob')") && Contains("'relationship'"));
    people[1].relationship = T(-0.1);
    CHECK_THROWS_WITH(build<T>(people), Contains("'relationship'"));
    people[1].relationship = nan;
    CHECK_THROWS_WITH(build<T>(people), Contains("'relationship'"));
  }
  SECTION("a sigma_si override ≤ 0 or NaN") {
    people[2].sigma_si = T(0);
    CHECK_THROWS_WITH(build<T>(people), Contains("person 2") && Contains("'sigma_si'"));
    people[2].sigma_si = T(-0.3);
    CHECK_THROWS_WITH(build<T>(people), Contains("'sigma_si'"));
    people[2].sigma_si = nan;
    CHECK_THROWS_WITH(build<T>(people), Contains("'sigma_si'"));
  }
  SECTION("a lateral spread ≤ 0 from the callable") {
    CHECK_THROWS_WITH(build<T>(people, {}, T(0)),
                      Contains("person 0") && Contains("'sigma_si'") && Contains("model"));
    CHECK_THROWS_WITH(build<T>(people, {}, -inf), Contains("'sigma_si'"));
  }
  SECTION("1 + γ_f v ≤ 0 (paper law: infinite or negative frontal spread)") {
    people[1].velocity = {T(2), T(0)};
    FieldParameters<T> params;
    params.gamma_f = T(-0.5);  // 1 + γ_f v = 0
    CHECK_THROWS_WITH(build<T>(people, params), Contains("person 1 ('bob')") &&
                                                    Contains("'sigma_front'") &&
                                                    Contains("1 + gamma_f * v = 0"));
    params.gamma_f = T(-1);  // 1 + γ_f v = −1
    CHECK_THROWS_WITH(build<T>(people, params), Contains("'sigma_front'"));
    CHECK_THROWS_WITH(build<T>(people, params, T(0.4), GrowingFrontalLaw{}),
                      Contains("person 1") && Contains("'sigma_front'"));
  }
}

TEMPLATE_TEST_CASE("bad field parameters are rejected, naming the parameter",
                   "[social][field][errors]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const auto people = three_people<T>();
  FieldParameters<T> params;
  SECTION("amplitude ≤ 0 or NaN") {
    for (const T a : {T(0), T(-1), nan, std::numeric_limits<T>::infinity()}) {
      params.amplitude = a;
      CHECK_THROWS_WITH(build<T>(people, params), Contains("'amplitude'"));
    }
  }
  SECTION("sigma_f0 ≤ 0 or NaN") {
    for (const T s : {T(0), T(-0.5), nan}) {
      params.sigma_f0 = s;
      CHECK_THROWS_WITH(build<T>(people, params), Contains("'sigma_f0'"));
    }
  }
  SECTION("gamma_f not finite") {
    params.gamma_f = nan;
    CHECK_THROWS_WITH(build<T>(people, params), Contains("'gamma_f'"));
  }
  SECTION("robot position not finite") {
    CHECK_THROWS_WITH(build<T>(people, params, T(0.4), proxemics::social::PaperFrontalLaw{},
                               Eigen::Matrix<T, 2, 1>(nan, 0)),
                      Contains("robot position"));
  }
  SECTION("bad field parameters are rejected even without people") {
    params.amplitude = T(-1);
    CHECK_THROWS_AS(build<T>({}, params), std::invalid_argument);
  }
}

TEST_CASE("messages follow the library's style: proxemics::social::<Name>: <what>, got <value>",
          "[social][errors]") {
  std::vector<Person<double>> people(1);
  people[0].id = "ann";
  people[0].relationship = 1.5;
  CHECK_THROWS_WITH(
      SocialField<double>(people, {}, Eigen::Vector2d::Zero(), FixedLateralSpread<double>{0.4}),
      "proxemics::social::SocialField: person 0 ('ann'): 'relationship' must lie in [0, 1], got "
      "1.5");
  FieldParameters<double> params;
  params.amplitude = -1;
  CHECK_THROWS_WITH(
      SocialField<double>({}, params),
      "proxemics::social::SocialField: parameter 'amplitude' must be positive and finite, got -1");
}
