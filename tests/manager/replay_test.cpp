// The Manager belongs to the engine host, not to the simulator: a log replay (the backend of
// `activa perceive`) gets it the same way, with the components, commands and the camera, and
// says plainly that it has no simulator and no behaviour files.
#include <gtest/gtest.h>

#include "engine/core/engine.hpp"
#include "tests/manager/replay_fixture.hpp"
#include "tools/runner/engine_host.hpp"

namespace activa::test {
namespace {

using nlohmann::json;

// What the replay's Manager shows of Perception.
json perception(const ManagedReplay& r) {
  const json snap = r.client().get("/api/v1/snapshot").json();
  for (const auto& c : snap["components"])
    if (c["name"] == "Perception") return c;
  return {};
}

TEST(ManagerOnReplay, ServesTheReplaysComponentsAndSaysWhatItLacks) {
  ManagedReplay r;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(r.run.next(), tools::ReplayRun::Outcome::Processed);
  const json api = r.client().get("/api/v1").json();
  EXPECT_EQ(api["backend"], "replay");
  EXPECT_FALSE(api["has"]["sim"].get<bool>());
  EXPECT_FALSE(api["has"]["behaviors"].get<bool>());

  const json p = perception(r);
  ASSERT_FALSE(p.is_null());
  EXPECT_TRUE(p["active"].get<bool>());
  EXPECT_EQ(p["holders"], json::array({"root"}));
  EXPECT_GE(p["stats"]["runs"].get<int>(), 3);

  const manager::Answer sim = r.client().get("/api/v1/sim");
  EXPECT_EQ(sim.status, 404);
  EXPECT_NE(sim.body.find("replay"), std::string::npos) << sim.body;
  EXPECT_EQ(r.client().get("/api/v1/behaviors").status, 404);
}

TEST(ManagerOnReplay, ACommandAppliesAtTheNextFrameAndTheCameraShowsTheLoggedImage) {
  ManagedReplay r;
  r.run.next();
  ASSERT_EQ(r.client().put("/api/v1/components/Perception/rate", R"({"hz": 5})").status, 202);
  r.run.next();
  EXPECT_DOUBLE_EQ(perception(r)["rate"]["manager_hz"].get<double>(), 5.0);

  const manager::Answer png = r.while_replaying([&] { return r.client().get("/api/v1/cameras/top.png"); });
  ASSERT_EQ(png.status, 200) << png.body;
  const std::vector<unsigned char> bytes(png.body.begin(), png.body.end());
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 320);
  EXPECT_EQ(img.rows, 240);
  // The ball's centre is the logged orange, through the robot's YUYV and back.
  const cv::Vec3b centre = img.at<cv::Vec3b>(150, 160);
  EXPECT_GT(centre[2], 200);
  EXPECT_LT(centre[0], 60);
}

}  // namespace
}  // namespace activa::test
