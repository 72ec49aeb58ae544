// proxemics_node: the social field of the tracked people as a nav_msgs/OccupancyGrid, their
// B_p / B_i boundaries as RViz markers, and nav_msgs/GetPlan answered by T-RRT over the field
// (docs/ros.md lists the topics, the service and the parameters).

#include <proxemics/personal/memory.hpp>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <people_msgs/People.h>
#include <proxemics_msgs/Feedback.h>
#include <proxemics_ros/memory_file.hpp>
#include <proxemics_ros/planner.hpp>
#include <proxemics_ros/social_layer.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <csignal>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace {

using proxemics_ros::LayerParameters;
using proxemics_ros::MapObstacles;
using proxemics_ros::SocialLayer;
namespace planning = proxemics::planning;
namespace personal = proxemics::personal;
namespace social = proxemics::social;

[[noreturn]] void bad_parameter(const std::string& name, const std::string& what) {
  throw std::invalid_argument("parameter '~" + name + "' " + what);
}

// A private parameter, or its default; a parameter of the wrong type is an error, not the default.
template <class T>
T parameter(const ros::NodeHandle& nh, const std::string& name, const T& fallback) {
  if (!nh.hasParam(name)) return fallback;
  T value{};
  if (nh.getParam(name, value)) return value;
  if constexpr (std::is_same_v<T, double>) {  // an integer is a number too (_robot_x:=0)
    int whole = 0;
    if (nh.getParam(name, whole)) return whole;
  }
  bad_parameter(name, std::is_same_v<T, double> ? "must be a number" : "has the wrong type");
}

double positive(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double v = parameter(nh, name, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) bad_parameter(name, "must be positive and finite");
  return v;
}

double finite(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double v = parameter(nh, name, fallback);
  if (!std::isfinite(v)) bad_parameter(name, "must be finite");
  return v;
}

social::Gender gender_parameter(const std::string& name, const std::string& text) {
  const auto g = proxemics_ros::parse_gender(text);
  if (!g) bad_parameter(name, "must be male or female (got '" + text + "')");
  return *g;
}

// ~people: {id: {gender: female, relationship: 0.8}, ...}.
std::map<std::string, proxemics_ros::PersonAttributes> people_parameter(const ros::NodeHandle& nh) {
  std::map<std::string, proxemics_ros::PersonAttributes> out;
  if (!nh.hasParam("people")) return out;
  XmlRpc::XmlRpcValue people;
  nh.getParam("people", people);
  if (people.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    bad_parameter("people", "must be a map from person id to attributes");
  for (auto it = people.begin(); it != people.end(); ++it) {
    const std::string key = "people/" + it->first;
    XmlRpc::XmlRpcValue& v = it->second;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      bad_parameter(key, "must be a map (gender, relationship)");
    proxemics_ros::PersonAttributes a;
    for (auto field = v.begin(); field != v.end(); ++field) {
      XmlRpc::XmlRpcValue& x = field->second;
      const std::string fkey = key + "/" + field->first;
      if (field->first == "gender") {
        if (x.getType() != XmlRpc::XmlRpcValue::TypeString)
          bad_parameter(fkey, "must be male or female");
        a.gender = gender_parameter(fkey, static_cast<std::string>(x));
      } else if (field->first == "relationship") {
        double r = std::numeric_limits<double>::quiet_NaN();
        if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble) r = static_cast<double>(x);
        if (x.getType() == XmlRpc::XmlRpcValue::TypeInt) r = static_cast<int>(x);
        if (!(r >= 0.0 && r <= 1.0)) bad_parameter(fkey, "must be a number in [0, 1]");
        a.relationship = r;
      } else {
        bad_parameter(fkey, "is not a person attribute (gender, relationship)");
      }
    }
    out[it->first] = a;
  }
  return out;
}

