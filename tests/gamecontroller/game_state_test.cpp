// The GameState component: the GameController's control message as outputs a behaviour reads,
// and the robot's answer built from Inertial and Perception. Here those two are stand-ins with
// the same names and outputs, set by the test; the link is polled on simulated time.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/core/engine.hpp"
#include "engine/core/registry.hpp"
#include "platform/gamecontroller/game_controller.hpp"
#include "platform/gamecontroller/robot_link.hpp"
#include "tests/support/status_fakes.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;
constexpr std::uint32_t kLoopback = 0x7f000001;

struct Rig {
  SimClock clock;
  Engine engine{clock, EngineOptions{100.0}};
  gc::GameController controller;
  std::unique_ptr<gc::RobotLink> link;
  Component* game_state = nullptr;
  FakeInertial* inertial = nullptr;
  FakePerception* perception = nullptr;

  explicit Rig(gc::GameControllerConfig c = config()) : controller(c) {
    for (const auto& r : registered_components())
      if (r.name == "GameState") game_state = &engine.add(r.make());
    inertial = static_cast<FakeInertial*>(&engine.add(std::make_unique<FakeInertial>()));
    perception = static_cast<FakePerception*>(&engine.add(std::make_unique<FakePerception>()));
  }
  static gc::GameControllerConfig config() {
    gc::GameControllerConfig c;
    c.our_team = 12;
    c.their_team = 34;
    c.bind = {kLoopback, 0};
    c.half_s = 60;
    return c;
  }
  void open(bool with_link = true) {
    ASSERT_EQ(controller.open(), "");
    if (with_link) {
      gc::LinkConfig l;
      l.team_number = 12;
      l.player_number = 3;
      l.listen = {kLoopback, 0};
      l.return_port = controller.local().port;
      link = std::make_unique<gc::RobotLink>(l);
      ASSERT_EQ(link->open(), "");
      controller.send_to(link->local());
      engine.provide<gc::RobotLink>(link.get());
    } else {
      controller.silence(true);  // nobody listens: never send to the default port 3838
    }
    engine.activate(*inertial);
    engine.activate(*perception);
    engine.activate(*game_state);
  }
  double t() const { return nanos_to_seconds(clock.now()); }
  void cycle() {
    const std::uint64_t sent = controller.packets_sent();
    controller.step(t());
    if (link && controller.packets_sent() != sent) link->wait(1.0);  // as GameSession does: read in this cycle
    if (link) link->poll(t());
    engine.cycle();
    clock.advance(engine.base_period());
  }
  void run_until(double end) {
    while (t() < end - 1e-9) cycle();
  }
  std::string choice(const char* port) const {
    const int i = game_state->output_index(port);
    EXPECT_GE(i, 0) << port;
    return game_state->outputs()[static_cast<std::size_t>(i)].format(game_state->output(i));
  }
  double number(const char* port) const { return game_state->output(game_state->output_index(port)); }
};

TEST(GameState, WithoutAGameControllerTheRobotPlays) {
  Rig rig;
  rig.open(/*with_link=*/false);
  rig.run_until(1.0);
  EXPECT_EQ(rig.choice("state"), "playing");
  EXPECT_EQ(rig.choice("penalty"), "none");
  EXPECT_EQ(rig.number("penalised"), 0);
  EXPECT_EQ(rig.number("connected"), 0);
}

