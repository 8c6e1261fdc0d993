// The fixed-movement tool's API (paper 6.3, docs/manager-api.md "Movements") with the real client
// on loopback: the movement files (list, read, check with positions, save with the diff against
// disk first, token and names checked), the mirror, and trying a movement through FixMove in the
// simulator with the report of the fall and the ball.
#include <cmath>
#include <numbers>

#include "platform/movement_read.hpp"
#include "tests/manager/fixture.hpp"

namespace activa::test {
namespace {

using nlohmann::json;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string save_body(const std::string& text, const json& base = nullptr) { return json{{"text", text}, {"base", base}}.dump(); }

TEST(ManagerMovements, ListAndReadWithTheRobotsJointLimits) {
  ManagedSim m;
  const json list = m.get("/api/v1/movements");
  ASSERT_EQ(list["movements"].size(), 12u) << list.dump();
  EXPECT_EQ(list["movements"][0]["name"], "getup_back");
  EXPECT_NEAR(list["robot"]["joints"]["HeadPitch"]["max"].get<double>(), 29.5, 1e-9) << "degrees, from platform/config";
  EXPECT_NEAR(list["robot"]["standing"]["LKneePitch"].get<double>(), 50, 1e-9);
  EXPECT_GT(list["robot"]["body"]["thigh_length"].get<double>(), 0.05);

  const json k = m.get("/api/v1/movements/kick_front_right");
  EXPECT_TRUE(k["ok"].get<bool>());
  EXPECT_EQ(k["source"], slurp(m.motions + "/kick_front_right.mov"));
  EXPECT_EQ(k["movement"]["steps"].size(), 9u);
  EXPECT_EQ(k["movement"]["joints"][0], "LAnkleRoll");
  EXPECT_NEAR(k["movement"]["angles"][0][0].get<double>(), -8, 1e-9);
  EXPECT_EQ(m.get("/api/v1/movements/kick_front_right.mov")["name"], "kick_front_right");
  EXPECT_EQ(m.client().get("/api/v1/movements/no_such_kick").status, 404);
  EXPECT_TRUE(m.get("/api/v1")["has"]["movements"].get<bool>());
}

TEST(ManagerMovements, TheCheckGivesEachErrorWithItsPosition) {
  ManagedSim m;
  const manager::Answer a = m.client().post("/api/v1/movements/wave/check", "wave\nRShoulderPitch Tail\n10\n20\n0.5\n-1\n", "text/plain");
  ASSERT_EQ(a.status, 200) << a.body;
  const json j = a.json();
  EXPECT_FALSE(j["ok"].get<bool>());
  ASSERT_EQ(j["diagnostics"].size(), 1u) << j.dump();
  EXPECT_EQ(j["diagnostics"][0]["file"], "wave.mov");
  EXPECT_EQ(j["diagnostics"][0]["line"], 2);
  EXPECT_EQ(j["diagnostics"][0]["col"], 16);
  EXPECT_EQ(j["diagnostics"][0]["text"], "wave.mov:2:16: error: unknown joint 'Tail'");

  const json limit = m.client().post("/api/v1/movements/wave/check", "wave\nHeadPitch\n0 31\n0.5 1\n", "text/plain").json();
  EXPECT_EQ(limit["text"], "wave.mov:3:3: error: angle 31 deg of HeadPitch is outside its range [-38.5, 29.5] deg\n");
  const json named = m.client().post("/api/v1/movements/wave/check", "hello\nHeadPitch\n0\n0.5\n", "text/plain").json();
  EXPECT_TRUE(named["ok"].get<bool>());
  ASSERT_EQ(named["diagnostics"].size(), 1u);
  EXPECT_EQ(named["diagnostics"][0]["severity"], "warning") << "FixMove plays files by their file name";
}

TEST(ManagerMovements, ASaveShowsTheDiffAgainstDiskBeforeItOverwrites) {
  ManagedSim m;
  const std::string path = m.motions + "/kick_front_right.mov";
  const std::string before = slurp(path);
  std::string edited = before;
  edited.replace(edited.find("-8 -8 0"), 7, "-6 -6 0");

  // Without the version it was made from: nothing is written, the diff comes back.
  manager::Answer a = m.client().put("/api/v1/movements/kick_front_right", save_body(edited));
  ASSERT_EQ(a.status, 409) << a.body;
  EXPECT_EQ(a.json()["status"], "conflict");
  EXPECT_NE(a.json()["diff"].get<std::string>().find("\n--8 -8 0\n+-6 -6 0\n"), std::string::npos) << a.json()["diff"];
  EXPECT_EQ(slurp(path), before);
  const std::string digest = a.json()["digest"];
  EXPECT_EQ(digest, m.get("/api/v1/movements/kick_front_right")["digest"]);

  // With it: saved, and the diff says what changed.
  a = m.client().put("/api/v1/movements/kick_front_right", save_body(edited, digest));
  ASSERT_EQ(a.status, 200) << a.body;
  EXPECT_EQ(a.json()["status"], "saved");
  EXPECT_EQ(slurp(path), edited);
  EXPECT_EQ(m.client().put("/api/v1/movements/kick_front_right", save_body(edited, digest)).json()["status"], "unchanged");

  // A stale version (the file changed since) is not overwritten.
  a = m.client().put("/api/v1/movements/kick_front_right", save_body(before, digest));
  EXPECT_EQ(a.status, 409);
  EXPECT_EQ(slurp(path), edited);

  // A broken text is refused with its positions, whatever the version.
  a = m.client().put("/api/v1/movements/kick_front_right", save_body("kick_front_right\nHeadYaw\n10\n0\n", a.json()["digest"]));
  EXPECT_EQ(a.status, 422);
  EXPECT_EQ(a.json()["text"], "kick_front_right.mov:4:1: error: the first time of HeadYaw must be after the start (> 0), found 0\n");
  EXPECT_EQ(slurp(path), edited);

  // A new file needs no version; it is in the list at once.
  a = m.client().put("/api/v1/movements/wave", save_body("wave\nRShoulderPitch\n-20 90\n0.5 1.5\n"));
  ASSERT_EQ(a.status, 200) << a.body;
  EXPECT_EQ(a.json()["diff"], "+wave\n+RShoulderPitch\n+-20 90\n+0.5 1.5\n");
  EXPECT_EQ(m.get("/api/v1/movements")["movements"].size(), 13u);  // the 12 shipped and this one
}

TEST(ManagerMovements, WritesNeedTheTokenAndNamesStayInTheFolder) {
  ManagedSim m;
  const std::string path = m.motions + "/kick_front_right.mov";
  const std::string before = slurp(path);
  const std::string digest = m.get("/api/v1/movements/kick_front_right")["digest"];
  const std::string text = "kick_front_right\nHeadYaw\n10\n0.5\n";
  EXPECT_EQ(m.client("wrong-token").put("/api/v1/movements/kick_front_right", save_body(text, digest)).status, 401);
  EXPECT_EQ(m.client("").post("/api/v1/movements/try", json{{"text", text}}.dump()).status, 401);
  EXPECT_EQ(m.client("").get("/api/v1/movements").status, 401);
  EXPECT_EQ(slurp(path), before);

  for (const std::string& bad : std::vector<std::string>{"..", ".hidden", "a.b", "a%20b", std::string(65, 'k'), "x.mov.mov"}) {
    const manager::Answer a = m.client().put("/api/v1/movements/" + bad, save_body(text));
    EXPECT_EQ(a.status, 400) << bad << ": " << a.body;
  }
  EXPECT_EQ(m.client().put("/api/v1/movements/../kick", save_body(text)).status / 100, 4);
  EXPECT_EQ(m.client().put("/api/v1/movements/kick%2F..%2Fx", save_body(text)).status / 100, 4);
  EXPECT_EQ(m.client().put("/api/v1/movements/k", "not json").status, 400);
  EXPECT_EQ(m.client().put("/api/v1/movements/k", R"({"text": 3})").status, 400);
  EXPECT_EQ(m.client().put("/api/v1/movements/k", R"({"text": "k\nHeadYaw\n1\n1\n", "base": 5})").status, 400);
  EXPECT_EQ(m.client().post("/api/v1/movements/try", R"({"text": "k\nHeadYaw\n1\n1\n", "mode": 3})").status, 400);
  EXPECT_EQ(m.client().post("/api/v1/movements/try", R"({"text": "k\nHeadYaw\n1\n1\n", "mode": "until", "step": 1})").status, 400);
  EXPECT_EQ(m.client().post("/api/v1/movements/try", R"({"text": "k\nHeadYaw\n1\n1\n", "ball": "left", "ball_x": 3})").status, 400);
  EXPECT_EQ(m.client().post("/api/v1/movements/try", R"({"text": "k\nHeadYaw\n999\n1\n"})").status, 422);
  // A link in the folder is not written through.
  std::filesystem::create_symlink(m.dir.file("elsewhere.mov"), m.motions + "/linked.mov");
  EXPECT_EQ(m.client().put("/api/v1/movements/linked", save_body("linked\nHeadYaw\n1\n1\n")).status, 400);
  EXPECT_FALSE(std::filesystem::exists(m.dir.file("elsewhere.mov")));
}

TEST(ManagerMovements, MirroringTwiceGivesTheSameMovement) {
  ManagedSim m;
  const json right = m.get("/api/v1/movements/kick_diagonal_right");
  const manager::Answer a = m.client().post("/api/v1/movements/mirror", right["source"].get<std::string>(), "text/plain");
  ASSERT_EQ(a.status, 200) << a.body;
  const json left = a.json();
  EXPECT_EQ(left["name"], "kick_diagonal_left");
  EXPECT_EQ(left["movement"]["joints"][2], "LHipRoll");
  const json back = m.client().post("/api/v1/movements/mirror", left["source"].get<std::string>(), "text/plain").json();
  EXPECT_EQ(back["movement"], right["movement"]);
  EXPECT_EQ(m.client().post("/api/v1/movements/mirror", "x\nTail\n1\n1\n", "text/plain").status, 422);
}

// A still robot (the root only reads the inertial sensor) at the origin facing +x.
struct StillRobot : ManagedSim {
  StillRobot() : ManagedSim(Options{.seed = 7, .simulator = true, .server = {}, .heartbeat_s = 5, .root = "Inertial"}) {
    sim->robot().set_pose(Eigen::Vector3d(0, 0, 0));
    cycles(5);
  }
  json trial(const json& request) {
    const manager::Answer a = client().post("/api/v1/movements/try", request.dump());
    EXPECT_EQ(a.status, 202) << a.body;
    const std::uint64_t id = a.json().value("trial", std::uint64_t{0});
    json r;
    cycle_until(
        [&] {
          r = get("/api/v1/movements/trial");
          return r["id"] == id && (r["state"] == "done" || r["state"] == "failed");
        },
        2000);
    return r;
  }
};

TEST(ManagerMovements, TryAKickInTheSimulatorAndItsMirror) {
  StillRobot m;
  const std::string right = m.get("/api/v1/movements/kick_diagonal_right")["source"];
  json r = m.trial({{"text", right}, {"ball", "right"}, {"ball_x", 0.14}, {"ball_y", 0.12}});
  ASSERT_EQ(r["state"], "done") << r.dump();
  EXPECT_FALSE(r["fell"].get<bool>());
  EXPECT_NEAR(r["ball"]["from"][0].get<double>(), 0.14, 1e-6);
  EXPECT_NEAR(r["ball"]["from"][1].get<double>(), -0.12, 1e-6);
  EXPECT_GT(r["ball"]["distance"].get<double>(), 0.5) << r.dump();
  const double direction = r["ball"]["direction_deg"];
  EXPECT_NEAR(direction, -45, 15);
  EXPECT_FALSE(r["ball"]["replaced"].get<bool>());
  EXPECT_FALSE(m.engine.manager_holds(*m.engine.find("FixMove"))) << "the hold goes with the trial";

  // The mirror, with the ball before the left foot, sends it to the other side.
  m.sim->robot().set_pose(Eigen::Vector3d(0, 0, 0));
  const std::string left = m.client().post("/api/v1/movements/mirror", right, "text/plain").json()["source"];
  r = m.trial({{"text", left}, {"ball", "left"}, {"ball_x", 0.14}, {"ball_y", 0.12}});
  ASSERT_EQ(r["state"], "done") << r.dump();
  EXPECT_NEAR(r["ball"]["direction_deg"].get<double>(), -direction, 3) << r.dump();
}

// A kick into touch or a goal ends with the referee putting the ball elsewhere: that jump is
// not the kick's; the report keeps where the ball was last seen rolling, and says so.
TEST(ManagerMovements, ABallThatTheRefereeMovesIsReportedWhereItWasLastRolling) {
  StillRobot m;
  const std::string kick = m.get("/api/v1/movements/kick_front_right")["source"];
  ASSERT_EQ(m.client().post("/api/v1/movements/try", json{{"text", kick}, {"ball", "right"}}.dump()).status, 202);
  ASSERT_TRUE(m.cycle_until([&] { return m.get("/api/v1/movements/trial")["state"] == "settling"; }, 1000));
  m.cycles(20);  // rolling
  const double rolled = m.get("/api/v1/movements/trial")["ball"]["distance"];
  EXPECT_GT(rolled, 0.2);
  m.sim->world().place_ball(Eigen::Vector2d(-2.5, -1.5), Eigen::Vector2d::Zero());  // as a throw-in would
  json r;
  ASSERT_TRUE(m.cycle_until([&] { return (r = m.get("/api/v1/movements/trial"))["state"] == "done"; }, 1000));
  EXPECT_TRUE(r["ball"]["replaced"].get<bool>());
  EXPECT_NEAR(r["ball"]["distance"].get<double>(), rolled, 0.1) << r.dump();
  EXPECT_NEAR(r["ball"]["direction_deg"].get<double>(), 0, 10) << "the front kick's, not the throw-in's";
}

TEST(ManagerMovements, AGetUpIsTriedFromTheFloor) {
  StillRobot m;
  m.sim->robot().push(platform::sim::FallSide::Front);
  ASSERT_TRUE(m.cycle_until([&] { return m.sim->robot().stance() == platform::sim::Stance::Lying; }, 300));
  const std::string getup = m.get("/api/v1/movements/getup_front")["source"];
  const json r = m.trial({{"text", getup}});
  ASSERT_EQ(r["state"], "done") << r.dump();
  EXPECT_TRUE(r["lying_at_start"].get<bool>());
  EXPECT_FALSE(r["lying_at_end"].get<bool>()) << "it got up";
  EXPECT_FALSE(r["fell"].get<bool>());
}

TEST(ManagerMovements, TryOneStepOrUpToAStep) {
  StillRobot m;
  const std::string kick = m.get("/api/v1/movements/kick_front_right")["source"];
  json r = m.trial({{"text", kick}, {"mode", "until"}, {"step", 2}});
  ASSERT_EQ(r["state"], "done") << r.dump();
  EXPECT_EQ(r["what"], "kick_front_right up to step 3");
  EXPECT_NEAR(r["ended"].get<double>() - r["started"].get<double>(), 0.8, 0.1) << "step 3 ends at 0.8 s";
  EXPECT_NEAR(m.sim->robot().joint_angle("RKneePitch") / (std::numbers::pi / 180), 60, 1.0) << "the pose of step 3";
  r = m.trial({{"text", kick}, {"mode", "step"}, {"step", 3}});
  ASSERT_EQ(r["state"], "done") << r.dump();
  EXPECT_NEAR(m.sim->robot().joint_angle("RKneePitch") / (std::numbers::pi / 180), 20, 1.0) << "step 4 sets the knee to 20";
  EXPECT_EQ(m.client().post("/api/v1/movements/try", json{{"text", kick}, {"mode", "step"}, {"step", 9}}.dump()).status, 400);
}

}  // namespace
}  // namespace activa::test
