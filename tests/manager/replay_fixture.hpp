// The Manager on a log replay (the backend of `activa perceive`): one field-green frame with a
// ball of a given colour, looped so the replay never ends, and its Manager on a free loopback
// port. A request that needs frames to move while it waits runs on another thread while the test
// replays (while_replaying()); nothing sleeps.
#pragma once

#include <gtest/gtest.h>

#include <future>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "tests/support/temp_dir.hpp"
#include "tools/manager/manager_client.hpp"
#include "tools/manager/manager_session.hpp"
#include "tools/runner/replay_run.hpp"

namespace activa::test {

inline constexpr const char* kReplayToken = "replay-token-0123456789abcdef";
inline const cv::Scalar kOrangeBgr(0, 110, 255);

struct ManagedReplay {
  TempDir dir;
  tools::ReplayRun run;
  manager::ManagerSession* session = nullptr;

  explicit ManagedReplay(cv::Scalar ball_bgr = kOrangeBgr) : run(frames(dir, ball_bgr)) {
    manager::ManagerOptions m;
    m.listen.port = 0;
    m.token = kReplayToken;
    m.calibration_dir = dir.file("calibration");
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

 private:
  static tools::ReplayRunOptions frames(TempDir& dir, cv::Scalar ball_bgr) {
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(40, 140, 40));
    cv::circle(img, {160, 150}, 14, ball_bgr, cv::FILLED);
    const std::string file = dir.file("ball.png");
    EXPECT_TRUE(cv::imwrite(file, img));
    tools::ReplayRunOptions o;
    o.frames.files = {file};
    o.frames.loop = true;
    o.frames.cache = true;
    return o;
  }
};

}  // namespace activa::test
