#pragma once
/// @file
/// @brief nav_msgs/GetPlan over the social field: T-RRT (docs/model.md, "Planner") with a static
/// nav_msgs/OccupancyGrid as obstacles, inflated by the robot's radius.

#include <proxemics/planning/trrt.hpp>
#include <proxemics/social/field.hpp>

#include <Eigen/Core>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace proxemics_ros {

/// @brief Obstacles from a static map: a cell is blocked if its occupancy is at least
/// `occupied_threshold` (or unknown, −1, when `unknown_is_obstacle`), and so is every cell
/// whose centre lies within ceil(robot_radius / resolution) cells of a blocked one (the robot's
/// footprint as a disc, on the grid). A point is valid if its cell is free.
/// Models the planner's ValidityChecker; copies share the mask, const calls are thread-safe.
class MapObstacles {
 public:
  /// @brief No map: every point is valid.
  MapObstacles() = default;

  /// @throws std::invalid_argument naming the field for a map the planner cannot use.
  MapObstacles(const nav_msgs::OccupancyGrid& map, double robot_radius, int occupied_threshold,
               bool unknown_is_obstacle) {
    const auto& info = map.info;
    if (!(info.resolution > 0.0f) || !std::isfinite(info.resolution))
      throw std::invalid_argument("map: 'info.resolution' must be positive and finite");
    if (info.width == 0 || info.height == 0)
      throw std::invalid_argument("map: 'info.width' and 'info.height' must be positive");
    if (map.data.size() != std::size_t(info.width) * std::size_t(info.height))
      throw std::invalid_argument(
          "map: 'data' holds " + std::to_string(map.data.size()) + " cells, not width x height = " +
          std::to_string(std::size_t(info.width) * std::size_t(info.height)));
    const auto& q = info.origin.orientation;
    if (std::abs(q.x) > 1e-9 || std::abs(q.y) > 1e-9 || std::abs(q.z) > 1e-9)
      throw std::invalid_argument("map: a rotated 'info.origin' is not supported (yaw must be 0)");
    if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y))
      throw std::invalid_argument("map: 'info.origin' must be finite");
    if (!(robot_radius >= 0.0) || !std::isfinite(robot_radius))
      throw std::invalid_argument("parameter 'robot_radius' must be finite and >= 0");
    width_ = static_cast<long>(info.width);
    height_ = static_cast<long>(info.height);
    resolution_ = static_cast<double>(info.resolution);
    origin_ = Eigen::Vector2d(info.origin.position.x, info.origin.position.y);
    auto blocked = std::make_shared<std::vector<std::uint8_t>>(map.data.size(), std::uint8_t(0));
    const long reach = static_cast<long>(std::ceil(robot_radius / resolution_));
    for (long r = 0; r < height_; ++r)
      for (long c = 0; c < width_; ++c) {
        const int v = map.data[std::size_t(r * width_ + c)];
        if (!(v >= occupied_threshold || (v < 0 && unknown_is_obstacle))) continue;
        for (long dr = -reach; dr <= reach; ++dr)
          for (long dc = -reach; dc <= reach; ++dc) {
            if (dr * dr + dc * dc > reach * reach) continue;
            const long rr = r + dr;
            const long cc = c + dc;
            if (rr >= 0 && rr < height_ && cc >= 0 && cc < width_)
              (*blocked)[std::size_t(rr * width_ + cc)] = 1;
          }
      }
    blocked_ = std::move(blocked);
  }

  /// @brief False inside an (inflated) obstacle or outside the map; true everywhere without a map.
  bool is_valid(const Eigen::Vector2d& p) const {
    if (!blocked_) return true;
    const double u = std::floor((p.x() - origin_.x()) / resolution_);
    const double v = std::floor((p.y() - origin_.y()) / resolution_);
    if (!(u >= 0.0 && v >= 0.0 && u < double(width_) && v < double(height_))) return false;
    return (*blocked_)[std::size_t(static_cast<long>(v) * width_ + static_cast<long>(u))] == 0;
  }

  bool has_map() const { return blocked_ != nullptr; }

  /// @brief The map's extent (meaningful only with a map).
  proxemics::planning::Box<2> bounds() const {
    return {origin_, Eigen::Vector2d(origin_.x() + double(width_) * resolution_,
                                     origin_.y() + double(height_) * resolution_)};
  }

 private:
  std::shared_ptr<const std::vector<std::uint8_t>> blocked_;
  long width_ = 0;
  long height_ = 0;
  double resolution_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
};

/// @brief The yaw of a quaternion, radians.
inline double yaw_of(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

/// @brief The quaternion of a yaw (radians).
inline geometry_msgs::Quaternion quaternion_of(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2.0);
  q.w = std::cos(yaw / 2.0);
  return q;
}

/// @brief One GetPlan query: T-RRT from `start` to `goal` over `field`, avoiding `obstacles`,
/// inside `bounds`. `path` gets the poses (each heading along its segment, the last the goal's
/// heading), or nothing; the returned PlanResult says why (status and reason).
inline proxemics::planning::PlanResult<2> plan_path(
    const proxemics::social::SocialField<double>& field, const MapObstacles& obstacles,
    const proxemics::planning::Box<2>& bounds, const proxemics::planning::TrrtSettings& settings,
    const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
    nav_msgs::Path& path) {
  using namespace proxemics::planning;
  path.poses.clear();
  path.header.frame_id = goal.header.frame_id;
  const Trrt<proxemics::social::SocialField<double>, 2, MapObstacles> planner(field, bounds,
                                                                              settings, obstacles);
  PlanResult<2> result =
      planner.solve(Eigen::Vector2d(start.pose.position.x, start.pose.position.y),
                    Eigen::Vector2d(goal.pose.position.x, goal.pose.position.y));
  if (!result.solved()) return result;
  for (std::size_t k = 0; k < result.path.size(); ++k) {
    geometry_msgs::PoseStamped pose;
    pose.header.frame_id = path.header.frame_id;
    pose.header.stamp = goal.header.stamp;
    pose.pose.position.x = result.path[k].x();
    pose.pose.position.y = result.path[k].y();
    if (k + 1 < result.path.size()) {
      const Eigen::Vector2d d = result.path[k + 1] - result.path[k];
      pose.pose.orientation = quaternion_of(std::atan2(d.y(), d.x()));
    } else {
      pose.pose.orientation = goal.pose.orientation;
    }
    path.poses.push_back(pose);
  }
  return result;
}

}  // namespace proxemics_ros
