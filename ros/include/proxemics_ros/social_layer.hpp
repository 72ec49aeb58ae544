#pragma once
/// @file
/// @brief The ROS-facing half of proxemics_node without the node: people messages to
/// social::Person, the social field (Eq. 1, 2, 4, 9) to a nav_msgs/OccupancyGrid, and the B_p /
/// B_i boundaries to a visualization_msgs/MarkerArray. No master needed, so the unit tests and
/// the benchmark use it as the node does.

#include <proxemics/detail/number.hpp>
#include <proxemics/social/boundary.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/grid.hpp>

#include <Eigen/Core>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <people_msgs/People.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace proxemics_ros {

namespace social = proxemics::social;

/// @brief Social attributes of one person given by parameters (`~people/<id>/...`).
struct PersonAttributes {
  std::optional<social::Gender> gender;
  std::optional<double> relationship;  ///< r_i ∈ [0, 1]
};

/// @brief Everything the layer needs from the node's parameters (docs/ros.md lists them).
struct LayerParameters {
  std::string frame_id = "map";  ///< the grid's frame; people must arrive in it
  social::Grid<double> grid = default_grid();
  social::FieldParameters<double> field{};
  double lethal_value = 1.0;     ///< F at or above it is occupancy 100; > 0
  double cutoff_epsilon = 1e-6;  ///< RasterOptions::cutoff_epsilon (0: no cut-off)
  social::Gender default_gender = social::Gender::male;
  /// r_i of a person nobody described: 1, a stranger (Eq. 7: r_i = 0 is familiar, 1 a stranger),
  /// the safe side (the widest private area).
  double default_relationship = 1.0;
  double facing_speed = 0.05;                          ///< m/s: faster people face where they walk
  std::map<std::string, PersonAttributes> attributes;  ///< by person id

  /// @brief 400 × 400 cells of 5 cm centred on the frame's origin (20 m × 20 m).
  static social::Grid<double> default_grid() {
    social::Grid<double> g;
    g.origin = Eigen::Vector2d(-10.0, -10.0);
    g.resolution = 0.05;
    g.rows = 400;
    g.cols = 400;
    return g;
  }
};

using proxemics::social::parse_gender;  // every spelling the project reads, any case

/// @brief A planar rigid transform (yaw about z, then a translation), the x-y part of a tf
/// transform from a message's frame into the grid frame.
struct PlanarTransform {
  double yaw = 0.0;                                       ///< radians
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();  ///< metres

  /// @brief The x-y part of a tf transform (the yaw of its rotation, its x and y).
  static PlanarTransform of(const geometry_msgs::Transform& t) {
    const auto& q = t.rotation;
    PlanarTransform out;
    out.yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    out.translation = Eigen::Vector2d(t.translation.x, t.translation.y);
    return out;
  }
  Eigen::Vector2d vector(const Eigen::Vector2d& v) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  }
  Eigen::Vector2d point(const Eigen::Vector2d& p) const { return vector(p) + translation; }
};

/// @brief Occupancy 0–100 of F: round(100 · clamp(F / lethal_value, 0, 1)); NaN → 0.
inline std::int8_t occupancy(double f, double lethal_value) {
  const double ratio = f / lethal_value;
  const double clamped = ratio > 1.0 ? 1.0 : (ratio > 0.0 ? ratio : 0.0);
  return static_cast<std::int8_t>(std::lround(100.0 * clamped));
}

/// @brief The social layer: the current people, the field over them and its messages.
///
/// The people come from set_people(); σ_si from the lateral spread (the paper's fuzzy model by
/// default; the node's personal memory when it has one), at the robot's current distance.
class SocialLayer {
 public:
  /// σ_si [m] of a person seen from the robot.
  using LateralSpread =
      std::function<double(const social::Person<double>&, const Eigen::Vector2d&)>;

  explicit SocialLayer(LayerParameters parameters) : parameters_(std::move(parameters)) {
    parameters_.grid.validate();
    social::SocialField<double>({}, parameters_.field);  // checks the field parameters
    if (!(parameters_.lethal_value > 0.0) || !std::isfinite(parameters_.lethal_value))
      throw std::invalid_argument("parameter 'lethal_value' must be positive and finite");
  }

