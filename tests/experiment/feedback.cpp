// The simulated feedback (Eq. 11-13) on hand-built paths, in both readings.
#include <proxemics/experiment/approach.hpp>
#include <proxemics/experiment/feedback.hpp>
#include <proxemics/social/field.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace proxemics::experiment;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// f(p) = exp(-x): a field that falls by e per metre along x, easy to count by hand.
const auto exp_x = [](const Point& p) { return std::exp(-p.x()); };
}  // namespace

TEST_CASE("band reading: one point adds to ID in the band, to UD inside the private area",
          "[experiment][feedback]") {
  const FeedbackParameters p;
  const double e2 = std::exp(-2.0), e3 = std::exp(-3.0);
  SECTION("inside the private area: UD += f") {
    const Degrees d = band_point(0.2, p);
    CHECK(d.unacceptable_degree == 0.2);
    CHECK(d.interaction_degree == 0.0);
  }
  SECTION("in the band: ID += 1 - f") {
    const Degrees d = band_point(0.06, p);
    CHECK_THAT(d.interaction_degree, WithinAbs(0.94, 1e-15));
    CHECK(d.unacceptable_degree == 0.0);
  }
  SECTION("exactly on B_p, and within the 1e-9 relative tolerance above it, counts as outside") {
    CHECK_THAT(band_point(e2, p).interaction_degree, WithinAbs(1.0 - e2, 1e-15));
    CHECK(band_point(e2 * (1.0 + 1e-10), p).unacceptable_degree == 0.0);
    CHECK(band_point(e2 * (1.0 + 1e-8), p).unacceptable_degree > 0.0);
  }
  SECTION("on B_i and beyond: nothing") {
    CHECK(band_point(e3, p).interaction_degree == 0.0);
    CHECK(band_point(0.01, p).interaction_degree == 0.0);
    CHECK(band_point(0.01, p).unacceptable_degree == 0.0);
  }
}

TEST_CASE("band reading on a straight approach, resampled at the spacing",
          "[experiment][feedback]") {
  FeedbackParameters p;
  p.spacing = 0.5;
  p.band_quadrature = BandQuadrature::points;
  // Points x = 3.5, 3, 2.5, 2, 1.5: f = e^-3.5 (out), e^-3 (out, on B_i), e^-2.5 (band),
  // e^-2 (band: on B_p counts outside), e^-1.5 (private).
  const Degrees d = band_degrees(exp_x, Point(3.5, 0.0), Point(1.5, 0.0), p);
  CHECK_THAT(d.interaction_degree,
             WithinRel((1.0 - std::exp(-2.5)) + (1.0 - std::exp(-2.0)), 1e-12));
  CHECK_THAT(d.unacceptable_degree, WithinRel(std::exp(-1.5), 1e-12));
  SECTION("a goal exactly on the boundary adds no UD") {
    const Degrees on = band_degrees(exp_x, Point(3.5, 0.0), Point(2.0, 0.0), p);
    CHECK(on.unacceptable_degree == 0.0);
    CHECK_THAT(on.interaction_degree,
               WithinRel((1.0 - std::exp(-2.5)) + (1.0 - std::exp(-2.0)), 1e-12));
  }
  SECTION("a zero-length approach is one point") {
    const Degrees one = band_degrees(exp_x, Point(1.0, 0.0), Point(1.0, 0.0), p);
    CHECK_THAT(one.unacceptable_degree, WithinRel(std::exp(-1.0), 1e-12));
  }
}

