// The Perception component itself, through an Engine on a FakeRobot with synthetic frames in the
// simulator's colours: its camera modulation drives the robot's camera, frames from the other
// camera are ignored, the stimulus chooses what is computed, and a ball's ground position from a
// known camera pose is right.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/engine.hpp"
#include "primitives/vision/geometry.hpp"
#include "primitives/perception_observer.hpp"
#include "primitives/perception_settings.hpp"
#include "primitives/vision/vision.hpp"
#include "tests/perception/synthetic_image.hpp"
#include "tests/support/fake_robot.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::perception {
namespace {

using testing::SyntheticImage;

// A camera at height h above the robot origin, looking forward, pitched down by `pitch`.
Eigen::Isometry3d camera_pose(double h, double pitch) {
  Eigen::Matrix3d cam_to_body;  // camera x right, y down, z forward -> robot x forward, y left, z up
  cam_to_body << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0, 0, h);
  t.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * cam_to_body;
  return t;
}

class PerceptionComponent : public ::testing::Test {
 protected:
  void SetUp() override {
    engine.add_registered();
    settings.calibration = testing::sim_calibration();
    observer.on_frame = [this](const platform::Frame&, const Vision& v) {
      ++frames_seen;
      last = v.detections();
    };
    engine.provide<platform::Robot>(&robot);
    engine.provide(&settings);
    engine.provide(&observer);
    engine.on_error([](const Component&, const char* what) { ADD_FAILURE() << what; });
    p = engine.find("Perception");
    ASSERT_NE(p, nullptr);
  }
  void set(const char* input, double v) { p->set_input(p->input_index(input), v); }
  double out(const char* output) const { return p->output(p->output_index(output)); }
  // A new frame from `cam`, then one engine cycle a Perception period later.
  void show(const SyntheticImage& img, platform::CameraId cam) {
    robot.frame.width = img.width;
    robot.frame.height = img.height;
    robot.frame.yuyv = img.yuyv;
    robot.frame.camera = cam;
    robot.frame.seq++;
    robot.has_frame = true;
    step();
  }
  void step() {
    clock.advance(seconds_to_nanos(0.04));
    engine.cycle();
  }
  static SyntheticImage field_with_ball_and_goal() {
    SyntheticImage img(640, 480, testing::sky());
    img.rect(0, 160, 639, 479, testing::green());
    img.rect(100, 40, 111, 170, testing::blue());  // posts and crossbar of a sky-blue goal
    img.rect(400, 40, 411, 170, testing::blue());
    img.rect(100, 40, 411, 49, testing::blue());
    img.disc(300, 360, 20, testing::orange());
    return img;
  }

  SimClock clock;
  Engine engine{clock};
  test::FakeRobot robot;
  PerceptionSettings settings;
  PerceptionObserver observer;
  Component* p = nullptr;
  Detections last;
  int frames_seen = 0;
};

TEST_F(PerceptionComponent, CameraModulationSelectsTheRobotsCamera) {
  robot.camera = platform::CameraId::Bottom;
  set("camera", 1);  // top
  engine.activate(*p);
  step();
  EXPECT_EQ(robot.camera, platform::CameraId::Top);
  EXPECT_EQ(out("active_camera"), 1);
  set("camera", 0);
  step();
  EXPECT_EQ(robot.camera, platform::CameraId::Bottom);
  EXPECT_EQ(out("active_camera"), 0);
}

TEST_F(PerceptionComponent, FramesFromTheOtherCameraAreNotPerceived) {
  set("camera", 1);  // wants top
  engine.activate(*p);
  show(field_with_ball_and_goal(), platform::CameraId::Bottom);  // still the old camera's image
  EXPECT_EQ(frames_seen, 0);
  EXPECT_FALSE(out("ball_visible"));
  EXPECT_FALSE(out("frame_fresh"));
  show(field_with_ball_and_goal(), platform::CameraId::Top);
  EXPECT_EQ(frames_seen, 1);
  EXPECT_TRUE(out("ball_visible"));
  EXPECT_TRUE(out("frame_fresh"));
  step();  // no new image: what was seen stays, nothing is recomputed
  EXPECT_EQ(frames_seen, 1);
  EXPECT_TRUE(out("ball_visible"));
  EXPECT_FALSE(out("frame_fresh"));
}

