// Kicks: the ball leaves along the kicking foot's motion.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

struct KickResult {
  bool kicked = false;
  double direction_deg = 0.0;  // of the ball's travel, robot frame
  double distance = 0.0;
};

// Robot at the origin facing +x; ball at (bx, by) in its frame; plays the kick, waits 6 s.
KickResult kick(const std::string& file, double bx, double by) {
  auto sim = make_sim();
  sim->robot().set_pose(Eigen::Vector3d(0, 0, 0));
  sim->world().place_ball(Eigen::Vector2d(bx, by), Eigen::Vector2d::Zero());
  run(*sim, 0.1);
  const Eigen::Vector2d start = sim->world().ball().pos;
  sim->robot().play(motion(file, sim->setup().robot));
  run(*sim, 6.0);
  KickResult r;
  const Eigen::Vector2d d = sim->world().ball().pos - start;
  r.distance = d.norm();
  r.kicked = r.distance > 0.3;
  r.direction_deg = std::atan2(d.y(), d.x()) / kDeg;
  EXPECT_TRUE(sim->robot().movement().done);
  return r;
}

TEST(Kick, FrontRightSendsBallForward) {
  const KickResult r = kick("kick_front_right.mov", 0.16, -0.05);
  EXPECT_TRUE(r.kicked) << r.distance;
  EXPECT_NEAR(r.direction_deg, 0.0, 10.0);
}

TEST(Kick, FrontLeftSendsBallForward) {
  const KickResult r = kick("kick_front_left.mov", 0.16, 0.05);
  EXPECT_TRUE(r.kicked) << r.distance;
  EXPECT_NEAR(r.direction_deg, 0.0, 10.0);
}

TEST(Kick, LateralRightSendsBallToTheRight) {
  const KickResult r = kick("kick_lateral_right.mov", 0.10, -0.12);
  EXPECT_TRUE(r.kicked) << r.distance;
  EXPECT_NEAR(r.direction_deg, -90.0, 15.0);
}

TEST(Kick, LateralLeftSendsBallToTheLeft) {
  const KickResult r = kick("kick_lateral_left.mov", 0.10, 0.12);
  EXPECT_TRUE(r.kicked) << r.distance;
  EXPECT_NEAR(r.direction_deg, 90.0, 15.0);
}

TEST(Kick, DiagonalRightSendsBallAt45DegreesRight) {
  const KickResult r = kick("kick_diagonal_right.mov", 0.14, -0.12);
  EXPECT_TRUE(r.kicked) << r.distance;
  EXPECT_NEAR(r.direction_deg, -45.0, 15.0);
}

TEST(Kick, DiagonalLeftSendsBallAt45DegreesLeft) {
  const KickResult r = kick("kick_diagonal_left.mov", 0.14, 0.12);
  EXPECT_TRUE(r.kicked) << r.distance;
  EXPECT_NEAR(r.direction_deg, 45.0, 15.0);
}

TEST(Kick, NoBallNoKick) {
  const KickResult r = kick("kick_front_right.mov", 1.0, 1.0);
  EXPECT_FALSE(r.kicked);
}

}  // namespace
}  // namespace activa::platform