TEST_CASE(
    "band reading as an integral: (1/spacing) times the integral of Eq. 12/13 over the approach",
    "[experiment][feedback]") {
  FeedbackParameters p;
  p.spacing = 0.5;
  // f = exp(-x) from x = 3.5 to 1.5: band for x in (2, 3), private area for x < 2.
  const Degrees d = band_degrees(exp_x, Point(3.5, 0.0), Point(1.5, 0.0), p);
  const double id = (1.0 - (std::exp(-2.0) - std::exp(-3.0))) / 0.5;  // ∫_2^3 (1 - e^-x) dx / h
  const double ud = (std::exp(-1.5) - std::exp(-2.0)) / 0.5;          // ∫_1.5^2 e^-x dx / h
  CHECK_THAT(d.interaction_degree, WithinRel(id, 1e-8));
  CHECK_THAT(d.unacceptable_degree, WithinRel(ud, 1e-8));
  SECTION("the direction of travel does not matter") {
    const Degrees r = band_degrees(exp_x, Point(1.5, 0.0), Point(3.5, 0.0), p);
    CHECK_THAT(r.interaction_degree, WithinRel(id, 1e-8));
    CHECK_THAT(r.unacceptable_degree, WithinRel(ud, 1e-8));
  }
  SECTION("a goal exactly on B_p adds no UD; a zero-length approach adds nothing") {
    const Degrees on = band_degrees(exp_x, Point(3.5, 0.0), Point(2.0, 0.0), p);
    CHECK(on.unacceptable_degree == 0.0);
    CHECK_THAT(on.interaction_degree, WithinRel(id, 1e-8));
    const Degrees none = band_degrees(exp_x, Point(1.0, 0.0), Point(1.0, 0.0), p);
    CHECK(none.interaction_degree == 0.0);
    CHECK(none.unacceptable_degree == 0.0);
  }
  SECTION("fine point sampling tends to the integral") {
    FeedbackParameters fine = p;
    fine.band_quadrature = BandQuadrature::points;
    fine.spacing = 1e-4;
    const Degrees pts = band_degrees(exp_x, Point(3.5, 0.0), Point(1.5, 0.0), fine);
    // points count one unit per 1e-4 m, the integral one per 0.5 m
    CHECK_THAT(pts.interaction_degree * 1e-4 / 0.5, WithinRel(id, 1e-3));
    CHECK_THAT(pts.unacceptable_degree * 1e-4 / 0.5, WithinRel(ud, 1e-3));
  }
  SECTION("along the approach, ID only grows until the goal reaches B_p, then UD only grows") {
    p.spacing = 0.005;
    Degrees last = band_degrees(exp_x, Point(3.5, 0.0), Point(3.5, 0.0), p);
    for (double goal = 3.5 - 0.0013; goal > 1.0; goal -= 0.0013) {
      const Degrees now = band_degrees(exp_x, Point(3.5, 0.0), Point(goal, 0.0), p);
      if (goal >= 2.0) {
        CHECK(now.interaction_degree >= last.interaction_degree - 1e-9);
        CHECK(now.unacceptable_degree == 0.0);
      } else {
        CHECK_THAT(now.interaction_degree,
                   WithinRel((1.0 - (std::exp(-2.0) - std::exp(-3.0))) / 0.005, 1e-9));
        CHECK(now.unacceptable_degree > last.unacceptable_degree);
      }
      last = now;
    }
  }
}

TEST_CASE("Eq. 11: R = k1 ID / (k2 UD + c)", "[experiment][feedback]") {
  Degrees d;
  d.interaction_degree = 6.0;
  d.unacceptable_degree = 1.0;
  CHECK(reward(d, 1.0, 1.0, 3.0) == 1.5);
  CHECK(reward(d, 2.0, 3.0, 3.0) == 2.0);
}

TEST_CASE("literal reading: every path point within the distance limit, Eq. 12/13",
          "[experiment][feedback]") {
  FeedbackParameters p;
  p.literal_distance_limit = 1.0;
  const Polyline pts{Point(0.5, 0.0), Point(1.0, 0.0), Point(1.5, 0.0), Point(0.0, 0.25)};
  const Degrees d = literal_degrees(exp_x, Point(0.0, 0.0), pts, p);
  const double f = std::exp(-0.5) + std::exp(-1.0) + 1.0;  // x = 0.5, 1.0 (on the limit), 0.0
  CHECK_THAT(d.unacceptable_degree, WithinRel(f, 1e-12));
  CHECK_THAT(d.interaction_degree, WithinRel(3.0 - f, 1e-12));
}

