// The integration test's client (run by ros/test/integration.sh against a real rosmaster and
// proxemics_node): publishes people (in the grid frame and through a tf chain of its own static
// broadcaster), checks the grid against SocialField at sample cells and the markers against the
// boundary thresholds, sends bad messages, publishes a static map, calls make_plan and checks the
// paths, approaches a person (~approach, the proposals topic, a plan to the goal that keeps out
// of every private area), sends feedback bound to its trial and refused feedback, checks the
// memory file, and lets the people time out. Exit status 0 only if every check passed; every
// failure is printed to stderr.
//
//   proxemics_ros_client first <memory_file>    checks against a node started fresh
//   proxemics_ros_client restart <memory_file>  checks against the node started again

#include <proxemics/social/boundary.hpp>
#include <proxemics/social/field.hpp>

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
#include <proxemics_ros/memory_file.hpp>
#include <proxemics_ros/planner.hpp>
#include <proxemics_ros/social_layer.hpp>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace social = proxemics::social;

int failures = 0;

void check(bool ok, const std::string& what) {
  if (ok) {
    std::cerr << "ok: " << what << "\n";
  } else {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

// Spins until `done` holds or `seconds` pass; returns done().
bool wait_for(const std::function<bool()>& done, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (done()) return true;
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

people_msgs::Person person(const std::string& name, double x, double y, double vx, double vy,
                           std::vector<std::pair<std::string, std::string>> tags = {}) {
  people_msgs::Person p;
  p.name = name;
  p.position.x = x;
  p.position.y = y;
  p.velocity.x = vx;
  p.velocity.y = vy;
  p.reliability = 1.0;
  for (auto& [k, v] : tags) {
    p.tagnames.push_back(k);
    p.tags.push_back(v);
  }
  return p;
}

// The people the test publishes: tags, a per-id parameter (bob, set by integration.sh) and the
// defaults; carol walks, so she faces where she goes.
people_msgs::People test_people() {
  people_msgs::People m;
  m.header.frame_id = "map";
  m.people.push_back(person("alice", 1.0, 0.5, 0.0, 0.0,
                            {{"gender", "female"}, {"relationship", "0.9"}, {"facing", "1.5708"}}));
  m.people.push_back(person("bob", -1.5, 1.2, 0.0, 0.0));
  m.people.push_back(person("carol", 0.5, -2.0, 0.0, -0.4, {{"gender", "m"}}));
  return m;
}

const Eigen::Vector2d robot_position(2.0, -1.0);

// What the node should compute, written out here rather than taken from the node's code: bob's
// attributes are those integration.sh sets as ~people/bob; the others' come from the tags.
// With a memory, σ_si has the means of a person's open trial, else their best-known means.
// carol is described by nobody: a stranger (r_i = 1, Eq. 7).
social::SocialField<double> expected_field(
    const proxemics::personal::PersonalMemory* memory = nullptr) {
  std::vector<social::Person<double>> people(3);
  people[0].id = "alice";
  people[0].position = {1.0, 0.5};
  people[0].facing = 1.5708;
  people[0].gender = social::Gender::female;
  people[0].relationship = 0.9;
  people[1].id = "bob";
  people[1].position = {-1.5, 1.2};
  people[1].gender = social::Gender::female;
  people[1].relationship = 0.3;
  people[2].id = "carol";
  people[2].position = {0.5, -2.0};
  people[2].velocity = {0.0, -0.4};
  people[2].facing = std::atan2(-0.4, 0.0);
  people[2].gender = social::Gender::male;
  people[2].relationship = 1.0;
  if (memory) {
    const auto spread = [memory](const social::Person<double>& p, const Eigen::Vector2d& robot) {
      const auto* trial = memory->pending(p.id);
      return memory->parameters().geometry.model.sigma_si(
          p.gender, proxemics::personal::ApproachGeometry::distance_cm(p.position, robot),
          p.relationship, trial ? trial->means : memory->best_means(p.id));
    };
    return social::SocialField<double>(people, {}, robot_position, spread);
  }
  return social::SocialField<double>(people, {}, robot_position);
}

// The largest |occupancy − expected| over sample cells (each person's cell and its row, and
// a lattice over the grid), and the cell where it occurs.
int grid_mismatch(const nav_msgs::OccupancyGrid& grid, const social::SocialField<double>& field,
                  std::string& where, int& costly) {
  const auto& info = grid.info;
  const double res = double(info.resolution);
  const long w = long(info.width);
  const long h = long(info.height);
  int worst = -1;
  costly = 0;
  const auto sample = [&](long r, long c) {
    if (r < 0 || c < 0 || r >= h || c >= w) return;
    const Eigen::Vector2d centre(info.origin.position.x + (double(c) + 0.5) * res,
                                 info.origin.position.y + (double(r) + 0.5) * res);
    const int expected = proxemics_ros::occupancy(field.cost(centre), 1.0);
    const int got = grid.data[std::size_t(r * w + c)];
    if (expected > 0) ++costly;
    if (std::abs(got - expected) > worst) {
      worst = std::abs(got - expected);
      std::ostringstream os;
      os << "cell (" << r << ", " << c << ") at (" << centre.x() << ", " << centre.y()
         << "): " << got << ", expected " << expected;
      where = os.str();
    }
  };
  for (const auto& p : field.people()) {
    const long r = long(std::floor((p.position.y() - info.origin.position.y) / res));
    const long c = long(std::floor((p.position.x() - info.origin.position.x) / res));
    for (long k = 0; k < w; ++k) sample(r, k);
    for (long k = 0; k < h; ++k) sample(k, c);
  }
  for (long r = 0; r < h; r += 7)
    for (long c = 0; c < w; c += 7) sample(r, c);
  return worst;
}

struct Listener {
  nav_msgs::OccupancyGrid grid;
  visualization_msgs::MarkerArray markers;
  unsigned grids = 0;
  unsigned marker_arrays = 0;
  void on_grid(const nav_msgs::OccupancyGrid& g) {
    grid = g;
    ++grids;
  }
  void on_markers(const visualization_msgs::MarkerArray& m) {
    markers = m;
    ++marker_arrays;
  }
};

// A 10 m × 6 m static map, origin (−5, −3), 5 cm cells: a wall at x ∈ [−0.1, 0.1] from the
// bottom up to y = 1.5, so that a path from the left to the right must go round its top.
nav_msgs::OccupancyGrid static_map() {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.resolution = 0.05f;
  m.info.width = 200;
  m.info.height = 120;
  m.info.origin.position.x = -5.0;
  m.info.origin.position.y = -3.0;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(200 * 120, 0);
  for (unsigned r = 0; r < 120; ++r)
    for (unsigned c = 0; c < 200; ++c) {
      const double x = -5.0 + (c + 0.5) * 0.05;
      const double y = -3.0 + (r + 0.5) * 0.05;
      if (std::abs(x) <= 0.1 && y <= 1.5) m.data[r * 200 + c] = 100;
    }
  return m;
}

bool occupied(const nav_msgs::OccupancyGrid& m, double x, double y) {
  const double res = double(m.info.resolution);
  const long c = long(std::floor((x - m.info.origin.position.x) / res));
  const long r = long(std::floor((y - m.info.origin.position.y) / res));
  if (c < 0 || r < 0 || c >= long(m.info.width) || r >= long(m.info.height)) return true;
  return m.data[std::size_t(r * long(m.info.width) + c)] >= 65;
}

geometry_msgs::PoseStamped pose(double x, double y, const std::string& frame = "map") {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.orientation.w = 1.0;
  return p;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

proxemics_msgs::Feedback feedback(const std::string& id, std::uint64_t trial, std::uint8_t kind,
                                  double value) {
  proxemics_msgs::Feedback f;
  f.id = id;
  f.trial = trial;
  f.kind = kind;
  f.value = value;
  return f;
}

// The memory file.
proxemics::personal::PersonalMemory load(const std::string& path) {
  try {
    return proxemics_ros::load_memory_file(path);
  } catch (const std::exception& e) {
    check(false, std::string("the memory file loads: ") + e.what());
    return proxemics::personal::PersonalMemory();
  }
}

bool call_plan(ros::ServiceClient& client, const geometry_msgs::PoseStamped& start,
               const geometry_msgs::PoseStamped& goal, double tolerance, nav_msgs::Path& plan) {
  nav_msgs::GetPlan srv;
  srv.request.start = start;
  srv.request.goal = goal;
  srv.request.tolerance = float(tolerance);
  if (!client.call(srv)) return false;
  plan = srv.response.plan;
  return true;
}

void check_grid_and_markers(Listener& l, const social::SocialField<double>& field,
                            const std::string& when) {
  std::string where;
  int mismatch = -1;
  int costly = 0;
  const bool matched = wait_for(
      [&] { return l.grids > 0 && (mismatch = grid_mismatch(l.grid, field, where, costly)) <= 1; },
      10.0);
  check(matched, when + ": the grid matches SocialField within 1 unit at the sample cells (worst " +
                     std::to_string(mismatch) + (where.empty() ? "" : ", " + where) + ")");
  check(costly >= 100, when + ": " + std::to_string(costly) +
                           " of the sample cells have a cost (at least 100 must)");
  check(l.grid.header.frame_id == "map" && l.grid.info.width == 400 && l.grid.info.height == 400 &&
            std::abs(l.grid.info.resolution - 0.05f) < 1e-7f &&
            l.grid.info.origin.position.x == -10.0,
        when + ": the grid's frame, size, resolution and origin are the parameters'");
  // Markers: DELETEALL, then B_p and B_i per person on f_i = e^-2 and e^-3 (waiting, as for the
  // grid, until the node has published the array of this field).
  const std::size_t n = field.size();
  const auto marker_error = [&] {
    if (l.markers.markers.size() != 1 + 2 * n) return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    for (std::size_t k = 1; k < l.markers.markers.size(); ++k) {
      const auto& m = l.markers.markers[k];
      const std::size_t i = std::size_t(m.id);
      const double level = m.ns == "private_area" ? std::exp(-2.0) : std::exp(-3.0);
      if (i >= n || m.points.size() < 4) return std::numeric_limits<double>::infinity();
      for (const auto& q : m.points)
        worst = std::max(worst, std::abs(field.person_cost(i, Eigen::Vector2d(q.x, q.y)) - level));
    }
    return worst;
  };
  double worst = marker_error();
  wait_for([&] { return (worst = marker_error()) < 1e-9; }, 8.0);
  check(l.markers.markers.size() == 1 + 2 * n,
        when + ": the marker array holds DELETEALL and 2 markers per person");
  check(worst < 1e-9,
        when + ": every marker vertex lies on its level set of f_i (worst |f_i - level| " +
            std::to_string(worst) + ")");
}

// Calls f at every 5 mm of every segment of `path`.
template <class F>
void along(const nav_msgs::Path& path, F&& f) {
  for (std::size_t k = 0; k + 1 < path.poses.size(); ++k) {
    const auto& a = path.poses[k].pose.position;
    const auto& b = path.poses[k + 1].pose.position;
    const int steps = int(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.005)) + 1;
    for (int s = 0; s <= steps; ++s) {
      const double t = double(s) / steps;
      f(Eigen::Vector2d(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)));
    }
  }
}

// Spins for `seconds` (timers and subscriptions are served meanwhile).
void pause(double seconds) {
  wait_for([] { return false; }, seconds);
}

// The map → odom transform of the test's static broadcaster: odom is turned a quarter turn and
// shifted by (1, 2) in the map.
const proxemics_ros::PlanarTransform odom_in_map{M_PI / 2, Eigen::Vector2d(1.0, 2.0)};

// `people` (in map) as a message in odom, stamped `stamp`: positions, velocities and facing tags
// taken back through the transform.
people_msgs::People in_odom(people_msgs::People people, const ros::Time& stamp) {
  people.header.frame_id = "odom";
  people.header.stamp = stamp;
  const proxemics_ros::PlanarTransform back{-odom_in_map.yaw, Eigen::Vector2d::Zero()};
  for (auto& p : people.people) {
    const Eigen::Vector2d q =
        back.point(Eigen::Vector2d(p.position.x, p.position.y) - odom_in_map.translation);
    const Eigen::Vector2d v = back.vector(Eigen::Vector2d(p.velocity.x, p.velocity.y));
    p.position.x = q.x();
    p.position.y = q.y();
    p.velocity.x = v.x();
    p.velocity.y = v.y();
    for (std::size_t k = 0; k < p.tagnames.size(); ++k)
      if (p.tagnames[k] == "facing") {
        std::ostringstream os;
        os.precision(17);
        os << std::stod(p.tags[k]) - odom_in_map.yaw;
        p.tags[k] = os.str();
      }
  }
  return people;
}

struct ProposalListener {
  proxemics_msgs::Proposals last;
  unsigned count = 0;
  void on(const proxemics_msgs::Proposals& p) {
    last = p;
    ++count;
  }
};

// What both runs open to the node: its grid, markers and proposals, the people and robot pose it
// reads (published again every 0.3 s while `people` is set: the node lets people time out), and
// its services (waited for).
struct NodeLink {
  Listener l;
  ProposalListener proposals;
  ros::Subscriber grid_sub, marker_sub, proposal_sub;
  ros::Publisher people_pub, robot_pub, amcl_pub;
  ros::ServiceClient plan, approach, forget_person, forget_unseen;
  std::optional<people_msgs::People> people;  // republished while set
  bool robot_by_amcl;                         // the robot's pose as amcl's, in odom
  Eigen::Vector2d robot = robot_position;     // in map
  ros::WallTimer republish;

  NodeLink(ros::NodeHandle& nh, const std::string& which, bool amcl)
      : grid_sub(nh.subscribe("social_grid", 1, &Listener::on_grid, &l)),
        marker_sub(nh.subscribe("social_markers", 1, &Listener::on_markers, &l)),
        proposal_sub(nh.subscribe("proposals", 1, &ProposalListener::on, &proposals)),
        people_pub(nh.advertise<people_msgs::People>("people", 10)),
        robot_pub(nh.advertise<geometry_msgs::PoseStamped>("robot_pose", 1, true)),
        amcl_pub(nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("amcl_pose", 1, true)),
        plan(nh.serviceClient<nav_msgs::GetPlan>("make_plan")),
        approach(nh.serviceClient<proxemics_msgs::Approach>("proxemics/approach")),
        forget_person(nh.serviceClient<proxemics_msgs::ForgetPerson>("proxemics/forget_person")),
        forget_unseen(nh.serviceClient<proxemics_msgs::ForgetUnseen>("proxemics/forget_unseen")),
        robot_by_amcl(amcl) {
    check(plan.waitForExistence(ros::Duration(10.0)), which + " serves make_plan");
    check(approach.waitForExistence(ros::Duration(5.0)), which + " serves ~approach");
    republish =
        nh.createWallTimer(ros::WallDuration(0.3), [this](const ros::WallTimerEvent&) { send(); });
  }
  NodeLink(const NodeLink&) = delete;  // the subscriptions hold &l
  NodeLink& operator=(const NodeLink&) = delete;

  void send() {
    if (!people) return;
    if (robot_by_amcl) {
      geometry_msgs::PoseWithCovarianceStamped p;
      p.header.frame_id = "odom";
      const proxemics_ros::PlanarTransform back{-odom_in_map.yaw, Eigen::Vector2d::Zero()};
      const Eigen::Vector2d q = back.point(robot - odom_in_map.translation);
      p.pose.pose.position.x = q.x();
      p.pose.pose.position.y = q.y();
      p.pose.pose.orientation.w = 1.0;
      amcl_pub.publish(p);
    } else {
      robot_pub.publish(pose(robot.x(), robot.y()));
    }
    people_pub.publish(*people);
  }

  // Publishes `message` (and again every 0.3 s) until the grid and markers are those of `field`.
  void people_in(const people_msgs::People& message, const social::SocialField<double>& field,
                 const std::string& when) {
    people = message;
    send();
    check_grid_and_markers(l, field, when);
  }

  // ~approach for `id`; the response (success false if the call failed).
  proxemics_msgs::Approach::Response approach_to(const std::string& id, bool new_trial = false) {
    proxemics_msgs::Approach srv;
    srv.request.id = id;
    srv.request.new_trial = new_trial;
    if (!approach.call(srv)) {
      check(false, "the ~approach call for '" + id + "' goes through");
      return {};
    }
    return srv.response;
  }
};

// The proposal's σ_si, poses and B_i against the model, written out here: σ_si of the trial's
// means at the robot's distance (Eq. 5-9); both goals on B_p of that person alone, on the rays at
// ±45° from their facing; B_i farther out on the same ray.
void check_proposal(const proxemics_msgs::Proposal& m, const social::Person<double>& p,
                    const std::string& when, const Eigen::Vector2d& robot = robot_position) {
  const proxemics::personal::MemoryParameters mp;
  const social::RelationshipMeans<double> means{m.mean_familiar, m.mean_acquaintance,
                                                m.mean_stranger};
  const double distance = (p.position - robot).norm();
  check(std::abs(m.robot_distance - distance) < 1e-6,
        when + ": the robot's distance is that of its pose through tf (" +
            std::to_string(m.robot_distance) + " m, expected " + std::to_string(distance) + ")");
  const double sigma =
      mp.geometry.model.sigma_si(p.gender, 100.0 * distance, p.relationship, means);
  check(std::abs(m.sigma_si - sigma) < 1e-9, when + ": sigma_si " + std::to_string(m.sigma_si) +
                                                 " m is the model's with the trial's means (" +
                                                 std::to_string(sigma) + ")");
  social::Person<double> alone = p;
  const social::SocialField<double> f({alone}, {}, robot,
                                      social::FixedLateralSpread<double>{m.sigma_si});
  for (const auto* goal : {&m.left, &m.right}) {
    const Eigen::Vector2d at(goal->pose.position.x, goal->pose.position.y);
    check(std::abs(f.person_cost(0, at) - std::exp(-2.0)) < 1e-9 &&
              std::abs((at - p.position).norm() - m.approach_distance) < 1e-9,
          when + ": a goal lies on B_p at the approach distance " +
              std::to_string(m.approach_distance) + " m");
  }
  const double ray = p.facing + m.approach_angle;
  const Eigen::Vector2d bi =
      p.position + m.interaction_distance * Eigen::Vector2d(std::cos(ray), std::sin(ray));
  check(m.interaction_distance > m.approach_distance &&
            std::abs(f.person_cost(0, bi) - std::exp(-3.0)) < 1e-9,
        when + ": B_i on the same ray lies beyond B_p (" + std::to_string(m.interaction_distance) +
            " m)");
  check(std::abs(m.approach_angle - M_PI / 4) < 1e-12, when + ": the approach rays are at 45°");
}

social::Person<double> person_of(const social::SocialField<double>& field, const std::string& id) {
  for (const auto& p : field.people())
    if (p.id == id) return p;
  check(false, "the expected field holds '" + id + "'");
  return {};
}

// Every 5 mm of `path`: free in `map` and outside every private area (f_j < e^-2 for each j,
// within 1e-9 at the goal, which lies on alice's B_p).
void check_path_clear(const nav_msgs::Path& path, const nav_msgs::OccupancyGrid& map,
                      const social::SocialField<double>& field, const std::string& when) {
  bool free = true;
  double worst = 0.0;  // the largest f_j - e^-2 met
  along(path, [&](const Eigen::Vector2d& q) {
    free = free && !occupied(map, q.x(), q.y());
    for (std::size_t j = 0; j < field.size(); ++j)
      worst = std::max(worst, field.person_cost(j, q) - std::exp(-2.0));
  });
  check(free, when + ": every segment is free in the static map (every 5 mm)");
  check(worst <= 1e-9, when + ": the path keeps out of every private area (f_j - e^-2 at most " +
                           std::to_string(worst) + ")");
}

int run_first(ros::NodeHandle& nh, const std::string& memory_file) {
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped odom;
  odom.header.frame_id = "map";
  odom.header.stamp = ros::Time::now();
  odom.child_frame_id = "odom";
  odom.transform.translation.x = odom_in_map.translation.x();
  odom.transform.translation.y = odom_in_map.translation.y();
  odom.transform.rotation.z = std::sin(odom_in_map.yaw / 2);
  odom.transform.rotation.w = std::cos(odom_in_map.yaw / 2);
  broadcaster.sendTransform(odom);

  NodeLink node(nh, "the node", true);
  Listener& l = node.l;
  ros::Publisher& people_pub = node.people_pub;
  ros::ServiceClient& plan = node.plan;
  auto map_pub = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  check(wait_for(
            [&] {
              return people_pub.getNumSubscribers() > 0 && node.amcl_pub.getNumSubscribers() > 0;
            },
            5.0),
        "the node subscribes to people and amcl_pose");

  check(std::string(ros::message_traits::md5sum<people_msgs::People>()) ==
            "18722f4b8db20cc2369740732357847b",
        "people_msgs/People has the people trackers' MD5 sum");

  const auto good = test_people();
  const auto field = expected_field();
  node.people_in(good, field, "people in (the robot's pose from amcl_pose in odom, through tf)");

  // Strangers by default: carol, undescribed, has the private area of a stranger (r_i = 1) ...
  auto tagged = good;
  tagged.people[2].tagnames.push_back("relationship");
  tagged.people[2].tags.push_back("1");
  node.people_in(tagged, field, "carol tagged a stranger (relationship 1)");
  // ... and not a familiar person's (r_i = 0): the same check tells the two apart.
  tagged.people[2].tags.back() = "0";
  node.people = tagged;
  std::string where;
  int costly = 0;
  check(wait_for([&] { return grid_mismatch(l.grid, field, where, costly) > 1; }, 5.0),
        "carol tagged familiar (relationship 0) gets another grid than undescribed carol");

  // Through tf: the same people in odom, stamped: the same grid, stamped with their time.
  const ros::Time stamp = ros::Time::now();
  node.people_in(in_odom(good, stamp), field, "people in odom (the test's static transform)");
  check(l.grid.header.stamp == stamp, "the grid is stamped with the people message's time");
  node.people_in(good, field, "people in map again");

  // Bad messages: each is dropped with a reason (integration.sh reads the node's log), and the
  // grid stays that of the good people.
  auto bad = good;
  bad.people[1].position.x = std::numeric_limits<double>::quiet_NaN();
  people_pub.publish(bad);
  bad = good;
  bad.people[0].tags[0] = "robot";
  people_pub.publish(bad);
  bad = good;
  bad.header.frame_id = "nowhere";
  people_pub.publish(bad);
  bad = good;
  bad.people[0].tags[1] = "1.5";
  people_pub.publish(bad);
  const unsigned before = l.grids;
  wait_for([&] { return l.grids >= before + 2; }, 3.0);
  check(plan.exists(), "the node still runs after the bad messages");
  check_grid_and_markers(l, field, "after bad messages");

  // Static map and GetPlan.
  const auto map = static_map();
  map_pub.publish(map);
  nav_msgs::Path path;
  // The map arrives asynchronously: a goal inside the wall is valid until it does.
  const bool map_in_use = wait_for(
      [&] {
        return call_plan(plan, pose(-4.0, -2.0), pose(0.0, -1.0), 0.0, path) && path.poses.empty();
      },
      10.0);
  check(map_in_use, "a goal inside the wall of the static map gets an empty plan");
  const bool answered = call_plan(plan, pose(-4.0, -2.0), pose(4.0, -2.0), 0.2, path);
  check(answered && !path.poses.empty(), "make_plan round the wall answers a path (" +
                                             std::to_string(path.poses.size()) + " poses)");
  if (answered && !path.poses.empty()) {
    const auto& first = path.poses.front().pose.position;
    const auto& last = path.poses.back().pose.position;
    check(path.header.frame_id == "map", "the path is in the map frame");
    check(std::hypot(first.x + 4.0, first.y + 2.0) < 1e-9, "the path starts at the start");
    check(std::hypot(last.x - 4.0, last.y + 2.0) <= 0.2, "the path ends within the goal tolerance");
    bool free = true;
    double highest = -10.0;
    along(path, [&](const Eigen::Vector2d& q) {
      free = free && !occupied(map, q.x(), q.y());
      highest = std::max(highest, q.y());
    });
    check(free, "every segment of the path is free in the static map (checked every 5 mm)");
    check(highest > 1.5, "the path goes round the top of the wall");
  }
  check(call_plan(plan, pose(-4.0, -2.0), pose(9.0, 0.0), 0.0, path) && path.poses.empty(),
        "a goal outside the map gets an empty plan");
  check(call_plan(plan, pose(-4.0, -2.0), pose(std::numeric_limits<double>::quiet_NaN(), 0.0), 0.0,
                  path) &&
            path.poses.empty(),
        "a NaN goal gets an empty plan");
  check(call_plan(plan, pose(-4.0, -2.0), pose(4.0, -2.0, "nowhere"), 0.0, path) &&
            path.poses.empty(),
        "a goal in a frame tf does not know gets an empty plan");
  // (-4, -1) in odom is (2, -2) in map.
  check(call_plan(plan, pose(-4.0, -2.0), pose(-4.0, -1.0, "odom"), 0.05, path) &&
            !path.poses.empty() &&
            std::hypot(path.poses.back().pose.position.x - 2.0,
                       path.poses.back().pose.position.y + 2.0) <= 0.05 &&
            path.header.frame_id == "map",
        "a goal in odom is planned to, through tf, in map");

  // Approaching alice: a trial, its goals, the proposals topic, a plan to a goal.
  check(!node.approach_to("zoe").success, "~approach refuses a person who is not tracked");
  const auto alice = person_of(field, "alice");
  auto trial = node.approach_to("alice");
  check(trial.success, "~approach starts a trial for alice (" + trial.message + ")");
  check(trial.proposal.mean_familiar == 0.0 && trial.proposal.mean_acquaintance == 0.5 &&
            trial.proposal.mean_stranger == 1.0,
        "her first trial has the initial means (0, 0.5, 1)");
  check_proposal(trial.proposal, alice, "alice's first trial");
  check(node.approach_to("alice").proposal.trial == trial.proposal.trial,
        "~approach again continues the open trial (the same trial number)");
  check(wait_for(
            [&] {
              return node.proposals.count > 0 && node.proposals.last.proposals.size() == 1 &&
                     node.proposals.last.proposals[0].id == "alice" &&
                     node.proposals.last.proposals[0].trial == trial.proposal.trial;
            },
            5.0),
        "the proposals topic holds alice's trial");
  // Within the trial, the robot moves 4 m away: the same trial and means, re-evaluated there
  // (σ_si depends on the robot's distance, Eq. 6).
  node.robot = alice.position + Eigen::Vector2d(0.0, 4.0);
  node.send();
  check(wait_for(
            [&] {
              const auto& ps = node.proposals.last.proposals;
              return ps.size() == 1 && std::abs(ps[0].robot_distance - 4.0) < 1e-6;
            },
            5.0),
        "the trial is re-evaluated at the robot's new distance (4 m)");
  if (node.proposals.last.proposals.size() == 1) {
    const auto& far = node.proposals.last.proposals[0];
    check(far.trial == trial.proposal.trial && far.mean_familiar == trial.proposal.mean_familiar &&
              far.mean_acquaintance == trial.proposal.mean_acquaintance &&
              far.mean_stranger == trial.proposal.mean_stranger,
          "the re-evaluated trial keeps its number and its means");
    check(std::abs(far.approach_distance - trial.proposal.approach_distance) > 0.01,
          "the approach distance changes with the robot's distance (" +
              std::to_string(trial.proposal.approach_distance) + " m at 1.8 m, " +
              std::to_string(far.approach_distance) + " m at 4 m)");
    check_proposal(far, alice, "alice's trial seen from 4 m", node.robot);
  }
  node.robot = robot_position;
  node.send();
  check(wait_for(
            [&] {
              const auto& ps = node.proposals.last.proposals;
              return ps.size() == 1 && std::abs(ps[0].robot_distance -
                                                (alice.position - robot_position).norm()) < 1e-6;
            },
            5.0),
        "back at its first position, the trial is evaluated there again");
  // The grid keeps the expected field: alice's trial means are her best-known ones (initial).
  check_grid_and_markers(l, field, "during alice's first trial");
  const auto& goal = trial.proposal.right;
  const bool reached = call_plan(plan, geometry_msgs::PoseStamped(), goal, 0.05, path);
  check(reached && !path.poses.empty(),
        "make_plan from the robot to alice's right-hand goal answers a path (" +
            std::to_string(path.poses.size()) + " poses)");
  if (reached && !path.poses.empty()) {
    const auto& end = path.poses.back().pose.position;
    check(std::hypot(end.x - goal.pose.position.x, end.y - goal.pose.position.y) <= 0.05,
          "the path ends at the goal");
    check_path_clear(path, map, field, "the path to alice's goal");
  }

  // Feedback bound to its trial. Refused: an unknown person, another trial, a bad kind or value
  // (integration.sh reads the reasons in the log); the file stays as it was.
  auto feedback_pub = nh.advertise<proxemics_msgs::Feedback>("feedback", 10);
  check(wait_for([&] { return feedback_pub.getNumSubscribers() > 0; }, 5.0),
        "the node subscribes to feedback");
  check(wait_for([&] { return !file_text(memory_file).empty(); }, 5.0),
        "the node saved the memory file after the trial started");
  const std::uint64_t t0 = trial.proposal.trial;
  std::string saved = file_text(memory_file);
  feedback_pub.publish(feedback("zoe", 0, proxemics_msgs::Feedback::REWARD, 1.0));
  feedback_pub.publish(feedback("alice", t0 + 1, proxemics_msgs::Feedback::REWARD, 1.0));
  feedback_pub.publish(feedback("bob", 0, proxemics_msgs::Feedback::REWARD, 1.0));
  feedback_pub.publish(feedback("alice", t0, 7, 1.0));
  feedback_pub.publish(feedback("alice", t0, proxemics_msgs::Feedback::REWARD,
                                std::numeric_limits<double>::quiet_NaN()));
  feedback_pub.publish(feedback("alice", t0, proxemics_msgs::Feedback::ACCEPTABLE, 0.5));
  pause(0.6);  // longer than the node's save delay (0.2 s, integration.sh)
  check(file_text(memory_file) == saved, "refused feedback leaves the memory file as it was");
  // alice says yes, then no three times, each to a trial of its own.
  const std::vector<double> answers{1.0, 0.0, 0.0, 0.0};
  bool moved = false;
  std::uint64_t last_trial = 0;
  for (std::size_t k = 0; k < answers.size(); ++k) {
    if (k > 0) trial = node.approach_to("alice");
    check(trial.success && (k == 0 || trial.proposal.trial > last_trial),
          "trial " + std::to_string(k + 1) + " has a new, larger trial number (" +
              std::to_string(trial.proposal.trial) + ")");
    last_trial = trial.proposal.trial;
    if (k > 0) {  // the grid: alice with this trial's means, bob and carol their best-known
      proxemics::personal::PersonalMemory during;
      wait_for(
          [&] {
            during = load(memory_file);
            return during.pending("alice") && during.pending("alice")->trial == last_trial;
          },
          5.0);
      const auto best = during.best_means("alice");
      const bool differs = !(best.familiar == trial.proposal.mean_familiar &&
                             best.acquaintance == trial.proposal.mean_acquaintance &&
                             best.stranger == trial.proposal.mean_stranger);
      check_grid_and_markers(l, expected_field(&during),
                             "during trial " + std::to_string(k + 1) +
                                 (differs ? " (its means are not alice's best-known)" : ""));
    }
    moved =
        moved || !(trial.proposal.mean_familiar == 0.0 && trial.proposal.mean_acquaintance == 0.5 &&
                   trial.proposal.mean_stranger == 1.0);
    const std::string previous = file_text(memory_file);
    const auto answer =
        feedback("alice", last_trial, proxemics_msgs::Feedback::ACCEPTABLE, answers[k]);
    feedback_pub.publish(answer);
    check(wait_for([&] { return file_text(memory_file) != previous; }, 5.0),
          "the memory file changes after the answer to trial " + std::to_string(k + 1));
    check(wait_for([&] { return node.proposals.last.proposals.empty(); }, 5.0),
          "the answered trial leaves the proposals topic");
    if (k == 0) {  // the same message again: the trial was answered, nothing changes
      saved = file_text(memory_file);
      feedback_pub.publish(answer);
      pause(0.6);
      check(file_text(memory_file) == saved, "a repeated answer leaves the memory file as it was");
    }
    if (k + 1 == answers.size())  // for the restarted node, latched: a replayed message
      std::ofstream(memory_file + ".last_feedback") << answer.trial << " " << answers[k] << "\n";
  }
  check(moved, "alice's trials moved her means from the initial (0, 0.5, 1)");
  pause(0.6);
  auto memory = load(memory_file);
  check(memory.size() == 1 && memory.contains("alice"),
        "the memory holds alice, the one person approached (bystanders are not tried)");
  check(memory.person("alice").trials == answers.size(),
        "alice's record counts " + std::to_string(answers.size()) + " answers");
  check(memory.pending("alice") == nullptr, "alice has no open trial");
  check_grid_and_markers(l, expected_field(&memory), "after feedback (best-known means)");

  // The tracker stops: the people leave the grid after ~person_timeout.
  node.people.reset();
  check(wait_for(
            [&] {
              return l.markers.markers.size() == 1 &&
                     std::all_of(l.grid.data.begin(), l.grid.data.end(),
                                 [](std::int8_t v) { return v == 0; });
            },
            10.0),
        "people not seen for ~person_timeout leave the grid and the markers");
  return failures == 0 ? 0 : 1;
}

int run_restart(ros::NodeHandle& nh, const std::string& memory_file) {
  NodeLink node(nh, "the restarted node", false);
  // The first run's last answer, latched, as a tracker-side recorder might replay it: the
  // restarted node must refuse it (its trial was answered).
  std::uint64_t answered = 0;
  double value = 0.0;
  std::ifstream(memory_file + ".last_feedback") >> answered >> value;
  auto replay = nh.advertise<proxemics_msgs::Feedback>("feedback", 10, true);
  const auto memory = load(memory_file);
  const std::string before_replay = file_text(memory_file);
  replay.publish(feedback("alice", answered, proxemics_msgs::Feedback::ACCEPTABLE, value));
  check(wait_for([&] { return replay.getNumSubscribers() > 0; }, 5.0),
        "the restarted node subscribes to feedback");
  check(memory.size() == 1 && memory.person("alice").trials == 4,
        "the memory file holds the first run's people and answers");
  node.people_in(test_people(), expected_field(&memory), "restarted, memory loaded");
  pause(1.5);  // longer than the save delay of the launch file (1 s)
  check(file_text(memory_file) == before_replay,
        "the replayed (latched) answer leaves the memory file as it was");
  // Learning goes on from the loaded record.
  const auto trial = node.approach_to("alice");
  check(trial.success && trial.proposal.trial > answered,
        "a new trial for alice has a larger number than the answered ones (" +
            std::to_string(trial.proposal.trial) + " > " + std::to_string(answered) + ")");
  const std::string before = file_text(memory_file);
  auto feedback_pub = nh.advertise<proxemics_msgs::Feedback>("feedback", 10);
  check(wait_for([&] { return feedback_pub.getNumSubscribers() > 0; }, 5.0),
        "the feedback publisher is connected");
  feedback_pub.publish(
      feedback("alice", trial.proposal.trial, proxemics_msgs::Feedback::REACTED_DISTANCE, 0.6));
  check(wait_for([&] { return load(memory_file).person("alice").trials == 5; }, 5.0),
        "alice's answers go on from the loaded 4 to 5");
  check(file_text(memory_file) != before, "the memory file changed");

  // Forgetting: bob is approached (so the memory knows him), then alice is erased.
  check(node.approach_to("bob").success, "~approach starts a trial for bob");
  check(wait_for([&] { return load(memory_file).contains("bob"); }, 5.0),
        "the memory file holds bob");
  proxemics_msgs::ForgetUnseen unseen;
  unseen.request.seconds = 3600.0;
  check(node.forget_unseen.call(unseen) && unseen.response.forgotten == 0,
        "~forget_unseen of an hour erases nobody seen in this run");
  proxemics_msgs::ForgetPerson zoe;
  zoe.request.id = "zoe";
  check(node.forget_person.call(zoe) && !zoe.response.forgotten,
        "~forget_person of someone unknown says so");
  proxemics_msgs::ForgetPerson forget_alice;
  forget_alice.request.id = "alice";
  check(node.forget_person.call(forget_alice) && forget_alice.response.forgotten,
        "~forget_person erases alice");
  check(wait_for(
            [&] {
              const auto m = load(memory_file);
              return !m.contains("alice") && m.contains("bob");
            },
            5.0),
        "alice is gone from the memory file, bob is kept");
  pause(0.2);  // bob was last seen at least this long ago
  unseen.request.seconds = 0.1;
  const bool called = node.forget_unseen.call(unseen);
  check(called && unseen.response.forgotten == 1,
        "~forget_unseen of 0.1 s erases bob, last seen before that (" +
            std::to_string(unseen.response.forgotten) + " erased)");
  check(wait_for([&] { return load(memory_file).size() == 0; }, 5.0), "the memory file is empty");
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "proxemics_test_client", ros::init_options::AnonymousName);
  if (argc != 3 || (std::string(argv[1]) != "first" && std::string(argv[1]) != "restart")) {
    std::cerr << "usage: proxemics_ros_client first|restart <memory_file>\n";
    return 2;
  }
  ros::NodeHandle nh;
  const int status =
      std::string(argv[1]) == "first" ? run_first(nh, argv[2]) : run_restart(nh, argv[2]);
  std::cerr << (status == 0 ? "all checks passed\n"
                            : std::to_string(failures) + " check(s) failed\n");
  return status;
}
