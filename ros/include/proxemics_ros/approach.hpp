#pragma once
/// @file
/// @brief A trial of the personal memory as a proxemics_msgs/Proposal: the means, σ_si, the
/// approach distance on B_p, the distance of B_i on the same ray, and one goal pose per side
/// (docs/ros.md, "Approaching a person"). No master needed, so the unit tests use it as the
/// node does.

#include <proxemics/personal/memory.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/field.hpp>

#include <Eigen/Core>
#include <proxemics_msgs/Proposal.h>

#include <cmath>
#include <string>

namespace proxemics_ros {

/// @brief The means the grid uses for person `id`: an open trial's (the person being approached),
/// else `best(id)`, their best-known means (no exploration round bystanders).
template <class BestMeans>
proxemics::social::RelationshipMeans<double> grid_means(
    const proxemics::personal::PersonalMemory& memory, const std::string& id,
    const BestMeans& best) {
  const proxemics::personal::Proposal* trial = memory.pending(id);
  return trial ? trial->means : best(id);
}

/// @brief The goal at `distance` metres from `person` along the ray at `relative_angle` from
/// their facing, facing the person.
inline geometry_msgs::PoseStamped approach_pose(const proxemics::social::Person<double>& person,
                                                double relative_angle, double distance,
                                                const std::string& frame, const ros::Time& stamp) {
  const double ray = person.facing + relative_angle;
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = frame;
  pose.header.stamp = stamp;
  pose.pose.position.x = person.position.x() + distance * std::cos(ray);
  pose.pose.position.y = person.position.y() + distance * std::sin(ray);
  const double yaw = std::atan2(-std::sin(ray), -std::cos(ray));  // towards the person
  pose.pose.orientation.z = std::sin(yaw / 2.0);
  pose.pose.orientation.w = std::cos(yaw / 2.0);
  return pose;
}

/// @brief The message of `trial`, the memory's open proposal for `person`, in `frame`. The means
/// and the trial number are the trial's; σ_si and the approach distance are the proposal's (the
/// memory evaluated them at `robot_distance`); B_i on the ray is computed here with the same
/// σ_si and the memory's field; the poses are placed from the person's current position and
/// facing.
inline proxemics_msgs::Proposal proposal_message(const proxemics::personal::Proposal& trial,
                                                 const proxemics::social::Person<double>& person,
                                                 const proxemics::personal::ApproachGeometry& g,
                                                 double robot_distance, const std::string& frame,
                                                 const ros::Time& stamp) {
  namespace social = proxemics::social;
  proxemics_msgs::Proposal m;
  m.id = person.id;
  m.trial = trial.trial;
  m.mean_familiar = trial.means.familiar;
  m.mean_acquaintance = trial.means.acquaintance;
  m.mean_stranger = trial.means.stranger;
  m.sigma_si = trial.sigma_si;
  m.robot_distance = robot_distance;
  m.approach_distance = trial.approach_distance;
  social::Person<double> alone = person;
  alone.sigma_si = trial.sigma_si;
  const social::SocialField<double> field({alone}, g.field, Eigen::Vector2d::Zero(),
                                          social::FixedLateralSpread<double>{trial.sigma_si});
  m.interaction_distance = social::level_set_distance(
      field, 0, g.approach_angle, social::boundary_level(social::interaction_exponent));
  m.approach_angle = g.approach_angle;
  m.left = approach_pose(person, g.approach_angle, trial.approach_distance, frame, stamp);
  m.right = approach_pose(person, -g.approach_angle, trial.approach_distance, frame, stamp);
  return m;
}

}  // namespace proxemics_ros
