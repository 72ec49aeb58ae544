// The node's work without the transport (docs/ros.md, "Benchmark"): a people_msgs/People
// message in -> the nav_msgs/OccupancyGrid out (validated, field built with the memory's σ_si,
// rasterized, mapped to 0-100, serialized as roscpp sends it), 10 people on the default
// 400 x 400 grid; the same with the B_p / B_i markers; and make_plan in the paper's 5-person room
// with its walls as a static map. Checks go to stderr, stdout is Google Benchmark's.

#include <proxemics/io/scenario_json.hpp>
#include <proxemics/personal/memory.hpp>

#include <benchmark/benchmark.h>
#include <nav_msgs/OccupancyGrid.h>
#include <people_msgs/People.h>
#include <proxemics_ros/memory_file.hpp>
#include <proxemics_ros/planner.hpp>
#include <proxemics_ros/social_layer.hpp>
#include <ros/serialization.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

namespace social = proxemics::social;

// 10 people spread over the grid, every third walking, with gender and relationship tags.
people_msgs::People ten_people(double shift) {
  people_msgs::People m;
  m.header.frame_id = "map";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-8.0, 8.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 10; ++i) {
    people_msgs::Person p;
    p.name = "person" + std::to_string(i);
    p.position.x = pos(rng) + shift;
    p.position.y = pos(rng);
    if (i % 3 == 0) p.velocity.x = 0.8;
    p.tagnames = {"gender", "relationship", "facing"};
    p.tags = {i % 2 ? "female" : "male", std::to_string(unit(rng)),
              std::to_string(6.28 * unit(rng))};
    p.reliability = 1.0;
    m.people.push_back(p);
  }
  return m;
}

// A memory with an open trial for every person: the node's most costly case (every σ_si from a
// trial's means; bystanders read best-known means, which the node caches per person).
proxemics::personal::PersonalMemory memory_for(proxemics_ros::SocialLayer& layer) {
  proxemics::personal::PersonalMemory memory;
  for (const auto& p : layer.people())
    memory.propose(proxemics_ros::observation_of(p), layer.robot());
  return memory;
}

void fail(const std::string& what) {
  std::fprintf(stderr, "check failed: %s\n", what.c_str());
  std::exit(1);
}

// Two messages that differ (people move by 1 cm), so every iteration builds a new field.
void people_to_grid(benchmark::State& state, bool markers) {
  proxemics_ros::SocialLayer layer{proxemics_ros::LayerParameters{}};
  const people_msgs::People a = ten_people(0.0);
  const people_msgs::People b = ten_people(0.01);
  if (!layer.set_people(a).empty()) fail("the benchmark's people are valid");
  const auto memory = memory_for(layer);
  layer.set_lateral_spread(memory.lateral_spread());
  nav_msgs::OccupancyGrid grid;
  std::vector<std::uint8_t> wire;
  std::size_t bytes = 0;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    layer.set_people(flip ? b : a);
    layer.fill_grid(grid);
    bytes = ros::serialization::serializationLength(grid);
    wire.resize(bytes);
    ros::serialization::OStream out(wire.data(), static_cast<std::uint32_t>(bytes));
    ros::serialization::serialize(out, grid);
    if (markers) {
      auto array = layer.markers(ros::Time(0, 0));
      benchmark::DoNotOptimize(array.markers.data());
    }
    benchmark::DoNotOptimize(wire.data());
    benchmark::ClobberMemory();
  }
  // The grid against the field at every 13th cell (cut-off and rounding: within 1 unit).
  const auto& f = layer.field();
  const auto& g = layer.parameters().grid;
  int worst = 0;
  for (Eigen::Index r = 0; r < g.rows; r += 13)
    for (Eigen::Index c = 0; c < g.cols; c += 13)
      worst = std::max(worst, std::abs(grid.data[std::size_t(r * g.cols + c)] -
                                       proxemics_ros::occupancy(f.cost(g.cell_center(r, c)), 1.0)));
  if (worst > 1)
    fail("the grid agrees with SocialField within 1 unit (worst " + std::to_string(worst) + ")");
  state.counters["people"] = double(f.size());
  state.counters["cells"] = double(grid.data.size());
  state.counters["bytes"] = double(bytes);
}

