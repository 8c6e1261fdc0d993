// GET /api/v1, /components and /components/NAME: every registered component, C++ or YAML,
// with its inputs (type, range, choices, doc, value, who wrote it), outputs, rates, holders
// and statistics; a state machine's structure and where it is.
#include "tests/manager/fixture.hpp"

namespace activa::test {
namespace {

using nlohmann::json;

const json* find_named(const json& list, const std::string& name) {
  for (const auto& x : list)
    if (x["name"] == name) return &x;
  return nullptr;
}

TEST(ManagerCatalogue, SaysWhatItServes) {
  ManagedSim m;
  const json hello = m.get("/api/v1");
  EXPECT_EQ(hello["version"], 1);
  EXPECT_EQ(hello["backend"], "sim");
  EXPECT_TRUE(hello["has"]["sim"].get<bool>());
  EXPECT_TRUE(hello["has"]["behaviors"].get<bool>());
}

TEST(ManagerCatalogue, ListsEveryComponentWithItsPorts) {
  ManagedSim m;
  m.cycles(20);
  const json j = m.get("/api/v1/components");
  const json& list = j["components"];
  EXPECT_EQ(list.size(), m.engine.components().size());
  for (const char* name : {"Perception", "Head", "Body", "GoStraight", "Turn", "FixMove", "Inertial", "FaceBall",
                           "FollowBall", "SearchBall", "SearchNet", "Player"})
    EXPECT_NE(find_named(list, name), nullptr) << name;

  const json& turn = *find_named(list, "Turn");
  EXPECT_EQ(turn["kind"], "c++");
  const json& speed = *find_named(turn["inputs"], "speed");
  EXPECT_EQ(speed["type"], "number");
  EXPECT_EQ(speed["min"], -1.0);
  EXPECT_EQ(speed["max"], 1.0);
  EXPECT_FALSE(speed["doc"].get<std::string>().empty());
  EXPECT_TRUE(speed.contains("value"));
  EXPECT_FALSE(speed["overridden"].get<bool>());
  EXPECT_EQ(turn["rate"]["default_hz"], 10.0);

  const json& perception = *find_named(list, "Perception");
  const json& camera = *find_named(perception["inputs"], "camera");
  EXPECT_EQ(camera["type"], "enum");
  EXPECT_EQ(camera["choices"], json::array({"bottom", "top"}));
  EXPECT_TRUE(camera["value"].is_string());
  EXPECT_NE(find_named(perception["outputs"], "ball_visible"), nullptr);
  EXPECT_EQ(find_named(perception["outputs"], "ball_visible")->at("type"), "bool");
}

TEST(ManagerCatalogue, ShowsHoldersWritersAndStatistics) {
  ManagedSim m;
  m.cycles(50);
  const json j = m.get("/api/v1/components");
  EXPECT_EQ(j["root"], json::array({"Player"}));
  const json& player = *find_named(j["components"], "Player");
  EXPECT_TRUE(player["active"].get<bool>());
  EXPECT_EQ(player["holders"], json::array({"root"}));
  EXPECT_GT(player["stats"]["runs"].get<int>(), 0);
  EXPECT_GT(player["stats"]["cpu_us"]["max"].get<double>(), 0);
  // Whatever the Player holds names it as a holder, and an input it modulates names its writer.
  for (const auto& child : player["children"]) {
    const json& c = *find_named(j["components"], child["name"].get<std::string>());
    EXPECT_TRUE(c["active"].get<bool>());
    EXPECT_NE(std::find(c["holders"].begin(), c["holders"].end(), json("Player")), c["holders"].end());
  }
  bool written_by_a_component = false;
  for (const auto& c : j["components"])
    for (const auto& in : c["inputs"]) written_by_a_component |= in["written_by"].is_string();
  EXPECT_TRUE(written_by_a_component);
}

TEST(ManagerCatalogue, OneComponentByName) {
  ManagedSim m;
  m.cycles(5);
  const json body = m.get("/api/v1/components/Body");
  EXPECT_EQ(body["name"], "Body");
  EXPECT_EQ(body["may_activate"], json::array({"GoStraight", "Turn"}));
  const manager::Answer a = m.client().get("/api/v1/components/Nobody");
  EXPECT_EQ(a.status, 404);
  EXPECT_NE(a.json()["error"].get<std::string>().find("Nobody"), std::string::npos);
}

TEST(ManagerCatalogue, StateMachineStructureAndWhereItIs) {
  ManagedSim m;
  ASSERT_TRUE(m.cycle_until([&] { return m.transitions.size() >= 3; }));
  m.cycle();
  const json player = m.get("/api/v1/components/Player");
  EXPECT_EQ(player["kind"], "behavior");
  const json& machine = player["machine"];
  const json& st = machine["structure"];
  EXPECT_NE(st["file"].get<std::string>().find("player.yaml"), std::string::npos);
  ASSERT_FALSE(st["states"].empty());
  const std::string state = machine["state"].get<std::string>();
  EXPECT_EQ(state, m.state_of("Player"));
  const json* current = find_named(st["states"], state);
  ASSERT_NE(current, nullptr);
  // One value per guard of the current state (true, false, or null if not evaluated).
  EXPECT_EQ(machine["guards"].size(), current->at("transitions").size());
  EXPECT_EQ(machine["any_guards"].size(), st["any"].size());
  for (const auto& t : current->at("transitions")) {
    EXPECT_FALSE(t["when"].get<std::string>().empty());
    EXPECT_GT(t["line"].get<int>(), 0);
  }
  EXPECT_GE(machine["time_in_state"].get<double>(), 0.0);
  // The last transitions with their times, the newest last, ending in the current state.
  const json& recent = machine["transitions"];
  ASSERT_FALSE(recent.empty());
  EXPECT_EQ(recent.back()["to"], state);
  for (std::size_t i = 1; i < recent.size(); ++i) EXPECT_LE(recent[i - 1]["t"].get<double>(), recent[i]["t"].get<double>());
}

TEST(ManagerCatalogue, GuardValuesAreTheLastStepsOnes) {
  ManagedSim m;
  // Run until the Player has stayed in a state over a step: then every guard of that state was
  // evaluated and none fired (or a `for:` held it), so each is true or false, none null.
  ASSERT_TRUE(m.cycle_until([&] {
    const json p = m.component("Player");
    const json& g = p["machine"]["guards"];
    return p["machine"]["time_in_state"].get<double>() > 0.3 && !g.empty() &&
           std::all_of(g.begin(), g.end(), [](const json& v) { return v.is_boolean(); });
  }));
}

}  // namespace
}  // namespace activa::test