TEST_CASE(
    "the simulated people judge a tour: their own approach (band) and all nearby points (literal)",
    "[experiment][feedback]") {
  FeedbackParameters p;
  p.spacing = 0.5;
  p.band_quadrature = BandQuadrature::points;
  p.literal_spacing = 0.5;
  p.literal_distance_limit = 0.75;
  using Field = std::function<double(const Point&)>;
  // Person 0 at the origin has f = exp(-|x|); person 1 far away contributes nothing here.
  std::vector<Field> fields{[](const Point& q) { return std::exp(-std::abs(q.x())); },
                            [](const Point& q) { return std::exp(-(q - Point(10, 0)).norm()); }};
  const SimulatedHuman<Field> human(fields, {Point(0, 0), Point(10, 0)}, p);
  Tour tour;
  Approach a;
  a.person = 0;
  a.pre_approach = Point(3.5, 0.0);
  a.goal = Point(1.5, 0.0);
  tour.approaches.push_back(a);
  tour.path = {Point(3.5, 0.0), Point(0.5, 0.0)};
  const Feedback fb = human.feedback(tour);
  const double id = (1.0 - std::exp(-2.5)) + (1.0 - std::exp(-2.0));
  CHECK_THAT(fb.band.interaction_degree, WithinRel(id, 1e-12));
  CHECK_THAT(fb.band_reward, WithinRel(id / (std::exp(-1.5) + 3.0 * 2), 1e-12));
  // Literal: path points 3.5, 3, ..., 0.5; within 0.75 of person 0 only x = 0.5.
  CHECK_THAT(fb.literal.unacceptable_degree, WithinRel(std::exp(-0.5), 1e-12));
  CHECK_THAT(fb.literal_reward, WithinRel((1.0 - std::exp(-0.5)) / (std::exp(-0.5) + 6.0), 1e-12));

  SECTION("an approach to a person who is not there is an error") {
    tour.approaches[0].person = 2;
    CHECK_THROWS_AS(human.feedback(tour), std::invalid_argument);
  }
  SECTION("mismatched or empty inputs are errors") {
    CHECK_THROWS_AS(SimulatedHuman<Field>(fields, {Point(0, 0)}, p), std::invalid_argument);
    CHECK_THROWS_AS(SimulatedHuman<Field>({}, {}, p), std::invalid_argument);
    FeedbackParameters bad = p;
    bad.c_per_person = 0.0;
    CHECK_THROWS_WITH(SimulatedHuman<Field>(fields, {Point(0, 0), Point(10, 0)}, bad),
                      Catch::Contains("c_per_person"));
  }
}

TEST_CASE("the goal lies where the estimated field falls to the private level",
          "[experiment][approach]") {
  // An isotropic Gaussian of spread 0.5 m (σ_f0 = σ_si = 0.5, v = 0): f = e^-2 at d = 2σ = 1 m.
  proxemics::social::Person<double> person;
  person.position = Point(1, 2);
  person.sigma_si = 0.5;
  const proxemics::social::SocialField<double> f({person, person});
  VisitParameters v;
  const Approach a = make_approach(f, 1, ApproachSide::right, v, std::exp(-2.0));
  CHECK(a.person == 1);
  CHECK(a.side == ApproachSide::right);
  CHECK_THAT(a.pre_approach.x(), WithinAbs(1 + 1.45 * std::sqrt(0.5), 1e-12));
  CHECK_THAT(a.pre_approach.y(), WithinAbs(2 - 1.45 * std::sqrt(0.5), 1e-12));
  CHECK_THAT((a.goal - Point(1, 2)).norm(), WithinAbs(1.0, 1e-12));
  CHECK_THAT(f.person_cost(1, a.goal), WithinAbs(std::exp(-2.0), 1e-12));
  // Left is counter-clockwise from the facing (θ_i + side angle): above a person facing +x.
  CHECK(make_approach(f, 1, ApproachSide::left, v, std::exp(-2.0)).pre_approach.y() > 2.0);
  // A private area reaching past the pre-approach point: the goal stops there.
  v.pre_approach_distance = 0.5;
  CHECK((make_approach(f, 0, ApproachSide::left, v, std::exp(-2.0)).goal - Point(1, 2)).norm() ==
        Approx(0.5));
}
