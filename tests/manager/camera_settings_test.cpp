// Camera settings through the Manager (docs/manager-api.md, "Camera settings"), with the real
// client on loopback: read both cameras' settings and the Nao's ranges, change some values of
// one camera (taken by the simulator at the next boundary, and seen in its frames), hostile
// bodies refused with a reason and nothing changed, a whole file refused at its file:line:col,
// Save writing the file the robot loads; the replay backend says its frames are fixed.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "platform/camera_settings_file.hpp"
#include "tests/manager/fixture.hpp"
#include "tools/runner/replay_run.hpp"

namespace activa::test {
namespace {

using nlohmann::json;
using platform::CameraId;

TEST(ManagerCameraSettings, ReadChangeAndSaveTheSimulatorsSettings) {
  ManagedSim m({.seed = 7, .simulator = true, .server = {}, .heartbeat_s = 5, .root = "Inertial"});
  json s = m.get("/api/v1/camera/settings");
  EXPECT_TRUE(s["supported"].get<bool>());
  EXPECT_EQ(s["cameras"]["top"]["exposure"], 100);
  EXPECT_EQ(s["ranges"].size(), 7u);
  EXPECT_EQ(s["ranges"][4]["key"], "exposure");
  EXPECT_EQ(s["ranges"][4]["max"], 2500);

  const manager::Answer a = m.client().put("/api/v1/camera/settings/bottom", R"({"exposure": 50, "auto_white_balance": true})");
  ASSERT_EQ(a.status, 200) << a.body;
  EXPECT_EQ(a.json()["cameras"]["bottom"]["exposure"], 50);
  EXPECT_EQ(a.json()["cameras"]["top"]["exposure"], 100) << "per camera";
  m.cycle();  // the loop takes it at its boundary
  EXPECT_EQ(m.sim->robot().camera_settings(CameraId::Bottom)->exposure, 50);
  EXPECT_TRUE(m.sim->robot().camera_settings(CameraId::Bottom)->auto_white_balance);
  EXPECT_EQ(m.sim->robot().camera_settings(CameraId::Top)->exposure, 100);

  // Hostile or wrong bodies: 400 with a reason, and nothing changes.
  const std::pair<const char*, const char*> bad[] = {
      {R"({"exposure": 0})", "\"exposure\" is out of the camera's range [1, 2500]"},
      {R"({"exposure": 99999999999999999999})", "\"exposure\" is out of the camera's range"},
      {R"({"gain": 40.5})", "\"gain\" must be a whole number in [32, 255]"},
      {R"({"gain": "40"})", "\"gain\" must be a whole number"},
      {R"({"auto_exposure": 1})", "\"auto_exposure\" must be true or false"},
      {R"({"exposre": 40})", "unknown camera setting \"exposre\""},
      {R"({"exposure": 40)", ""},  // not JSON
      {R"([1, 2])", "expected a JSON object"},
      {"", "expected a JSON body"},
  };
  for (const auto& [body, why] : bad) {
    SCOPED_TRACE(body);
    const manager::Answer r = m.client().put("/api/v1/camera/settings/top", body);
    EXPECT_EQ(r.status, 400) << r.body;
    EXPECT_NE(r.json().value("error", std::string()).find(why), std::string::npos) << r.body;
  }
  EXPECT_EQ(m.client().put("/api/v1/camera/settings/left", R"({"exposure": 40})").status, 404);
  EXPECT_EQ(m.client("not-the-token").put("/api/v1/camera/settings/top", R"({"exposure": 40})").status, 401);
  m.cycle();
  EXPECT_EQ(*m.sim->robot().camera_settings(CameraId::Top), platform::CameraSettings{}) << "nothing bad was taken";

  // A whole file: refused where it is wrong, with the settings in use kept.
  const manager::Answer file = m.client().put("/api/v1/camera/settings", "top:\n  hue: 400\n", "text/yaml");
  EXPECT_EQ(file.status, 422) << file.body;
  EXPECT_NE(file.body.find("camera_settings.yaml:2:8: error: 'hue' is 400"), std::string::npos) << file.body;
  EXPECT_EQ(m.get("/api/v1/camera/settings")["cameras"]["bottom"]["exposure"], 50);
  ASSERT_EQ(m.client().put("/api/v1/camera/settings", "top: {gain: 64}\nbottom: {exposure: 70}\n", "text/yaml").status, 200);
  m.cycle();
  EXPECT_EQ(m.sim->robot().camera_settings(CameraId::Top)->gain, 64);
  EXPECT_EQ(m.sim->robot().camera_settings(CameraId::Bottom)->exposure, 70);

  // Save: the file the robot loads at start, holding what is in use.
  const manager::Answer saved = m.client().post("/api/v1/camera/settings/save", "");
  ASSERT_EQ(saved.status, 200) << saved.body;
  const auto back = platform::load_camera_settings(saved.json()["saved"].get<std::string>());
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ((*back.value)[CameraId::Top].gain, 64);
  EXPECT_EQ((*back.value)[CameraId::Bottom].exposure, 70);
}

TEST(ManagerCameraSettings, TheSimulatorsImageChangesWithTheExposure) {
  ManagedSim m({.seed = 7, .simulator = true, .server = {}, .heartbeat_s = 5, .root = "Inertial"});
  auto mean_y = [&] {
    const std::uint64_t from = m.sim->robot().latest_frame() ? m.sim->robot().latest_frame()->seq : 0;
    m.cycle_until([&] { return m.sim->robot().latest_frame() && m.sim->robot().latest_frame()->seq > from; });
    const auto& f = *m.sim->robot().latest_frame();
    double sum = 0;
    for (std::size_t i = 0; i < f.yuyv.size(); i += 2) sum += f.yuyv[i];
    return sum / (f.yuyv.size() / 2.0);
  };
  const double before = mean_y();
  const auto cam = m.sim->robot().selected_camera() == CameraId::Top ? "top" : "bottom";
  ASSERT_EQ(m.client().put(std::string("/api/v1/camera/settings/") + cam, R"({"exposure": 50})").status, 200);
  m.cycle();
  const double after = mean_y();
  EXPECT_NEAR(after / before, 0.5, 0.05) << before << " -> " << after;
}

TEST(ManagerCameraSettings, TheReplaySaysItsFramesAreFixed) {
  TempDir dir;
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(40, 140, 40));
  const std::string file = dir.file("green.png");
  ASSERT_TRUE(cv::imwrite(file, img));
  tools::ReplayRunOptions o;
  o.frames.files = {file};
  o.frames.loop = true;
  tools::ReplayRun run(o);
  manager::ManagerOptions mo;
  mo.listen.port = 0;
  mo.token = kToken;
  std::string error, note;
  manager::ManagerSession* session = run.host().serve_manager(mo, nullptr, "replay", error, note);
  ASSERT_NE(session, nullptr) << error;
  const manager::ManagerClient c({"127.0.0.1", session->port(), kToken});
  const json s = c.get("/api/v1/camera/settings").json();
  EXPECT_FALSE(s["supported"].get<bool>());
  EXPECT_EQ(s["reason"], "not supported: replay frames are fixed");
  const manager::Answer a = c.put("/api/v1/camera/settings/top", R"({"exposure": 50})");
  EXPECT_EQ(a.status, 409);
  EXPECT_NE(a.body.find("not supported: replay frames are fixed"), std::string::npos) << a.body;
  EXPECT_EQ(c.put("/api/v1/camera/settings", "top: {gain: 40}\n", "text/yaml").status, 409);
  EXPECT_EQ(c.post("/api/v1/camera/settings/save", "").status, 409);
}

}  // namespace
}  // namespace activa::test
