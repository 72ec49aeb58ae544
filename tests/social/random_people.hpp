// Random people for the field tests (boundary, grid, field_properties): one generator, each test
// with its own ranges and seed.
#pragma once

#include <proxemics/social/person.hpp>

#include <random>
#include <vector>

namespace test_social {

struct PeopleRanges {
  double position_min = -2.0, position_max = 2.0;  // each coordinate
  double speed = 0.6;                              // each velocity component in [-speed, speed]
  double facing = 3.2;                             // facing in [-facing, facing] rad
  double spread_min = 0.25, spread_max = 0.5;      // sigma_si
  bool relationship = false;  // also a uniform relationship in [0, 1] and alternating genders
};

// n people; the draws per person, in order: x, y, vx, vy, facing, [relationship], sigma_si.
template <class T>
std::vector<proxemics::social::Person<T>> random_people(std::mt19937& rng, int n,
                                                        const PeopleRanges& r) {
  std::uniform_real_distribution<double> pos(r.position_min, r.position_max),
      vel(-r.speed, r.speed), angle(-r.facing, r.facing), spread(r.spread_min, r.spread_max),
      unit(0, 1);
  std::vector<proxemics::social::Person<T>> people;
  for (int i = 0; i < n; ++i) {
    proxemics::social::Person<T> p;
    p.position = {T(pos(rng)), T(pos(rng))};
    p.velocity = {T(vel(rng)), T(vel(rng))};
    p.facing = T(angle(rng));
    if (r.relationship) {
      p.gender = i % 2 == 0 ? proxemics::social::Gender::male : proxemics::social::Gender::female;
      p.relationship = T(unit(rng));
    }
    p.sigma_si = T(spread(rng));
    people.push_back(p);
  }
  return people;
}

}  // namespace test_social
