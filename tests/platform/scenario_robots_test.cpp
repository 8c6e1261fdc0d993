// The scenario's `robots:` list: several playing robots placed by team and role; bad entries are
// refused with their place in the file.
#include <gtest/gtest.h>

#include "platform/sim/scenario.hpp"
#include "platform/sim/simulator.hpp"

namespace activa::platform {
namespace {

constexpr const char* kTwo = R"(seed: 4
robots:
  - {name: red-forward, team: red, role: forward, x: -1, y: 0.5, theta: 0, root: Player}
  - {name: blue-keeper, team: blue, role: keeper, x: 2.9, y: 0, theta: 3.14, behaviors: [keepers, ../b.yaml], manager: off}
ball: {x: 0, y: 0}
)";

TEST(ScenarioRobots, ParsesTeamsRolesAndDefaults) {
  auto s = parse_scenario(kTwo, "/tmp/sc/s.yaml");
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s.value->robots.size(), 2u);
  const ScenarioRobot& a = s.value->robots[0];
  const ScenarioRobot& b = s.value->robots[1];
  EXPECT_EQ(a.name, "red-forward");
  EXPECT_EQ(a.team, sim::Team::Red);
  EXPECT_EQ(a.root, "Player");
  EXPECT_DOUBLE_EQ(a.pose.y(), 0.5);
  EXPECT_TRUE(a.behaviors.empty());
  EXPECT_EQ(a.line, 3);
  EXPECT_EQ(b.team, sim::Team::Blue);
  EXPECT_EQ(b.role, "keeper");
  EXPECT_EQ(b.root, "Keeper");  // a keeper's default root
  EXPECT_EQ(b.manager, "off");
  EXPECT_EQ(b.behaviors, (std::vector<std::string>{"/tmp/sc/keepers", "/tmp/b.yaml"}));
  // The first robot of the list is the simulator's robot 0; each has its own body and team.
  auto sim = sim::Simulator::from_scenario(*s.value);
  ASSERT_TRUE(sim.ok()) << sim.message();
  ASSERT_EQ((*sim.value)->robot_count(), 2u);
  EXPECT_EQ((*sim.value)->robot(1).body().team, sim::Team::Blue);
  EXPECT_DOUBLE_EQ((*sim.value)->robot(1).body().pose.x(), 2.9);
  EXPECT_DOUBLE_EQ((*sim.value)->robot(0).body().pose.y(), 0.5);
}

TEST(ScenarioRobots, BadEntriesAreLocated) {
  auto s = parse_scenario(
      "robots:\n"
      "  - {name: a, team: green, x: 1}\n"
      "  - {name: a, team: red, role: striker}\n"
      "  - {team: red, colour: red}\n"
      "  - {name: 'b c', team: blue}\n",
      "s.yaml");
  ASSERT_FALSE(s.ok());
  const std::string m = s.message();
  EXPECT_NE(m.find("s.yaml:2:21: error: team must be red or blue, found 'green'"), std::string::npos) << m;
  EXPECT_NE(m.find("s.yaml:3:12: error: a second robot named 'a'"), std::string::npos) << m;
  EXPECT_NE(m.find("s.yaml:3:32: error: role must be forward or keeper, found 'striker'"), std::string::npos) << m;
  EXPECT_NE(m.find("s.yaml:4:17: error: unknown key 'colour' in a robot"), std::string::npos) << m;
  EXPECT_NE(m.find("s.yaml:4:5: error: missing key 'name'"), std::string::npos) << m;
  EXPECT_NE(m.find("s.yaml:5:12: error: a robot's name must be"), std::string::npos) << m;
}

TEST(ScenarioRobots, RobotAndRobotsTogetherAreRefused) {
  auto s = parse_scenario("robot: {x: 1}\nrobots: [{name: a, team: red}]\n", "s.yaml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.diagnostics[0].str().rfind("s.yaml:2:9: error: robots replaces robot", 0), 0u) << s.message();
  auto e = parse_scenario("robots: []\n", "s.yaml");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.diagnostics[0].str().rfind("s.yaml:1:9: error: robots must be a non-empty list", 0), 0u) << e.message();
}

}  // namespace
}  // namespace activa::platform
