// The joints for the fixed-movement tool (paper 6.3), with the real client on loopback: each
// joint's angle and stiffness as the loop publishes them, a joint's stiffness turned off, the
// limp joint moved by hand in the simulator and read back; a stiff joint refuses the hand; the
// Manager leaves no joint limp behind.
#include "tests/manager/fixture.hpp"

namespace activa::test {
namespace {

using nlohmann::json;

// GET /api/v1/joints waits for the loop's next boundary: the loop keeps going meanwhile.
json joints(ManagedSim& m) {
  const manager::Answer a = m.while_cycling([&] { return m.client().get("/api/v1/joints"); });
  EXPECT_EQ(a.status, 200) << a.body;
  return a.json();
}

json reading(const json& j, const std::string& name) {
  for (const auto& x : j["joints"])
    if (x["name"] == name) return x;
  ADD_FAILURE() << "no joint " << name;
  return {};
}

TEST(ManagerJoints, LimpAJointMoveItByHandAndReadItBack) {
  {
    ManagedSim m({.seed = 7, .simulator = true, .server = {}, .heartbeat_s = 5, .root = "Inertial"});
    json j = joints(m);
    EXPECT_TRUE(j["fresh"].get<bool>());
    EXPECT_TRUE(j["by_hand"].get<bool>());
    EXPECT_EQ(j["joints"].size(), 22u);
    EXPECT_NEAR(reading(j, "RKneePitch")["angle"].get<double>(), 50, 0.5) << "the stand pose, degrees";
    EXPECT_EQ(reading(j, "RKneePitch")["stiffness"], 1.0);

    EXPECT_EQ(m.client().post("/api/v1/joints/RKneePitch/move", R"({"angle": 70})").status, 409) << "stiff";
    ASSERT_EQ(m.client().put("/api/v1/joints/RKneePitch/stiffness", R"({"stiffness": 0})").status, 202);
    m.cycle();
    EXPECT_EQ(m.sim->robot().stiffness("RKneePitch"), 0.0);
    EXPECT_EQ(reading(joints(m), "RKneePitch")["stiffness"], 0.0);
    ASSERT_EQ(m.client().post("/api/v1/joints/RKneePitch/move", R"({"angle": 70})").status, 202);
    m.cycle();
    EXPECT_NEAR(reading(joints(m), "RKneePitch")["angle"].get<double>(), 70, 1e-3);
    const json events = m.get("/api/v1/events");
    bool told = false;
    for (const auto& e : events["events"]) told = told || (e["type"] == "stiffness" && e["fields"]["applied"] == true);
    EXPECT_TRUE(told) << events.dump();

    EXPECT_EQ(m.client().put("/api/v1/joints/Tail/stiffness", R"({"stiffness": 0})").status, 404);
    EXPECT_EQ(m.client().put("/api/v1/joints/RKneePitch/stiffness", R"({"stiffness": 2})").status, 400);
    EXPECT_EQ(m.client().put("/api/v1/joints/RKneePitch/stiffness", "").status, 400);
    EXPECT_EQ(m.client().post("/api/v1/joints/RKneePitch/move", R"({"angle": "x"})").status, 400);
    EXPECT_EQ(m.client("bad").put("/api/v1/joints/RKneePitch/stiffness", R"({"stiffness": 1})").status, 401);
    m.host.close_manager();
    EXPECT_EQ(m.sim->robot().stiffness("RKneePitch"), 1.0) << "the Manager leaves no joint limp";
  }
  ManagedSim replay({.seed = 7, .simulator = false, .server = {}});
  EXPECT_EQ(replay.client().post("/api/v1/joints/RKneePitch/move", R"({"angle": 70})").status, 404) << "no hand but the simulator's";
}

}  // namespace
}  // namespace activa::test
