// Both ends of the GameController link over loopback UDP: the simulated GameController and the
// robot's link, on ports the system picks (never a fixed port, so runs never collide), driven by
// simulated time: every socket is polled without blocking on the loop's 10 ms schedule, and
// nothing sleeps. Loopback delivers a datagram before sendto returns (or, on a busy machine, a
// moment later: the robot's side then waits for the packet sent), so each run is the same.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "platform/gamecontroller/game_controller.hpp"
#include "platform/gamecontroller/robot_link.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;
constexpr std::uint32_t kLoopback = 0x7f000001;

struct Pair {
  gc::GameController controller;
  std::unique_ptr<gc::RobotLink> link;
  std::uint8_t team, player;
  double t = 0;

  explicit Pair(gc::GameControllerConfig c = {}, std::uint8_t team_number = 1, std::uint8_t player_number = 2)
      : controller(on_loopback(c)), team(team_number), player(player_number) {}

  static gc::GameControllerConfig on_loopback(gc::GameControllerConfig c) {
    c.bind = {kLoopback, 0};
    return c;
  }
  // The GameController binds first, so the robot's answers can be addressed to its port.
  void open() {
    ASSERT_EQ(controller.open(), "");
    gc::LinkConfig l;
    l.team_number = team;
    l.player_number = player;
    l.listen = {kLoopback, 0};
    l.return_port = controller.local().port;
    link = std::make_unique<gc::RobotLink>(l);
    ASSERT_EQ(link->open(), "");
    controller.send_to(link->local());
  }
  // One 10 ms cycle: GameController, then the robot's network side, as the simulator runs them.
  void cycle(const gc::RobotReport& r = {}) {
    const std::uint64_t sent = controller.packets_sent();
    controller.step(t);
    if (controller.packets_sent() != sent) link->wait(1.0);  // as GameSession does: read in this cycle
    link->poll(t);
    link->report(r);
    t += 0.01;
  }
  void run_until(double end, const gc::RobotReport& r = {}) {
    while (t < end - 1e-9) cycle(r);
  }
};

TEST(GameControllerLink, ReturnMessagesAtAboutOneHertzWhileControlMessagesArrive) {
  Pair p;
  p.open();
  gc::RobotReport r;
  r.pose = {-1500.0f, 250.0f, 0.5f};
  r.ball_age = 0.25f;
  r.ball = {800.0f, -100.0f};
  p.run_until(20.0, r);
  const auto& got = p.controller.returns();
  ASSERT_GE(got.size(), 19u);
  ASSERT_LE(got.size(), 21u);
  for (std::size_t i = 1; i < got.size(); ++i) {
    const double gap = got[i].t - got[i - 1].t;
    EXPECT_GE(gap, 0.9) << i;
    EXPECT_LE(gap, 1.1) << i;
  }
  const gc::ReturnMessage& m = got.back().message;
  EXPECT_EQ(m.team_number, 1);
  EXPECT_EQ(m.player_number, 2);
  EXPECT_EQ(m.fallen, 0);
  EXPECT_EQ(m.pose, r.pose);
  EXPECT_EQ(m.ball_age, 0.25f);
  EXPECT_EQ(m.ball, r.ball);
  EXPECT_EQ(p.controller.return_counts().ignored(), 0u);
  // About twice a second, plus one at every state change (initial -> ready at 2 s).
  EXPECT_NEAR(static_cast<double>(p.controller.packets_sent()), 41, 2);
  gc::LinkView v;
  ASSERT_TRUE(p.link->view(v));
  EXPECT_TRUE(v.connected);
  EXPECT_EQ(v.counts.accepted, p.controller.packets_sent());
  EXPECT_EQ(v.counts.ignored(), 0u);
  EXPECT_EQ(v.answers, got.size());
  EXPECT_EQ(v.message.state, static_cast<std::uint8_t>(gc::State::Ready));
  EXPECT_EQ(v.gamecontroller.address, kLoopback);
  EXPECT_EQ(v.gamecontroller.port, p.controller.local().port);
}

