// The game in the Manager: what the robot heard from the GameController (state, score, our
// penalty) and the simulated GameController's buttons, pressed over the API with a real client
// on loopback while the Game plays in the simulator.
#include "tests/manager/fixture.hpp"

namespace activa::test {
namespace {

using nlohmann::json;

std::string output(const ManagedSim& m, const std::string& component, const std::string& name) {
  const json c = m.component(component);
  for (const auto& o : c["outputs"])
    if (o["name"] == name) return o["value"].is_string() ? o["value"].get<std::string>() : o["value"].dump();
  ADD_FAILURE() << component << " has no output " << name;
  return {};
}

ManagedSimOptions with_game() {
  ManagedSimOptions o;
  o.game = true;
  o.root = "Game";
  return o;
}

// Cycles until the robot heard `state` (GET /api/v1/game), at most `max` cycles.
bool until_state(ManagedSim& m, const std::string& state, int max = 300) {
  return m.cycle_until([&] { return m.get("/api/v1/game").value("state", "") == state; }, max);
}

TEST(ManagerGame, TheButtonsRunTheGameOnceTheRefereesClockIsOff) {
  ManagedSim m(with_game());
  ASSERT_TRUE(m.ok);
  EXPECT_TRUE(m.get("/api/v1")["has"]["game"].get<bool>());
  ASSERT_TRUE(until_state(m, "initial"));
  json g = m.get("/api/v1/game");
  EXPECT_EQ(g["gamecontroller"], "simulated");
  EXPECT_TRUE(g["automatic"].get<bool>());
  EXPECT_EQ(g["team"], 5);
  EXPECT_EQ(g["player"], 2);
  EXPECT_EQ(g["me"]["penalty"], "none");

  // While the referee's clock runs, the buttons are refused: it would undo them.
  const manager::Answer refused = m.client().post("/api/v1/game/next", "");
  EXPECT_EQ(refused.status, 409) << refused.body;
  EXPECT_NE(refused.body.find("referee"), std::string::npos) << refused.body;

  EXPECT_EQ(m.client().post("/api/v1/game/referee", R"({"automatic": false})").status, 202);
  m.cycles(400);  // 4 s: past the 2 s of initial the clock would have allowed
  g = m.get("/api/v1/game");
  EXPECT_FALSE(g["automatic"].get<bool>());
  EXPECT_EQ(g["state"], "initial");
  EXPECT_EQ(output(m, "GameState", "state"), "initial");
  EXPECT_EQ(g["records"].back()["what"], "referee manual");

  EXPECT_EQ(m.client().post("/api/v1/game/next", "").status, 202);
  ASSERT_TRUE(until_state(m, "ready"));
  m.cycles(2);
  EXPECT_EQ(output(m, "GameState", "state"), "ready") << "the robot's component reads what the button sent";
  EXPECT_EQ(m.state_of("Game"), "Ready");

  EXPECT_EQ(m.client().post("/api/v1/game/state", R"({"state": "playing"})").status, 202);
  ASSERT_TRUE(until_state(m, "playing"));

  // A penalty takes the robot off the field; lifting it puts the robot back at the side line.
  EXPECT_EQ(m.client().post("/api/v1/game/penalty", R"({"penalty": "pushing", "secs": 30})").status, 202);
  ASSERT_TRUE(m.cycle_until([&] { return m.get("/api/v1/game")["me"]["penalty"] == "pushing"; }, 300));
  m.cycles(2);
  const double half_width = m.sim->world().field().half_width();
  EXPECT_GT(std::abs(m.sim->robot().body().pose.y()), half_width + 0.2) << "off the field";
  EXPECT_EQ(output(m, "GameState", "penalty"), "pushing");
  const json penalised = m.get("/api/v1/game");
  EXPECT_LE(penalised["me"]["secs_till_unpenalised"].get<int>(), 30);
  EXPECT_EQ(m.client().del("/api/v1/game/penalty").status, 202);
  ASSERT_TRUE(m.cycle_until([&] { return m.get("/api/v1/game")["me"]["penalty"] == "none"; }, 300));
  m.cycles(2);
  EXPECT_NEAR(std::abs(m.sim->robot().body().pose.y()), half_width, 0.05) << "back at the side line";

  // A goal for them: the score, then ready with our kick-off.
  EXPECT_EQ(m.client().post("/api/v1/game/goal", R"({"team": "theirs"})").status, 202);
  ASSERT_TRUE(until_state(m, "ready"));
  g = m.get("/api/v1/game");
  ASSERT_EQ(g["teams"].size(), 2u);
  EXPECT_TRUE(g["teams"][0]["ours"].get<bool>());
  EXPECT_EQ(g["teams"][0]["score"], 0);
  EXPECT_EQ(g["teams"][1]["score"], 1);
  EXPECT_TRUE(g["we_kick_off"].get<bool>());
  EXPECT_EQ(m.client().post("/api/v1/game/goal", R"({"team": "ours"})").status, 409) << "only while playing";

  // The referee's clock back on: it moves the game on by itself again.
  EXPECT_EQ(m.client().post("/api/v1/game/referee", R"({"automatic": true})").status, 202);
  EXPECT_TRUE(until_state(m, "set", 5000));
}

TEST(ManagerGame, HostileButtonPressesChangeNothing) {
  ManagedSim m(with_game());
  ASSERT_TRUE(m.ok);
  m.client().post("/api/v1/game/referee", R"({"automatic": false})");
  ASSERT_TRUE(until_state(m, "initial"));
  const std::uint64_t before = m.last_command();
  for (const char* bad : {R"({"state": "bogus"})", R"({"state": 3})", R"({})", "not json"})
    EXPECT_EQ(m.client().post("/api/v1/game/state", bad).status, 400) << bad;
  for (const char* bad : {R"({"penalty": "none"})", R"({"penalty": "shouting"})", R"({"secs": 1e9})", R"({"secs": -1})"})
    EXPECT_EQ(m.client().post("/api/v1/game/penalty", bad).status, 400) << bad;
  for (const char* bad : {R"({"automatic": "no"})", R"({})"})
    EXPECT_EQ(m.client().post("/api/v1/game/referee", bad).status, 400) << bad;
  EXPECT_EQ(m.client().post("/api/v1/game/goal", R"({"team": "both"})").status, 400);
  EXPECT_EQ(m.client("wrong-token").post("/api/v1/game/next", "").status, 401);
  EXPECT_EQ(m.client("wrong-token").get("/api/v1/game").status, 401);
  m.cycles(3);
  EXPECT_EQ(m.last_command(), before) << "no refused request became a command";
  EXPECT_EQ(m.get("/api/v1/game")["state"], "initial");
}

TEST(ManagerGame, WithoutAGameControllerLinkThereIsNoGame) {
  ManagedSim m;
  ASSERT_TRUE(m.ok);
  EXPECT_FALSE(m.get("/api/v1")["has"]["game"].get<bool>());
  EXPECT_EQ(m.client().get("/api/v1/game").status, 404);
  EXPECT_EQ(m.client().post("/api/v1/game/next", "").status, 404);
}

}  // namespace
}  // namespace activa::test