TEST(GameState, PublishesTheGameControllersStateForOurTeam) {
  Rig rig;
  rig.open();
  rig.cycle();
  EXPECT_EQ(rig.choice("state"), "initial");
  EXPECT_EQ(rig.number("connected"), 1);
  EXPECT_EQ(rig.choice("kicking"), "none");
  rig.run_until(2.5);
  EXPECT_EQ(rig.choice("state"), "ready");
  EXPECT_EQ(rig.choice("kicking"), "ours");
  EXPECT_EQ(rig.number("secondary_time"), 45);
  rig.run_until(55);
  EXPECT_EQ(rig.choice("state"), "playing");
  EXPECT_EQ(rig.number("secs_remaining"), 58);
  rig.controller.goal(/*ours=*/false, rig.t());
  rig.cycle();
  EXPECT_EQ(rig.choice("state"), "ready");
  EXPECT_EQ(rig.number("their_score"), 1);
  EXPECT_EQ(rig.number("our_score"), 0);
  EXPECT_EQ(rig.choice("kicking"), "ours") << "we conceded, we kick off";
  rig.controller.penalise(3, gc::Penalty::Pushing, 30, rig.t());
  rig.cycle();  // sent at once, seen in the same cycle
  EXPECT_EQ(rig.choice("penalty"), "pushing");
  EXPECT_EQ(rig.number("penalised"), 1);
  EXPECT_EQ(rig.number("secs_till_unpenalised"), 30);
  rig.controller.penalise(3, gc::Penalty::Substitute, 30, rig.t());
  rig.cycle();
  EXPECT_EQ(rig.choice("penalty"), "substitute");
  rig.controller.penalise(2, gc::Penalty::Manual, 30, rig.t());  // a team mate
  rig.controller.unpenalise(3);
  rig.cycle();
  EXPECT_EQ(rig.choice("penalty"), "none");
  EXPECT_EQ(rig.number("penalised"), 0);
}

TEST(GameState, TwoSecondsWithoutControlMessagesItPlaysOnItsOwn) {
  Rig rig;
  rig.open();
  rig.run_until(5.0);
  EXPECT_EQ(rig.choice("state"), "ready");
  rig.controller.silence(true);
  rig.run_until(6.45);  // the last message came at 4.5 s
  EXPECT_EQ(rig.choice("state"), "ready");
  rig.run_until(6.6);
  EXPECT_EQ(rig.choice("state"), "playing");
  EXPECT_EQ(rig.number("connected"), 0);
}

TEST(GameState, AnswersWithFallenPoseAndBallInTheLeaguesUnits) {
  Rig rig;
  rig.open();
  rig.run_until(1.0);
  ASSERT_FALSE(rig.controller.returns().empty());
  EXPECT_EQ(rig.controller.returns().back().message.ball_age, -1.0f) << "never seen";
  rig.inertial->fallen.set(true);
  rig.perception->pose_valid.set(true);
  rig.perception->pose_x.set(-1.25);
  rig.perception->pose_y.set(0.5);
  rig.perception->pose_theta.set(90);
  rig.perception->ball_visible.set(true);
  rig.perception->ball_ground_valid.set(true);
  rig.perception->ball_ground_x.set(0.8);
  rig.perception->ball_ground_y.set(-0.1);
  rig.cycle();
  rig.perception->ball_visible.set(false);
  rig.perception->pose_valid.set(false);  // the pose stays the last one the goals gave
  const std::size_t before = rig.controller.returns().size();
  rig.run_until(3.2);
  ASSERT_GT(rig.controller.returns().size(), before);
  const auto& last = rig.controller.returns().back();
  const gc::ReturnMessage& m = last.message;
  EXPECT_EQ(m.player_number, 3);
  EXPECT_EQ(m.team_number, 12);
  EXPECT_EQ(m.fallen, 1);
  EXPECT_FLOAT_EQ(m.pose[0], -1250.0f);
  EXPECT_FLOAT_EQ(m.pose[1], 500.0f);
  EXPECT_FLOAT_EQ(m.pose[2], static_cast<float>(M_PI / 2));
  EXPECT_FLOAT_EQ(m.ball[0], 800.0f);
  EXPECT_FLOAT_EQ(m.ball[1], -100.0f);
  // Seen at 1.0 s. The answer carries the report of the cycle before it was sent, and arrives
  // a cycle after: two cycles older than the time it arrived.
  EXPECT_NEAR(m.ball_age, last.t - 1.0 - 0.02, 0.005);
}

}  // namespace
}  // namespace activa::test