TEST(GameControllerLink, AnswersStopTwoSecondsAfterTheGameControllerStops) {
  Pair p;
  p.open();
  p.run_until(10.0);
  p.controller.silence(true);
  const std::size_t before = p.controller.returns().size();
  p.run_until(30.0);
  const std::vector<gc::ReceivedReturn> got = p.controller.returns();
  ASSERT_GT(got.size(), before);  // the last message at ~9.5 s is still answered for 2 s
  EXPECT_LE(got.back().t, 9.5 + 2.0 + 0.02);
  EXPECT_LE(got.size() - before, 2u);
  gc::LinkView v;
  ASSERT_TRUE(p.link->view(v));
  EXPECT_FALSE(v.connected);
  // Back on: its next message (within 0.5 s) is answered at once, then about once a second.
  p.controller.silence(false);
  p.run_until(35.0);
  ASSERT_GT(p.controller.returns().size(), got.size());
  EXPECT_LE(p.controller.returns().at(got.size()).t, 30.5 + 0.02);
  EXPECT_GE(p.controller.returns().size() - got.size(), 4u);
  ASSERT_TRUE(p.link->view(v));
  EXPECT_TRUE(v.connected);
}

TEST(GameControllerLink, AGameOfOtherTeamsIsIgnoredAndNeverAnswered) {
  gc::GameControllerConfig c;
  c.our_team = 7;
  c.their_team = 8;
  Pair p(c, /*team=*/1);
  p.open();
  p.run_until(5.0);
  gc::LinkView v;
  ASSERT_TRUE(p.link->view(v));
  EXPECT_FALSE(v.connected);
  EXPECT_EQ(v.counts.accepted, 0u);
  EXPECT_EQ(v.counts.other_teams, p.controller.packets_sent());
  EXPECT_TRUE(p.controller.returns().empty());
}

TEST(GameControllerLink, MalformedDatagramsAreCountedAndTheLinkGoesOn) {
  Pair p;
  p.open();
  gc::UdpSocket junk;
  ASSERT_EQ(junk.open({kLoopback, 0}), "");
  std::vector<std::uint8_t> big(1000, 'R'), small(3, 0);
  gc::ControlBytes old = gc::write_control(p.controller.message());
  old[4] = 17;
  gc::ControlBytes header = gc::write_control(p.controller.message());
  header[0] = 'X';
  for (int i = 0; i < 3; ++i) {
    junk.send_to(big, p.link->local());
    junk.send_to(small, p.link->local());
    junk.send_to(old, p.link->local());
    junk.send_to(header, p.link->local());
    p.run_until(p.t + 1.0);
  }
  gc::LinkView v;
  ASSERT_TRUE(p.link->view(v));
  EXPECT_EQ(v.counts.wrong_size, 6u);
  EXPECT_EQ(v.counts.wrong_version, 3u);
  EXPECT_EQ(v.counts.wrong_header, 3u);
  EXPECT_EQ(v.counts.accepted, p.controller.packets_sent());
  EXPECT_TRUE(v.connected);
  EXPECT_GE(p.controller.returns().size(), 2u);
}

// A robot's return message that the GameController must drop is counted, not kept.
TEST(GameControllerLink, TheGameControllerDropsBadReturnMessages) {
  Pair p({}, 1, /*player=*/1);
  p.open();
  gc::UdpSocket robot;
  ASSERT_EQ(robot.open({kLoopback, 0}), "");
  gc::ReturnMessage m;
  m.team_number = 1;
  m.player_number = 0;  // not a player number
  robot.send_to(gc::write_return(m), p.controller.local());
  m.player_number = 3;
  m.pose[0] = std::nanf("");
  robot.send_to(gc::write_return(m), p.controller.local());
  m.pose[0] = 0;
  m.team_number = 99;  // not in this game
  robot.send_to(gc::write_return(m), p.controller.local());
  p.cycle();  // the GameController reads them, then sends; the link answers
  p.cycle();  // the GameController reads the answer
  EXPECT_EQ(p.controller.return_counts().bad_value, 2u);
  EXPECT_EQ(p.controller.return_counts().other_teams, 1u);
  EXPECT_EQ(p.controller.returns().size(), 1u);  // the link's answer to the first control message
}

