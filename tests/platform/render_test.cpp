// Camera rendering: what the frame shows is where the kinematics says it is.
#include <gtest/gtest.h>

#include <cstdio>

#include "platform/kinematics.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;


// The flat camera these exact-pixel tests are about: no noise, no camera_realism effects
// (those have their own tests, camera_realism_test.cpp).
std::unique_ptr<sim::Simulator> flat_sim(std::uint64_t seed = 1, bool noise = false) {
  SimSetup s = default_setup();
  if (!noise) s.sim.noise_sigma = 0.0;
  s.sim.realism.on.fill(false);
  return std::make_unique<sim::Simulator>(s, seed);
}

Yuv pixel(const Frame& f, int col, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * f.width + (col & ~1)) * 2;
  return Yuv{f.yuyv[i + (col & 1 ? 2 : 0)], f.yuyv[i + 1], f.yuyv[i + 3]};
}

bool near(const Yuv& p, const Yuv& c, int tol) {
  return std::abs(p.y - c.y) <= tol && std::abs(p.u - c.u) <= tol && std::abs(p.v - c.v) <= tol;
}

// Centroid (continuous image coordinates) of the pixels of one colour.
Eigen::Vector2d centroid(const Frame& f, const Yuv& c, int& count) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  count = 0;
  for (int r = 0; r < f.height; ++r)
    for (int col = 0; col < f.width; ++col)
      if (near(pixel(f, col, r), c, 12)) {
        sum += Eigen::Vector2d(col + 0.5, r + 0.5);
        ++count;
      }
  return count ? Eigen::Vector2d(sum / count) : sum;
}

TEST(Render, FrameIs640x480Yuyv) {
  auto sim = flat_sim();
  run(*sim, 0.05);
  const Frame* f = sim->robot().latest_frame();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->width, 640);
  EXPECT_EQ(f->height, 480);
  EXPECT_EQ(f->yuyv.size(), 640u * 480u * 2u);
}

TEST(Render, BallAppearsWhereTheProjectionSaysWithin1Px) {
  const double positions[][2] = {{0.6, 0.1}, {1.0, -0.2}, {0.45, 0.0}, {2.0, 0.3}};
  for (const auto& p : positions) {
    auto sim = flat_sim();
    sim->robot().set_pose(Eigen::Vector3d(0, 0, 0));
    // Look at the ball with the bottom camera (mounted 40 deg down), so all of it is in view.
    const double cam_h = sim->robot().camera_pose(CameraId::Bottom).translation().z();
    const double dist = std::hypot(p[0], p[1]);
    sim->robot().set_head_angles(std::atan2(p[1], p[0]), std::atan2(cam_h, dist) - 40 * kDeg);
    sim->robot().select_camera(CameraId::Bottom);
    sim->world().place_ball(Eigen::Vector2d(p[0], p[1]), Eigen::Vector2d::Zero());
    run(*sim, 0.05);
    const Frame* f = sim->robot().latest_frame();
    ASSERT_NE(f, nullptr);
    const auto orange = rgb_to_yuv(sim->setup().sim.colours.ball);
    int n = 0;
    const Eigen::Vector2d c = centroid(*f, orange, n);
    const PinholeCamera cam(sim->robot().intrinsics(f->camera), sim->robot().camera_pose(f->camera));
    Eigen::Vector2d expected;
    ASSERT_TRUE(cam.project(Eigen::Vector3d(p[0], p[1], sim->setup().field.ball_radius()), expected));
    ASSERT_GT(n, 10) << "ball at " << p[0] << "," << p[1] << " expected at " << expected.transpose();
    EXPECT_LT((c - expected).norm(), 1.0) << "centroid " << c.transpose() << " projection " << expected.transpose();
    // Its apparent size matches too: area ~ pi r^2 with r = f * R / distance.
    const double range = (cam.pose().inverse() * Eigen::Vector3d(p[0], p[1], 0.0325)).norm();
    const double r_px = cam.fx() * 0.0325 / range;
    EXPECT_NEAR(std::sqrt(n / std::numbers::pi), r_px, 0.15 * r_px + 1.0);
  }
}