TEST_F(PerceptionComponent, StimulusChoosesWhatIsComputed) {
  set("camera", 0);
  set("stimulus", 0);  // ball
  engine.activate(*p);
  show(field_with_ball_and_goal(), platform::CameraId::Bottom);
  EXPECT_TRUE(out("ball_visible"));
  EXPECT_FALSE(out("blue_goal_visible"));
  EXPECT_FALSE(last.blue_goal.visible);  // not merely hidden: not computed
  EXPECT_NEAR(out("ball_x"), 2.0 * 300.5 / 640 - 1, 0.01);

  set("stimulus", 1);  // goals
  robot.bottom_pose = camera_pose(0.45, 0);  // level: a column's bearing is atan of its offset
  show(field_with_ball_and_goal(), platform::CameraId::Bottom);
  EXPECT_FALSE(out("ball_visible"));
  EXPECT_FALSE(last.ball.visible);
  EXPECT_TRUE(out("blue_goal_visible"));
  EXPECT_TRUE(last.blue_goal.posts_visible);
  // The goal's bearings (left positive): its sides are the outer edges of columns 100 and 411.
  const double fx = 320 / std::tan(0.8343 / 2);
  EXPECT_TRUE(out("blue_goal_posts"));
  EXPECT_TRUE(out("blue_goal_left_in"));
  EXPECT_TRUE(out("blue_goal_right_in"));
  EXPECT_NEAR(out("blue_goal_left_deg"), std::atan((320 - 100) / fx) * 180 / M_PI, 1e-6);
  EXPECT_NEAR(out("blue_goal_right_deg"), std::atan((320 - 412) / fx) * 180 / M_PI, 1e-6);
  EXPECT_GT(out("blue_goal_bearing_deg"), out("blue_goal_right_deg"));
  EXPECT_LT(out("blue_goal_bearing_deg"), out("blue_goal_left_deg"));
  EXPECT_FALSE(out("yellow_goal_visible"));

  set("stimulus", 3);  // everything (activa perceive)
  show(field_with_ball_and_goal(), platform::CameraId::Bottom);
  EXPECT_TRUE(out("ball_visible"));
  EXPECT_TRUE(out("blue_goal_visible"));
}

TEST_F(PerceptionComponent, BallGroundPositionFromAKnownCameraPoseIsWithinFivePercent) {
  const double h = 0.45, pitch = 30 * M_PI / 180, r = 0.0325;
  robot.bottom_pose = camera_pose(h, pitch);
  const auto cam = PinholeCamera::from(robot.intr);
  for (const Eigen::Vector2d& ground : {Eigen::Vector2d(0.8, 0.1), Eigen::Vector2d(0.6, -0.15), Eigen::Vector2d(1.2, 0.0)}) {
    const Eigen::Vector3d centre_cam = robot.bottom_pose.inverse() * Eigen::Vector3d(ground.x(), ground.y(), r);
    const Eigen::Vector2d px = cam.project(centre_cam);
    const double radius_px = cam.fx * r / centre_cam.norm();
    SyntheticImage img(640, 480, testing::green());
    img.disc(px.x(), px.y(), radius_px, testing::orange());
    set("camera", 0);
    engine.activate(*p);
    show(img, platform::CameraId::Bottom);
    ASSERT_TRUE(out("ball_visible")) << ground.transpose();
    ASSERT_TRUE(out("ball_ground_valid"));
    const Eigen::Vector2d seen(out("ball_ground_x"), out("ball_ground_y"));
    EXPECT_LT((seen - ground).norm(), 0.05 * ground.norm()) << "seen " << seen.transpose() << " true " << ground.transpose();
    EXPECT_NEAR(out("ball_distance"), ground.norm(), 0.05 * ground.norm());
    EXPECT_NEAR(out("ball_bearing_deg"), std::atan2(ground.y(), ground.x()) * 180 / M_PI, 3.0);
  }
}

}  // namespace
}  // namespace activa::perception

namespace activa::perception {
namespace {

// A broken calibration is reported through the engine, at start and at every step it is retried;
// the component never runs blind (no frame processed with an empty colour table).
TEST(PerceptionComponentErrors, CorruptCalibrationIsReportedNeverSilent) {
  test::TempDir dir;
  SimClock clock;
  Engine engine(clock);
  engine.add_registered();
  test::FakeRobot robot;
  PerceptionSettings settings{dir.write("cal.yaml", "version: 1\nclasses:\n  orange:\n    radius: lots\n"), {}};
  int processed = 0;
  PerceptionObserver observer{[&](const platform::Frame&, const Vision&) { ++processed; }};
  std::vector<std::string> errors;
  engine.provide<platform::Robot>(&robot);
  engine.provide(&settings);
  engine.provide(&observer);
  engine.on_error([&](const Component&, const char* what) { errors.push_back(what); });
  Component* p = engine.find("Perception");
  engine.activate(*p);
  SyntheticImage img(64, 48, testing::green());
  robot.frame = {64, 48, img.yuyv, 0.0, platform::CameraId::Bottom, 1};
  robot.has_frame = true;
  clock.advance(seconds_to_nanos(0.04));
  engine.cycle();
  ASSERT_GE(errors.size(), 2u);  // at start, and again at the step
  EXPECT_NE(errors[0].find(settings.calibration + ":4:"), std::string::npos) << errors[0];
  EXPECT_EQ(processed, 0);
  EXPECT_FALSE(p->output(p->output_index("ball_visible")));
}

}  // namespace
}  // namespace activa::perception
