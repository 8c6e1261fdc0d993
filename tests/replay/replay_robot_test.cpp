// The replay backend on files written by the test: frames in order, one per advance(), the clock
// 1/fps per frame, commands recorded, and every bad file named with a reason, never a crash.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <opencv2/imgcodecs.hpp>

#include "platform/replay/frame_file.hpp"
#include "platform/replay/replay_robot.hpp"
#include "platform/yuv.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::platform {
namespace {

std::string raw(int w, int h, std::uint8_t fill) { return std::string(static_cast<std::size_t>(w) * h * 2, static_cast<char>(fill)); }

ReplayOptions options(std::vector<std::string> files, int w = 8, int h = 4) {
  ReplayOptions o;
  o.files = std::move(files);
  o.width = w;
  o.height = h;
  return o;
}

TEST(ReplayRobot, DeliversFramesInOrderOnePerAdvance) {
  test::TempDir dir;
  ReplayRobot r(options({dir.write("a.yuyv", raw(8, 4, 10)), dir.write("b.yuyv", raw(8, 4, 20)),
                         dir.write("c.yuyv", raw(8, 4, 30))}));
  EXPECT_EQ(r.latest_frame(), nullptr);  // nothing before the first advance
  std::vector<int> firsts;
  std::vector<double> stamps;
  std::uint64_t last_seq = 0;
  while (r.advance()) {
    const Frame* f = r.latest_frame();
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->width, 8);
    EXPECT_EQ(f->height, 4);
    EXPECT_EQ(f->yuyv.size(), 64u);
    EXPECT_EQ(f->camera, CameraId::Top);
    EXPECT_GT(f->seq, last_seq);
    last_seq = f->seq;
    firsts.push_back(f->yuyv[0]);
    stamps.push_back(f->stamp);
    EXPECT_DOUBLE_EQ(r.time(), f->stamp);
  }
  EXPECT_TRUE(r.done());
  EXPECT_TRUE(r.error().empty());
  EXPECT_EQ(firsts, (std::vector<int>{10, 20, 30}));
  ASSERT_EQ(stamps.size(), 3u);
  EXPECT_DOUBLE_EQ(stamps[0], 0.0);
  EXPECT_NEAR(stamps[2], 2.0 / 30.0, 1e-12);
  EXPECT_EQ(r.frames_delivered(), 3u);
}

TEST(ReplayRobot, LoopWithCacheReadsEachFileOnceAndKeepsCounting) {
  test::TempDir dir;
  auto o = options({dir.write("a.yuyv", raw(8, 4, 10)), dir.write("b.yuyv", raw(8, 4, 20))});
  o.loop = o.cache = true;
  ReplayRobot r(o);
  ASSERT_TRUE(r.advance());
  ASSERT_TRUE(r.advance());
  std::filesystem::remove(dir.file("a.yuyv"));  // cached: not read again
  ASSERT_TRUE(r.advance()) << r.error();
  EXPECT_EQ(r.latest_frame()->yuyv[0], 10);
  EXPECT_EQ(r.latest_frame()->seq, 3u);
  EXPECT_NEAR(r.time(), 2.0 / 30.0, 1e-12);
  EXPECT_FALSE(r.done());
}

TEST(ReplayRobot, PngIsConvertedToYuyv) {
  test::TempDir dir;
  cv::Mat img(6, 10, CV_8UC3, cv::Scalar(0, 110, 255));  // BGR: the simulator's orange
  ASSERT_TRUE(cv::imwrite(dir.file("o.png"), img));
  ReplayRobot r(options({dir.file("o.png")}, 0, 0));
  ASSERT_TRUE(r.advance()) << r.error();
  const Frame* f = r.latest_frame();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->width, 10);
  EXPECT_EQ(f->height, 6);
  const auto yuv = rgb_to_yuv({255, 110, 0});
  EXPECT_EQ(f->yuyv[0], yuv.y);
  EXPECT_EQ(f->yuyv[1], yuv.u);
  EXPECT_EQ(f->yuyv[3], yuv.v);
}

