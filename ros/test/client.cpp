// The integration test's client (run by ros/test/integration.sh against a real rosmaster and
// proxemics_node): publishes people, checks the grid against SocialField at sample cells and the
// markers against the boundary thresholds, sends bad messages, publishes a static map, calls
// make_plan and checks the paths, sends feedback and checks the memory file. Exit status 0 only
// if every check passed; every failure is printed to stderr.
//
//   proxemics_ros_client first <memory_file>    checks against a node started fresh
//   proxemics_ros_client restart <memory_file>  checks against the node started again

#include <proxemics/social/boundary.hpp>
#include <proxemics/social/field.hpp>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <people_msgs/People.h>
#include <proxemics_msgs/Feedback.h>
#include <proxemics_ros/memory_file.hpp>
#include <proxemics_ros/planner.hpp>
#include <proxemics_ros/social_layer.hpp>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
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
// With a memory, σ_si is the memory's (the means of each person's pending proposal).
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
  people[2].relationship = 0.0;
  if (memory)
    return social::SocialField<double>(people, {}, robot_position, memory->lateral_spread());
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

proxemics_msgs::Feedback feedback(const std::string& id, std::uint8_t kind, double value) {
  proxemics_msgs::Feedback f;
  f.id = id;
  f.kind = kind;
  f.value = value;
  return f;
}

