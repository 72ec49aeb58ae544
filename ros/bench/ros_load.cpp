// The node under load (docs/ros.md, "Benchmark"), against a running master and proxemics_node
// (ros/bench/load.sh starts both): people messages of N people at R Hz, each stamped when it is
// sent, with a make_plan call every P seconds on a thread of its own; the latency of each people
// message is the time from its stamp to the arrival here of the social_grid stamped with it (the
// node stamps the grid with its data's time). A people message for which no grid arrives was
// dropped somewhere (the node's subscription queue, its grid publisher, this subscription).
// Prints the counts and the latency percentiles; exit status 1 if a check fails (p99 above the
// bound, a dropped message), 2 for a usage error.
//
//   proxemics_ros_load [--people N] [--rate HZ] [--seconds S] [--plan-period P] [--p99-ms MS]

#include <proxemics/detail/number.hpp>

#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <people_msgs/People.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Options {
  unsigned long long people = 20;
  double rate = 30.0;
  double seconds = 20.0;
  double plan_period = 1.0;
  double p99_ms = 50.0;
  double goal_x = 9.0, goal_y = 9.0;  // make_plan from (-9, -9) to here
};

const char* const usage =
    "usage: proxemics_ros_load [--people N] [--rate HZ] [--seconds S] [--plan-period P]\n"
    "                          [--p99-ms MS] [--goal X Y]\n"
    "Loads a running proxemics_node (ROS_MASTER_URI): N people (20) at HZ (30) for S seconds\n"
    "(20), make_plan every P seconds (1) on its own thread; checks that every people message\n"
    "gets its grid and that the people -> grid latency's 99th percentile is at most MS (50).\n"
    "make_plan goes from (-9, -9) to (X, Y) (9, 9); the people walk on a ring of 6 m.\n";

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << usage;
      std::exit(0);
    }
    if (i + 1 >= argc) return false;
    if (a == "--goal") {
      if (i + 2 >= argc) return false;
      const auto gx = proxemics::detail::whole_number(argv[i + 1]);
      const auto gy = proxemics::detail::whole_number(argv[i + 2]);
      if (!gx || !gy) return false;
      o.goal_x = *gx;
      o.goal_y = *gy;
      i += 2;
      continue;
    }
    const std::string v = argv[++i];
    const auto x = proxemics::detail::whole_number(v);
    if (a == "--people") {
      const auto n = proxemics::detail::whole_count(v, 1000);
      if (!n || *n == 0) return false;
      o.people = *n;
    } else if (x && *x > 0.0 && a == "--rate" && *x <= 1000.0) {
      o.rate = *x;
    } else if (x && *x > 0.0 && a == "--seconds" && *x <= 3600.0) {
      o.seconds = *x;
    } else if (x && *x > 0.0 && a == "--plan-period") {
      o.plan_period = *x;
    } else if (x && *x > 0.0 && a == "--p99-ms") {
      o.p99_ms = *x;
    } else {
      return false;
    }
  }
  return true;
}

