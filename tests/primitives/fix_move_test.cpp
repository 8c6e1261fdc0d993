// FixMove (paper 5.2.3): timing of progress and done, the alignment walk before the movement,
// restart and supersession, every file in motions/, and refused edits of a movement file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "platform/paths.hpp"
#include "platform/robot_config.hpp"
#include "platform/movement_file.hpp"
#include "primitives/motion_library.hpp"
#include "tests/platform/sim_fixture.hpp"
#include "tests/primitives/fixture.hpp"
#include "tests/support/fake_robot.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::test {
namespace {

platform::RobotConfig robot_config() { return platform::testing::default_setup().robot; }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// FixMove on the simulator, engine and sim moving together in 10 ms steps.
struct SimRig {
  std::unique_ptr<platform::sim::Simulator> sim = platform::testing::make_sim();
  Rig rig{sim->robot(), {"FixMove"}};
  void step() {
    sim->step(0.01);
    rig.cycle();
  }
  std::string phase() { return rig.out_choice("FixMove", "phase"); }
};

// FixMove on a fake robot that knows the real robot's joints, so the files parse.
struct FakeRig {
  FakeRobot robot;
  Rig rig{robot, {"FixMove"}};
  FakeRig() {
    robot.joints = robot_config().joints;
    robot.limits = robot_config().walk.limits;
  }
  // One FixMove period (50 Hz): two base cycles.
  void step() {
    for (int i = 0; i < 2; ++i) {
      robot.now = rig.t();
      rig.cycle();
    }
  }
  std::string phase() { return rig.out_choice("FixMove", "phase"); }
};

TEST(FixMove, ProgressGoesFromZeroToOneOverTheMovementAndThenItIsDone) {
  SimRig s;
  const double duration = platform::testing::motion("kick_front_right.mov", s.sim->setup().robot).duration();
  ASSERT_GT(duration, 1.0);
  s.rig.choose("FixMove", "movement", "kick_front_right");
  s.rig.engine.activate("FixMove");
  double prev = 0, done_at = -1;
  const double t0 = s.rig.t();
  while (s.rig.t() - t0 < duration + 1.0) {
    s.step();
    const double p = s.rig.out("FixMove", "progress");
    const double t = s.rig.t() - t0;
    ASSERT_GE(p, prev) << t;
    ASSERT_LE(p, 1.0);
    if (t > 0.05 && t < duration - 0.05) {
      EXPECT_EQ(s.phase(), "playing") << t;
      EXPECT_NEAR(p, t / duration, 0.03) << t;
      EXPECT_FALSE(s.rig.out("FixMove", "done"));
    }
    if (done_at < 0 && s.rig.out("FixMove", "done")) done_at = t;
    prev = p;
  }
  EXPECT_NEAR(done_at, duration, 0.04);
  EXPECT_EQ(s.phase(), "done");
  EXPECT_DOUBLE_EQ(s.rig.out("FixMove", "progress"), 1.0);
  EXPECT_TRUE(s.rig.errors.empty());
}

TEST(FixMove, AlignmentWalksTheRightWayForTheRightTimeBeforePlaying) {
  FakeRig f;
  f.rig.choose("FixMove", "movement", "kick_lateral_left");
  f.rig.in("FixMove", "align_x", 0.10);
  f.rig.in("FixMove", "align_y", -0.04);
  f.rig.engine.activate("FixMove");
  // Half the max speeds (0.10 and 0.05 m/s): x takes 2.0 s, y 1.6 s; both arrive together at 2 s.
  const platform::WalkLimits lim = f.robot.limits;
  const double T = std::max(0.10 / (0.5 * lim.max_forward), 0.04 / (0.5 * lim.max_sideways));
  double walked = 0;
  while (f.robot.played.empty() && f.rig.t() < 5) {
    f.step();
    if (f.robot.walking()) {
      EXPECT_EQ(f.phase(), "aligning");
      EXPECT_GT(f.robot.walk_cmd.forward, 0);
      EXPECT_LT(f.robot.walk_cmd.sideways, 0);
      EXPECT_DOUBLE_EQ(f.robot.walk_cmd.turn, 0);
      // Distances per axis: commanded speed x time gives the requested displacement.
      EXPECT_NEAR(f.robot.walk_cmd.forward * lim.max_forward * T, 0.10, 1e-9);
      EXPECT_NEAR(f.robot.walk_cmd.sideways * lim.max_sideways * T, -0.04, 1e-9);
      walked += 0.02;
    }
    EXPECT_DOUBLE_EQ(f.rig.out("FixMove", "progress"), 0.0);
  }
  ASSERT_EQ(f.robot.played.size(), 1u);
  EXPECT_NEAR(walked, T, 0.03);
  EXPECT_FALSE(f.robot.walking());
  EXPECT_EQ(f.robot.played[0].name, "kick_lateral_left");
  EXPECT_EQ(f.phase(), "playing");
}

TEST(FixMove, NoAlignmentBelowOneCentimetre) {
  FakeRig f;
  f.rig.in("FixMove", "align_x", 0.005);
  f.rig.in("FixMove", "align_y", 0.005);
  f.rig.engine.activate("FixMove");
  f.step();
  EXPECT_EQ(f.robot.walk_calls, 0);
  EXPECT_EQ(f.robot.played.size(), 1u);
}

TEST(FixMove, AlignmentInTheSimulatorCoversTheRequestedDisplacementAndTheKickHits) {
  SimRig s;
  s.sim->robot().set_pose(Eigen::Vector3d(0, 0, 0));
  // The ball 14 cm too far and 4 cm too far left for kick_front_right's sweet spot (0.16, -0.05).
  s.sim->world().place_ball(Eigen::Vector2d(0.30, -0.09), Eigen::Vector2d::Zero());
  s.rig.choose("FixMove", "movement", "kick_front_right");
  s.rig.in("FixMove", "align_x", 0.14);
  s.rig.in("FixMove", "align_y", -0.04);
  s.rig.engine.activate("FixMove");
  while (s.phase() != "playing" && s.rig.t() < 6) s.step();
  ASSERT_EQ(s.phase(), "playing");
  const Eigen::Vector3d p = s.sim->robot().body().pose;
  EXPECT_NEAR(p.x(), 0.14, 0.015);
  EXPECT_NEAR(p.y(), -0.04, 0.015);
  const Eigen::Vector2d ball = s.sim->world().ball().pos;
  while (!s.rig.out("FixMove", "done") && s.rig.t() < 12) s.step();
  for (int i = 0; i < 300; ++i) s.step();
  const Eigen::Vector2d d = s.sim->world().ball().pos - ball;
  EXPECT_GT(d.norm(), 0.3) << "the kick missed the ball";
  EXPECT_NEAR(std::atan2(d.y(), d.x()), 0.0, 0.2);
}

TEST(FixMove, ReactivationRestartsTheMovement) {
  FakeRig f;
  f.rig.engine.activate("FixMove");
  f.step();
  ASSERT_EQ(f.robot.played.size(), 1u);
  f.robot.status = {false, 1.0, true, f.robot.status.id};
  f.step();
  EXPECT_TRUE(f.rig.out("FixMove", "done"));
  f.rig.engine.release(f.rig.c("FixMove"));
  f.rig.engine.activate("FixMove");
  EXPECT_FALSE(f.rig.out("FixMove", "done"));
  f.step();
  EXPECT_EQ(f.robot.played.size(), 2u);
  EXPECT_EQ(f.phase(), "playing");
  EXPECT_FALSE(f.rig.out("FixMove", "done"));
}

TEST(FixMove, AnotherMovementOrAnAbortIsNotClaimedDone) {
  {
    FakeRig f;
    f.rig.engine.activate("FixMove");
    f.step();
    f.robot.play(platform::JointSequence{"other", {}, {}, {}});  // someone else played
    f.robot.status.done = true;
    f.step();
    EXPECT_FALSE(f.rig.out("FixMove", "done"));
    EXPECT_EQ(f.phase(), "failed");
  }
  {
    FakeRig f;
    f.rig.engine.activate("FixMove");
    f.step();
    f.robot.status.playing = false;  // a fall aborted it: neither playing nor done
    f.step();
    EXPECT_FALSE(f.rig.out("FixMove", "done"));
    EXPECT_EQ(f.phase(), "failed");
  }
}

TEST(FixMove, EveryMovementInMotionsParsesAgainstTheRobotConfig) {
  FakeRobot robot;
  Rig rig{robot, {"FixMove"}};
  const platform::RobotConfig cfg = robot_config();
  const auto& spec = rig.c("FixMove").inputs()[static_cast<std::size_t>(rig.c("FixMove").input_index("movement"))];
  std::set<std::string> choices(spec.choices.begin(), spec.choices.end());
  std::set<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(platform::motions_dir()))
    if (e.path().extension() == ".mov") files.insert(e.path().stem().string());
  EXPECT_EQ(choices, files) << "FixMove's movement table and motions/ disagree";
  for (const auto& name : spec.choices) {
    const auto m = platform::load_movement(platform::motions_dir() + "/" + name + ".mov", cfg.joints);
    EXPECT_TRUE(m.ok()) << name << ": " << m.message();
    if (m.ok()) {
      EXPECT_EQ(m.value->name, name);
      EXPECT_GT(m.value->duration(), 0.5) << name;
    }
  }
}

