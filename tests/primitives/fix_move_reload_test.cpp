// Hot reload of movement files in FixMove (paper 6.3: a saved movement plays without a restart),
// in the simulator: an edit while FixMove is idle plays at the next activation; an edit while it
// plays leaves the running play to finish with the old version; a broken edit keeps the last
// good one. And the Manager's trial: offered once, played instead of the file, then gone.
#include <gtest/gtest.h>

#include <cmath>

#include "platform/movement_read.hpp"
#include "primitives/motion_library.hpp"
#include "tests/platform/sim_fixture.hpp"
#include "tests/primitives/fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::test {
namespace {

constexpr double kDeg = platform::testing::kDeg;

// The right arm goes to `deg` in half a second (nothing else moves it): easy to see where a play ended.
std::string look(double deg) { return "kick_front_right\nRShoulderPitch\n" + std::to_string(deg) + "\n0.5\n"; }

struct ReloadRig {
  TempDir dir;
  primitives::MotionLibrary library{dir.path()};
  std::unique_ptr<platform::sim::Simulator> sim = platform::testing::make_sim();
  Rig rig{sim->robot(), {"FixMove"}};

  ReloadRig() {
    rig.engine.provide(&library);
    rig.choose("FixMove", "movement", "kick_front_right");
  }
  void write(const std::string& text) { dir.write("kick_front_right.mov", text); }
  void step() {
    sim->step(0.01);
    rig.cycle();
  }
  std::string phase() { return rig.out_choice("FixMove", "phase"); }
  // Activates FixMove afresh and runs until it is done (at most 3 s).
  void play() {
    rig.engine.release(rig.c("FixMove"));
    rig.engine.activate("FixMove");
    for (int i = 0; i < 300 && phase() != "done"; ++i) step();
    EXPECT_EQ(phase(), "done");
  }
  double arm_deg() const { return sim->robot().joint_angle("RShoulderPitch") / kDeg; }
};

TEST(FixMoveReload, AnEditWhileIdlePlaysAtTheNextActivation) {
  ReloadRig r;
  r.write(look(30));
  r.play();
  EXPECT_NEAR(r.arm_deg(), 30, 0.5);
  r.write(look(-20));  // FixMove is done: idle
  r.play();
  EXPECT_NEAR(r.arm_deg(), -20, 0.5);
  EXPECT_TRUE(r.rig.errors.empty());
}

TEST(FixMoveReload, APlayInProgressFinishesWithTheOldVersion) {
  ReloadRig r;
  r.write(look(30));
  r.rig.engine.activate("FixMove");
  for (int i = 0; i < 20; ++i) r.step();
  ASSERT_EQ(r.phase(), "playing");
  r.write(look(60));  // mid-play
  for (int i = 0; i < 100 && r.phase() != "done"; ++i) r.step();
  EXPECT_EQ(r.phase(), "done");
  EXPECT_NEAR(r.arm_deg(), 30, 0.5) << "the running play is not cut or changed";
  r.play();
  EXPECT_NEAR(r.arm_deg(), 60, 0.5) << "the next activation plays the new version";
}

TEST(FixMoveReload, ABrokenEditKeepsTheLastGoodVersionAndSaysWhere) {
  ReloadRig r;
  r.write(look(30));
  r.play();
  r.write(look(-10));
  r.play();
  r.write("kick_front_right\nRShoulderPitch\n30\n-1\n");
  r.play();
  EXPECT_NEAR(r.arm_deg(), -10, 0.5) << "the last good version played";
  ASSERT_EQ(r.rig.errors.size(), 1u);
  EXPECT_NE(r.rig.errors[0].find("kick_front_right.mov:4:1: error: the first time of RShoulderPitch"), std::string::npos)
      << r.rig.errors[0];
}

TEST(FixMoveReload, ATrialPlaysOnceInsteadOfTheFile) {
  ReloadRig r;
  r.write(look(30));
  const auto trial = platform::read_movement(look(-40), "trial.mov", r.sim->setup().robot.joints);
  ASSERT_TRUE(trial.ok());
  r.library.offer_trial(trial.sequence);
  r.play();
  EXPECT_NEAR(r.arm_deg(), -40, 0.5);
  EXPECT_FALSE(r.library.has_trial());
  r.play();
  EXPECT_NEAR(r.arm_deg(), 30, 0.5);
}

}  // namespace
}  // namespace activa::test
