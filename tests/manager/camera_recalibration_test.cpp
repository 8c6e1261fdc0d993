// Issue 14 in the simulator: the camera settings matter to the colour calibration. A lower
// exposure darkens the ball out of the shipped sim table's reach; strokes on the new image,
// through the same stroke -> samples -> table code the Camera page uses (CalibrationSession),
// make a table that finds it again where it is.
#include <gtest/gtest.h>

#include "platform/sim/simulator.hpp"
#include "primitives/vision/geometry.hpp"
#include "primitives/vision/vision.hpp"
#include "tools/manager/calibration_session.hpp"

namespace activa::test {
namespace {

using perception::ColourClass;
using platform::CameraId;

// Where Perception should see the ball: its centre projected into the bottom camera.
Eigen::Vector2d ball_pixel(platform::sim::Simulator& sim) {
  auto& r = sim.robot();
  const auto in = r.intrinsics(CameraId::Bottom);
  const auto pc = perception::PinholeCamera::from(in);
  const Eigen::Vector2d b = sim.world().ball().pos;
  const double radius = sim.setup().field.ball_radius();
  return pc.project(r.world_T_camera(CameraId::Bottom).inverse() * Eigen::Vector3d(b.x(), b.y(), radius));
}

// The next frame the bottom camera delivers.
platform::Frame next_frame(platform::sim::Simulator& sim) {
  const platform::Frame* f = sim.robot().latest_frame();
  const std::uint64_t from = f ? f->seq : 0;
  for (int k = 0; k < 1000; ++k) {
    sim.step(0.01);
    f = sim.robot().latest_frame();
    if (f && f->seq > from) return *f;
  }
  ADD_FAILURE() << "no frame";
  return {};
}

bool finds_ball_at(perception::Vision& v, const platform::Frame& f, const Eigen::Vector2d& px) {
  const auto& d = v.process(f, perception::Stimulus::Ball);
  return d.ball.visible && (Eigen::Vector2d(d.ball.cx, d.ball.cy) - px).norm() < 8;
}

TEST(CameraRecalibration, AnExposureChangeLosesTheBallAndRecalibratingFindsItAgain) {
  auto made = platform::sim::Simulator::with_defaults(4);  // image noise on, seeded
  ASSERT_TRUE(made.ok()) << made.message();
  auto& sim = **made.value;
  auto& robot = sim.robot();
  // Away from every line: carpet and ball only.
  robot.set_pose(Eigen::Vector3d(-1.5, 0.8, 0.0));
  robot.set_head_angles(0.0, 0.25);
  robot.select_camera(CameraId::Bottom);
  sim.world().place_ball(Eigen::Vector2d(-1.05, 0.8), Eigen::Vector2d::Zero());

  perception::Vision shipped;
  ASSERT_TRUE(shipped.load_calibration(std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/sim.yaml").empty());
  const platform::Frame before = next_frame(sim);
  const Eigen::Vector2d px = ball_pixel(sim);
  ASSERT_TRUE(px.x() > 20 && px.x() < before.width - 20 && px.y() > 20 && px.y() < before.height - 20) << px.transpose();
  EXPECT_TRUE(finds_ball_at(shipped, before, px)) << "the shipped table finds the ball at the default settings";

  platform::CameraSettings dark;
  dark.exposure = 35;  // 3.5 ms: a third of the light, below the 0.5x the sim table allows for
  ASSERT_EQ(robot.set_camera_settings(CameraId::Bottom, dark), "");
  const platform::Frame after = next_frame(sim);
  EXPECT_FALSE(finds_ball_at(shipped, after, px)) << "the old table still finds the ball under the new exposure";

  // The page's session: the new frame, a grown click on the ball, brushes on the carpet.
  manager::CalibrationSession session("", nullptr);
  ASSERT_FALSE(has_errors(session.set_settings(
      "classes:\n  orange: {radius: 8, min_count: 1}\n  green: {radius: 4, min_count: 3}\n", "settings.yaml")));
  const auto name = session.add_frame(after);
  ASSERT_TRUE(name.ok()) << name.message();
  const int bx = static_cast<int>(px.x()), by = static_cast<int>(px.y());
  ASSERT_TRUE(session.stroke(*name.value, ColourClass::Orange, {bx, by, 2, 16}).ok());
  for (const auto& [x, y] : {std::pair{60, 440}, {580, 440}, {60, 60}, {580, 60}, {320, 40}})
    ASSERT_TRUE(session.stroke(*name.value, ColourClass::Green, {x, y, 20, 0}).ok());
  perception::Vision recalibrated;
  recalibrated.set_calibration(session.calibration());
  EXPECT_TRUE(finds_ball_at(recalibrated, after, px)) << "the table made under the new exposure finds the ball";
  // And on the next frames too (new noise), not just the one it was drawn on.
  int found = 0;
  for (int k = 0; k < 5; ++k) found += finds_ball_at(recalibrated, next_frame(sim), px);
  EXPECT_GE(found, 4);
}

}  // namespace
}  // namespace activa::test
