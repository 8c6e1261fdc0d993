// The two files a game reads: the robot's player config (platform/config/player.yaml) and a
// scenario's game: section. Errors come back located, every one of them, never as a crash.
#include <gtest/gtest.h>

#include "platform/gamecontroller/player_config.hpp"
#include "platform/sim/scenario.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;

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
  const std::string e = c.message();
  EXPECT_NE(e.find("p.yaml:1:16: error: player_number must be 1..20"), std::string::npos) << e;
  EXPECT_NE(e.find("p.yaml:2:14: error: team_number must be 1..254"), std::string::npos) << e;
  EXPECT_NE(e.find("p.yaml:3:1: error: unknown key 'team'"), std::string::npos) << e;
  EXPECT_NE(e.find("address must be a dotted IPv4 address"), std::string::npos) << e;
  EXPECT_NE(e.find("port must be 0..65535"), std::string::npos) << e;
  EXPECT_FALSE(gc::parse_player_config("player_number: 2\n", "p.yaml").ok()) << "team_number is required";
  EXPECT_FALSE(gc::parse_player_config("[1, 2", "p.yaml").ok());
  EXPECT_FALSE(gc::load_player_config("/nonexistent/player.yaml").ok());
}

TEST(PlayerConfig, ReadThroughTheYamlLayerOfEveryUserFile) {
  // An unknown key anywhere, with the keys it could have been.
  const auto typo = gc::parse_player_config("player_number: 2\nteam_number: 5\ngamecontroller:\n  adress: 10.0.0.1\n", "p.yaml");
  EXPECT_FALSE(typo.ok());
  EXPECT_EQ(typo.message(),
            "p.yaml:4:3: error: unknown key 'adress' in gamecontroller (expected one of: address, port, return_port)\n");
  // Numbers decimal only, each key once, no anchors.
  const auto hex = gc::parse_player_config("player_number: 0x2\nteam_number: 5\n", "p.yaml");
  EXPECT_EQ(hex.message(),
            "p.yaml:1:16: error: 'player_number' must be an integer (write numbers in decimal: 0x, 0o and 0b are not read)\n");
  const auto twice = gc::parse_player_config("player_number: 2\nteam_number: 5\nplayer_number: 3\n", "p.yaml");
  EXPECT_EQ(twice.message(), "p.yaml:3:1: error: duplicate key 'player_number' (first at line 1)\n");
  const auto anchor = gc::parse_player_config("player_number: &n 2\nteam_number: *n\n", "p.yaml");
  EXPECT_FALSE(anchor.ok());
  EXPECT_EQ(anchor.message().rfind("p.yaml:1:", 0), 0u) << anchor.message();
  EXPECT_NE(anchor.message().find(": error: YAML anchors (&name) are not allowed"), std::string::npos) << anchor.message();
  const auto list = gc::parse_player_config("- 1\n- 2\n", "p.yaml");
  EXPECT_EQ(list.message(), "p.yaml:1:1: error: a player config must be a map (player_number, team_number, gamecontroller)\n");
  // The file itself: one clean line, no position.
  EXPECT_EQ(gc::load_player_config("/nonexistent/player.yaml").message(),
            "/nonexistent/player.yaml: error: cannot open player config\n");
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
  const std::string e = s.message();
  EXPECT_NE(e.find("s.yaml:2:3: error: unknown key 'ready'"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:3:10: error: set_s must not be negative"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:4:12: error: kickoff must be ours or theirs"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:6:35: error: unknown penalty 'tripping'"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:7:7: error: a game event needs exactly one of penalise, goal, state"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown state 'halftime'"), std::string::npos) << e;
  EXPECT_NE(e.find("goal must be ours or theirs, found 'everyone'"), std::string::npos) << e;
}

TEST(GameScript, ReadThroughTheYamlLayerOfEveryUserFile) {
  // Unknown keys in a game event and in its penalty, each at its place and named with its map.
  const auto s = platform::parse_scenario(
      "game:\n"
      "  events:\n"
      "    - {t: 5, goal: ours, when: 3}\n"
      "    - {t: 9, penalise: {penalty: pushing, sec: 30}}\n",
      "s.yaml");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            "s.yaml:3:26: error: unknown key 'when' in a game event (expected one of: t, penalise, goal, state)\n"
            "s.yaml:4:43: error: unknown key 'sec' in penalise (expected one of: penalty, secs)\n");
  // Numbers decimal and finite; a duplicate key in the section.
  const auto hex = platform::parse_scenario("game:\n  ready_s: 0x2d\n  half_s: .inf\n", "s.yaml");
  EXPECT_EQ(hex.message(),
            "s.yaml:2:12: error: expected a number, found '0x2d' (write numbers in decimal: 0x, 0o and 0b are not read)\n"
            "s.yaml:3:11: error: expected a finite number, found '.inf'\n");
  const auto twice = platform::parse_scenario("game:\n  half_s: 300\n  half_s: 200\n", "s.yaml");
  EXPECT_EQ(twice.message(), "s.yaml:3:3: error: duplicate key 'half_s' (first at line 2)\n");
  // The event's line is the 1-based line of the file.
  const auto lines = platform::parse_scenario("duration: 5\ngame:\n  events:\n    - {t: 1, goal: ours}\n", "s.yaml");
  ASSERT_TRUE(lines.ok()) << lines.message();
  ASSERT_EQ(lines.value->game->events.size(), 1u);
  EXPECT_EQ(lines.value->game->events[0].line, 4);
}

}  // namespace
}  // namespace activa::test