// The memory file as the node's parameters read it (the field's defaults).
proxemics::personal::PersonalMemory load(const std::string& path) {
  proxemics::personal::MemoryParameters mp;
  try {
    return proxemics_ros::load_memory_file(path, mp);
  } catch (const std::exception& e) {
    check(false, std::string("the memory file loads: ") + e.what());
    return proxemics::personal::PersonalMemory(mp);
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

// What both runs open to the node: its grid and markers, the people and robot pose it reads, and
// make_plan (waited for).
struct NodeLink {
  Listener l;
  ros::Subscriber grid_sub, marker_sub;
  ros::Publisher people_pub, robot_pub;
  ros::ServiceClient plan;

  NodeLink(ros::NodeHandle& nh, const std::string& which)
      : grid_sub(nh.subscribe("social_grid", 1, &Listener::on_grid, &l)),
        marker_sub(nh.subscribe("social_markers", 1, &Listener::on_markers, &l)),
        people_pub(nh.advertise<people_msgs::People>("people", 10)),
        robot_pub(nh.advertise<geometry_msgs::PoseStamped>("robot_pose", 1, true)),
        plan(nh.serviceClient<nav_msgs::GetPlan>("make_plan")) {
    check(plan.waitForExistence(ros::Duration(10.0)), which + " serves make_plan");
  }
  NodeLink(const NodeLink&) = delete;  // the subscriptions hold &l
  NodeLink& operator=(const NodeLink&) = delete;

  // Publishes the robot's pose and `people` (again every 0.3 s: the first messages may go before
  // the connection is up) until the grid and markers are those of `field`.
  void people_in(ros::NodeHandle& nh, const people_msgs::People& people,
                 const social::SocialField<double>& field, const std::string& when) {
    robot_pub.publish(pose(robot_position.x(), robot_position.y()));
    const auto again = [&](const ros::WallTimerEvent&) { people_pub.publish(people); };
    ros::WallTimer republish = nh.createWallTimer(ros::WallDuration(0.3), again);
    people_pub.publish(people);
    check_grid_and_markers(l, field, when);
    republish.stop();
  }
};

int run_first(ros::NodeHandle& nh, const std::string& memory_file) {
  NodeLink node(nh, "the node");
  Listener& l = node.l;
  ros::Publisher& people_pub = node.people_pub;
  ros::Publisher& robot_pub = node.robot_pub;
  ros::ServiceClient& plan = node.plan;
  auto map_pub = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  check(wait_for(
            [&] { return people_pub.getNumSubscribers() > 0 && robot_pub.getNumSubscribers() > 0; },
            5.0),
        "the node subscribes to people and robot_pose");

  check(std::string(ros::message_traits::md5sum<people_msgs::People>()) ==
            "18722f4b8db20cc2369740732357847b",
        "people_msgs/People has the people trackers' MD5 sum");

  const auto good = test_people();
  const auto field = expected_field();
  node.people_in(nh, good, field, "people in");

  // Bad messages: each is dropped with a reason (integration.sh reads the node's log), and the
  // grid stays that of the good people.
  auto bad = good;
  bad.people[1].position.x = std::numeric_limits<double>::quiet_NaN();
  people_pub.publish(bad);
  bad = good;
  bad.people[0].tags[0] = "robot";
  people_pub.publish(bad);
  bad = good;
  bad.header.frame_id = "odom";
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
    for (std::size_t k = 0; k + 1 < path.poses.size(); ++k) {
      const auto& a = path.poses[k].pose.position;
      const auto& b = path.poses[k + 1].pose.position;
      const int steps = int(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.005)) + 1;
      for (int s = 0; s <= steps; ++s) {
        const double t = double(s) / steps;
        free = free && !occupied(map, a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
      }
      highest = std::max(highest, a.y);
    }
    check(free, "every segment of the path is free in the static map (checked every 5 mm)");
    check(highest > 1.5, "the path goes round the top of the wall");
  }
  check(call_plan(plan, pose(-4.0, -2.0), pose(9.0, 0.0), 0.0, path) && path.poses.empty(),
        "a goal outside the map gets an empty plan");
  check(call_plan(plan, pose(-4.0, -2.0), pose(std::numeric_limits<double>::quiet_NaN(), 0.0), 0.0,
                  path) &&
            path.poses.empty(),
        "a NaN goal gets an empty plan");
  check(call_plan(plan, pose(-4.0, -2.0), pose(4.0, -2.0, "odom"), 0.0, path) && path.poses.empty(),
        "a goal in another frame gets an empty plan");

  // The personal memory: each person got a proposal at first sight, and the node saved them.
  check(wait_for([&] { return !file_text(memory_file).empty(); }, 3.0),
        "the node saved the memory file");
  auto memory = load(memory_file);
  check(memory.size() == 3 && memory.pending("alice") && memory.pending("bob") &&
            memory.pending("carol"),
        "the memory file holds alice, bob and carol with a pending proposal each");
  auto feedback_pub = nh.advertise<proxemics_msgs::Feedback>("feedback", 10);
  check(wait_for([&] { return feedback_pub.getNumSubscribers() > 0; }, 5.0),
        "the node subscribes to feedback");
  // Bad feedback is dropped (integration.sh reads the reasons in the log): the file stays.
  const std::string saved = file_text(memory_file);
  feedback_pub.publish(feedback("zoe", proxemics_msgs::Feedback::REWARD, 1.0));
  feedback_pub.publish(feedback("alice", 7, 1.0));
  feedback_pub.publish(feedback("alice", proxemics_msgs::Feedback::REWARD,
                                std::numeric_limits<double>::quiet_NaN()));
  feedback_pub.publish(feedback("alice", proxemics_msgs::Feedback::ACCEPTABLE, 0.5));
  ros::WallDuration(0.5).sleep();
  check(file_text(memory_file) == saved, "bad feedback leaves the memory file as it was");
  // alice says yes, then no three times: the first answer sets ρ, the next ones move her means.
  const std::vector<double> answers{1.0, 0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < answers.size(); ++k) {
    const std::string previous = file_text(memory_file);
    feedback_pub.publish(feedback("alice", proxemics_msgs::Feedback::ACCEPTABLE, answers[k]));
    check(wait_for([&] { return file_text(memory_file) != previous; }, 5.0),
          "the memory file changes after feedback " + std::to_string(k + 1));
  }
  memory = load(memory_file);
  check(memory.person("alice").trials == answers.size(),
        "alice's record counts " + std::to_string(answers.size()) + " answers");
  check(memory.pending("alice") != nullptr, "alice has a new pending proposal");
  const auto m = memory.means("alice");
  check(!(m.familiar == 0.0 && m.acquaintance == 0.5 && m.stranger == 1.0),
        "alice's means moved from the initial (0, 0.5, 1) (so that the restart check can tell)");
  check_grid_and_markers(l, expected_field(&memory), "after feedback");
  return failures == 0 ? 0 : 1;
}

int run_restart(ros::NodeHandle& nh, const std::string& memory_file) {
  NodeLink node(nh, "the restarted node");
  auto feedback_pub = nh.advertise<proxemics_msgs::Feedback>("feedback", 10);
  // The memory as the first node left it (saved at its shutdown).
  const auto memory = load(memory_file);
  check(memory.size() == 3 && memory.person("alice").trials == 4,
        "the memory file holds the first run's people and answers");
  node.people_in(nh, test_people(), expected_field(&memory), "restarted, memory loaded");
  // Learning goes on from the loaded record.
  check(wait_for([&] { return feedback_pub.getNumSubscribers() > 0; }, 5.0),
        "the restarted node subscribes to feedback");
  const std::string before = file_text(memory_file);
  feedback_pub.publish(feedback("alice", proxemics_msgs::Feedback::REACTED_DISTANCE, 0.6));
  check(wait_for([&] { return file_text(memory_file) != before; }, 5.0),
        "the memory file changes after feedback");
  check(load(memory_file).person("alice").trials == 5,
        "alice's answers go on from the loaded 4 to 5");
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