  /// @brief Replaces the people with those of `message`, or, if the message is bad, keeps the
  /// current ones and returns why (the first problem found, naming the person and field).
  std::string set_people(const people_msgs::People& message) {
    if (message.header.frame_id != parameters_.frame_id)
      return "frame '" + message.header.frame_id + "' is not the grid frame '" +
             parameters_.frame_id + "'";
    return set_people(message, PlanarTransform{});
  }

  /// @brief As set_people(message), for a message in another frame: `to_grid` takes its
  /// positions, velocities and facings into the grid frame (the caller looked it up in tf).
  std::string set_people(const people_msgs::People& message, const PlanarTransform& to_grid) {
    std::vector<social::Person<double>> people;
    people.reserve(message.people.size());
    std::set<std::string> names;
    for (std::size_t i = 0; i < message.people.size(); ++i) {
      social::Person<double> p;
      if (std::string why = to_person(message.people[i], to_grid, p); !why.empty())
        return "person " + std::to_string(i) + label(message.people[i].name) + ": " + why;
      if (!names.insert(p.id).second)
        return "person " + std::to_string(i) + label(p.id) + ": the name repeats";
      people.push_back(std::move(p));
    }
    // The field checks what the message cannot (e.g. 1 + γ_f v ≤ 0): build it before accepting.
    std::swap(people_, people);
    field_.reset();
    try {
      field();
    } catch (const std::invalid_argument& e) {
      std::swap(people_, people);
      field_.reset();
      return e.what();
    }
    for (const auto& p : people_) last_facing_[p.id] = p.facing;
    return {};
  }

  /// @brief Removes every person (their last message is older than the node's timeout).
  void clear_people() {
    people_.clear();
    field_.reset();
  }

  /// @brief The robot position the lateral spreads are measured from (metres, grid frame).
  void set_robot(const Eigen::Vector2d& robot) {
    if (robot != robot_) field_.reset();
    robot_ = robot;
  }

  /// @brief Where σ_si comes from (a LateralSpread, docs/concepts.md; it must outlive the layer).
  void set_lateral_spread(LateralSpread spread) {
    spread_ = std::move(spread);
    field_.reset();
  }

  /// @brief Rebuild the field at the next use (the lateral spread's source changed).
  void invalidate() { field_.reset(); }

  /// @brief The field over the current people (built once per change).
  const social::SocialField<double>& field() const {
    if (!field_) field_ = social::SocialField<double>(people_, parameters_.field, robot_, spread_);
    return *field_;
  }

  /// @brief Fills `grid` (header, info, data) with the occupancy of F; reuses its buffer.
  void fill_grid(nav_msgs::OccupancyGrid& grid) const {
    const auto& g = parameters_.grid;
    social::RasterOptions<double> options;
    options.cutoff = parameters_.cutoff_epsilon > 0.0;
    if (options.cutoff) options.cutoff_epsilon = parameters_.cutoff_epsilon;
    social::rasterize_into(field(), g, values_, options);
    grid.header.frame_id = parameters_.frame_id;
    grid.info.resolution = static_cast<float>(g.resolution);
    grid.info.width = static_cast<std::uint32_t>(g.cols);
    grid.info.height = static_cast<std::uint32_t>(g.rows);
    grid.info.origin.position.x = g.origin.x();
    grid.info.origin.position.y = g.origin.y();
    grid.info.origin.position.z = 0.0;
    grid.info.origin.orientation = identity();
    // Both row-major with row 0 at the lowest y: the layouts agree cell for cell.
    grid.data.resize(static_cast<std::size_t>(values_.size()));
    const double* v = values_.data();
    for (std::size_t k = 0; k < grid.data.size(); ++k)
      grid.data[k] = occupancy(v[k], parameters_.lethal_value);
  }

  /// @brief B_p and B_i of every person as closed LINE_STRIPs (namespaces "private_area" and
  /// "interaction_area", id = the person's index), after a DELETEALL that clears people gone.
  visualization_msgs::MarkerArray markers(const ros::Time& stamp, std::size_t vertices = 72) const {
    visualization_msgs::MarkerArray out;
    visualization_msgs::Marker clear;
    clear.header.frame_id = parameters_.frame_id;
    clear.header.stamp = stamp;
    clear.action = visualization_msgs::Marker::DELETEALL;
    out.markers.push_back(clear);
    const auto& f = field();
    for (std::size_t i = 0; i < f.size(); ++i) {
      out.markers.push_back(boundary_marker(social::private_area_boundary(f, i, vertices),
                                            "private_area", i, stamp, 0.9f, 0.1f, 0.1f));
      out.markers.push_back(boundary_marker(social::interaction_boundary(f, i, vertices),
                                            "interaction_area", i, stamp, 1.0f, 0.6f, 0.0f));
    }
    return out;
  }

