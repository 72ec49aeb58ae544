// The node's pieces that need no master: people messages to people, the grid and markers, the
// static-map obstacles, the memory file.

#include <proxemics/social/grid.hpp>

#include <catch2/catch.hpp>
#include <proxemics_ros/approach.hpp>
#include <proxemics_ros/memory_file.hpp>
#include <proxemics_ros/planner.hpp>
#include <proxemics_ros/social_layer.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
namespace social = proxemics::social;
namespace personal = proxemics::personal;

namespace {

people_msgs::Person person(const std::string& name, double x, double y) {
  people_msgs::Person p;
  p.name = name;
  p.position.x = x;
  p.position.y = y;
  return p;
}

void tag(people_msgs::Person& p, const std::string& name, const std::string& value) {
  p.tagnames.push_back(name);
  p.tags.push_back(value);
}

people_msgs::People message(std::vector<people_msgs::Person> people,
                            const std::string& frame = "map") {
  people_msgs::People m;
  m.header.frame_id = frame;
  m.people = std::move(people);
  return m;
}

std::string temp_path(const std::string& name) {
  return std::string(PROXEMICS_ROS_TEST_DIR) + "/" + name;
}

// A memory file of one person with a pending proposal.
void save_alice(const std::string& path) {
  personal::PersonalMemory memory;
  personal::Observation o;
  o.id = "alice";
  memory.propose(o, Eigen::Vector2d(1.0, 0.0));
  proxemics_ros::save_memory_file(memory, path);
}

}  // namespace

TEST_CASE("people messages: attributes from tags, then parameters, then defaults") {
  proxemics_ros::LayerParameters lp;
  lp.attributes["bob"].gender = social::Gender::female;
  lp.attributes["bob"].relationship = 0.3;
  lp.default_relationship = 0.1;
  proxemics_ros::SocialLayer layer(lp);
  auto alice = person("alice", 1.0, 2.0);
  tag(alice, "gender", "F");
  tag(alice, "relationship", "0.9");
  tag(alice, "facing", "1.5");
  auto bob = person("bob", -1.0, 0.0);
  tag(bob, "relationship", "0.6");  // a tag wins over the parameter
  auto carol = person("carol", 0.0, -3.0);
  carol.velocity.y = 0.5;
  REQUIRE(layer.set_people(message({alice, bob, carol})).empty());
  const auto& p = layer.people();
  REQUIRE(p.size() == 3);
  CHECK(p[0].gender == social::Gender::female);
  CHECK(p[0].relationship == 0.9);
  CHECK(p[0].facing == 1.5);
  CHECK(p[1].gender == social::Gender::female);
  CHECK(p[1].relationship == 0.6);
  CHECK(p[2].gender == social::Gender::male);
  CHECK(p[2].relationship == 0.1);
  CHECK_THAT(p[2].facing, WithinAbs(std::atan2(0.5, 0.0), 1e-15));

  SECTION("a person who stops keeps the facing they walked with") {
    carol.velocity.y = 0.0;
    REQUIRE(layer.set_people(message({carol})).empty());
    CHECK_THAT(layer.people()[0].facing, WithinAbs(std::atan2(0.5, 0.0), 1e-15));
  }
}

TEST_CASE("people messages: a bad message is refused with the reason and changes nothing") {
  proxemics_ros::SocialLayer layer{proxemics_ros::LayerParameters{}};
  REQUIRE(layer.set_people(message({person("alice", 1.0, 2.0)})).empty());
  auto bad = person("bob", 0.0, 0.0);
  std::string expected;
  SECTION("NaN position") {
    bad.position.x = std::numeric_limits<double>::quiet_NaN();
    expected = "person 1 ('bob'): the position is not finite";
  }
  SECTION("infinite velocity") {
    bad.velocity.y = std::numeric_limits<double>::infinity();
    expected = "person 1 ('bob'): the velocity is not finite";
  }
  SECTION("unknown gender") {
    tag(bad, "gender", "x");
    expected = "person 1 ('bob'): unknown gender 'x'";
  }
  SECTION("relationship outside [0, 1]") {
    tag(bad, "relationship", "-0.1");
    expected = "relationship '-0.1' is not a number in [0, 1]";
  }
  SECTION("relationship that is not a number") {
    tag(bad, "relationship", "0.5x");
    expected = "relationship '0.5x' is not a number";
  }
  SECTION("tags and names of different lengths") {
    bad.tagnames.push_back("gender");
    expected = "1 tag names but 0 tags";
  }
  SECTION("no name") {
    bad.name.clear();
    expected = "no name";
  }
  SECTION("a repeated name") {
    bad.name = "alice";
    expected = "person 1 ('alice'): the name repeats";
  }
  const auto why = layer.set_people(message({person("alice", 1.0, 2.0), bad}));
  CHECK_THAT(why, Contains(expected));
  REQUIRE(layer.people().size() == 1);
  CHECK(layer.people()[0].id == "alice");
}