// The half as the league plays it, on the GameController's clock alone.
TEST(GameControllerRules, AHalfGoesInitialReadySetPlayingAndReadyAgainAfterAGoal) {
  gc::GameControllerConfig c;
  c.half_s = 20;
  Pair p(c);
  p.open();
  p.run_until(1.0);
  EXPECT_EQ(p.controller.state(), gc::State::Initial);
  p.run_until(2.5);
  EXPECT_EQ(p.controller.state(), gc::State::Ready);
  EXPECT_EQ(p.controller.message().kicking_team, 1);
  EXPECT_EQ(p.controller.message().secondary_time, 45);
  p.run_until(47.5);
  EXPECT_EQ(p.controller.state(), gc::State::Set);
  p.run_until(52.5);
  EXPECT_EQ(p.controller.state(), gc::State::Playing);
  EXPECT_EQ(p.controller.message().secs_remaining, 20);
  EXPECT_EQ(p.controller.message().secondary_time, 10);  // the kick-off hold
  p.run_until(57.5);
  EXPECT_EQ(p.controller.message().secs_remaining, 15);
  p.controller.goal(/*ours=*/true, p.t);
  EXPECT_EQ(p.controller.state(), gc::State::Ready);
  EXPECT_EQ(p.controller.message().teams[0].score, 1);
  EXPECT_EQ(p.controller.message().kicking_team, 2) << "the team that conceded kicks off";
  p.run_until(110.0);  // ready 45 s, set 5 s, then the remaining 15 s of the half
  EXPECT_EQ(p.controller.state(), gc::State::Playing);
  p.run_until(125.0);
  EXPECT_EQ(p.controller.state(), gc::State::Finished);
  const auto changes = p.controller.take_state_changes();
  std::vector<gc::State> seen;
  for (const auto& ch : changes) seen.push_back(ch.to);
  EXPECT_EQ(seen, (std::vector<gc::State>{gc::State::Ready, gc::State::Set, gc::State::Playing, gc::State::Ready,
                                          gc::State::Set, gc::State::Playing, gc::State::Finished}));
  EXPECT_NEAR(changes.back().t, 2 + 45 + 5 + 5 + 45 + 5 + 15, 0.05);  // a cycle late at most per state
  gc::LinkView v;
  ASSERT_TRUE(p.link->view(v));
  EXPECT_EQ(v.message.state, static_cast<std::uint8_t>(gc::State::Finished));
  EXPECT_EQ(v.message.teams[0].score, 1);
}

TEST(GameControllerRules, APenaltyCountsDownAndEndsOnItsOwn) {
  Pair p;
  p.open();
  p.run_until(10.0);
  p.controller.penalise(2, gc::Penalty::LeavingTheField, 45, p.t);
  p.cycle();  // sent at once
  gc::LinkView v;
  ASSERT_TRUE(p.link->view(v));
  EXPECT_EQ(v.message.teams[0].players[1].penalty, static_cast<std::uint8_t>(gc::Penalty::LeavingTheField));
  EXPECT_EQ(v.message.teams[0].players[1].secs_till_unpenalised, 45);
  p.run_until(40.5);
  ASSERT_TRUE(p.link->view(v));
  EXPECT_EQ(v.message.teams[0].players[1].secs_till_unpenalised, 15);
  EXPECT_TRUE(p.controller.take_unpenalised().empty());
  p.run_until(56.0);
  EXPECT_FALSE(p.controller.penalised(2));
  EXPECT_EQ(p.controller.take_unpenalised(), std::vector<std::uint8_t>{2});
  ASSERT_TRUE(p.link->view(v));
  EXPECT_EQ(v.message.teams[0].players[1].penalty, 0);
}