void BM_PeopleToGrid(benchmark::State& state) { people_to_grid(state, false); }
void BM_PeopleToGridAndMarkers(benchmark::State& state) { people_to_grid(state, true); }

// make_plan in the 5-person room (examples/scenarios/people5.json): 7.5 m x 7.5 m, walls of one
// cell round it as the static map, from the robot's position to the far side of the group.
void BM_GetPlan_People5(benchmark::State& state) {
  const auto scenario =
      proxemics::io::read_scenario(PROXEMICS_SOURCE_DIR "/examples/scenarios/people5.json");
  proxemics_ros::LayerParameters lp;
  lp.grid =
      social::Grid<double>::covering(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(7.5, 7.5), 0.05);
  lp.field = scenario.field;
  proxemics_ros::SocialLayer layer(lp);
  people_msgs::People m;
  m.header.frame_id = "map";
  for (std::size_t i = 0; i < scenario.people.size(); ++i) {
    const auto& s = scenario.people[i];
    people_msgs::Person p;
    p.name = "p" + std::to_string(i);
    p.position.x = s.position.x();
    p.position.y = s.position.y();
    p.tagnames = {"gender", "relationship", "facing"};
    p.tags = {s.gender == social::Gender::male ? "male" : "female", std::to_string(s.relationship),
              std::to_string(s.facing)};
    m.people.push_back(p);
  }
  layer.set_robot(scenario.robot_start);
  if (!layer.set_people(m).empty()) fail("the 5-person room's people are valid");
  nav_msgs::OccupancyGrid map;
  map.header.frame_id = "map";
  map.info.resolution = 0.05f;
  map.info.width = 150;
  map.info.height = 150;
  map.info.origin.orientation.w = 1.0;
  map.data.assign(150 * 150, 0);
  for (unsigned k = 0; k < 150; ++k) {
    map.data[k] = map.data[149 * 150 + k] = 100;
    map.data[k * 150] = map.data[k * 150 + 149] = 100;
  }
  const proxemics_ros::MapObstacles obstacles(map, 0.15, 65, true);
  proxemics::planning::TrrtSettings s;  // the node's defaults (docs/ros.md)
  s.step = 0.25;
  s.goal_tolerance = 0.2;
  s.max_iterations = 50000;
  s.seed = 1;
  geometry_msgs::PoseStamped start;
  start.header.frame_id = "map";
  start.pose.position.x = scenario.robot_start.x();
  start.pose.position.y = scenario.robot_start.y();
  start.pose.orientation.w = 1.0;
  geometry_msgs::PoseStamped goal = start;
  goal.pose.position.x = 3.75;
  goal.pose.position.y = 7.0;
  nav_msgs::Path path;
  std::size_t iterations = 0;
  for (auto _ : state) {
    const auto result = proxemics_ros::plan_path(layer.field(), obstacles, obstacles.bounds(), s,
                                                 start, goal, path);
    if (!result.solved()) fail("make_plan solves the 5-person room: " + result.reason);
    iterations = result.stats.iterations;
    benchmark::DoNotOptimize(path.poses.data());
  }
  const auto& last = path.poses.back().pose.position;
  if (std::hypot(last.x - 3.75, last.y - 7.0) > 0.2)
    fail("the path ends within the goal tolerance");
  for (const auto& p : path.poses)
    if (!obstacles.is_valid(Eigen::Vector2d(p.pose.position.x, p.pose.position.y)))
      fail("every pose is free");
  state.counters["iterations"] = double(iterations);
  state.counters["poses"] = double(path.poses.size());
}

}  // namespace

BENCHMARK(BM_PeopleToGrid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PeopleToGridAndMarkers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GetPlan_People5)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