LayerParameters layer_parameters(const ros::NodeHandle& nh) {
  LayerParameters p;
  p.frame_id = parameter<std::string>(nh, "frame_id", p.frame_id);
  if (p.frame_id.empty()) bad_parameter("frame_id", "must not be empty");
  p.grid.resolution = positive(nh, "resolution", p.grid.resolution);
  const int width = parameter(nh, "width", int(p.grid.cols));
  const int height = parameter(nh, "height", int(p.grid.rows));
  if (width < 1) bad_parameter("width", "must be at least 1 cell");
  if (height < 1) bad_parameter("height", "must be at least 1 cell");
  p.grid.cols = width;
  p.grid.rows = height;
  p.grid.origin.x() = finite(nh, "origin_x", p.grid.origin.x());
  p.grid.origin.y() = finite(nh, "origin_y", p.grid.origin.y());
  p.field.amplitude = positive(nh, "amplitude", p.field.amplitude);
  p.field.sigma_f0 = positive(nh, "sigma_f0", p.field.sigma_f0);
  p.field.gamma_f = finite(nh, "gamma_f", p.field.gamma_f);
  const std::string combination = parameter<std::string>(nh, "combination", "sum");
  if (combination == "sum")
    p.field.combination = social::Combination::sum;
  else if (combination == "max")
    p.field.combination = social::Combination::max;
  else
    bad_parameter("combination", "must be sum or max (got '" + combination + "')");
  p.lethal_value = positive(nh, "lethal_value", p.field.amplitude);
  p.cutoff_epsilon = parameter(nh, "cutoff_epsilon", p.cutoff_epsilon);
  if (!(p.cutoff_epsilon >= 0.0) || !std::isfinite(p.cutoff_epsilon))
    bad_parameter("cutoff_epsilon", "must be finite and >= 0");
  p.default_gender =
      gender_parameter("default_gender", parameter<std::string>(nh, "default_gender", "male"));
  p.default_relationship = parameter(nh, "default_relationship", p.default_relationship);
  if (!(p.default_relationship >= 0.0 && p.default_relationship <= 1.0))
    bad_parameter("default_relationship", "must lie in [0, 1]");
  p.facing_speed = parameter(nh, "facing_speed", p.facing_speed);
  if (!(p.facing_speed >= 0.0) || !std::isfinite(p.facing_speed))
    bad_parameter("facing_speed", "must be finite and >= 0");
  p.attributes = people_parameter(nh);
  return p;
}

