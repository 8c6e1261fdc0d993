// The Manager belongs to the engine host, not to the simulator: a log replay (the backend of
// `activa perceive`) gets it the same way, with the components, commands and the camera, and
// says plainly that it has no simulator and no behaviour files.
#include <gtest/gtest.h>

#include <future>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/engine.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/manager/manager_client.hpp"
#include "tools/manager/manager_session.hpp"
#include "tools/runner/engine_host.hpp"
#include "tools/runner/replay_run.hpp"

namespace activa::test {
namespace {

using nlohmann::json;
constexpr const char* kReplayToken = "replay-token-0123456789abcdef";

struct ManagedReplay {
  TempDir dir;
  tools::ReplayRun run;
  manager::ManagerSession* session = nullptr;

  static tools::ReplayRunOptions frames(TempDir& dir) {
    // A field-green frame with an orange ball in it, looped so the replay never ends.
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(40, 140, 40));
    cv::circle(img, {160, 150}, 14, cv::Scalar(0, 110, 255), cv::FILLED);
    const std::string file = dir.file("ball.png");
    EXPECT_TRUE(cv::imwrite(file, img));
    tools::ReplayRunOptions o;
    o.frames.files = {file};
    o.frames.loop = true;
    o.frames.cache = true;
    return o;
  }

  ManagedReplay() : run(frames(dir)) {
    manager::ManagerOptions m;
    m.listen.port = 0;
    m.token = kReplayToken;
    std::string error, note;
    session = run.host().serve_manager(m, nullptr, "replay", error, note);
    EXPECT_NE(session, nullptr) << error;
  }

  manager::ManagerClient client() const { return manager::ManagerClient({"127.0.0.1", session->port(), kReplayToken}); }
  template <class F>
  auto while_replaying(F&& f) {
    auto fut = std::async(std::launch::async, std::forward<F>(f));
    for (int i = 0; i < 20000 && fut.wait_for(std::chrono::seconds(0)) != std::future_status::ready; ++i) run.next();
    return fut.get();
  }
  json perception() const {
    const json snap = client().get("/api/v1/snapshot").json();
    for (const auto& c : snap["components"])
      if (c["name"] == "Perception") return c;
    return {};
  }
};

TEST(ManagerOnReplay, ServesTheReplaysComponentsAndSaysWhatItLacks) {
  ManagedReplay r;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(r.run.next(), tools::ReplayRun::Outcome::Processed);
  const json api = r.client().get("/api/v1").json();
  EXPECT_EQ(api["backend"], "replay");
  EXPECT_FALSE(api["has"]["sim"].get<bool>());
  EXPECT_FALSE(api["has"]["behaviors"].get<bool>());

  const json p = r.perception();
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
  EXPECT_DOUBLE_EQ(r.perception()["rate"]["manager_hz"].get<double>(), 5.0);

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