TEST(Render, GoalPostsHaveTheirColours) {
  auto sim = flat_sim();
  // Stand 2 m in front of the sky-blue goal (+x) looking at it with the top camera.
  sim->robot().set_pose(Eigen::Vector3d(1.0, 0, 0));
  sim->robot().set_head_angles(0.0, 0.0);
  sim->robot().select_camera(CameraId::Top);
  sim->world().place_ball(Eigen::Vector2d(-2, -1.5), Eigen::Vector2d::Zero());
  run(*sim, 0.2);
  const Frame* f = sim->robot().latest_frame();
  ASSERT_NE(f, nullptr);
  const PinholeCamera cam(sim->robot().intrinsics(CameraId::Top), sim->robot().camera_pose(CameraId::Top));
  // A point half-way up the +y post, in the robot frame (robot at x = 1.0).
  const double post_y = 0.7 + 0.05;
  Eigen::Vector2d px;
  ASSERT_TRUE(cam.project(Eigen::Vector3d(3.0 - 1.0, post_y, 0.4), px));
  ASSERT_TRUE(cam.in_image(px)) << px.transpose();
  const auto sky = rgb_to_yuv(sim->setup().sim.colours.sky_blue);
  EXPECT_TRUE(near(pixel(*f, int(px.x()), int(px.y())), sky, 3));
  // Carpet below, in front of the robot.
  ASSERT_TRUE(cam.project(Eigen::Vector3d(1.8, -0.3, 0.0), px));
  ASSERT_TRUE(cam.in_image(px)) << px.transpose();
  EXPECT_TRUE(near(pixel(*f, int(px.x()), int(px.y())), rgb_to_yuv(sim->setup().sim.colours.carpet), 3));
  // The goal line, between the posts.
  ASSERT_TRUE(cam.project(Eigen::Vector3d(3.0 - 1.0, 0.3, 0.0), px));
  ASSERT_TRUE(cam.in_image(px)) << px.transpose();
  EXPECT_TRUE(near(pixel(*f, int(px.x()), int(px.y())), rgb_to_yuv(sim->setup().sim.colours.line), 3));
}

TEST(Render, OtherRobotsAreDrawn) {
  auto sim = flat_sim();
  sim->robot().set_pose(Eigen::Vector3d(0, 0, 0));
  sim->robot().set_head_angles(0.0, 0.0);
  sim->robot().select_camera(CameraId::Top);
  sim->add_robot(Eigen::Vector3d(1.0, 0.0, 3.14), sim::Team::Blue);
  run(*sim, 0.2);
  const Frame* f = sim->robot().latest_frame();
  ASSERT_NE(f, nullptr);
  const PinholeCamera cam(sim->robot().intrinsics(CameraId::Top), sim->robot().camera_pose(CameraId::Top));
  Eigen::Vector2d px;
  ASSERT_TRUE(cam.project(Eigen::Vector3d(0.9, 0.0, 0.35), px));  // its team band
  EXPECT_TRUE(near(pixel(*f, int(px.x()), int(px.y())), rgb_to_yuv(sim->setup().sim.colours.team_blue), 3));
}

TEST(Render, NoiseIsSeededAndGainDarkens) {
  auto a = flat_sim(7, true), b = flat_sim(7, true);
  run(*a, 0.1);
  run(*b, 0.1);
  ASSERT_NE(a->robot().latest_frame(), nullptr);
  EXPECT_EQ(a->robot().latest_frame()->yuyv, b->robot().latest_frame()->yuyv);
  auto clean = flat_sim(7, false);
  run(*clean, 0.1);
  EXPECT_NE(a->robot().latest_frame()->yuyv, clean->robot().latest_frame()->yuyv);

  auto dark = flat_sim(7, false);
  dark->robot().renderer().set_gain(0.5);
  run(*dark, 0.1);
  long sum_dark = 0, sum_clean = 0;
  const auto& fd = dark->robot().latest_frame()->yuyv;
  const auto& fc = clean->robot().latest_frame()->yuyv;
  for (std::size_t i = 0; i < fd.size(); i += 2) {
    sum_dark += fd[i];
    sum_clean += fc[i];
  }
  EXPECT_LT(sum_dark, sum_clean * 0.6);
}

TEST(Render, ColourClassesAreSeparableInYuv) {
  const Colours& c = default_setup().sim.colours;
  const Rgb classes[] = {c.ball, c.carpet, c.line, c.yellow, c.sky_blue, c.wall};
  const char* names[] = {"ball", "carpet", "line", "yellow", "sky_blue", "wall"};
  for (int i = 0; i < 6; ++i) {
    const auto a = rgb_to_yuv(classes[i]);
    std::printf("%-9s RGB (%3d,%3d,%3d) -> YUV (%3d,%3d,%3d)\n", names[i], classes[i].r, classes[i].g, classes[i].b, a.y,
                a.u, a.v);
    for (int j = i + 1; j < 6; ++j) {
      const auto b = rgb_to_yuv(classes[j]);
      const int d = std::max({std::abs(a.y - b.y), std::abs(a.u - b.u), std::abs(a.v - b.v)});
      EXPECT_GE(d, 20) << names[i] << " vs " << names[j];  // > 6 sigma of the default noise
    }
  }
}

}  // namespace
}  // namespace activa::platform
