// One social field shared by two planners in two threads: the field's const evaluation is safe
// for concurrent readers (docs/concepts.md), so each planner's path is the one it finds alone.
// scripts/tsan.sh runs this under ThreadSanitizer, which reports any data race.
#include <proxemics/planning/trrt.hpp>
#include <proxemics/social.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <memory>
#include <thread>
#include <vector>

namespace {
using Point = Eigen::Vector2d;
using Field = proxemics::social::SocialField<double>;

// A cost field that reads one shared SocialField (the planner copies its field; this copy is a
// pointer).
struct SharedField {
  std::shared_ptr<const Field> field;
  double cost(const Point& p) const { return field->cost(p); }
};

std::shared_ptr<const Field> three_people() {
  std::vector<proxemics::social::Person<double>> people(3);
  const Point at[] = {{3.0, 4.0}, {5.0, 6.0}, {7.0, 4.0}};
  for (std::size_t i = 0; i < people.size(); ++i) {
    people[i].position = at[i];
    people[i].facing = 1.0 * static_cast<double>(i);
    people[i].gender = i % 2 ? proxemics::social::Gender::female : proxemics::social::Gender::male;
    people[i].relationship = 0.3 * static_cast<double>(i);
  }
  return std::make_shared<const Field>(people, proxemics::social::FieldParameters<double>{},
                                       Point(1.0, 1.0),
                                       proxemics::social::PaperLateralSpread<double>{});
}

proxemics::planning::TrrtSettings settings(std::uint64_t seed) {
  proxemics::planning::TrrtSettings s;
  s.step = 0.3;
  s.goal_tolerance = 0.2;
  s.max_iterations = 3000;
  s.seed = seed;
  return s;
}
}  // namespace

TEST_CASE("two planners share one field in two threads", "[concurrency]") {
  const auto field = three_people();
  const proxemics::planning::Box<2> box{Point(0.0, 0.0), Point(10.0, 10.0)};
  const proxemics::planning::Trrt a(SharedField{field}, box, settings(1));
  const proxemics::planning::Trrt b(SharedField{field}, box, settings(2));
  const Point start(1.0, 1.0), goal(9.0, 9.0);
  const auto alone_a = a.solve(start, goal);
  const auto alone_b = b.solve(start, goal);
  REQUIRE(alone_a.solved());
  REQUIRE(alone_b.solved());

  decltype(a.solve(start, goal)) together_a, together_b;
  std::thread ta([&] { together_a = a.solve(start, goal); });
  std::thread tb([&] { together_b = b.solve(start, goal); });
  ta.join();
  tb.join();
  CHECK(together_a.path == alone_a.path);
  CHECK(together_b.path == alone_b.path);
}
