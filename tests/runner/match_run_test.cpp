// A match run: several robots in one world, each with its own engine, log and statistics, each
// attacking its team's goal; goals counted per team, own goals per robot.
#include "tools/runner/match_run.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "platform/paths.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/runner/engine_host.hpp"

namespace activa::tools {
namespace {

using platform::sim::Team;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr const char* kPair = R"(seed: 3
duration: 6
robots:
  - {name: red-a, team: red, x: -1.0, y: 0.5, theta: 0, head_pitch: 0.3, root: Player}
  - {name: blue-b, team: blue, x: 1.0, y: -0.5, theta: 3.14, head_pitch: 0.3, root: Player}
ball: {x: 0, y: 1.5}
)";

TEST(MatchRun, EachRobotHasItsOwnEngineLogAndStatistics) {
  test::TempDir dir;
  auto sc = platform::parse_scenario(kPair, dir.file("s.yaml"));
  ASSERT_TRUE(sc.ok()) << sc.message();
  MatchRunOptions o;
  o.out = dir.path();
  const MatchRunResult r = run_match(*sc.value, o);
  ASSERT_TRUE(r.ran) << to_text(r.diagnostics);
  ASSERT_EQ(r.robots.size(), 2u);
  for (const auto& rb : r.robots) {
    EXPECT_EQ(rb.run.cycles, 600u) << rb.name;  // 6 s at 100 Hz, each engine on its own
    EXPECT_FALSE(rb.run.transitions.empty()) << rb.name;
    EXPECT_FALSE(rb.run.component_stats.empty()) << rb.name;
  }
  const std::string a = read(dir.file("robot-red-a/run.jsonl"));
  const std::string b = read(dir.file("robot-blue-b/run.jsonl"));
  EXPECT_NE(a.find(R"("name":"red-a")"), std::string::npos);
  EXPECT_EQ(a.find("blue-b"), std::string::npos);  // only this robot's own lines
  EXPECT_NE(b.find(R"("team":"blue")"), std::string::npos);
  EXPECT_NE(a.find(R"("type":"pose")"), std::string::npos);
  EXPECT_NE(b.find(R"("type":"pose")"), std::string::npos);
  EXPECT_NE(a, b);
  // The world's log has every robot's events, each tagged with its robot.
  const std::string w = read(dir.file("run.jsonl"));
  EXPECT_NE(w.find(R"("robot":"red-a")"), std::string::npos);
  EXPECT_NE(w.find(R"("robot":"blue-b")"), std::string::npos);
  EXPECT_NE(format_match_summary(r).find("--- robot blue-b (blue forward, root Player)"), std::string::npos);
}

TEST(MatchRun, EachRobotHasItsOwnManagerUnlessOff) {
  test::TempDir dir;
  auto sc = platform::parse_scenario(R"(duration: 0.5
robots:
  - {name: a, team: red, root: Player}
  - {name: b, team: blue, root: Player}
  - {name: c, team: blue, root: Player, manager: off}
)",
                                     dir.file("s.yaml"));
  ASSERT_TRUE(sc.ok()) << sc.message();
  MatchRunOptions o;
  manager::ManagerOptions m;
  m.listen.port = 0;  // any free port, for each
  o.manager = m;
  std::vector<std::pair<std::string, std::string>> told;
  o.on_manager = [&told](const std::string& robot, const manager::ManagerSession& s, const std::string&) {
    told.emplace_back(robot, s.url());
  };
  const MatchRunResult r = run_match(*sc.value, o);
  ASSERT_TRUE(r.ran) << to_text(r.diagnostics);
  ASSERT_EQ(told.size(), 2u);
  EXPECT_EQ(told[0].first, "a");
  EXPECT_EQ(told[1].first, "b");
  EXPECT_NE(told[0].second, told[1].second);
}

TEST(MatchRun, EachTeamAttacksItsOwnGoal) {
  EngineHost host;
  ASSERT_FALSE(has_errors(host.load_behaviors({default_behaviors_dir()})));
  auto field = platform::load_field_config(platform::default_field_config_path());
  ASSERT_TRUE(field.ok());
  Component* player = host.engine().find("Player");
  ASSERT_TRUE(player);
  const int goal = player->input_index("goal");
  const auto& spec = player->inputs()[static_cast<std::size_t>(goal)];
  tell_attacked_goal(host.engine(), *field.value, Team::Blue);
  EXPECT_EQ(spec.format(player->input(goal)), "yellow");  // the -x goal on the SPL 2009 field
  tell_attacked_goal(host.engine(), *field.value, Team::Red);
  EXPECT_EQ(spec.format(player->input(goal)), "blue");
}

TEST(MatchRun, GoalsCountForTheTeamAttackingThatGoalAndOwnGoalsForTheRobot) {
  const std::vector<std::string> names{"red-a", "blue-b", ""};
  const std::vector<Team> teams{Team::Red, Team::Blue, Team::Blue};
  const MatchGoal red = attribute_goal({10.0, platform::GoalColour::SkyBlue, 1, 0}, names, teams);
  EXPECT_EQ(red.for_team, Team::Red);
  EXPECT_EQ(red.by, "red-a");
  EXPECT_FALSE(red.own);
  const MatchGoal own = attribute_goal({12.0, platform::GoalColour::SkyBlue, 1, 1}, names, teams);
  EXPECT_EQ(own.for_team, Team::Red);
  EXPECT_TRUE(own.own);  // blue-b put it into the goal blue defends
  const MatchGoal blue = attribute_goal({14.0, platform::GoalColour::Yellow, -1, -1}, names, teams);
  EXPECT_EQ(blue.for_team, Team::Blue);
  EXPECT_TRUE(blue.by.empty());
  EXPECT_FALSE(blue.own);
  MatchRunResult r;
  r.goals = {red, own, blue};
  EXPECT_EQ(r.score(Team::Red), 2);
  EXPECT_EQ(r.score(Team::Blue), 1);
}

}  // namespace
}  // namespace activa::tools
