// Simulator controls (sim backend only): the world truth for a field view, placing the ball and
// the robot, pause / resume / single-step, speed; and the camera frames as PNG.
#include "tests/manager/fixture.hpp"
#include "tools/manager/frame_tap.hpp"

namespace activa::test {
namespace {

using nlohmann::json;

TEST(ManagerSim, WorldTruth) {
  ManagedSim m;
  m.cycles(10);
  const json t = m.get("/api/v1/sim");
  EXPECT_NEAR(t["sim_time"].get<double>(), m.sim->time() - 0.01, 1e-9);  // published after the last cycle, before its step
  EXPECT_NEAR(t["ball"]["x"].get<double>(), m.sim->world().ball().pos.x(), 0.05);
  EXPECT_NEAR(t["robot"]["x"].get<double>(), m.sim->robot().body().pose.x(), 0.05);
  EXPECT_EQ(t["robot"]["stance"], "upright");
  EXPECT_EQ(t["field"]["length"], 6.0);
  EXPECT_FALSE(t["paused"].get<bool>());
}

TEST(ManagerSim, PlaceTheBallAndTheRobot) {
  ManagedSim m;
  m.cycles(3);
  EXPECT_EQ(m.client().post("/api/v1/sim/ball", R"({"x": 1.5, "y": -0.5})").status, 202);
  EXPECT_EQ(m.client().post("/api/v1/sim/robot", R"({"x": -1, "y": 0.25, "theta": 0.5})").status, 202);
  m.cycle();
  const json t = m.get("/api/v1/sim");
  EXPECT_NEAR(t["ball"]["x"].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(t["ball"]["y"].get<double>(), -0.5, 1e-9);
  EXPECT_NEAR(t["robot"]["x"].get<double>(), -1.0, 0.02);
  EXPECT_NEAR(t["robot"]["theta"].get<double>(), 0.5, 0.02);
  EXPECT_EQ(m.client().post("/api/v1/sim/ball", R"({"x": 10, "y": 0})").status, 400) << "off the carpet";
  EXPECT_EQ(m.client().post("/api/v1/sim/ball", R"({"x": "a", "y": 0})").status, 400);
  EXPECT_EQ(m.client().post("/api/v1/sim/robot", R"({"y": 0})").status, 400);
}

TEST(ManagerSim, PauseStepAndResume) {
  ManagedSim m;
  m.cycles(5);
  m.client().post("/api/v1/sim/pause", "");
  EXPECT_TRUE(m.cycle()) << "the cycle runs; the pause applies at its boundary";
  const std::uint64_t cycles = m.engine.cycles();
  const double t = m.sim->time();
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(m.cycle());
  EXPECT_EQ(m.sim->time(), t);
  EXPECT_EQ(m.engine.cycles(), cycles);
  EXPECT_TRUE(m.get("/api/v1/sim")["paused"].get<bool>());
  // Commands still apply while paused, and the state is still published.
  m.client().post("/api/v1/components/FixMove/activate", "");
  EXPECT_FALSE(m.cycle());
  EXPECT_TRUE(m.component("FixMove")["manager_holds"].get<bool>());

  m.client().post("/api/v1/sim/step", R"({"cycles": 3})");
  int ran = 0;
  for (int i = 0; i < 10; ++i) ran += m.cycle();
  EXPECT_EQ(ran, 3);
  EXPECT_EQ(m.engine.cycles(), cycles + 3);
  EXPECT_EQ(m.client().post("/api/v1/sim/step", R"({"cycles": 0})").status, 400);

  m.client().post("/api/v1/sim/resume", "");
  m.cycle();  // applies the resume at its boundary
  EXPECT_TRUE(m.cycle());
  EXPECT_TRUE(m.cycle());
  EXPECT_FALSE(m.get("/api/v1/sim")["paused"].get<bool>());
}

TEST(ManagerSim, Speed) {
  ManagedSim m;
  EXPECT_EQ(m.client().put("/api/v1/sim/speed", R"({"speed": 2})").status, 202);
  m.cycle();
  EXPECT_EQ(m.get("/api/v1/sim")["speed"], 2.0);
  EXPECT_EQ(m.client().put("/api/v1/sim/speed", R"({"speed": -1})").status, 400);
}

TEST(ManagerSim, OnlyWithASimulator) {
  ManagedSim m({.seed = 7, .simulator = false, .server = {}});
  EXPECT_FALSE(m.get("/api/v1")["has"]["sim"].get<bool>());
  const manager::Answer a = m.client().post("/api/v1/sim/pause", "");
  EXPECT_EQ(a.status, 404);
  EXPECT_NE(a.json()["error"].get<std::string>().find("no simulator"), std::string::npos);
  EXPECT_EQ(m.client().get("/api/v1/sim").status, 404);
  EXPECT_TRUE(m.cycle());
}

// PNG width and height from its IHDR chunk.
std::pair<int, int> png_size(const std::string& png) {
  if (png.size() < 24 || png.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](std::size_t o) {
    return (static_cast<unsigned char>(png[o]) << 24) | (static_cast<unsigned char>(png[o + 1]) << 16) |
           (static_cast<unsigned char>(png[o + 2]) << 8) | static_cast<unsigned char>(png[o + 3]);
  };
  return {static_cast<int>(be(16)), static_cast<int>(be(20))};
}

TEST(ManagerCameras, TheLatestFrameAsPngWithOrWithoutTheOverlay) {
  ManagedSim m;
  m.cycles(5);
  const std::string cam = m.sim->robot().selected_camera() == platform::CameraId::Top ? "top" : "bottom";
  const manager::Answer plain = m.while_cycling([&] { return m.client().get("/api/v1/cameras/" + cam + ".png"); });
  ASSERT_EQ(plain.status, 200) << plain.body;
  EXPECT_EQ(png_size(plain.body), std::make_pair(640, 480));
  const manager::Answer overlay = m.while_cycling([&] { return m.client().get("/api/v1/cameras/" + cam + ".png?overlay=1"); });
  ASSERT_EQ(overlay.status, 200);
  // The annotation `activa perceive --annotate` draws: the image above the class image.
  EXPECT_EQ(png_size(overlay.body), std::make_pair(640, 960));
  const json list = m.get("/api/v1/cameras");
  ASSERT_FALSE(list["cameras"].empty());
  EXPECT_EQ(m.client().get("/api/v1/cameras/side.png").status, 404);
}

}  // namespace
}  // namespace activa::test
