// The goal-based localisation judged against the simulator's truth: a run that looks at the
// net gets estimates, each compared with where the robot really stood, and the spread says how
// far a behaviour deciding by pose may be off.
#include <gtest/gtest.h>

#include "platform/sim/scenario.hpp"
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
  // decimetres of ground. One estimate there was 4.7 m off, behind our own goal, before
  // Perception refused poses off the carpet; the rare case needs the whole run to reach it.
  const SimRunResult r = run_sim(platform::random_start(5, 101.0), {});
  ASSERT_TRUE(r.ran) << to_text(r.diagnostics);
  ASSERT_GE(r.pose_errors.position_m.size(), 10u);
  const Spread m = spread_of(r.pose_errors.position_m);
  EXPECT_LT(m.max, 1.0) << format_summary(r);
  EXPECT_LT(m.median, 0.15) << format_summary(r);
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
