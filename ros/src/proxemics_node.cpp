// proxemics_node: the social field of the tracked people as a nav_msgs/OccupancyGrid, their
// B_p / B_i boundaries as RViz markers, and nav_msgs/GetPlan answered by T-RRT over the field
// (docs/ros.md lists the topics, the service and the parameters).

#include <proxemics/personal/memory.hpp>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <people_msgs/People.h>
#include <proxemics_msgs/Approach.h>
#include <proxemics_msgs/Feedback.h>
#include <proxemics_msgs/ForgetPerson.h>
#include <proxemics_msgs/ForgetUnseen.h>
#include <proxemics_msgs/Proposals.h>
#include <proxemics_ros/approach.hpp>
#include <proxemics_ros/memory_file.hpp>
#include <proxemics_ros/planner.hpp>
#include <proxemics_ros/social_layer.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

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

// One warning per reason and period, with the number of repeats it held back. Thread-safe: the
// planning and saving threads warn too.
class ThrottledWarnings {
 public:
  explicit ThrottledWarnings(double period) : period_(period) {}
  void warn(const std::string& reason) {
    const std::lock_guard<std::mutex> lock(mutex_);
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
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

// What make_plan plans over: a copy of the field and the robot's position, shared by the people
// path (which replaces it) and the planning thread (which reads it).
struct FieldSnapshot {
  social::SocialField<double> field;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
};

// The memory's saves, off the callback thread: a request marks the memory dirty; the saver takes
// a copy (under the memory's lock) and writes it `delay` seconds after the first unsaved request,
// so a burst of changes is one save and a change is on disk within delay + one save.
class Saver {
 public:
  using Save = std::function<void()>;
  Saver(double delay, Save save) : delay_(delay), save_(std::move(save)) {
    thread_ = std::thread([this] { run(); });
  }
  Saver(const Saver&) = delete;
  Saver& operator=(const Saver&) = delete;
  ~Saver() { stop(); }

  void request() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!due_) due_ = std::chrono::steady_clock::now() + delay();
    wake_.notify_one();
  }

  // Ends the thread; a request it had not served yet is dropped (the caller saves at shutdown).
  void stop() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
      wake_.notify_one();
    }
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::chrono::steady_clock::duration delay() const {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(delay_));
  }
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stopping_) {
      if (!due_) {
        wake_.wait(lock);
        continue;
      }
      if (wake_.wait_until(lock, *due_, [this] { return stopping_; })) break;
      due_.reset();
      lock.unlock();
      save_();
      lock.lock();
    }
  }

  double delay_;
  Save save_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::chrono::steady_clock::time_point> due_;
  bool stopping_ = false;
  std::thread thread_;
};

