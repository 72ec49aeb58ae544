#pragma once
/// @file
/// @brief A scenario of the paper's simulations (Sec. 4.1): the room, the robot's start, the
/// people (pose, velocity, gender, relationship degree), the field parameters, the protocol and
/// the ground-truth membership means.

#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/person.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace proxemics::experiment {

/// @brief Which frontal-spread law of Eq. 4 the field uses (docs/model.md, Social field).
enum class FrontalLaw { paper, growing };

/// @brief Everything one experiment needs. The robot side is built from all of it except `truth`.
struct Scenario {
  std::string name;
  std::vector<social::Person<double>> people;  ///< observable: pose, velocity, gender, r_i
  social::FieldParameters<double> field;       ///< A, σ_f0, γ_f (Eq. 2, 4)
  FrontalLaw frontal_law = FrontalLaw::paper;
  Point robot_start = Point(3.75, 0.5);  ///< metres
  Protocol protocol;                     ///< what the robot knows and does
  GroundTruth truth;                     ///< what only the simulated people know

  /// @brief Throws std::invalid_argument naming the part that is wrong: no people, a person or
  /// the robot outside the room, a person with a σ_si override (the experiment learns σ_si), or
  /// any protocol parameter out of range.
  void validate() const {
    protocol.validate();
    truth.validate();
    detail::require(!people.empty(), "people must not be empty");
    const Room& r = protocol.room;
    const auto inside = [&](const Point& p) {
      return std::isfinite(p.x()) && std::isfinite(p.y()) && p.x() >= 0.0 && p.y() >= 0.0 &&
             p.x() <= r.width && p.y() <= r.height;
    };
    detail::require(inside(robot_start), "robot.position must lie inside the room");
    for (std::size_t i = 0; i < people.size(); ++i) {
      detail::require(inside(people[i].position),
                      "people[" + std::to_string(i) + "].position must lie inside the room");
      detail::require(std::isfinite(people[i].relationship) && people[i].relationship >= 0.0 &&
                          people[i].relationship <= 1.0,
                      "people[" + std::to_string(i) + "].relationship must be in [0, 1]");
      detail::require(std::isfinite(people[i].facing),
                      "people[" + std::to_string(i) + "].facing must be finite");
      detail::require(!people[i].sigma_si,
                      "people[" + std::to_string(i) +
                          "].sigma_si must not be set: the experiment learns sigma_si");
    }
  }
};

/// @brief The relationship model of a scenario: the paper's (Eq. 5–8) with the Gaussians' spread s
/// of Eq. 7 set to the scenario's means.spread (the robot's and the simulated people's alike).
inline social::RelationshipModel<double> relationship_model_for(const Scenario& s) {
  social::RelationshipModelParameters<double> p;
  p.relationship_sd = s.protocol.means.spread;
  return social::RelationshipModel<double>(p);
}

}  // namespace proxemics::experiment