  const std::vector<social::Person<double>>& people() const { return people_; }
  const LayerParameters& parameters() const { return parameters_; }
  const Eigen::Vector2d& robot() const { return robot_; }

 private:
  static std::string label(const std::string& name) {
    return name.empty() ? "" : " ('" + name + "')";
  }

  static geometry_msgs::Quaternion identity() {
    geometry_msgs::Quaternion q;
    q.w = 1.0;
    return q;
  }

  static bool finite(const geometry_msgs::Point& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  }

  // One person, or the reason it is unusable.
  std::string to_person(const people_msgs::Person& m, const PlanarTransform& to_grid,
                        social::Person<double>& p) const {
    if (m.name.empty()) return "no name (the name is the person's id)";
    if (!finite(m.position)) return "the position is not finite";
    if (!finite(m.velocity)) return "the velocity is not finite";
    if (m.tagnames.size() != m.tags.size())
      return std::to_string(m.tagnames.size()) + " tag names but " + std::to_string(m.tags.size()) +
             " tags";
    p.id = m.name;
    p.position = to_grid.point(Eigen::Vector2d(m.position.x, m.position.y));
    p.velocity = to_grid.vector(Eigen::Vector2d(m.velocity.x, m.velocity.y));
    const auto known = parameters_.attributes.find(m.name);
    const PersonAttributes* given =
        known == parameters_.attributes.end() ? nullptr : &known->second;
    p.gender = given && given->gender ? *given->gender : parameters_.default_gender;
    p.relationship =
        given && given->relationship ? *given->relationship : parameters_.default_relationship;
    std::optional<double> facing;
    for (std::size_t k = 0; k < m.tagnames.size(); ++k) {
      const std::string& name = m.tagnames[k];
      const std::string& value = m.tags[k];
      if (name == "gender") {
        const auto g = parse_gender(value);
        if (!g) return "unknown gender '" + value + "' (tag 'gender': male or female)";
        p.gender = *g;
      } else if (name == "relationship") {
        const auto r = proxemics::detail::whole_number(value);
        if (!r || !(*r >= 0.0 && *r <= 1.0))
          return "relationship '" + value + "' is not a number in [0, 1] (tag 'relationship')";
        p.relationship = *r;
      } else if (name == "facing") {
        facing = proxemics::detail::whole_number(value);
        if (!facing)
          return "facing '" + value + "' is not a finite angle in radians (tag 'facing')";
      }
    }
    // Facing: the tag, else the walking direction, else the last one seen, else the x axis.
    if (facing) {
      p.facing = *facing + to_grid.yaw;
    } else if (p.velocity.norm() >= parameters_.facing_speed) {
      p.facing = std::atan2(p.velocity.y(), p.velocity.x());
    } else if (auto it = last_facing_.find(p.id); it != last_facing_.end()) {
      p.facing = it->second;
    }
    return {};
  }

  visualization_msgs::Marker boundary_marker(const std::vector<Eigen::Vector2d>& polygon,
                                             const char* ns, std::size_t index,
                                             const ros::Time& stamp, float r, float g,
                                             float b) const {
    visualization_msgs::Marker m;
    m.header.frame_id = parameters_.frame_id;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = static_cast<std::int32_t>(index);
    m.type = visualization_msgs::Marker::LINE_STRIP;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation = identity();
    m.scale.x = 0.03;  // line width, metres
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 1.0f;
    m.points.reserve(polygon.size() + 1);
    for (const auto& v : polygon) {
      geometry_msgs::Point q;
      q.x = v.x();
      q.y = v.y();
      m.points.push_back(q);
    }
    if (!polygon.empty()) m.points.push_back(m.points.front());  // closed
    return m;
  }

  LayerParameters parameters_;
  std::vector<social::Person<double>> people_;
  std::map<std::string, double> last_facing_;
  LateralSpread spread_ = social::PaperLateralSpread<double>{};
  Eigen::Vector2d robot_ = Eigen::Vector2d::Zero();
  mutable std::optional<social::SocialField<double>> field_;
  mutable social::GridArray<double> values_;
};

}  // namespace proxemics_ros