std::string describe(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

class ProxemicsNode {
 public:
  ProxemicsNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : layer_(layer_parameters(pnh)),
        settings_(plan_settings(pnh)),
        warnings_(positive(pnh, "warning_period", 5.0)),
        tf_listener_(tf_) {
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
    person_timeout_ = parameter(pnh, "person_timeout", 2.0);
    if (!(person_timeout_ >= 0.0) || !std::isfinite(person_timeout_))
      bad_parameter("person_timeout", "must be finite and >= 0 (0: people never time out)");
    transform_tolerance_ = parameter(pnh, "transform_tolerance", 0.2);
    if (!(transform_tolerance_ >= 0.0) || !std::isfinite(transform_tolerance_))
      bad_parameter("transform_tolerance", "must be finite and >= 0");
    reevaluate_distance_ = positive(pnh, "reevaluate_distance", 0.05);
    const double save_delay = parameter(pnh, "save_delay", 1.0);
    if (!(save_delay >= 0.0) || !std::isfinite(save_delay))
      bad_parameter("save_delay", "must be finite and >= 0");
    robot_frame_ = parameter<std::string>(pnh, "robot_frame", "");
    layer_.set_robot(Eigen::Vector2d(finite(pnh, "robot_x", 0.0), finite(pnh, "robot_y", 0.0)));
    load_memory(pnh);
    layer_.set_lateral_spread([this](const social::Person<double>& p,
                                     const Eigen::Vector2d& robot) { return sigma_si(p, robot); });
    saver_.emplace(save_delay, [this] { save_memory(); });

    grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("social_grid", 10, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("social_markers", 10, true);
    proposals_pub_ = nh.advertise<proxemics_msgs::Proposals>("proposals", 10, true);
    const int people_queue = parameter(pnh, "people_queue", 10);
    if (people_queue < 1) bad_parameter("people_queue", "must be at least 1");
    people_sub_ = nh.subscribe("people", std::uint32_t(people_queue), &ProxemicsNode::on_people,
                               this, ros::TransportHints().tcpNoDelay());
    if (robot_frame_.empty()) {
      robot_sub_ = nh.subscribe("robot_pose", 10, &ProxemicsNode::on_robot, this);
      amcl_sub_ = nh.subscribe("amcl_pose", 10, &ProxemicsNode::on_amcl, this);
    }
    feedback_sub_ = nh.subscribe("feedback", 10, &ProxemicsNode::on_feedback, this);
    approach_srv_ = pnh.advertiseService("approach", &ProxemicsNode::on_approach, this);
    forget_person_srv_ =
        pnh.advertiseService("forget_person", &ProxemicsNode::on_forget_person, this);
    forget_unseen_srv_ =
        pnh.advertiseService("forget_unseen", &ProxemicsNode::on_forget_unseen, this);
    if (rate > 0.0)
      timer_ =
          nh.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { publish(); });
    housekeeping_ = nh.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) { tick(); });

    // Planning and the static map's inflation on their own queue and thread: a plan of up to
    // ~plan_max_time never holds up people, poses or feedback.
    ros::NodeHandle plan_nh(nh);
    plan_nh.setCallbackQueue(&plan_queue_);
    map_sub_ = plan_nh.subscribe("map", 1, &ProxemicsNode::on_map, this);
    plan_srv_ = plan_nh.advertiseService("make_plan", &ProxemicsNode::on_plan, this);
    publish();
    plan_spinner_.emplace(1, &plan_queue_);
    plan_spinner_->start();
    const auto& g = layer_.parameters().grid;
    ROS_INFO("proxemics_node: %ldx%ld grid of %.3f m in '%s', publishing at %.2f Hz", long(g.cols),
             long(g.rows), g.resolution, layer_.parameters().frame_id.c_str(), rate);
  }

  /// @brief Stops planning and the saver, then saves the memory (always, at shutdown).
  void shutdown() {
    if (plan_spinner_) plan_spinner_->stop();
    saver_.reset();
    if (save_memory())
      ROS_INFO("saved the personal memory to '%s' at shutdown", memory_file_.c_str());
  }

 private:
  // ---- The memory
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
    // Only a file that does not exist starts empty; any other failure stops the node, and the
    // file is never written over.
    auto loaded = proxemics_ros::load_memory_file_if_exists(memory_file_);
    if (!loaded) {
      ROS_INFO("personal memory: no file '%s' yet, starting empty", memory_file_.c_str());
      return;
    }
    // A file of other field parameters is refused: its B_p and approach distances would not be
    // the published grid's.
    if (const std::string diff = proxemics_ros::field_differences(
            loaded->parameters().geometry.field, mp.geometry.field);
        !diff.empty())
      throw std::invalid_argument(
          "memory file '" + memory_file_ + "' was made with other field parameters: " + diff +
          "; start the node with the file's values, or give another ~memory_file to start a new "
          "memory (the file is left as it is)");
    memory_ = std::move(*loaded);
    ROS_INFO("loaded the personal memory from '%s': %zu people", memory_file_.c_str(),
             memory_.size());
  }

  // On the saver's thread (and at shutdown): a copy under the lock, the write outside it.
  bool save_memory() {
    if (memory_file_.empty()) return false;
    std::optional<personal::PersonalMemory> copy;
    {
      const std::lock_guard<std::mutex> lock(memory_mutex_);
      copy.emplace(memory_);
    }
    try {
      proxemics_ros::save_memory_file(*copy, memory_file_);
      return true;
    } catch (const std::exception& e) {
      warnings_.warn(std::string("could not save the personal memory: ") + e.what());
      return false;
    }
  }

  void request_save() {
    if (!memory_file_.empty() && saver_) saver_->request();
  }

  // σ_si of a person for the grid (Eq. 5-9): the trial's means for a person being approached,
  // everyone else their best-known means (no exploration round bystanders).
  double sigma_si(const social::Person<double>& p, const Eigen::Vector2d& robot) const {
    const auto means = proxemics_ros::grid_means(
        memory_, p.id, [this](const std::string& id) { return best_means(id); });
    return memory_.parameters().geometry.model.sigma_si(
        p.gender, personal::ApproachGeometry::distance_cm(p.position, robot), p.relationship,
        means);
  }

  social::RelationshipMeans<double> best_means(const std::string& id) const {
    auto it = best_.find(id);
    if (it == best_.end()) it = best_.emplace(id, memory_.best_means(id)).first;
    return it->second;
  }

  // ---- People and the robot
  // The transform from `frame` into ~frame_id at `stamp`, or the latest one if it is within
  // ~transform_tolerance of the stamp (a static transform always is); else why not.
  std::optional<proxemics_ros::PlanarTransform> to_grid(const std::string& frame,
                                                        const ros::Time& stamp, std::string& why) {
    const std::string& target = layer_.parameters().frame_id;
    if (frame == target) return proxemics_ros::PlanarTransform{};
    try {
      return proxemics_ros::PlanarTransform::of(
          tf_.lookupTransform(target, frame, stamp).transform);
    } catch (const tf2::TransformException& at_stamp) {
      try {
        const auto latest = tf_.lookupTransform(target, frame, ros::Time(0));
        if (latest.header.stamp.isZero() ||
            std::abs((latest.header.stamp - stamp).toSec()) <= transform_tolerance_)
          return proxemics_ros::PlanarTransform::of(latest.transform);
      } catch (const tf2::TransformException&) {
      }
      why = "no transform from '" + frame + "' to '" + target + "': " + at_stamp.what();
      return std::nullopt;
    }
  }

  void on_people(const people_msgs::People& message) {
    // A message without a stamp is taken as of its arrival.
    const ros::Time stamp = message.header.stamp.isZero() ? ros::Time::now() : message.header.stamp;
    std::string why;
    const auto transform = to_grid(message.header.frame_id, stamp, why);
    if (transform) why = layer_.set_people(message, *transform);
    if (!why.empty()) {
      warnings_.warn("dropped a people message: " + why);
      return;
    }
    stamp_ = stamp;
    if (!robot_frame_.empty()) robot_from_tf();
    reevaluate_trials();
    publish();
    if (has_trials_) publish_proposals();
  }

  // The robot's position from tf (~robot_frame), the latest transform.
  void robot_from_tf() {
    try {
      const auto t = tf_.lookupTransform(layer_.parameters().frame_id, robot_frame_, ros::Time(0));
      set_robot(Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y),
                "robot frame");
    } catch (const tf2::TransformException& e) {
      warnings_.warn("no robot position: no transform from '" + robot_frame_ + "' to '" +
                     layer_.parameters().frame_id + "': " + e.what());
    }
  }

  void set_robot(const Eigen::Vector2d& robot, const char* what) {
    if (!robot.allFinite()) {
      warnings_.warn(std::string("dropped a ") + what + ": the position is not finite");
      return;
    }
    const Eigen::Vector2d previous = layer_.robot();
    layer_.set_robot(robot);
    try {
      layer_.field();
    } catch (const std::exception& e) {  // a spread the new distance makes unusable
      layer_.set_robot(previous);
      warnings_.warn(std::string("dropped a ") + what + ": " + e.what());
    }
  }

  void robot_pose_in(const geometry_msgs::PoseStamped& pose, const char* what) {
    std::string why;
    const ros::Time stamp = pose.header.stamp.isZero() ? ros::Time::now() : pose.header.stamp;
    const auto transform = to_grid(pose.header.frame_id, stamp, why);
    if (!transform) return warnings_.warn(std::string("dropped a ") + what + ": " + why);
    set_robot(transform->point(Eigen::Vector2d(pose.pose.position.x, pose.pose.position.y)), what);
    reevaluate_trials();
  }

  void on_robot(const geometry_msgs::PoseStamped& pose) { robot_pose_in(pose, "robot pose"); }

  void on_amcl(const geometry_msgs::PoseWithCovarianceStamped& pose) {
    geometry_msgs::PoseStamped p;
    p.header = pose.header;
    p.pose = pose.pose.pose;
    robot_pose_in(p, "robot pose (amcl_pose)");
  }

  // Every 0.1 s: people whose last message is older than ~person_timeout leave the grid; the
  // robot's position from tf.
  void tick() {
    if (!robot_frame_.empty()) {
      robot_from_tf();
      reevaluate_trials();
    }
    if (person_timeout_ > 0.0 && !layer_.people().empty() &&
        (ros::Time::now() - stamp_).toSec() > person_timeout_) {
      ROS_INFO(
          "people: the last message (stamp %.3f) is older than ~person_timeout (%g s): the "
          "grid is cleared",
          stamp_.toSec(), person_timeout_);
      layer_.clear_people();
      stamp_ = ros::Time::now();
      publish();
      publish_proposals();
    }
  }

  // ---- Trials
  const social::Person<double>* tracked(const std::string& id) const {
    for (const auto& p : layer_.people())
      if (p.id == id) return &p;
    return nullptr;
  }

  // What the memory observes of a tracked person; its time (when they were last seen, which
  // ~forget_unseen reads) is the stamp of their people message.
  personal::Observation observation(const social::Person<double>& p) const {
    personal::Observation o = personal::observation_of(p);
    o.time = stamp_.toSec();
    return o;
  }

  // The memory re-evaluates a trial (same means, same trial number) for the current distance:
  // when the robot's distance to the person or the person's speed changed by
  // ~reevaluate_distance (metres, m/s) since the last evaluation.
  void reevaluate_trials() {
    bool changed = false;
    for (auto& [id, at] : evaluated_) {
      const social::Person<double>* p = tracked(id);
      if (!p || memory_.pending(id) == nullptr) continue;
      const double distance = (p->position - layer_.robot()).norm();
      const double speed = p->velocity.norm();
      if (std::abs(distance - at.first) < reevaluate_distance_ &&
          std::abs(speed - at.second) < reevaluate_distance_)
        continue;
      try {
        const std::lock_guard<std::mutex> lock(memory_mutex_);
        memory_.propose(observation(*p), layer_.robot());
        at = {distance, speed};
        changed = true;
      } catch (const std::exception& e) {
        warnings_.warn("personal memory: the trial of '" + id + "' not re-evaluated: " + e.what());
      }
    }
    if (changed) {
      layer_.invalidate();
      request_save();
    }
  }

  proxemics_msgs::Proposals proposals() const {
    proxemics_msgs::Proposals out;
    out.header.frame_id = layer_.parameters().frame_id;
    out.header.stamp = stamp_;
    for (const auto& p : layer_.people())
      if (const personal::Proposal* trial = memory_.pending(p.id)) {
        const auto at = evaluated_.find(p.id);
        out.proposals.push_back(proxemics_ros::proposal_message(
            *trial, p, memory_.parameters().geometry,
            at == evaluated_.end() ? (p.position - layer_.robot()).norm() : at->second.first,
            out.header.frame_id, stamp_));
      }
    return out;
  }

  void publish_proposals() {
    auto out = proposals();
    has_trials_ = !out.proposals.empty();
    proposals_pub_.publish(out);
  }

  bool on_approach(proxemics_msgs::Approach::Request& request,
                   proxemics_msgs::Approach::Response& response) {
    const social::Person<double>* p = tracked(request.id);
    if (!p) {
      response.success = false;
      response.message = "'" + request.id + "' is not among the tracked people";
      warnings_.warn("approach: " + response.message);
      return true;
    }
    try {
      const std::lock_guard<std::mutex> lock(memory_mutex_);
      if (request.new_trial && memory_.pending(p->id)) memory_.withdraw(p->id);
      memory_.propose(observation(*p), layer_.robot());
    } catch (const std::exception& e) {
      response.success = false;
      response.message = "no proposal for '" + request.id + "': " + e.what();
      warnings_.warn("approach: " + response.message);
      return true;
    }
    evaluated_[p->id] = {(p->position - layer_.robot()).norm(), p->velocity.norm()};
    const auto all = proposals();
    for (const auto& m : all.proposals)
      if (m.id == request.id) response.proposal = m;
    response.success = true;
    ROS_INFO(
        "approach '%s': trial %lu, means (%.2f, %.2f, %.2f), sigma_si %.3f m, approach "
        "distance %.3f m",
        request.id.c_str(), static_cast<unsigned long>(response.proposal.trial),
        response.proposal.mean_familiar, response.proposal.mean_acquaintance,
        response.proposal.mean_stranger, response.proposal.sigma_si,
        response.proposal.approach_distance);
    layer_.invalidate();
    publish();
    publish_proposals();
    request_save();
    return true;
  }

  void on_feedback(const proxemics_msgs::Feedback& f) {
    const std::string who =
        "refused feedback for '" + f.id + "' (trial " + std::to_string(f.trial) + "): ";
    if (!std::isfinite(f.value)) return warnings_.warn(who + "the value is not finite");
    if (f.kind > proxemics_msgs::Feedback::REACTED_DISTANCE)
      return warnings_.warn(who + "unknown kind " + std::to_string(int(f.kind)) +
                            " (0 reward, 1 acceptable, 2 reacted distance)");
    if (f.kind == proxemics_msgs::Feedback::ACCEPTABLE && f.value != 0.0 && f.value != 1.0)
      return warnings_.warn(who + "ACCEPTABLE takes 1 (yes) or 0 (no), got " + describe(f.value));
    personal::FeedbackStatus status = personal::FeedbackStatus::learned;
    try {
      const std::lock_guard<std::mutex> lock(memory_mutex_);
      switch (f.kind) {
        case proxemics_msgs::Feedback::REWARD:
          status = memory_.feedback(f.id, f.trial, personal::Reward{f.value});
          break;
        case proxemics_msgs::Feedback::ACCEPTABLE:
          status = memory_.feedback(f.id, f.trial, personal::Acceptable{f.value == 1.0});
          break;
        default: status = memory_.feedback(f.id, f.trial, personal::ReactedAt{f.value}); break;
      }
    } catch (const std::exception& e) {
      return warnings_.warn(who + e.what());
    }
    // Another trial, a repeat, a replayed message, a person without a trial: nothing learned.
    if (status != personal::FeedbackStatus::learned) {
      const personal::Proposal* open = memory_.pending(f.id);
      return warnings_.warn(
          who + personal::to_string(status) +
          (open ? " (the open trial is " + std::to_string(open->trial) + ")" : std::string()));
    }
    best_.erase(f.id);
    evaluated_.erase(f.id);
    const auto m = memory_.best_means(f.id);
    ROS_INFO("feedback for '%s' trial %lu (kind %d, value %g): best means now (%.2f, %.2f, %.2f)",
             f.id.c_str(), static_cast<unsigned long>(f.trial), int(f.kind), f.value, m.familiar,
             m.acquaintance, m.stranger);
    request_save();
    layer_.invalidate();
    publish();
    publish_proposals();
  }

  bool on_forget_person(proxemics_msgs::ForgetPerson::Request& request,
                        proxemics_msgs::ForgetPerson::Response& response) {
    {
      const std::lock_guard<std::mutex> lock(memory_mutex_);
      response.forgotten = memory_.erase(request.id);
    }
    ROS_INFO("forget_person '%s': %s", request.id.c_str(),
             response.forgotten ? "erased" : "not in the memory");
    forgot();
    return true;
  }

  bool on_forget_unseen(proxemics_msgs::ForgetUnseen::Request& request,
                        proxemics_msgs::ForgetUnseen::Response& response) {
    if (!(request.seconds >= 0.0) || !std::isfinite(request.seconds)) {
      warnings_.warn("forget_unseen: seconds must be finite and >= 0, got " +
                     describe(request.seconds));
      return false;
    }
    {
      const std::lock_guard<std::mutex> lock(memory_mutex_);
      response.forgotten = static_cast<std::uint32_t>(
          memory_.forget_unseen_since(ros::Time::now().toSec() - request.seconds));
    }
    ROS_INFO("forget_unseen %g s: %u people erased", request.seconds, response.forgotten);
    forgot();
    return true;
  }

  void forgot() {
    best_.clear();
    for (auto it = evaluated_.begin(); it != evaluated_.end();)
      it = memory_.contains(it->first) ? std::next(it) : evaluated_.erase(it);
    request_save();
    layer_.invalidate();
    publish();
    publish_proposals();
  }

  // ---- Planning (on the planning thread)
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

  // A pose of a plan request in ~frame_id (the latest transform), or why not.
  std::optional<Eigen::Vector2d> plan_point(const geometry_msgs::PoseStamped& pose,
                                            const char* what, std::string& why) const {
    const std::string& frame = layer_.parameters().frame_id;
    const Eigen::Vector2d p(pose.pose.position.x, pose.pose.position.y);
    if (pose.header.frame_id == frame) return p;
    try {
      return proxemics_ros::PlanarTransform::of(
                 tf_.lookupTransform(frame, pose.header.frame_id, ros::Time(0)).transform)
          .point(p);
    } catch (const tf2::TransformException& e) {
      why = std::string("no transform for the ") + what + " from '" + pose.header.frame_id +
            "' to '" + frame + "': " + e.what();
      return std::nullopt;
    }
  }

  bool on_plan(nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response) {
    const auto& frame = layer_.parameters().frame_id;
    response.plan.header.frame_id = frame;
    response.plan.header.stamp = ros::Time::now();
    std::shared_ptr<const FieldSnapshot> snapshot;
    {
      const std::lock_guard<std::mutex> lock(snapshot_mutex_);
      snapshot = snapshot_;
    }
    const auto refuse = [&](const std::string& why) {
      ROS_WARN("make_plan: empty plan: %s", why.c_str());
      return true;
    };
    std::string why;
    geometry_msgs::PoseStamped start = request.start, goal = request.goal;
    if (start.header.frame_id.empty()) {  // as move_base: no start frame means the robot's pose
      start.header.frame_id = frame;
      start.pose.position.x = snapshot->robot.x();
      start.pose.position.y = snapshot->robot.y();
    }
    const auto from = plan_point(start, "start", why);
    if (!from) return refuse(why);
    const auto to = plan_point(goal, "goal", why);
    if (!to) return refuse(why);
    start.header.frame_id = goal.header.frame_id = frame;
    start.pose.position.x = from->x();
    start.pose.position.y = from->y();
    goal.pose.position.x = to->x();
    goal.pose.position.y = to->y();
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
    const auto result = proxemics_ros::plan_path(snapshot->field, obstacles_, bounds, s, start,
                                                 goal, response.plan);
    if (!result.solved())
      return refuse(std::string(planning::to_string(result.status)) + ": " + result.reason +
                    " (from (" + std::to_string(start.pose.position.x) + ", " +
                    std::to_string(start.pose.position.y) + ") to (" +
                    std::to_string(goal.pose.position.x) + ", " +
                    std::to_string(goal.pose.position.y) + "))");
    ROS_INFO("make_plan: %zu poses, %zu iterations, %.1f ms", response.plan.poses.size(),
             result.stats.iterations, 1e3 * result.stats.time_seconds);
    return true;
  }

  // ---- Out
  // The grid is stamped with the time of the data it shows (the last people message).
  void publish() {
    grid_.header.stamp = stamp_;
    grid_.info.map_load_time = stamp_;
    layer_.fill_grid(grid_);
    grid_pub_.publish(grid_);
    marker_pub_.publish(layer_.markers(stamp_));
    auto snapshot = std::make_shared<FieldSnapshot>();
    snapshot->field = layer_.field();
    snapshot->robot = layer_.robot();
    const std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snapshot_ = std::move(snapshot);
  }

  SocialLayer layer_;
  personal::PersonalMemory memory_;
  std::mutex memory_mutex_;  // the saver reads memory_ while the callbacks change it
  mutable std::map<std::string, social::RelationshipMeans<double>> best_;
  std::map<std::string, std::pair<double, double>> evaluated_;  // open trials: distance, speed
  bool has_trials_ = false;
  std::string memory_file_;
  planning::TrrtSettings settings_;
  ThrottledWarnings warnings_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  std::string robot_frame_;
  double person_timeout_ = 2.0;
  double transform_tolerance_ = 0.2;
  double reevaluate_distance_ = 0.05;
  ros::Time stamp_ = ros::Time::now();
  MapObstacles obstacles_;  // the planning thread's
  double robot_radius_ = 0.15;
  int occupied_threshold_ = 65;
  bool unknown_is_obstacle_ = true;
  std::mutex snapshot_mutex_;
  std::shared_ptr<const FieldSnapshot> snapshot_;
  nav_msgs::OccupancyGrid grid_;
  ros::Publisher grid_pub_;
  ros::Publisher marker_pub_;
  ros::Publisher proposals_pub_;
  ros::Subscriber people_sub_;
  ros::Subscriber robot_sub_;
  ros::Subscriber amcl_sub_;
  ros::Subscriber feedback_sub_;
  ros::ServiceServer approach_srv_;
  ros::ServiceServer forget_person_srv_;
  ros::ServiceServer forget_unseen_srv_;
  ros::Timer timer_;
  ros::Timer housekeeping_;
  ros::CallbackQueue plan_queue_;
  ros::Subscriber map_sub_;
  ros::ServiceServer plan_srv_;
  std::optional<ros::AsyncSpinner> plan_spinner_;
  std::optional<Saver> saver_;
};

}  // namespace

namespace {
volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }
}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::printf(
          "usage: proxemics_node [__name:=NAME] [_parameter:=value ...]\n"
          "The social field of the tracked people (people_msgs/People on 'people') as a\n"
          "nav_msgs/OccupancyGrid ('social_grid') and RViz markers, make_plan (T-RRT), approach\n"
          "goals per trial (~approach, 'proposals'), feedback bound to its trial ('feedback'),\n"
          "and the personal memory in ~memory_file. docs/ros.md lists every topic, service and\n"
          "parameter. Exit status 2 for a bad parameter or an unusable memory file.\n");
      return 0;
    }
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
