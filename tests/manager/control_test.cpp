// Component debugging through the Manager (paper 6.1): activate, modulate, set a rate, reset
// statistics. Every command is applied by the loop at the next cycle boundary and shows in the
// snapshot published after that cycle; bad requests are refused and change nothing.
#include "tests/manager/fixture.hpp"

namespace activa::test {
namespace {

using nlohmann::json;

TEST(ManagerControl, ActivateModulateAndRateShowInTheNextCyclesSnapshot) {
  ManagedSim m;
  m.cycles(10);
  const auto c = m.client();
  EXPECT_EQ(c.post("/api/v1/components/Turn/activate", "").status, 202);
  EXPECT_EQ(c.put("/api/v1/components/Turn/inputs/speed", R"({"value": 0.5})").status, 202);
  const manager::Answer rate = c.put("/api/v1/components/Turn/rate", R"({"hz": 5})");
  EXPECT_EQ(rate.status, 202);
  const std::uint64_t last = rate.json()["command"].get<std::uint64_t>();
  // Nothing changes until the loop applies the commands...
  EXPECT_FALSE(m.engine.manager_holds(*m.engine.find("Turn")));
  m.cycle();
  // ...and the snapshot of that very cycle shows all three.
  const json snap = m.get("/api/v1/snapshot");
  EXPECT_EQ(snap["last_command"].get<std::uint64_t>(), last);
  json turn;
  for (const auto& x : snap["components"])
    if (x["name"] == "Turn") turn = x;
  EXPECT_TRUE(turn["active"].get<bool>());
  EXPECT_TRUE(turn["manager_holds"].get<bool>());
  EXPECT_NE(std::find(turn["holders"].begin(), turn["holders"].end(), json("Manager")), turn["holders"].end());
  const json speed = ManagedSim::input(turn, "speed");
  EXPECT_EQ(speed["value"], 0.5);
  EXPECT_TRUE(speed["overridden"].get<bool>());
  EXPECT_EQ(speed["written_by"], "Manager");
  EXPECT_EQ(turn["rate"]["set_hz"], 5.0);
  EXPECT_EQ(turn["rate"]["manager_hz"], 5.0);
  EXPECT_EQ(snap["manager"], json::array({"Turn"}));
  // At 5 Hz under the 100 Hz loop, the effective rate comes to 5 Hz.
  m.cycles(300);
  EXPECT_NEAR(m.component("Turn")["rate"]["effective_hz"].get<double>(), 5.0, 0.2);
}

TEST(ManagerControl, DeactivatingReleasesOnlyTheManagersHold) {
  ManagedSim m;
  ASSERT_TRUE(m.cycle_until([&] { return m.engine.find("Head")->active(); }));
  const auto c = m.client();
  EXPECT_EQ(c.post("/api/v1/components/Head/activate", "").status, 202);
  m.cycle();
  json head = m.component("Head");
  EXPECT_TRUE(head["manager_holds"].get<bool>());
  EXPECT_GE(head["holders"].size(), 2u);
  EXPECT_EQ(c.post("/api/v1/components/Head/deactivate", "").status, 202);
  m.cycle();
  head = m.component("Head");
  EXPECT_FALSE(head["manager_holds"].get<bool>());
  EXPECT_TRUE(head["active"].get<bool>()) << "the behaviour still holds it";
  EXPECT_EQ(std::find(head["holders"].begin(), head["holders"].end(), json("Manager")), head["holders"].end());
}

TEST(ManagerControl, ActivatingAloneAndDeactivatingStopsIt) {
  ManagedSim m;
  m.cycles(3);
  ASSERT_FALSE(m.engine.find("FixMove")->active());
  const auto c = m.client();
  c.post("/api/v1/components/FixMove/activate", "");
  m.cycle();
  EXPECT_TRUE(m.component("FixMove")["active"].get<bool>());
  EXPECT_EQ(m.component("FixMove")["holders"], json::array({"Manager"}));
  c.post("/api/v1/components/FixMove/deactivate", "");
  m.cycle();
  EXPECT_FALSE(m.component("FixMove")["active"].get<bool>());
}

TEST(ManagerControl, AnOverrideWinsOverTheBehaviourUntilReleased) {
  ManagedSim m;
  // The Player's states modulate Perception's stimulus every step: the override must hold
  // against those writes, cycle after cycle.
  Component& perception = *m.engine.find("Perception");
  ASSERT_TRUE(m.cycle_until([&] { return perception.input_writer(perception.input_index("stimulus")) >= 0; }));
  const auto c = m.client();
  EXPECT_EQ(c.put("/api/v1/components/Perception/inputs/camera", R"({"value": "top"})").status, 202);
  EXPECT_EQ(c.put("/api/v1/components/Perception/inputs/stimulus", R"({"value": "everything"})").status, 202);
  for (int i = 0; i < 200; ++i) {
    m.cycle();
    Component& p = *m.engine.find("Perception");
    ASSERT_EQ(p.input(p.input_index("stimulus")), 3.0) << "cycle " << i;
    ASSERT_EQ(p.input_writer(p.input_index("stimulus")), Component::kWrittenByManager);
  }
  json stim = ManagedSim::input(m.component("Perception"), "stimulus");
  EXPECT_EQ(stim["value"], "everything");
  EXPECT_TRUE(stim["overridden"].get<bool>());
  EXPECT_TRUE(stim["underneath"].is_string()) << "what the behaviour writes meanwhile is shown";
  EXPECT_EQ(c.del("/api/v1/components/Perception/inputs/stimulus").status, 202);
  m.cycles(20);
  stim = ManagedSim::input(m.component("Perception"), "stimulus");
  EXPECT_FALSE(stim["overridden"].get<bool>());
  EXPECT_NE(stim["written_by"], "Manager");
  EXPECT_TRUE(ManagedSim::input(m.component("Perception"), "camera")["overridden"].get<bool>());
  EXPECT_EQ(c.del("/api/v1/components/Perception/inputs").status, 202);  // every override of it
  m.cycle();
  EXPECT_FALSE(ManagedSim::input(m.component("Perception"), "camera")["overridden"].get<bool>());
}

TEST(ManagerControl, ValuesInTheirTypes) {
  ManagedSim m;
  m.cycles(3);
  const auto c = m.client();
  EXPECT_EQ(c.put("/api/v1/components/Perception/inputs/camera", R"({"value": 1})").status, 202);  // index
  EXPECT_EQ(c.put("/api/v1/components/FollowBall/inputs/turn_threshold_deg", R"({"value": 50})").status, 202);
  m.cycle();
  EXPECT_EQ(ManagedSim::input(m.component("Perception"), "camera")["value"], "top");
  EXPECT_EQ(ManagedSim::input(m.component("FollowBall"), "turn_threshold_deg")["value"], 50.0);
}

TEST(ManagerControl, RateOverrideWinsAndIsRestored) {
  ManagedSim m;
  m.cycles(3);
  const auto c = m.client();
  c.put("/api/v1/components/Head/rate", R"({"hz": 2})");
  m.cycle();
  EXPECT_EQ(m.engine.find("Head")->rate_hz(), 2.0);
  m.cycles(50);  // through whatever the states set
  EXPECT_EQ(m.engine.find("Head")->rate_hz(), 2.0);
  c.del("/api/v1/components/Head/rate");
  m.cycle();
  const json head = m.component("Head");
  EXPECT_TRUE(head["rate"]["manager_hz"].is_null());
  EXPECT_NE(head["rate"]["set_hz"], 2.0);
}

TEST(ManagerControl, StatisticsAndTheirReset) {
  ManagedSim m;
  m.cycles(100);
  const json before = m.get("/api/v1/stats");
  std::uint64_t runs = 0;
  for (const auto& c : before["components"])
    if (c["name"] == "Player") runs = c["runs"];
  EXPECT_GT(runs, 5u);
  EXPECT_EQ(m.client().post("/api/v1/stats/reset", R"({"component": "Player"})").status, 202);
  m.cycle();
  const json p = m.component("Player");
  EXPECT_LE(p["stats"]["runs"].get<std::uint64_t>(), 1u);
  EXPECT_GT(m.component("Head")["stats"]["runs"].get<std::uint64_t>(), 5u) << "only the Player's";
  m.client().post("/api/v1/stats/reset", "");
  m.cycle();
  const nlohmann::json stats = m.get("/api/v1/stats");
  for (const auto& c : stats["components"]) EXPECT_LE(c["runs"].get<std::uint64_t>(), 1u) << c["name"];
}

// ---- Refused, and nothing changes ----

struct Refused : ::testing::Test {
  ManagedSim m;
  void SetUp() override { m.cycles(5); }
  void expect(int status, const manager::Answer& a, const char* says) {
    EXPECT_EQ(a.status, status) << a.body;
    EXPECT_NE(a.json()["error"].get<std::string>().find(says), std::string::npos) << a.body;
    const std::uint64_t cmd = m.last_command();
    m.cycle();
    EXPECT_EQ(m.last_command(), cmd) << "no command was queued";
    EXPECT_FALSE(m.engine.find("Turn")->input_overridden(0));
  }
};

TEST_F(Refused, AnOutOfRangeValue) {
  expect(400, m.client().put("/api/v1/components/Turn/inputs/speed", R"({"value": 1.5})"), "out of its range");
}
TEST_F(Refused, AWrongType) {
  expect(400, m.client().put("/api/v1/components/Turn/inputs/speed", R"({"value": "fast"})"), "number");
  expect(400, m.client().put("/api/v1/components/Perception/inputs/camera", R"({"value": "side"})"), "one of");
}
TEST_F(Refused, MalformedJson) {
  expect(400, m.client().put("/api/v1/components/Turn/inputs/speed", R"({"value": )"), "malformed JSON");
  expect(400, m.client().put("/api/v1/components/Turn/inputs/speed", R"([0.5])"), "JSON object");
  expect(400, m.client().put("/api/v1/components/Turn/inputs/speed", R"({"v": 0.5})"), "value");
}
TEST_F(Refused, AnUnknownComponent) {
  expect(404, m.client().post("/api/v1/components/Nobody/activate", ""), "no component named 'Nobody'");
}
TEST_F(Refused, AnUnknownInput) {
  expect(404, m.client().put("/api/v1/components/Turn/inputs/sped", R"({"value": 0.5})"), "no input 'sped'");
}
TEST_F(Refused, ABadRate) {
  expect(400, m.client().put("/api/v1/components/Turn/rate", R"({"hz": -3})"), "hz");
  expect(400, m.client().put("/api/v1/components/Turn/rate", R"({"hz": "fast"})"), "number");
}
TEST_F(Refused, AnUnknownEndpoint) {
  expect(404, m.client().get("/api/v1/nothing"), "no such endpoint");
}

}  // namespace
}  // namespace activa::test