TEST_CASE("people messages: another frame is refused") {
  proxemics_ros::SocialLayer layer{proxemics_ros::LayerParameters{}};
  CHECK(layer.set_people(message({person("alice", 1.0, 2.0)}, "odom")) ==
        "frame 'odom' is not the grid frame 'map'");
  CHECK(layer.people().empty());
}

TEST_CASE("occupancy: round(100 F / lethal), clamped, NaN free") {
  CHECK(proxemics_ros::occupancy(0.0, 1.0) == 0);
  CHECK(proxemics_ros::occupancy(0.004, 1.0) == 0);
  CHECK(proxemics_ros::occupancy(0.005, 1.0) == 1);
  CHECK(proxemics_ros::occupancy(0.5, 2.0) == 25);
  CHECK(proxemics_ros::occupancy(1.0, 1.0) == 100);
  CHECK(proxemics_ros::occupancy(3.0, 1.0) == 100);
  CHECK(proxemics_ros::occupancy(-1.0, 1.0) == 0);
  CHECK(proxemics_ros::occupancy(std::numeric_limits<double>::quiet_NaN(), 1.0) == 0);
}

TEST_CASE("the grid message is the rasterized field, cell for cell") {
  proxemics_ros::LayerParameters lp;
  lp.grid.origin = Eigen::Vector2d(-2.0, -1.0);
  lp.grid.resolution = 0.1;
  lp.grid.rows = 30;
  lp.grid.cols = 50;
  lp.frame_id = "world";
  lp.cutoff_epsilon = 0.0;  // exact
  proxemics_ros::SocialLayer layer(lp);
  auto walker = person("walker", 1.0, 0.5);
  walker.velocity.x = 0.7;
  REQUIRE(layer.set_people(message({person("still", -1.0, 0.0), walker}, "world")).empty());
  nav_msgs::OccupancyGrid grid;
  layer.fill_grid(grid);
  CHECK(grid.header.frame_id == "world");
  CHECK(grid.info.width == 50);
  CHECK(grid.info.height == 30);
  CHECK(grid.info.resolution == 0.1f);
  CHECK(grid.info.origin.position.x == -2.0);
  CHECK(grid.info.origin.position.y == -1.0);
  CHECK(grid.info.origin.orientation.w == 1.0);
  const auto values = social::rasterize(layer.field(), lp.grid);
  int costly = 0;
  for (Eigen::Index r = 0; r < lp.grid.rows; ++r)
    for (Eigen::Index c = 0; c < lp.grid.cols; ++c) {
      const int got = grid.data[std::size_t(r * lp.grid.cols + c)];
      REQUIRE(got == proxemics_ros::occupancy(values(r, c), 1.0));
      REQUIRE(std::abs(got - proxemics_ros::occupancy(layer.field().cost(lp.grid.cell_center(r, c)),
                                                      1.0)) <= 1);
      costly += got > 0;
    }
  CHECK(costly > 100);
}

TEST_CASE("markers: DELETEALL, then B_p and B_i of each person, closed, on their level sets") {
  proxemics_ros::SocialLayer layer{proxemics_ros::LayerParameters{}};
  REQUIRE(layer.set_people(message({person("a", 0.0, 0.0), person("b", 2.0, 1.0)})).empty());
  const auto m = layer.markers(ros::Time(5, 0), 36);
  REQUIRE(m.markers.size() == 5);
  CHECK(m.markers[0].action == visualization_msgs::Marker::DELETEALL);
  for (std::size_t k = 1; k < 5; ++k) {
    const auto& x = m.markers[k];
    CHECK(x.header.frame_id == "map");
    CHECK(x.type == visualization_msgs::Marker::LINE_STRIP);
    REQUIRE(x.points.size() == 37);
    CHECK(x.points.front() == x.points.back());
    const double level = x.ns == "private_area" ? std::exp(-2.0) : std::exp(-3.0);
    for (const auto& q : x.points)
      CHECK_THAT(layer.field().person_cost(std::size_t(x.id), Eigen::Vector2d(q.x, q.y)),
                 WithinAbs(level, 1e-12));
  }
}