// kick_front_left.mov copied into a folder of its own, and a library reading that folder; line 3
// ("8 8 0": LAnkleRoll first) can be rewritten.
struct KickCopy {
  TempDir dir;
  std::string good = read(platform::motions_dir() + "/kick_front_left.mov");
  std::string path = dir.write("kick_front_left.mov", good);
  primitives::MotionLibrary library{dir.path()};
  // The file with line 3's first angle replaced by `angle`.
  std::string with_line3(const std::string& angle) const {
    std::string s = good;
    s.replace(s.find("\n8 8 0\n") + 1, 1, angle);
    return s;
  }
};

TEST(FixMove, ABrokenFileIsRefusedWithItsLocationAndTheLastGoodOneKeepsPlaying) {
  KickCopy kick;
  const std::string& path = kick.path;
  FakeRig f;
  f.rig.engine.provide(&kick.library);
  f.rig.choose("FixMove", "movement", "kick_front_left");
  f.rig.engine.activate("FixMove");
  f.step();
  ASSERT_EQ(f.robot.played.size(), 1u);
  const platform::JointSequence first = f.robot.played[0];

  // Mid-movement, the file gets an angle outside LAnkleRoll's range (line 3, column 1).
  kick.dir.write("kick_front_left.mov", kick.with_line3("99"));
  f.robot.status.progress = 0.5;
  f.step();
  EXPECT_EQ(f.phase(), "playing");  // not cut: nothing is reloaded while it plays
  EXPECT_EQ(f.robot.played.size(), 1u);
  f.robot.status = {false, 1.0, true, f.robot.status.id};
  f.step();
  EXPECT_TRUE(f.rig.out("FixMove", "done"));
  EXPECT_TRUE(f.rig.errors.empty());

  // The next activation refuses the edit, says where, and plays the last good version.
  f.rig.engine.release(f.rig.c("FixMove"));
  f.rig.engine.activate("FixMove");
  f.step();
  ASSERT_EQ(f.rig.errors.size(), 1u);
  EXPECT_NE(f.rig.errors[0].find(path + ":3:1: error: angle 99 deg of LAnkleRoll"), std::string::npos)
      << f.rig.errors[0];
  ASSERT_EQ(f.robot.played.size(), 2u);
  EXPECT_EQ(f.robot.played[1].angles, first.angles);
  EXPECT_EQ(f.phase(), "playing");
  EXPECT_EQ(f.rig.c("FixMove").stats().errors, 1u);

  // Fixed again: the new text plays.
  kick.dir.write("kick_front_left.mov", kick.with_line3("5"));
  f.rig.engine.release(f.rig.c("FixMove"));
  f.rig.engine.activate("FixMove");
  f.step();
  ASSERT_EQ(f.robot.played.size(), 3u);
  EXPECT_NE(f.robot.played[2].angles, first.angles);
  EXPECT_EQ(f.rig.errors.size(), 1u);
}