// The referee's clock off (a person at the Manager runs the game): the states stay until a button
// moves them on, the half's clock still runs in playing, and a penalty lifted by hand is told
// like one that ran out, so the simulator puts the robot back.
TEST(GameControllerRules, WithTheRefereesClockOffOnlyTheButtonsMoveTheGameOn) {
  Pair p;
  p.open();
  p.controller.set_automatic(false);
  p.run_until(60.0);  // well past initial (2 s) and ready (45 s)
  EXPECT_EQ(p.controller.state(), gc::State::Initial);
  p.controller.next_state(p.t);
  p.controller.next_state(p.t);
  p.controller.next_state(p.t);
  p.run_until(70.0);
  EXPECT_EQ(p.controller.state(), gc::State::Playing);
  EXPECT_NEAR(p.controller.message().secs_remaining, 590, 1);  // the half's clock ran for the 10 s of playing
  p.controller.penalise(2, gc::Penalty::Pushing, 45, p.t);
  p.run_until(75.0);
  EXPECT_TRUE(p.controller.penalised(2));
  p.controller.unpenalise(2);
  p.controller.unpenalise(2);  // twice: told once
  EXPECT_EQ(p.controller.take_unpenalised(), std::vector<std::uint8_t>{2});
  p.controller.unpenalise(3);  // never penalised: nothing to tell
  EXPECT_TRUE(p.controller.take_unpenalised().empty());
  p.cycle();
  gc::LinkView v;
  ASSERT_TRUE(p.link->view(v));
  EXPECT_EQ(v.message.teams[0].players[1].penalty, 0);
  EXPECT_EQ(v.message.state, static_cast<std::uint8_t>(gc::State::Playing));
}

// The network side on its own thread (a real robot): the loop side reads and reports at will
// and is never blocked. Waits only on the socket (for the answer) with a generous deadline; the
// ThreadSanitizer build of this test is what checks the hand-over.
TEST(GameControllerLink, OnItsOwnThreadTheLoopSideNeverWaits) {
  gc::UdpSocket controller;
  ASSERT_EQ(controller.open({kLoopback, 0}), "");
  gc::LinkConfig c;
  c.team_number = 3;
  c.player_number = 4;
  c.listen = {kLoopback, 0};
  c.return_port = controller.local().port;
  c.answer_every_s = 0.05;  // several answers while the loop side runs
  gc::RobotLink link(c);
  ASSERT_EQ(link.open(), "");
  link.start();
  gc::ControlMessage m;
  m.teams[0].team_number = 3;
  m.teams[1].team_number = 9;
  m.state = static_cast<std::uint8_t>(gc::State::Set);
  std::atomic<bool> done{false};
  std::uint64_t views = 0, busy = 0;
  std::thread loop([&] {  // the control loop: never blocks
    gc::LinkView v;
    gc::RobotReport r;
    while (!done) {
      if (link.view(v)) ++views; else ++busy;
      r.pose[0] += 1;
      link.report(r);
      std::this_thread::yield();
    }
  });
  std::optional<gc::ReturnMessage> answer;
  int answers = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::array<std::uint8_t, 64> buf{};
  while (answers < 3 && std::chrono::steady_clock::now() < deadline) {
    m.packet_number++;
    controller.send_to(gc::write_control(m), link.local());
    if (controller.wait(0.2))
      while (const auto d = controller.receive(buf))
        if ((answer = gc::parse_return(std::span(buf.data(), d->size)))) ++answers;
  }
  done = true;
  loop.join();
  link.stop();
  ASSERT_EQ(answers, 3) << "return messages within 20 s";
  EXPECT_EQ(answer->team_number, 3);
  EXPECT_EQ(answer->player_number, 4);
  gc::LinkView v;
  ASSERT_TRUE(link.view(v));
  EXPECT_GE(v.counts.accepted, 1u);
  EXPECT_EQ(v.message.state, static_cast<std::uint8_t>(gc::State::Set));
  EXPECT_GT(views, 0u);
  std::printf("loop side: %llu views, %llu found the lock busy\n", static_cast<unsigned long long>(views),
              static_cast<unsigned long long>(busy));
}

}  // namespace
}  // namespace activa::test
