// The YAML goalkeeper (behaviors/keeper.yaml, root Keeper) alone in the simulator, defending the
// -x (yellow) goal: straight shots from the penalty mark (placed from the field config), a slow
// ball that comes close, a ball moving across the field, and a keeper that starts off its line.
// Each run is a few simulated seconds; what was saved is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "platform/field_config.hpp"
#include "platform/paths.hpp"
#include "platform/sim/scenario.hpp"
#include "tools/runner/sim_run.hpp"

namespace activa::test {
namespace {

// keeper.yaml's line_offset_m: where the keeper stands in front of its goal line.
constexpr double kLineOffset = 0.35;
constexpr double kShotAt = 3.0;     // s: the keeper has seen the ball lying on the mark by then
constexpr double kShotSpeed = 2.5;  // m/s: about the forward's front kick (~3 m)

const platform::FieldConfig& field() {
  static const platform::FieldConfig f = *platform::load_field_config(platform::default_field_config_path()).value;
  return f;
}
double goal_x() { return -field().half_length(); }
double mark_x() { return goal_x() + field().penalty_mark_distance; }

platform::Scenario keeper_scenario(std::uint64_t seed, double duration) {
  platform::Scenario s;
  s.file = "keeper, seed " + std::to_string(seed);
  s.seed = seed;
  s.duration = duration;
  s.robot_config = platform::default_robot_config_path();
  s.field_config = platform::default_field_config_path();
  s.sim_config = platform::default_sim_params_path();
  s.robot_pose = Eigen::Vector3d(goal_x() + kLineOffset, 0, 0);
  s.head_pitch = 0.3;
  return s;
}

// The ball lies on the penalty mark, then at kShotAt is shot straight at aim_y on the goal line.
platform::Scenario penalty_shot(double aim_y, std::uint64_t seed = 1) {
  platform::Scenario s = keeper_scenario(seed, kShotAt + 3.0);
  s.ball = Eigen::Vector2d(mark_x(), 0);
  const Eigen::Vector2d dir = Eigen::Vector2d(goal_x() - mark_x(), aim_y).normalized();
  platform::ScenarioEvent shot;
  shot.t = kShotAt;
  shot.kind = platform::ScenarioEvent::Kind::MoveBall;
  shot.pose = Eigen::Vector3d(mark_x(), 0, 0);
  shot.velocity = kShotSpeed * dir;
  s.events.push_back(shot);
  return s;
}

struct KeeperRun {
  tools::SimRunResult result;
  std::vector<Eigen::Vector3d> robot;  // true pose, every cycle
  std::vector<Eigen::Vector2d> ball;
  std::vector<double> t;
};

KeeperRun run_keeper(const platform::Scenario& s, bool stop_at_goal = true) {
  KeeperRun k;
  tools::SimRunOptions o;
  o.root = "Keeper";
  o.stop_at_first_goal = stop_at_goal;
  o.referee = {};  // the ball stays where the keeper sent it
  o.run.stop = [&k](const platform::sim::Simulator& sim) {
    k.robot.push_back(sim.world().bodies().front().pose);  // the keeper: the only robot
    k.ball.push_back(sim.world().ball().pos);
    k.t.push_back(sim.time());
    return false;
  };
  k.result = tools::run_sim(s, o);
  return k;
}

bool saved(const KeeperRun& k) { return k.result.ran && k.result.goals.empty(); }

std::string shot_line(const char* name, double aim, const KeeperRun& k) {
  char line[200];
  std::snprintf(line, sizeof line, "shot %-6s aim y %+.2f: %s; ball at end (%+.2f, %+.2f)\n", name, aim,
                saved(k) ? "saved" : "goal", k.ball.back().x(), k.ball.back().y());
  return line;
}

TEST(Keeper, SavesAtLeastOneOfThreeStraightShotsFromThePenaltyMark) {
  const double side = 0.3;  // m: halfway between the centre and a post's inner edge is 0.35
  std::string report;
  int saves = 0, side_saves = 0;
  for (const auto& [name, aim] : {std::pair{"centre", 0.0}, std::pair{"left", side}, std::pair{"right", -side}}) {
    const KeeperRun k = run_keeper(penalty_shot(aim));
    ASSERT_TRUE(k.result.ran) << to_text(k.result.diagnostics);
    saves += saved(k);
    side_saves += aim != 0 && saved(k);
    report += shot_line(name, aim, k);
  }
  std::printf("%s%d of 3 saved\n", report.c_str(), saves);
  EXPECT_GE(saves, 1) << report;
  // A keeper standing still stops the centre shot with its body; one to the side needs a block.
  EXPECT_GE(side_saves, 1) << report;
}

// Shots at random aims within the goal, seeded; the save rate is printed (not a ctest: run with
// build/tests/activa_player_tests --gtest_filter='Keeper.*Random*' --gtest_also_run_disabled_tests).
TEST(Keeper, DISABLED_RandomShotsFromThePenaltyMark) {
  const int n = 20;
  const double reach = field().goal_width / 2 - field().ball_radius();
  int saves = 0;
  std::string report;
  for (int seed = 1; seed <= n; ++seed) {
    std::uint64_t x = static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ull;
    x ^= x >> 29;
    const double u = static_cast<double>((x * 0xBF58476D1CE4E5B9ull) >> 11) / 9007199254740992.0;
    const double aim = (2 * u - 1) * reach;
    const KeeperRun k = run_keeper(penalty_shot(aim, static_cast<std::uint64_t>(seed)));
    ASSERT_TRUE(k.result.ran) << to_text(k.result.diagnostics);
    saves += saved(k);
    report += "seed " + std::to_string(seed) + " " + shot_line("random", aim, k);
  }
  std::printf("%s%d of %d saved\n", report.c_str(), saves, n);
}

platform::Scenario scenario_file(const char* name) {
  auto s = platform::load_scenario(std::string(ACTIVA_SOURCE_DIR) + "/platform/scenarios/" + name + ".yaml");
  EXPECT_TRUE(s.ok()) << s.message();
  return s.ok() ? *s.value : platform::Scenario{};
}

double off_place(const Eigen::Vector3d& pose, double y) { return std::hypot(pose.x() - (goal_x() + kLineOffset), pose.y() - y); }

// A slow ball stops half a metre in front of the keeper: it walks to it, kicks it up the field and
// walks back to its line.
TEST(Keeper, ClearsASlowBallThatComesCloseAndGoesBack) {
  const KeeperRun k = run_keeper(scenario_file("keeper_clear"));
  ASSERT_TRUE(k.result.ran) << to_text(k.result.diagnostics);
  EXPECT_TRUE(k.result.goals.empty());
  EXPECT_GT(k.ball.back().x(), goal_x() + 2.0) << "cleared: the ball ends at x " << k.ball.back().x() << "\n"
                                               << k.result.tree_at_end;
  EXPECT_LT(off_place(k.robot.back(), 0.0), 0.2) << "back at (" << k.robot.back().x() << ", " << k.robot.back().y() << ")";
}

// The ball steps across the field 1.5 m out; the keeper side-steps to stay on the line from the
// goal's centre to the ball: at its line that is 0.35 / 1.5 of the ball's y.
TEST(Keeper, StaysBetweenBallAndGoalCentreAsTheBallMovesAcross) {
  const KeeperRun k = run_keeper(scenario_file("keeper_across"));
  ASSERT_TRUE(k.result.ran) << to_text(k.result.diagnostics);
  const double depth = -1.5 - goal_x();
  std::string trace;
  double at_12 = 0;
  for (std::size_t i = 0; i < k.t.size(); ++i) {
    if (std::fmod(k.t[i] + 1e-6, 2.0) < 0.01) {
      char line[120];
      std::snprintf(line, sizeof line, "t %5.1f ball y %+.2f keeper y %+.3f (the line's %+.3f)\n", k.t[i], k.ball[i].y(),
                    k.robot[i].y(), k.ball[i].y() * kLineOffset / depth);
      trace += line;
    }
    if (k.t[i] < 12.0) at_12 = k.robot[i].y();
  }
  std::printf("%s", trace.c_str());
  EXPECT_GT(at_12, 0.05) << "following the ball to its left (at +0.6 since 10 s)\n" << trace;
  const double ideal = k.ball.back().y() * kLineOffset / depth;
  EXPECT_NEAR(k.robot.back().y(), ideal, 0.08) << trace;
  EXPECT_NEAR(k.robot.back().x(), goal_x() + kLineOffset, 0.1) << "on its line";
}

// Started 0.8 m from its place and turned 45 degrees (as after a clearance or a get-up), it walks
// back to its line and faces the field.
TEST(Keeper, ReturnsToItsLineFromElsewhere) {
  const KeeperRun k = run_keeper(scenario_file("keeper_return"));
  ASSERT_TRUE(k.result.ran) << to_text(k.result.diagnostics);
  const Eigen::Vector3d end = k.robot.back();
  std::printf("from (%.2f, %.2f, %.0f deg) to (%.3f, %.3f, %.1f deg)\n", k.robot.front().x(), k.robot.front().y(),
              k.robot.front().z() * 57.2958, end.x(), end.y(), end.z() * 57.2958);
  EXPECT_LT(off_place(end, 0.0), 0.2);
  EXPECT_LT(std::abs(end.z()), 0.2) << "facing the field";
}

}  // namespace
}  // namespace activa::test