TEST(MotionLibrary, ARefusedFileComesBackWithItsErrorsAndTheLastGoodVersionStays) {
  KickCopy kick;
  primitives::MotionLibrary& library = kick.library;
  FakeRig f;
  EXPECT_EQ(library.last_good("kick_front_left"), nullptr);
  const auto first = library.load("kick_front_left", f.robot);
  ASSERT_TRUE(first.ok()) << first.message();
  ASSERT_NE(*first, nullptr);
  EXPECT_EQ(library.load("kick_front_left", f.robot).value, first.value) << "unchanged text: the same sequence";

  kick.dir.write("kick_front_left.mov", kick.with_line3("99"));
  const auto refused = library.load("kick_front_left", f.robot);
  EXPECT_FALSE(refused.ok());
  EXPECT_FALSE(refused.value) << "a refused file has no value";
  ASSERT_FALSE(refused.diagnostics.empty());
  EXPECT_EQ(refused.diagnostics[0].str().rfind(kick.path + ":3:1: error: angle 99 deg of LAnkleRoll", 0), 0u)
      << refused.message();
  EXPECT_EQ(library.last_good("kick_front_left"), *first);

  const auto missing = library.load("no_such_move", f.robot);
  EXPECT_FALSE(missing.ok());
  EXPECT_EQ(missing.message(), kick.dir.path() + "/no_such_move.mov: error: cannot open movement file\n");
  EXPECT_EQ(library.last_good("no_such_move"), nullptr);
}

TEST(FixMove, WithoutAnyGoodVersionItFailsAndReports) {
  TempDir dir;
  const std::string path = dir.write("getup_back.mov", "getup_back\nNoSuchJoint\n10\n1.0\n");
  primitives::MotionLibrary library(dir.path());
  FakeRig f;
  f.rig.engine.provide(&library);
  f.rig.choose("FixMove", "movement", "getup_back");
  f.rig.engine.activate("FixMove");
  f.step();
  EXPECT_TRUE(f.robot.played.empty());
  EXPECT_EQ(f.phase(), "failed");
  EXPECT_FALSE(f.rig.out("FixMove", "done"));
  ASSERT_EQ(f.rig.errors.size(), 1u);
  EXPECT_NE(f.rig.errors[0].find(path + ":2:1: error: unknown joint 'NoSuchJoint'"), std::string::npos)
      << f.rig.errors[0];
}

TEST(FixMove, StoppingWhileAligningStopsTheWalk) {
  FakeRig f;
  f.rig.in("FixMove", "align_x", 0.2);
  f.rig.engine.activate("FixMove");
  f.step();
  EXPECT_TRUE(f.robot.walking());
  f.rig.engine.release(f.rig.c("FixMove"));
  EXPECT_FALSE(f.robot.walking());
  EXPECT_TRUE(f.robot.played.empty());
  EXPECT_EQ(f.phase(), "idle");
}

}  // namespace
}  // namespace activa::test
