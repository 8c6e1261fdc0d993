// The goal-based localisation judged against the simulator's truth: a run that looks at the
// net gets estimates, each compared with where the robot really stood, and the spread says how
// far a behaviour deciding by pose may be off.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "platform/field_config.hpp"
#include "platform/paths.hpp"
#include "platform/sim/scenario.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/runner/sim_run.hpp"
#include "tools/runner/summary.hpp"

namespace activa::tools {
namespace {

TEST(PoseCheck, EstimatesFromTheNetAreComparedWithTheTruePose) {
  // Close to the ball, the net 3 m ahead (both posts in view): the Player looks for the net
  // (SearchNet) within seconds.
  platform::Scenario sc = platform::random_start(3, 12.0);
  sc.robot_pose = {0.0, 0.3, 0.1};
  sc.ball = {0.25, 0.3};
  const SimRunResult r = run_sim(sc, {});
  ASSERT_TRUE(r.ran) << to_text(r.diagnostics);
  const PoseErrors& e = r.pose_errors;
  ASSERT_GE(e.position_m.size(), 3u) << "the net was looked at: estimates are expected\n" << r.tree_at_end;
  ASSERT_EQ(e.heading_deg.size(), e.position_m.size());
  const Spread m = spread_of(e.position_m);
  EXPECT_LT(m.median, 0.3) << "median position error of " << m.n << " estimates";
  EXPECT_LT(spread_of(e.heading_deg).median, 10.0);
  for (double d : e.heading_deg) EXPECT_TRUE(d >= 0 && d <= 180) << d;
  EXPECT_NE(format_summary(r).find("goal-based pose: " + std::to_string(m.n) + " estimates"), std::string::npos)
      << format_summary(r);
}

TEST(PoseCheck, NoEstimatePutsTheRobotOffTheCarpet) {
  // Seed 5 (the README's example run) to just past its second kick-off: at the centre spot,
  // looking at the net 3 m ahead, the feet of its posts lie near the horizon, where a pixel is
  // decimetres of ground. One estimate there put the robot at (-4.14, 2.17), behind our own
  // goal and off the carpet, before Perception refused poses off the carpet; the rare case needs
  // the whole run to reach it. Every estimate the run logged must lie on the carpet (how far
  // off the ones on it may be is the other tests' matter: it depends on the camera and compiler).
  const test::TempDir dir;
  SimRunOptions o;
  o.run.log_path = dir.file("run.jsonl");
  const SimRunResult r = run_sim(platform::random_start(5, 101.0), o);
  ASSERT_TRUE(r.ran) << to_text(r.diagnostics);
  const auto field = platform::load_field_config(platform::default_field_config_path());
  ASSERT_TRUE(field.ok()) << field.message();
  std::ifstream in(dir.file("run.jsonl"));
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    const auto e = nlohmann::json::parse(line, nullptr, false);
    if (e.is_discarded() || e.value("type", "") != "pose_estimate") continue;
    ++n;
    EXPECT_LE(std::abs(e.at("x").get<double>()), field->half_length() + field->border) << line;
    EXPECT_LE(std::abs(e.at("y").get<double>()), field->half_width() + field->border) << line;
  }
  EXPECT_GE(n, 10u);
  EXPECT_EQ(n, r.pose_errors.position_m.size()) << "every estimate is logged";
}

TEST(PoseCheck, ARunThatNeverSeesANetHasNoEstimates) {
  // Facing our own half's side line from its corner with the ball behind: no posts in view
  // before the run ends.
  platform::Scenario sc = platform::random_start(3, 1.0);
  sc.robot_pose = {-2.5, -1.5, -1.5707963};
  sc.ball = {-2.5, -1.2};
  const SimRunResult r = run_sim(sc, {});
  ASSERT_TRUE(r.ran) << to_text(r.diagnostics);
  EXPECT_TRUE(r.pose_errors.position_m.empty());
  EXPECT_EQ(format_summary(r).find("goal-based pose"), std::string::npos);
}

}  // namespace
}  // namespace activa::tools