// N people on a ring of 6 m, walking round it at 0.5 m/s: every message differs.
people_msgs::People crowd(std::size_t n, double t) {
  people_msgs::People m;
  m.header.frame_id = "map";
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * double(i) / double(n) + 0.5 * t / 6.0;
    people_msgs::Person p;
    p.name = "person" + std::to_string(i);
    p.position.x = 6.0 * std::cos(a);
    p.position.y = 6.0 * std::sin(a);
    p.velocity.x = -0.5 * std::sin(a);
    p.velocity.y = 0.5 * std::cos(a);
    p.tagnames = {"gender", "relationship"};
    p.tags = {i % 2 ? "female" : "male", i % 3 ? "0.5" : "1"};
    p.reliability = 1.0;
    m.people.push_back(p);
  }
  return m;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, std::size_t(std::ceil(q * double(v.size())) - 1));
  return v[k];
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "proxemics_ros_load", ros::init_options::AnonymousName);
  Options o;
  if (!parse(argc, argv, o)) {
    std::cerr << usage;
    return 2;
  }
  ros::NodeHandle nh;
  std::mutex mutex;
  std::map<double, double> sent;     // stamp -> nothing (the set of stamps sent)
  std::vector<double> latencies_ms;  // per people message, at its grid's arrival
  std::set<double> answered;         // stamps whose grid arrived
  const auto on_grid = [&](const nav_msgs::OccupancyGrid::ConstPtr& g) {
    const double now = ros::WallTime::now().toSec();
    const double stamp = g->header.stamp.toSec();
    const std::lock_guard<std::mutex> lock(mutex);
    if (!sent.count(stamp) || !answered.insert(stamp).second) return;  // the timer's repeats
    latencies_ms.push_back(1e3 * (now - stamp));
  };
  auto grid_sub = nh.subscribe<nav_msgs::OccupancyGrid>(
      "social_grid", 1000, on_grid, ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  auto people_pub = nh.advertise<people_msgs::People>("people", 1000);
  auto plan = nh.serviceClient<nav_msgs::GetPlan>("make_plan");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  if (!plan.waitForExistence(ros::Duration(10.0))) {
    std::cerr << "proxemics_ros_load: no make_plan service (is proxemics_node running?)\n";
    return 1;
  }
  const ros::WallTime wait_end = ros::WallTime::now() + ros::WallDuration(5.0);
  while ((people_pub.getNumSubscribers() == 0 || grid_sub.getNumPublishers() == 0) &&
         ros::WallTime::now() < wait_end)
    ros::WallDuration(0.05).sleep();

  std::atomic<bool> done{false};
  std::vector<double> plan_ms;
  std::size_t plans_solved = 0;
  std::thread planner([&] {
    while (!done) {
      nav_msgs::GetPlan srv;
      srv.request.start.header.frame_id = srv.request.goal.header.frame_id = "map";
      srv.request.start.pose.position.x = -9.0;
      srv.request.start.pose.position.y = -9.0;
      srv.request.goal.pose.position.x = o.goal_x;
      srv.request.goal.pose.position.y = o.goal_y;
      srv.request.start.pose.orientation.w = srv.request.goal.pose.orientation.w = 1.0;
      const ros::WallTime t0 = ros::WallTime::now();
      if (plan.call(srv)) {
        plan_ms.push_back(1e3 * (ros::WallTime::now() - t0).toSec());
        if (!srv.response.plan.poses.empty()) ++plans_solved;
      }
      const ros::WallTime next = t0 + ros::WallDuration(o.plan_period);
      while (!done && ros::WallTime::now() < next) ros::WallDuration(0.01).sleep();
    }
  });

  ros::WallRate rate(o.rate);
  const ros::WallTime start = ros::WallTime::now();
  std::size_t messages = 0;
  while (ros::ok() && (ros::WallTime::now() - start).toSec() < o.seconds) {
    auto m = crowd(std::size_t(o.people), (ros::WallTime::now() - start).toSec());
    const ros::WallTime now = ros::WallTime::now();
    m.header.stamp = ros::Time(now.sec, now.nsec);
    {
      const std::lock_guard<std::mutex> lock(mutex);
      sent[m.header.stamp.toSec()] = 0.0;
    }
    people_pub.publish(m);
    ++messages;
    rate.sleep();
  }
  done = true;
  planner.join();
  ros::WallDuration(1.0).sleep();  // the last grids
  spinner.stop();

  const std::lock_guard<std::mutex> lock(mutex);
  const std::size_t dropped = messages - answered.size();
  const double p50 = percentile(latencies_ms, 0.5), p99 = percentile(latencies_ms, 0.99);
  const double worst =
      latencies_ms.empty() ? NAN : *std::max_element(latencies_ms.begin(), latencies_ms.end());
  std::printf(
      "people messages: %zu of %llu people at %.0f Hz for %.0f s; grids for %zu, dropped "
      "%zu\n",
      messages, o.people, o.rate, o.seconds, answered.size(), dropped);
  std::printf("people -> grid latency: p50 %.1f ms, p99 %.1f ms, max %.1f ms\n", p50, p99, worst);
  std::printf("make_plan: %zu calls (%zu solved) during the run, p50 %.0f ms, max %.0f ms\n",
              plan_ms.size(), plans_solved, percentile(plan_ms, 0.5),
              plan_ms.empty() ? NAN : *std::max_element(plan_ms.begin(), plan_ms.end()));
  bool ok = true;
  if (dropped > 0) {
    std::fprintf(stderr, "check failed: %zu people messages got no grid\n", dropped);
    ok = false;
  }
  if (!(p99 <= o.p99_ms)) {
    std::fprintf(stderr, "check failed: p99 latency %.1f ms above %.1f ms\n", p99, o.p99_ms);
    ok = false;
  }
  return ok ? 0 : 1;
}
