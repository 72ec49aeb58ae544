// proxemics_approach: a behaviour that approaches one person with proxemics_node (docs/ros.md,
// "Approaching a person: a worked example"). It starts a trial (~approach), picks the goal of
// the side of the shorter path, asks make_plan for a path to it (a robot would send the goal to
// move_base here, whose global planner would be make_plan), and answers the trial with
// proxemics_msgs/Feedback carrying its trial number. Without a people tracker, --person X Y
// publishes the person (people_msgs/People, in map) for the run.

#include <proxemics/detail/number.hpp>

#include <nav_msgs/GetPlan.h>
#include <people_msgs/People.h>
#include <proxemics_msgs/Approach.h>
#include <proxemics_msgs/Feedback.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

namespace {

const char* const usage =
    "usage: proxemics_approach --id ID [--answer yes|no|none] [--person X Y] [--node NAME]\n"
    "Approaches person ID with proxemics_node: starts a trial (<NAME>/approach, NAME\n"
    "'proxemics'), plans to both goals (make_plan), takes the shorter path, and answers the\n"
    "trial (feedback: ACCEPTABLE 1 for yes, 0 for no; none sends nothing). --person X Y\n"
    "publishes ID standing at (X, Y) in map, for a run without a people tracker.\n";

struct Options {
  std::string id;
  std::string answer = "none";
  std::string node = "proxemics";
  std::optional<std::pair<double, double>> person;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << usage;
      std::exit(0);
    }
    if (i + 1 >= argc) return false;
    if (a == "--id") {
      o.id = argv[++i];
    } else if (a == "--answer") {
      o.answer = argv[++i];
      if (o.answer != "yes" && o.answer != "no" && o.answer != "none") return false;
    } else if (a == "--node") {
      o.node = argv[++i];
    } else if (a == "--person" && i + 2 < argc) {
      const auto x = proxemics::detail::whole_number(argv[i + 1]);
      const auto y = proxemics::detail::whole_number(argv[i + 2]);
      if (!x || !y) return false;
      o.person = std::make_pair(*x, *y);
      i += 2;
    } else {
      return false;
    }
  }
  return !o.id.empty();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "proxemics_approach", ros::init_options::AnonymousName);
  Options o;
  if (!parse(argc, argv, o)) {
    std::cerr << usage;
    return 2;
  }
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ros::Publisher people = nh.advertise<people_msgs::People>("people", 1);
  ros::WallTimer tracker;
  if (o.person) {  // a stand-in tracker: the person, 10 times a second
    tracker = nh.createWallTimer(ros::WallDuration(0.1), [&](const ros::WallTimerEvent&) {
      people_msgs::People m;
      m.header.frame_id = "map";
      m.header.stamp = ros::Time::now();
      people_msgs::Person p;
      p.name = o.id;
      p.position.x = o.person->first;
      p.position.y = o.person->second;
      p.reliability = 1.0;
      m.people.push_back(p);
      people.publish(m);
    });
    ros::WallDuration(1.0).sleep();  // connected, and the node has seen them
  }
  auto approach = nh.serviceClient<proxemics_msgs::Approach>(o.node + "/approach");
  auto plan = nh.serviceClient<nav_msgs::GetPlan>("make_plan");
  if (!approach.waitForExistence(ros::Duration(10.0)) ||
      !plan.waitForExistence(ros::Duration(10.0))) {
    std::cerr << "proxemics_approach: no proxemics_node (" << o.node << "/approach, make_plan)\n";
    return 1;
  }
  proxemics_msgs::Approach trial;
  trial.request.id = o.id;
  if (!approach.call(trial) || !trial.response.success) {
    std::cerr << "proxemics_approach: no trial for '" << o.id << "': " << trial.response.message
              << "\n";
    return 1;
  }
  const auto& p = trial.response.proposal;
  std::printf("trial %llu for '%s': means (%.2f, %.2f, %.2f), sigma_si %.3f m, robot %.2f m away\n",
              static_cast<unsigned long long>(p.trial), p.id.c_str(), p.mean_familiar,
              p.mean_acquaintance, p.mean_stranger, p.sigma_si, p.robot_distance);
  std::printf("approach distance (B_p) %.3f m, B_i %.3f m on the rays at +-%.0f deg\n",
              p.approach_distance, p.interaction_distance, p.approach_angle * 180.0 / M_PI);
  // The goal with the shorter path: make_plan from the robot (an empty start frame).
  nav_msgs::Path best;
  double best_length = 0.0;
  const char* side = "";
  for (const auto* goal : {&p.left, &p.right}) {
    nav_msgs::GetPlan srv;
    srv.request.goal = *goal;
    srv.request.tolerance = 0.0f;  // the node's ~plan_goal_tolerance
    if (!plan.call(srv) || srv.response.plan.poses.empty()) continue;
    double length = 0.0;
    for (std::size_t k = 1; k < srv.response.plan.poses.size(); ++k)
      length += std::hypot(srv.response.plan.poses[k].pose.position.x -
                               srv.response.plan.poses[k - 1].pose.position.x,
                           srv.response.plan.poses[k].pose.position.y -
                               srv.response.plan.poses[k - 1].pose.position.y);
    std::printf("%s goal (%.3f, %.3f): a path of %zu poses, %.2f m\n",
                goal == &p.left ? "left" : "right", goal->pose.position.x, goal->pose.position.y,
                srv.response.plan.poses.size(), length);
    if (best.poses.empty() || length < best_length) {
      best = srv.response.plan;
      best_length = length;
      side = goal == &p.left ? "left" : "right";
    }
  }
  if (best.poses.empty()) {
    std::cerr << "proxemics_approach: no path to either goal\n";
    return 1;
  }
  std::printf("going to the %s goal (a robot sends it to move_base here)\n", side);
  if (o.answer != "none") {
    ros::Publisher feedback = nh.advertise<proxemics_msgs::Feedback>("feedback", 1);
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(5.0);
    while (feedback.getNumSubscribers() == 0 && ros::WallTime::now() < end)
      ros::WallDuration(0.05).sleep();
    proxemics_msgs::Feedback f;
    f.id = o.id;
    f.trial = p.trial;
    f.kind = proxemics_msgs::Feedback::ACCEPTABLE;
    f.value = o.answer == "yes" ? 1.0 : 0.0;
    feedback.publish(f);
    ros::WallDuration(0.5).sleep();  // delivered before the connection closes
    std::printf("answered trial %llu: %s\n", static_cast<unsigned long long>(p.trial),
                o.answer.c_str());
  }
  return 0;
}
