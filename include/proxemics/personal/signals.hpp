#pragma once
/// @file
/// @brief What a robot observes of a person and the feedback it can get from them
/// (docs/model.md, "Personal proxemics").

#include <proxemics/social/person.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <Eigen/Core>

#include <string>

namespace proxemics::personal {

/// @brief One sighting of a person: who they are, where they stand and their social factors.
///
/// Units: metres, radians (counter-clockwise from the world x axis), m/s.
struct Observation {
  std::string id;                                      ///< the key of the memory, not empty
  social::Gender gender = social::Gender::male;        ///< Eq. 5
  double relationship = 0.0;                           ///< r_i ∈ [0, 1] (Eq. 7)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< (x_i, y_i)
  double facing = 0.0;                                 ///< θ_i
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< (ẋ_i, ẏ_i), Eq. 3
  /// When the person was seen: seconds on the caller's clock (finite; e.g. a message stamp). The
  /// memory keeps the latest as the person's last-seen time (PersonalMemory::last_seen).
  double time = 0.0;
};

/// @brief What the memory observes of a person of the social field (the id, pose, velocity and
/// social factors; a σ_si override is not an observation and is ignored).
inline Observation observation_of(const social::Person<double>& p) {
  Observation o;
  o.id = p.id;
  o.gender = p.gender;
  o.relationship = p.relationship;
  o.position = p.position;
  o.facing = p.facing;
  o.velocity = p.velocity;
  return o;
}

/// @brief The paper's reward R of Eq. 11 for the last approach (any finite value).
struct Reward {
  double value = 0.0;
};

/// @brief A yes/no answer: "that approach was fine" (yes) or not.
struct Acceptable {
  bool yes = false;
};

/// @brief The person reacted (stepped back, said "too close") when the robot was `distance`
/// metres from them on its approach: the robot came closer than they accept.
struct ReactedAt {
  double distance = 0.0;  ///< metres, finite and ≥ 0
};

}  // namespace proxemics::personal
