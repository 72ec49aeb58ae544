// Person: every way of making one gives every member a value.
#include <proxemics/social/person.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <type_traits>
#include <utility>

using proxemics::social::Gender;
using proxemics::social::Person;

namespace {

// Whether `Person<T>{position, {}, facing}` compiles: the braces would default-construct a
// fixed-size Eigen vector, which leaves it uninitialised.
template <class T, class = void>
struct takes_empty_velocity : std::false_type {};
template <class T>
struct takes_empty_velocity<T, std::void_t<decltype(Person<T>{
                                   std::declval<Eigen::Matrix<T, 2, 1>>(), {}, std::declval<T>()})>>
    : std::true_type {};

}  // namespace

TEMPLATE_TEST_CASE("a person's members are all set, whichever constructor", "[social][person]",
                   float, double) {
  using T = TestType;
  using V = Eigen::Matrix<T, 2, 1>;
  SECTION("default: standing at the origin, facing +x") {
    const Person<T> p;
    CHECK(p.position == V::Zero());
    CHECK(p.velocity == V::Zero());
    CHECK(p.facing == T(0));
    CHECK(p.gender == Gender::male);
    CHECK(p.relationship == T(0));
    CHECK(p.id.empty());
    CHECK_FALSE(p.sigma_si.has_value());
  }
  SECTION("standing still: the velocity is zero") {
    const Person<T> p(V(1, 2), T(0.5), Gender::female, T(0.4), "ann");
    CHECK(p.position == V(1, 2));
    CHECK(p.velocity == V::Zero());
    CHECK(p.facing == T(0.5));
    CHECK(p.gender == Gender::female);
    CHECK(p.relationship == T(0.4));
    CHECK(p.id == "ann");
    CHECK(p.speed() == T(0));
  }
  SECTION("walking: an Eigen expression for each vector") {
    const Person<T> p(V(1, 2), V::UnitX() * T(3) + V::UnitY() * T(4), T(-1));
    CHECK(p.velocity == V(3, 4));
    CHECK(p.speed() == T(5));
    CHECK(p.gender == Gender::male);
    CHECK(p.relationship == T(0));
  }
  SECTION("members stay public and assignable") {
    Person<T> p;
    p.velocity = V(0, 1);
    p.sigma_si = T(0.3);
    CHECK(p.speed() == T(1));
    CHECK(*p.sigma_si == T(0.3));
  }
  STATIC_REQUIRE_FALSE(takes_empty_velocity<T>::value);
  STATIC_REQUIRE(std::is_default_constructible_v<Person<T>>);
}

TEST_CASE("gender: one parser for every spelling the project reads, one printer",
          "[social][person]") {
  using proxemics::social::gender_name;
  using proxemics::social::parse_gender;
  for (const char* m : {"male", "M", "m", "Male", "MALE"})
    CHECK(parse_gender(m) == proxemics::social::Gender::male);
  for (const char* f : {"female", "Fe", "f", "F", "FE", "Female"})
    CHECK(parse_gender(f) == proxemics::social::Gender::female);
  for (const char* bad : {"", "x", "ma", "fem", "males", " male", "mále"})
    CHECK_FALSE(parse_gender(bad).has_value());
  CHECK(std::string(gender_name(proxemics::social::Gender::male)) == "male");
  CHECK(std::string(gender_name(proxemics::social::Gender::female)) == "female");
  for (const auto g : {proxemics::social::Gender::male, proxemics::social::Gender::female})
    CHECK(parse_gender(gender_name(g)) == g);
}