TEST_CASE("static map: occupied and unknown cells, inflated by the robot radius") {
  nav_msgs::OccupancyGrid map;
  map.info.resolution = 0.1f;
  map.info.width = 20;
  map.info.height = 10;
  map.info.origin.position.x = 1.0;
  map.info.origin.orientation.w = 1.0;
  map.data.assign(200, 0);
  map.data[5 * 20 + 10] = 100;  // the cell [2.0, 2.1) x [0.5, 0.6)
  map.data[0] = -1;
  const proxemics_ros::MapObstacles bare(map, 0.0, 65, true);
  CHECK_FALSE(bare.is_valid(Eigen::Vector2d(2.05, 0.55)));
  CHECK(bare.is_valid(Eigen::Vector2d(2.15, 0.55)));
  CHECK_FALSE(bare.is_valid(Eigen::Vector2d(1.05, 0.05)));  // unknown
  CHECK_FALSE(bare.is_valid(Eigen::Vector2d(0.95, 0.5)));   // outside
  CHECK(proxemics_ros::MapObstacles(map, 0.0, 65, false).is_valid(Eigen::Vector2d(1.05, 0.05)));
  const proxemics_ros::MapObstacles inflated(map, 0.2, 65, true);
  CHECK_FALSE(inflated.is_valid(Eigen::Vector2d(2.25, 0.55)));  // 2 cells away
  CHECK(inflated.is_valid(Eigen::Vector2d(2.35, 0.55)));        // 3 cells away
  CHECK_FALSE(inflated.is_valid(Eigen::Vector2d(2.15, 0.65)));  // the diagonal neighbour
  CHECK(inflated.bounds().upper.isApprox(Eigen::Vector2d(3.0, 1.0), 1e-6));  // float resolution
  CHECK(proxemics_ros::MapObstacles().is_valid(Eigen::Vector2d(100.0, -5.0)));

  SECTION("unusable maps name the field") {
    auto bad = map;
    bad.data.pop_back();
    CHECK_THROWS_WITH(proxemics_ros::MapObstacles(bad, 0.1, 65, true),
                      Contains("'data' holds 199 cells"));
    bad = map;
    bad.info.resolution = 0.0f;
    CHECK_THROWS_WITH(proxemics_ros::MapObstacles(bad, 0.1, 65, true), Contains("info.resolution"));
    bad = map;
    bad.info.origin.orientation.z = 0.38;
    CHECK_THROWS_WITH(proxemics_ros::MapObstacles(bad, 0.1, 65, true), Contains("rotated"));
  }
}

TEST_CASE("memory file: what is saved loads back and goes on the same way") {
  personal::MemoryParameters mp;
  personal::PersonalMemory memory(mp, 42);
  personal::Observation alice;
  alice.id = "alice";
  alice.gender = social::Gender::female;
  alice.relationship = 0.8;
  alice.position = Eigen::Vector2d(1.0, 2.0);
  alice.facing = 0.5;
  personal::Observation bob = alice;
  bob.id = "bob";
  bob.gender = social::Gender::male;
  const Eigen::Vector2d robot(0.0, -1.0);
  for (int k = 0; k < 6; ++k) {
    memory.propose(alice, robot);
    memory.feedback("alice", personal::Acceptable{k % 3 == 0});
  }
  memory.propose(alice, robot);  // left pending
  memory.propose(bob, robot);
  memory.feedback("bob", personal::ReactedAt{0.7});
  const std::string path = temp_path("memory_roundtrip.json");
  proxemics_ros::save_memory_file(memory, path);
  auto loaded = proxemics_ros::load_memory_file(path);
  REQUIRE(loaded.size() == 2);
  CHECK(loaded.seed() == 42);
  for (const std::string id : {"alice", "bob"}) {
    const auto& a = memory.person(id);
    const auto& b = loaded.person(id);
    CHECK(a.state == b.state);
    CHECK(a.trials == b.trials);
    CHECK(a.rng_state == b.rng_state);
    CHECK(bool(a.pending) == bool(b.pending));
    CHECK(a.last_observation.position == b.last_observation.position);
  }
  REQUIRE(loaded.pending("alice"));
  CHECK(loaded.pending("alice")->sigma_si == memory.pending("alice")->sigma_si);
  // Both go on alike: the same answers give the same proposals.
  for (int k = 0; k < 5; ++k) {
    memory.feedback("alice", personal::Acceptable{k % 2 == 0});
    loaded.feedback("alice", personal::Acceptable{k % 2 == 0});
    CHECK(memory.propose(alice, robot).state == loaded.propose(alice, robot).state);
  }
  std::remove(path.c_str());
}

