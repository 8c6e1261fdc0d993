// Closed-loop acceptance (issue 6): from 20 seeded random starts (robot anywhere in its half, ball
// anywhere on the field), the forward scores into the opponent's goal in at least 18 within 120
// simulated seconds, with no own goals. The same runs as `build/activa score`. No timing
// assertion: the sense-think-act CPU is printed (median and max), never asserted, so the test
// does not depend on the machine's load.
#include <cstdio>

#include <gtest/gtest.h>

#include "tools/runner/sim_run.hpp"

namespace activa::test {
namespace {

TEST(Acceptance, TwentySeededRandomStartsScoreAtLeastEighteenWithNoOwnGoals) {
  constexpr int kStarts = 20;
  constexpr double kLimit = 120.0;
  int scored = 0, own = 0;
  std::vector<double> times, cpu;
  std::string report;
  for (int seed = 1; seed <= kStarts; ++seed) {
    const platform::Scenario sc = platform::random_start(static_cast<std::uint64_t>(seed), kLimit);
    tools::SimRunOptions o;
    o.stop_at_first_goal = true;
    const tools::SimRunResult r = tools::run_sim(sc, o);
    ASSERT_TRUE(r.ran) << "seed " << seed << ": " << to_text(r.diagnostics);
    own += r.own_goals();
    const double t = r.first_goal_time();
    if (t >= 0 && r.own_goals() == 0) {
      ++scored;
      times.push_back(t);
    }
    cpu.insert(cpu.end(), r.cost_per_frame_us.begin(), r.cost_per_frame_us.end());
    char line[200];
    std::snprintf(line, sizeof line, "seed %2d: robot (%+.2f, %+.2f, %+.2f) ball (%+.2f, %+.2f): %s, falls %d\n", seed,
                  sc.robot_pose.x(), sc.robot_pose.y(), sc.robot_pose.z(), sc.ball.x(), sc.ball.y(),
                  r.own_goals() ? "OWN GOAL" : t >= 0 ? ("goal at " + std::to_string(t).substr(0, 5) + " s").c_str() : "no goal",
                  r.falls);
    report += line;
  }
  std::printf("%s%d/%d scored, %d own goals, median time to goal %.1f s\n", report.c_str(), scored, kStarts, own,
              times.empty() ? -1.0 : tools::spread_of(times).median);
  if (const tools::Spread c = tools::spread_of(cpu); c.n > 0)
    std::printf("sense-think-act CPU per camera cycle: median %.0f us, max %.0f us (reported, not asserted)\n", c.median,
                c.max);
  EXPECT_GE(scored, 18) << report;
  EXPECT_EQ(own, 0) << report;
}

}  // namespace
}  // namespace activa::test
