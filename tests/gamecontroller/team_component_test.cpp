// The Team component: two robots' engines, each with Team, stand-ins for Inertial and Perception
// and a fake robot, their links stepped over loopback UDP as the simulator steps them. The robot
// nearer the ball keeps it, the other leaves it, and each knows where the other saw it.
#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "engine/core/engine.hpp"
#include "engine/core/registry.hpp"
#include "platform/gamecontroller/team_link.hpp"
#include "primitives/team_play.hpp"
#include "tests/support/fake_robot.hpp"
#include "tests/support/status_fakes.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;

struct Robot {
  SimClock clock;
  Engine engine{clock, EngineOptions{100.0}};
  FakeRobot body;
  std::unique_ptr<gc::TeamLink> link;
  Component* team = nullptr;
  FakeInertial* inertial = nullptr;
  FakePerception* perception = nullptr;

  Robot(std::uint8_t player, std::uint16_t port) {
    gc::TeamLinkConfig c;
    c.team_number = 4;
    c.player_number = player;
    c.listen = {0, port};
    c.broadcast = 0x7fffffff;
    c.team_players = 2;
    c.stepped = true;
    link = std::make_unique<gc::TeamLink>(c);
    EXPECT_EQ(link->open(), "");
    for (const auto& r : registered_components())
      if (r.name == "Team") team = &engine.add(r.make());
    inertial = static_cast<FakeInertial*>(&engine.add(std::make_unique<FakeInertial>()));
    perception = static_cast<FakePerception*>(&engine.add(std::make_unique<FakePerception>()));
    engine.provide<platform::Robot>(&body);
    engine.provide<gc::TeamLink>(link.get());
    engine.activate(*inertial);
    engine.activate(*perception);
    engine.activate(*team);
  }
  // Where this robot stands and where it sees the ball (robot frame, m).
  void sees(double pose_x, double pose_y, double theta_deg, double ball_x, double ball_y) {
    perception->pose_valid.set(true);
    perception->pose_x.set(pose_x);
    perception->pose_y.set(pose_y);
    perception->pose_theta.set(theta_deg);
    perception->ball_visible.set(true);
    perception->ball_ground_valid.set(true);
    perception->ball_ground_x.set(ball_x);
    perception->ball_ground_y.set(ball_y);
  }
  void chase(bool on) { team->set_input(team->input_index("chasing"), on ? 1 : 0); }
  double out(const char* port) const { return team->output(team->output_index(port)); }
};

struct Pair {
  std::uint16_t port = [] {
    gc::UdpSocket s;
    EXPECT_EQ(s.open({0x7f000001, 0}), "");
    return s.local().port;
  }();
  std::array<std::unique_ptr<Robot>, 2> robots{std::make_unique<Robot>(1, port), std::make_unique<Robot>(2, port)};

  void run_for(double seconds) {
    const int cycles = static_cast<int>(seconds * 100 + 0.5);
    for (int i = 0; i < cycles; ++i) {
      std::uint64_t before = 0, after = 0;
      for (auto& r : robots) before += r->link->view().sent;
      for (auto& r : robots) r->engine.cycle();
      for (auto& r : robots) after += r->link->view().sent;
      for (auto& r : robots) {
        EXPECT_TRUE(r->link->await(r->link->datagrams() + (after - before), nanos_to_seconds(r->clock.now()), 1.0));
        r->clock.advance(r->engine.base_period());
      }
    }
  }
};

TEST(TeamComponent, TheRobotNearerTheBallKeepsItAndTheOtherLeavesIt) {
  Pair p;
  Robot& near = *p.robots[0];
  Robot& far = *p.robots[1];
  near.sees(-1.0, 0.0, 0.0, 0.5, 0.0);  // ball 0.5 m ahead
  far.sees(-2.5, 1.0, 0.0, 2.0, -1.0);  // the same ball, 2.2 m away and to the right
  near.chase(true);
  far.chase(true);
  p.run_for(3);
  EXPECT_EQ(near.out("mates"), 1);
  EXPECT_EQ(far.out("mates"), 1);
  EXPECT_LT(near.out("ball_cost"), far.out("ball_cost"));
  EXPECT_EQ(near.out("mate_has_ball"), 0) << "nearer: keeps it";
  EXPECT_EQ(far.out("mate_has_ball"), 1) << "farther: leaves it";
  // Each knows where the other saw the ball, in the field frame: (-0.5, 0).
  EXPECT_EQ(far.out("mate_ball_seen"), 1);
  EXPECT_NEAR(far.out("mate_ball_x"), -0.5, 1e-3);
  EXPECT_NEAR(far.out("mate_ball_y"), 0.0, 1e-3);
  EXPECT_NEAR(near.out("mate_ball_x"), -0.5, 1e-3);

  // The near one falls: its claim no longer counts, once its teammate has heard so.
  const double standing = near.out("ball_cost");
  near.inertial->fallen.set(true);
  p.run_for(3);
  EXPECT_EQ(far.out("mate_has_ball"), 0);
  EXPECT_DOUBLE_EQ(near.out("ball_cost"), standing + primitives::kFallenCost_s) << "a get-up costs time";
}

TEST(TeamComponent, WithoutALinkThereAreNoTeammates) {
  SimClock clock;
  Engine engine{clock, EngineOptions{100.0}};
  FakeRobot body;
  engine.provide<platform::Robot>(&body);
  Component* team = nullptr;
  for (const auto& r : registered_components())
    if (r.name == "Team") team = &engine.add(r.make());
  ASSERT_NE(team, nullptr);
  engine.activate(*team);
  for (int i = 0; i < 100; ++i) {
    engine.cycle();
    clock.advance(engine.base_period());
  }
  EXPECT_EQ(team->output(team->output_index("mates")), 0);
  EXPECT_EQ(team->output(team->output_index("mate_has_ball")), 0);
  EXPECT_EQ(team->output(team->output_index("ball_cost")), 1000) << "no ball seen";
}

}  // namespace
}  // namespace activa::test