TEST(ReplayRobot, BadFilesAreNamedWithAReasonAndTheReplayGoesOn) {
  test::TempDir dir;
  const std::string truncated = dir.write("truncated.yuyv", raw(8, 4, 1).substr(0, 50));
  const std::string too_big = dir.write("big.yuyv", raw(8, 5, 1));
  const std::string not_png = dir.write("broken.png", "this is not a PNG");
  const std::string good = dir.write("good.yuyv", raw(8, 4, 7));
  const std::string missing = dir.file("missing.yuyv");
  ReplayRobot r(options({truncated, too_big, not_png, missing, dir.path(), good}));
  auto expect_error = [&](const std::string& file, const std::string& reason) {
    EXPECT_FALSE(r.advance());
    EXPECT_EQ(r.current_file(), file);
    EXPECT_EQ(r.error().rfind(file + ": ", 0), 0u) << r.error();
    EXPECT_NE(r.error().find(reason), std::string::npos) << r.error();
    EXPECT_EQ(r.latest_frame(), nullptr);  // a bad file shows nothing, not the previous image
  };
  expect_error(truncated, "50 bytes, but a 8x4 YUYV frame has 64 (truncated?)");
  expect_error(too_big, "80 bytes, but a 8x4 YUYV frame has 64 (wrong --size?)");
  expect_error(not_png, "cannot read image");
  expect_error(missing, "no such file");
  expect_error(dir.path(), "is a folder");
  EXPECT_TRUE(r.advance()) << r.error();
  ASSERT_NE(r.latest_frame(), nullptr);
  EXPECT_EQ(r.latest_frame()->yuyv[0], 7);
  EXPECT_TRUE(r.done());
  EXPECT_FALSE(r.advance());
  EXPECT_TRUE(r.error().empty());  // the end is not an error
}

TEST(ReplayRobot, AFifoIsRefusedWithoutWaitingForIt) {
  test::TempDir dir;
  const std::string fifo = dir.file("camera.yuyv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto read = read_frame_file(fifo, 8, 4);  // would block for a writer if it were opened
  EXPECT_FALSE(read.ok());
  EXPECT_EQ(read.message(), fifo + ": error: not a regular file (a device, a pipe or a socket cannot be read as a frame)\n");
  ReplayRobot r(options({fifo}));
  EXPECT_FALSE(r.advance());
  EXPECT_EQ(r.error(), fifo + ": error: not a regular file (a device, a pipe or a socket cannot be read as a frame)");
}

TEST(ReplayRobot, RawFramesNeedASize) {
  test::TempDir dir;
  ReplayRobot r(options({dir.write("a.yuyv", raw(8, 4, 1))}, 0, 0));
  EXPECT_FALSE(r.advance());
  EXPECT_NE(r.error().find("raw YUYV needs an even width and a height (--size WxH)"), std::string::npos) << r.error();
}

TEST(ReplayRobot, OnlyTheLoggedCameraDeliversAndCommandsAreRecorded) {
  test::TempDir dir;
  ReplayRobot r(options({dir.write("a.yuyv", raw(8, 4, 1))}));
  ASSERT_TRUE(r.advance());
  r.select_camera(CameraId::Bottom);
  EXPECT_EQ(r.selected_camera(), CameraId::Bottom);
  EXPECT_EQ(r.latest_frame(), nullptr);
  r.select_camera(CameraId::Top);
  EXPECT_NE(r.latest_frame(), nullptr);
  EXPECT_EQ(r.camera_switches(), 2);

  r.set_head_target(0.3, -0.2);
  EXPECT_DOUBLE_EQ(r.head_target_yaw(), 0.3);
  EXPECT_DOUBLE_EQ(r.head().yaw, 0.0);  // recorded, not moved: the log fixes where it looked
  r.walk({0.5, 0, 0.1});
  EXPECT_TRUE(r.walking());
  EXPECT_DOUBLE_EQ(r.last_walk().forward, 0.5);
  r.stop_walk();
  EXPECT_FALSE(r.walking());
  JointSequence kick;
  kick.name = "kick_front_left";
  r.play(kick);
  EXPECT_TRUE(r.movement().done);
  EXPECT_EQ(r.played(), std::vector<std::string>{"kick_front_left"});
  EXPECT_NEAR(r.torso_angles().norm(), 0.0, 1e-12);
  EXPECT_TRUE(r.has_joint("HeadYaw"));
}

TEST(ReplayRobot, DefaultPoseIsAStandingNaoLookingAhead) {
  ReplayRobot r(options({}));
  const Eigen::Isometry3d top = r.camera_pose(CameraId::Top), bottom = r.camera_pose(CameraId::Bottom);
  // Torso ~0.315 m + neck 0.1265 m + mount 0.0679 m: the top camera is ~0.51 m up.
  EXPECT_NEAR(top.translation().z(), 0.51, 0.02);
  EXPECT_NEAR(top.translation().x(), 0.054, 0.01);
  // Optical axis (camera z) straight ahead for the top camera, 40 degrees down for the bottom one.
  const Eigen::Vector3d zt = top.linear().col(2), zb = bottom.linear().col(2);
  EXPECT_NEAR(zt.x(), 1.0, 1e-6);
  EXPECT_NEAR(std::asin(-zb.z()) * 180 / M_PI, 40.0, 1e-6);
  EXPECT_NEAR(r.intrinsics(CameraId::Top).hfov * 180 / M_PI, 47.8, 1e-9);
}

}  // namespace
}  // namespace activa::platform