planning::TrrtSettings plan_settings(const ros::NodeHandle& nh) {
  planning::TrrtSettings s;
  s.step = 0.25;
  s.goal_tolerance = 0.2;
  s.max_iterations = 50000;
  s.max_time = 2.0;
  s.step = positive(nh, "plan_step", s.step);
  s.goal_tolerance = positive(nh, "plan_goal_tolerance", s.goal_tolerance);
  const int iterations = parameter(nh, "plan_max_iterations", int(s.max_iterations));
  if (iterations < 1) bad_parameter("plan_max_iterations", "must be at least 1");
  s.max_iterations = static_cast<std::size_t>(iterations);
  s.max_time = positive(nh, "plan_max_time", s.max_time);
  const int seed = parameter(nh, "plan_seed", 1);
  if (seed < 0) bad_parameter("plan_seed", "must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  return s;
}

// One warning per reason and period, with the number of repeats it held back.
class ThrottledWarnings {
 public:
  explicit ThrottledWarnings(double period) : period_(period) {}
  void warn(const std::string& reason) {
    const ros::WallTime now = ros::WallTime::now();
    auto& e = entries_[reason];
    if (e.count > 0 && (now - e.last).toSec() < period_) {
      ++e.held;
      return;
    }
    if (e.held > 0)
      ROS_WARN("%s (and %lu more times in the last %.0f s)", reason.c_str(), e.held, period_);
    else
      ROS_WARN("%s", reason.c_str());
    e.last = now;
    e.held = 0;
    ++e.count;
  }

 private:
  struct Entry {
    ros::WallTime last;
    unsigned long count = 0;
    unsigned long held = 0;
  };
  double period_;
  std::map<std::string, Entry> entries_;
};

class ProxemicsNode {
 public:
  ProxemicsNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : layer_(layer_parameters(pnh)),
        settings_(plan_settings(pnh)),
        warnings_(positive(pnh, "warning_period", 5.0)) {
    settings_.validate();
    robot_radius_ = parameter(pnh, "robot_radius", 0.15);
    if (!(robot_radius_ >= 0.0) || !std::isfinite(robot_radius_))
      bad_parameter("robot_radius", "must be finite and >= 0");
    occupied_threshold_ = parameter(pnh, "occupied_threshold", 65);
    if (occupied_threshold_ < 1 || occupied_threshold_ > 100)
      bad_parameter("occupied_threshold", "must lie in [1, 100]");
    unknown_is_obstacle_ = parameter(pnh, "unknown_is_obstacle", true);
    const double rate = parameter(pnh, "publish_rate", 1.0);
    if (!(rate >= 0.0) || !std::isfinite(rate))
      bad_parameter("publish_rate", "must be finite and >= 0 (0: on change only)");
    layer_.set_robot(Eigen::Vector2d(finite(pnh, "robot_x", 0.0), finite(pnh, "robot_y", 0.0)));
    load_memory(pnh);
    layer_.set_lateral_spread(memory_.lateral_spread());

    grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("social_grid", 1, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("social_markers", 1, true);
    people_sub_ = nh.subscribe("people", 10, &ProxemicsNode::on_people, this);
    map_sub_ = nh.subscribe("map", 1, &ProxemicsNode::on_map, this);
    robot_sub_ = nh.subscribe("robot_pose", 10, &ProxemicsNode::on_robot, this);
    feedback_sub_ = nh.subscribe("feedback", 10, &ProxemicsNode::on_feedback, this);
    plan_srv_ = nh.advertiseService("make_plan", &ProxemicsNode::on_plan, this);
    if (rate > 0.0)
      timer_ =
          nh.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { publish(); });
    publish();
    const auto& g = layer_.parameters().grid;
    ROS_INFO("proxemics_node: %ldx%ld grid of %.3f m in '%s', publishing at %.2f Hz", long(g.cols),
             long(g.rows), g.resolution, layer_.parameters().frame_id.c_str(), rate);
  }

  /// @brief Saves the memory (at shutdown).
  void shutdown() {
    if (save_memory())
      ROS_INFO("saved the personal memory to '%s' at shutdown", memory_file_.c_str());
  }

 private:
  void load_memory(const ros::NodeHandle& pnh) {
    personal::MemoryParameters mp;
    mp.geometry.field = layer_.parameters().field;  // the memory's B_p is the published field's
    const int seed = parameter(pnh, "memory_seed", 1);
    if (seed < 0) bad_parameter("memory_seed", "must be >= 0");
    memory_ = personal::PersonalMemory(mp, static_cast<std::uint64_t>(seed));
    memory_file_ = parameter<std::string>(pnh, "memory_file", "");
    if (memory_file_.empty()) {
      ROS_INFO("no ~memory_file: the personal memory is not kept across restarts");
      return;
    }
    if (!std::ifstream(memory_file_).good()) {
      ROS_INFO("personal memory: no file '%s' yet, starting empty", memory_file_.c_str());
      return;
    }
    memory_ = proxemics_ros::load_memory_file(memory_file_,
                                              mp);  // a bad file is fatal: never overwrite it
    ROS_INFO("loaded the personal memory from '%s': %zu people", memory_file_.c_str(),
             memory_.size());
  }

  bool save_memory() {
    if (memory_file_.empty()) return false;
    try {
      proxemics_ros::save_memory_file(memory_, memory_file_);
      return true;
    } catch (const std::exception& e) {
      warnings_.warn(std::string("could not save the personal memory: ") + e.what());
      return false;
    }
  }

  // Every tracked person has a pending proposal: the means the grid uses for them (Eq. 5-9).
  void propose(const social::Person<double>& p) {
    try {
      memory_.propose(proxemics_ros::observation_of(p), layer_.robot());
    } catch (const std::exception& e) {
      warnings_.warn("personal memory: no proposal for '" + p.id + "': " + e.what());
    }
  }

  void on_people(const people_msgs::People& message) {
    if (std::string why = layer_.set_people(message); !why.empty()) {
      warnings_.warn("dropped a people message: " + why);
      return;
    }
    bool proposed = false;
    for (const auto& p : layer_.people())
      if (memory_.pending(p.id) == nullptr) {
        propose(p);
        proposed = true;
      }
    if (proposed) {
      layer_.invalidate();
      save_memory();
    }
    publish();
  }

  void on_feedback(const proxemics_msgs::Feedback& f) {
    const std::string who = "dropped feedback for '" + f.id + "': ";
    if (!std::isfinite(f.value)) return warnings_.warn(who + "the value is not finite");
    try {
      switch (f.kind) {
        case proxemics_msgs::Feedback::REWARD:
          memory_.feedback(f.id, personal::Reward{f.value});
          break;
        case proxemics_msgs::Feedback::ACCEPTABLE:
          if (f.value != 0.0 && f.value != 1.0)
            return warnings_.warn(who + "ACCEPTABLE takes 1 (yes) or 0 (no), got " +
                                  std::to_string(f.value));
          memory_.feedback(f.id, personal::Acceptable{f.value == 1.0});
          break;
        case proxemics_msgs::Feedback::REACTED_DISTANCE:
          memory_.feedback(f.id, personal::ReactedAt{f.value});
          break;
        default:
          return warnings_.warn(who + "unknown kind " + std::to_string(int(f.kind)) +
                                " (0 reward, 1 acceptable, 2 reacted distance)");
      }
    } catch (const std::exception& e) {
      return warnings_.warn(who + e.what());
    }
    // The next proposal for them, if they are here (else at their next sighting).
    for (const auto& p : layer_.people())
      if (p.id == f.id) propose(p);
    const auto m = memory_.means(f.id);
    ROS_INFO("feedback for '%s' (kind %d, value %g): means now (%.2f, %.2f, %.2f)", f.id.c_str(),
             int(f.kind), f.value, m.familiar, m.acquaintance, m.stranger);
    save_memory();
    layer_.invalidate();
    publish();
  }

  void on_robot(const geometry_msgs::PoseStamped& pose) {
    const auto& frame = layer_.parameters().frame_id;
    if (pose.header.frame_id != frame) {
      warnings_.warn("dropped a robot pose: frame '" + pose.header.frame_id +
                     "' is not the grid frame '" + frame + "'");
      return;
    }
    if (!std::isfinite(pose.pose.position.x) || !std::isfinite(pose.pose.position.y)) {
      warnings_.warn("dropped a robot pose: the position is not finite");
      return;
    }
    const Eigen::Vector2d previous = layer_.robot();
    layer_.set_robot(Eigen::Vector2d(pose.pose.position.x, pose.pose.position.y));
    try {
      layer_.field();
    } catch (const std::exception& e) {  // a spread the new distance makes unusable
      layer_.set_robot(previous);
      warnings_.warn(std::string("dropped a robot pose: ") + e.what());
    }
  }

  void on_map(const nav_msgs::OccupancyGrid& map) {
    const auto& frame = layer_.parameters().frame_id;
    if (map.header.frame_id != frame) {
      warnings_.warn("dropped a map: frame '" + map.header.frame_id + "' is not the grid frame '" +
                     frame + "'");
      return;
    }
    try {
      obstacles_ = MapObstacles(map, robot_radius_, occupied_threshold_, unknown_is_obstacle_);
      ROS_INFO("static map: %ux%u cells of %.3f m", map.info.width, map.info.height,
               double(map.info.resolution));
    } catch (const std::invalid_argument& e) {
      warnings_.warn(std::string("dropped a map: ") + e.what());
    }
  }

  bool on_plan(nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response) {
    const auto& frame = layer_.parameters().frame_id;
    response.plan.header.frame_id = frame;
    response.plan.header.stamp = ros::Time::now();
    geometry_msgs::PoseStamped start = request.start;
    if (start.header.frame_id.empty()) {  // as move_base: no start frame means the robot's pose
      start.header.frame_id = frame;
      start.pose.position.x = layer_.robot().x();
      start.pose.position.y = layer_.robot().y();
    }
    const auto refuse = [&](const std::string& why) {
      ROS_WARN("make_plan: empty plan: %s", why.c_str());
      return true;
    };
    if (start.header.frame_id != frame)
      return refuse("the start frame '" + start.header.frame_id + "' is not '" + frame + "'");
    if (request.goal.header.frame_id != frame)
      return refuse("the goal frame '" + request.goal.header.frame_id + "' is not '" + frame + "'");
    planning::TrrtSettings s = settings_;
    if (!std::isfinite(request.tolerance) || request.tolerance < 0.0f)
      return refuse("the tolerance " + std::to_string(request.tolerance) +
                    " is not a finite number >= 0");
    if (request.tolerance > 0.0f) s.goal_tolerance = double(request.tolerance);
    const auto& g = layer_.parameters().grid;
    const planning::Box<2> bounds =
        obstacles_.has_map()
            ? obstacles_.bounds()
            : planning::Box<2>{g.origin, g.origin + g.resolution * Eigen::Vector2d(double(g.cols),
                                                                                   double(g.rows))};
    const auto result = proxemics_ros::plan_path(layer_.field(), obstacles_, bounds, s, start,
                                                 request.goal, response.plan);
    if (!result.solved())
      return refuse(std::string(planning::to_string(result.status)) + ": " + result.reason +
                    " (from (" + std::to_string(start.pose.position.x) + ", " +
                    std::to_string(start.pose.position.y) + ") to (" +
                    std::to_string(request.goal.pose.position.x) + ", " +
                    std::to_string(request.goal.pose.position.y) + "))");
    ROS_INFO("make_plan: %zu poses, %zu iterations, %.1f ms", response.plan.poses.size(),
             result.stats.iterations, 1e3 * result.stats.time_seconds);
    return true;
  }

  void publish() {
    grid_.header.stamp = ros::Time::now();
    grid_.info.map_load_time = grid_.header.stamp;
    layer_.fill_grid(grid_);
    grid_pub_.publish(grid_);
    marker_pub_.publish(layer_.markers(grid_.header.stamp));
  }

  SocialLayer layer_;
  personal::PersonalMemory memory_;
  std::string memory_file_;
  planning::TrrtSettings settings_;
  ThrottledWarnings warnings_;
  MapObstacles obstacles_;
  double robot_radius_ = 0.15;
  int occupied_threshold_ = 65;
  bool unknown_is_obstacle_ = true;
  nav_msgs::OccupancyGrid grid_;
  ros::Publisher grid_pub_;
  ros::Publisher marker_pub_;
  ros::Subscriber people_sub_;
  ros::Subscriber map_sub_;
  ros::Subscriber robot_sub_;
  ros::Subscriber feedback_sub_;
  ros::ServiceServer plan_srv_;
  ros::Timer timer_;
};

}  // namespace

namespace {
volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }
}  // namespace

int main(int argc, char** argv) {
  // Our own SIGINT/SIGTERM handling: the memory is saved while ROS (and its log) still runs.
  ros::init(argc, argv, "proxemics_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ProxemicsNode node(nh, pnh);
    while (ros::ok() && !stop_requested)
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    node.shutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("proxemics_node: %s", e.what());
    ros::shutdown();
    return 2;
  }
  ros::shutdown();
  return 0;
}