TEST_CASE("memory file: a bad file names the file and the key") {
  const std::string path = temp_path("memory_bad.json");
  const auto write = [&](const std::string& text) { std::ofstream(path, std::ios::trunc) << text; };
  SECTION("missing: only then an empty memory") {
    CHECK_FALSE(proxemics_ros::load_memory_file_if_exists(temp_path("no_such_memory.json")));
    CHECK_THROWS_AS(proxemics_ros::load_memory_file(temp_path("no_such_memory.json")),
                    proxemics_ros::MemoryFileError);
  }
  SECTION("a directory: an error naming it, not an empty memory") {
    CHECK_THROWS_WITH(proxemics_ros::load_memory_file_if_exists(PROXEMICS_ROS_TEST_DIR),
                      Contains(PROXEMICS_ROS_TEST_DIR));
  }
  SECTION("a path through a file: an error naming it, not an empty memory") {
    save_alice(path);
    CHECK_THROWS_WITH(proxemics_ros::load_memory_file_if_exists(path + "/memory.json"),
                      Contains("memory_bad.json/memory.json"));
  }
  SECTION("not JSON") {
    write("{people");
    CHECK_THROWS_AS(proxemics_ros::load_memory_file(path), proxemics_ros::MemoryFileError);
    CHECK_THROWS_WITH(proxemics_ros::load_memory_file(path), Contains("memory_bad.json"));
  }
  SECTION("truncated") {
    save_alice(path);
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write(text.substr(0, text.size() / 2));
    CHECK_THROWS_WITH(proxemics_ros::load_memory_file(path), Contains("memory_bad.json"));
  }
  SECTION("a state off the grid, named by its key") {
    save_alice(path);
    std::ifstream in(path);
    auto j = nlohmann::json::parse(in);
    j["people"][0]["state"] = 99999;
    write(j.dump());
    CHECK_THROWS_WITH(proxemics_ros::load_memory_file(path), Contains("people[0].state"));
  }
  std::remove(path.c_str());
}

TEST_CASE("memory file: each field parameter that differs is named") {
  social::FieldParameters<double> file, node;
  CHECK(proxemics_ros::field_differences(file, node).empty());
  node.amplitude = 2.0;
  node.gamma_f = 0.5;
  const std::string d = proxemics_ros::field_differences(file, node);
  CHECK_THAT(d, Contains("amplitude 1 (the node's ~amplitude: 2)"));
  CHECK_THAT(d, Contains("gamma_f 1 (the node's ~gamma_f: 0.5)"));
  CHECK_THAT(d, !Contains("sigma_f0"));
}

TEST_CASE("strangers by default: an undescribed person's private area is a stranger's") {
  CHECK(proxemics_ros::LayerParameters{}.default_relationship == 1.0);  // Eq. 7: r_i = 1
  proxemics_ros::SocialLayer layer{proxemics_ros::LayerParameters{}};
  layer.set_robot(Eigen::Vector2d(2.0, 0.0));
  auto stranger = person("s", 0.0, 0.0);
  tag(stranger, "relationship", "1");
  auto familiar = person("f", 0.0, 0.0);
  tag(familiar, "relationship", "0");
  const auto sigma = [&](const people_msgs::Person& p) {
    REQUIRE(layer.set_people(message({p})).empty());
    return layer.field().terms(0).sigma_si;
  };
  const double untagged = sigma(person("u", 0.0, 0.0));
  CHECK(untagged == sigma(stranger));
  CHECK(untagged > sigma(familiar) + 0.05);  // the test can tell the two ends apart
}

TEST_CASE("people in another frame: positions, velocities and facings through the transform") {
  proxemics_ros::SocialLayer layer{proxemics_ros::LayerParameters{}};
  auto p = person("a", 1.0, 0.0);
  p.velocity.x = 0.5;
  geometry_msgs::Transform t;
  t.translation.x = 2.0;
  t.translation.y = -1.0;
  t.rotation.z = std::sin(M_PI / 4);  // a quarter turn
  t.rotation.w = std::cos(M_PI / 4);
  REQUIRE(layer.set_people(message({p}, "odom"), proxemics_ros::PlanarTransform::of(t)).empty());
  const auto& q = layer.people().at(0);
  CHECK_THAT(q.position.x(), WithinAbs(2.0, 1e-12));
  CHECK_THAT(q.position.y(), WithinAbs(0.0, 1e-12));
  CHECK_THAT(q.velocity.x(), WithinAbs(0.0, 1e-12));
  CHECK_THAT(q.velocity.y(), WithinAbs(0.5, 1e-12));
  CHECK_THAT(q.facing, WithinAbs(M_PI / 2, 1e-12));  // walking along the rotated x axis
}

