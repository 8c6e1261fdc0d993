// The two files a game reads: the robot's player config (platform/config/player.yaml) and a
// scenario's game: section. Errors come back located, every one of them, never as a crash.
#include <gtest/gtest.h>

#include "platform/gamecontroller/player_config.hpp"
#include "platform/sim/scenario.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;

std::string all(const std::vector<std::string>& errors) {
  std::string s;
  for (const auto& e : errors) s += e + "\n";
  return s;
}

TEST(PlayerConfig, TheShippedFileLoads) {
  const auto c = gc::load_player_config(gc::default_player_config_path());
  ASSERT_TRUE(c.ok()) << c.message();
  EXPECT_EQ(c.value->player_number, 1);
  EXPECT_EQ(c.value->team_number, 5);
  EXPECT_EQ(c.value->listen.address, 0u);
  EXPECT_EQ(c.value->listen.port, gc::kControlPort);
  EXPECT_EQ(c.value->return_port, gc::kReturnPort);
}

TEST(PlayerConfig, AddressAndPortsAreConfigurable) {
  const auto c = gc::parse_player_config(
      "player_number: 4\nteam_number: 33\ngamecontroller: {address: 127.0.0.1, port: 0, return_port: 40000}\n", "p.yaml");
  ASSERT_TRUE(c.ok()) << c.message();
  EXPECT_EQ(c.value->player_number, 4);
  EXPECT_EQ(c.value->team_number, 33);
  EXPECT_EQ(c.value->listen, (gc::Endpoint{0x7f000001, 0}));
  EXPECT_EQ(c.value->return_port, 40000);
}

TEST(PlayerConfig, EveryMistakeIsReportedWithItsPlace) {
  const auto c = gc::parse_player_config(
      "player_number: 21\nteam_number: 0\nteam: 3\ngamecontroller: {address: localhost, port: 70000}\n", "p.yaml");
  EXPECT_FALSE(c.ok());
  const std::string e = all(c.errors);
  EXPECT_NE(e.find("p.yaml:1:16: error: player_number must be 1..20"), std::string::npos) << e;
  EXPECT_NE(e.find("p.yaml:2:14: error: team_number must be 1..254"), std::string::npos) << e;
  EXPECT_NE(e.find("p.yaml:3:1: error: unknown key 'team'"), std::string::npos) << e;
  EXPECT_NE(e.find("address must be a dotted IPv4 address"), std::string::npos) << e;
  EXPECT_NE(e.find("port must be 0..65535"), std::string::npos) << e;
  EXPECT_FALSE(gc::parse_player_config("player_number: 2\n", "p.yaml").ok()) << "team_number is required";
  EXPECT_FALSE(gc::parse_player_config("[1, 2", "p.yaml").ok());
  EXPECT_FALSE(gc::load_player_config("/nonexistent/player.yaml").ok());
}

TEST(GameScript, AScenarioScriptsTheGame) {
  const auto s = platform::parse_scenario(
      "game:\n"
      "  ready_s: 20\n"
      "  half_s: 300\n"
      "  kickoff: theirs\n"
      "  opponent_team: 9\n"
      "  events:\n"
      "    - {t: 60, goal: theirs}\n"
      "    - {t: 30, penalise: {penalty: leaving_the_field}}\n"
      "    - {t: 90, state: finished}\n",
      "s.yaml");
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_TRUE(s.value->game);
  const platform::GameScript& g = *s.value->game;
  EXPECT_EQ(g.ready_s, 20);
  EXPECT_EQ(g.half_s, 300);
  EXPECT_FALSE(g.we_kick_off);
  EXPECT_EQ(g.opponent_team, 9);
  ASSERT_EQ(g.events.size(), 3u);
  EXPECT_EQ(g.events[0].kind, platform::GameEvent::Kind::Penalise);  // sorted by time
  EXPECT_EQ(g.events[0].penalty, gc::Penalty::LeavingTheField);
  EXPECT_EQ(g.events[0].secs, 45);
  EXPECT_EQ(g.events[1].kind, platform::GameEvent::Kind::Goal);
  EXPECT_FALSE(g.events[1].ours);
  EXPECT_EQ(g.events[2].state, gc::State::Finished);
  EXPECT_FALSE(platform::parse_scenario("duration: 5\n", "s.yaml").value->game) << "no game: section, no game";
}

TEST(GameScript, EveryMistakeIsReportedWithItsPlace) {
  const auto s = platform::parse_scenario(
      "game:\n"
      "  ready: 20\n"
      "  set_s: -1\n"
      "  kickoff: us\n"
      "  events:\n"
      "    - {t: 30, penalise: {penalty: tripping}}\n"
      "    - {t: 40, goal: ours, state: ready}\n"
      "    - {t: 50, state: halftime}\n"
      "    - {t: 60, goal: everyone}\n",
      "s.yaml");
  EXPECT_FALSE(s.ok());
  const std::string e = all(s.errors);
  EXPECT_NE(e.find("s.yaml:2:3: error: unknown key 'ready'"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:3:10: error: set_s must not be negative"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:4:12: error: kickoff must be ours or theirs"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:6:35: error: unknown penalty 'tripping'"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:7:7: error: a game event needs exactly one of penalise, goal, state"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown state 'halftime'"), std::string::npos) << e;
  EXPECT_NE(e.find("goal must be ours or theirs, found 'everyone'"), std::string::npos) << e;
}

}  // namespace
}  // namespace activa::test