TEST_CASE("a proposal as a message: goals on B_p on both rays, facing the person; B_i beyond") {
  personal::PersonalMemory memory;
  personal::Observation o;
  o.id = "alice";
  o.position = Eigen::Vector2d(1.0, 2.0);
  o.facing = 0.3;
  const auto& trial = memory.propose(o, Eigen::Vector2d(3.0, 2.0));
  social::Person<double> p;
  p.id = "alice";
  p.position = o.position;
  p.facing = o.facing;
  const auto& g = memory.parameters().geometry;
  const auto m = proxemics_ros::proposal_message(trial, p, g, 2.0, "map", ros::Time(5.0));
  CHECK(m.trial == trial.trial);
  CHECK(m.approach_distance == trial.approach_distance);
  CHECK(m.interaction_distance > m.approach_distance);
  p.sigma_si = trial.sigma_si;
  const social::SocialField<double> f({p}, g.field, Eigen::Vector2d::Zero(),
                                      social::FixedLateralSpread<double>{trial.sigma_si});
  for (const auto* goal : {&m.left, &m.right}) {
    const Eigen::Vector2d at(goal->pose.position.x, goal->pose.position.y);
    CHECK_THAT(f.person_cost(0, at), WithinAbs(g.private_level, 1e-9));
    CHECK_THAT((at - p.position).norm(), WithinAbs(trial.approach_distance, 1e-12));
    const double yaw = proxemics_ros::yaw_of(goal->pose.orientation);
    const Eigen::Vector2d to_person = p.position - at;
    CHECK_THAT(std::remainder(yaw - std::atan2(to_person.y(), to_person.x()), 2 * M_PI),
               WithinAbs(0.0, 1e-9));
    CHECK(goal->header.frame_id == "map");
  }
  const Eigen::Vector2d left(m.left.pose.position.x, m.left.pose.position.y);
  const Eigen::Vector2d right(m.right.pose.position.x, m.right.pose.position.y);
  CHECK_THAT((left - right).norm(),
             WithinAbs(2 * trial.approach_distance * std::sin(g.approach_angle), 1e-9));
}

TEST_CASE("the grid's means: the trial's for the person approached, best-known for the others") {
  personal::PersonalMemory memory;
  personal::Observation alice;
  alice.id = "alice";
  alice.position = Eigen::Vector2d(1.0, 0.0);
  personal::Observation bob = alice;
  bob.id = "bob";
  const Eigen::Vector2d robot(3.0, 0.0);
  const auto best = [&](const std::string& id) { return memory.best_means(id); };
  const auto same = [](const social::RelationshipMeans<double>& a,
                       const social::RelationshipMeans<double>& b) {
    return a.familiar == b.familiar && a.acquaintance == b.acquaintance && a.stranger == b.stranger;
  };
  // Trials until one's means are not alice's best-known ones (exploration moves them: with
  // reward answers the average-reward learner tries the nodes it has not tried; yes/no answers
  // would let the band posterior propose its best guess, the best-known means themselves).
  bool apart = false;
  for (int k = 0; k < 50 && !apart; ++k) {
    const auto& t = memory.propose(alice, robot);
    apart = !same(t.means, memory.best_means("alice"));
    if (!apart)
      REQUIRE(memory.feedback("alice", t.trial, personal::Reward{1.0}) ==
              personal::FeedbackStatus::learned);
  }
  REQUIRE(apart);
  CHECK(same(proxemics_ros::grid_means(memory, "alice", best), memory.pending("alice")->means));
  const auto& b = memory.propose(bob, robot);
  REQUIRE(memory.feedback("bob", b.trial, personal::Acceptable{true}) ==
          personal::FeedbackStatus::learned);
  CHECK(same(proxemics_ros::grid_means(memory, "bob", best), memory.best_means("bob")));
  CHECK(same(proxemics_ros::grid_means(memory, "zoe", best), memory.best_means("zoe")));
}
