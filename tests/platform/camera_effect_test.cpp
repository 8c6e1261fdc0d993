// What the camera settings do to the simulator's image (platform/sim/camera_effect.hpp):
// exposure and gain scale the light, saturation and hue move the chroma, contrast and brightness
// the luminance, white balance tints, and the automatics pull towards their targets.
#include <gtest/gtest.h>

#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

struct Means {
  double y = 0, u = 0, v = 0;
  int u_min = 255, u_max = 0, v_min = 255, v_max = 0;
};

Means means(const Frame& f) {
  Means m;
  const std::size_t pairs = f.yuyv.size() / 4;
  for (std::size_t i = 0; i < pairs; ++i) {
    const std::uint8_t* p = &f.yuyv[i * 4];
    m.y += p[0] + p[2];
    m.u += p[1];
    m.v += p[3];
    m.u_min = std::min<int>(m.u_min, p[1]);
    m.u_max = std::max<int>(m.u_max, p[1]);
    m.v_min = std::min<int>(m.v_min, p[3]);
    m.v_max = std::max<int>(m.v_max, p[3]);
  }
  m.y /= 2.0 * pairs;
  m.u /= pairs;
  m.v /= pairs;
  return m;
}

// The bottom camera's `frames`-th frame with these settings (default: none changed), of a scene with
// carpet, lines and the ball. No noise: the same scene renders the same pixels.
Frame shot(const CameraSettings& s = {}, int frames = 1) {
  auto sim = make_sim();
  sim::SimRobot& r = sim->robot();
  r.set_pose(Eigen::Vector3d(0, 0, 0));
  r.set_head_angles(0.0, 0.2);
  r.select_camera(CameraId::Bottom);
  sim->world().place_ball(Eigen::Vector2d(0.4, 0.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(r.set_camera_settings(CameraId::Bottom, s), "");
  std::uint64_t seen = 0;
  for (int k = 0; k < 2000 && seen < static_cast<std::uint64_t>(frames); ++k) {
    sim->step(0.01);
    if (const Frame* f = r.latest_frame()) seen = f->seq;
  }
  return *r.latest_frame();
}

TEST(CameraEffect, TheDefaultsChangeNothing) {
  auto sim = make_sim();
  sim::SimRobot& r = sim->robot();
  r.select_camera(CameraId::Bottom);
  run(*sim, 0.3);
  const Frame plain = *r.latest_frame();
  Frame rendered;
  rendered.stamp = plain.stamp;  // the same moment: the renderer's drift and walkers read it
  rendered.camera = plain.camera;
  r.renderer().render(r.world_T_camera(CameraId::Bottom), r.intrinsics(CameraId::Bottom), sim->world().ball().pos,
                      sim->world().bodies(), 0, rendered);
  EXPECT_EQ(plain.yuyv, rendered.yuyv);
}

TEST(CameraEffect, HalfTheExposureHalvesTheMeanLuminance) {
  const Means normal = means(shot());
  CameraSettings s;
  s.exposure = 50;
  const Means half = means(shot(s));
  EXPECT_NEAR(half.y / normal.y, 0.5, 0.02) << normal.y << " -> " << half.y;
  s = CameraSettings{};
  s.gain = 64;  // gain does the same as exposure, up to a full pixel
  const Means twice = means(shot(s));
  EXPECT_GT(twice.y, 1.6 * normal.y);
  EXPECT_LE(twice.y, 2.0 * normal.y + 1);
}

TEST(CameraEffect, NoSaturationIsGrey) {
  CameraSettings s;
  s.saturation = 0;
  const Means m = means(shot(s));
  EXPECT_EQ(m.u_min, 128);
  EXPECT_EQ(m.u_max, 128);
  EXPECT_EQ(m.v_min, 128);
  EXPECT_EQ(m.v_max, 128);
}

TEST(CameraEffect, HueTurnsTheChroma) {
  const Means normal = means(shot());
  CameraSettings s;
  s.hue = 180;  // half a turn: every chroma mirrored through grey
  const Means turned = means(shot(s));
  EXPECT_NEAR(turned.u - 128, -(normal.u - 128), 1.0);
  EXPECT_NEAR(turned.v - 128, -(normal.v - 128), 1.0);
  EXPECT_NEAR(turned.y, normal.y, 0.5);
}

TEST(CameraEffect, ContrastAndBrightnessMoveTheLuminance) {
  const Means normal = means(shot());
  CameraSettings s;
  s.brightness = 45;  // -10 (darker, so that no line's white clips at 255)
  EXPECT_NEAR(means(shot(s)).y, normal.y - 10, 0.5);
  s = CameraSettings{};
  s.contrast = 16;  // half the slope around 128
  EXPECT_NEAR(means(shot(s)).y, 128 + (normal.y - 128) / 2, 1.0);
}

TEST(CameraEffect, WhiteBalanceTints) {
  const Means normal = means(shot());
  CameraSettings s;
  s.white_balance = 2700;  // the camera takes the light for warm: the image turns blue
  const Means cold = means(shot(s));
  EXPECT_GT(cold.u, normal.u + 5);
  EXPECT_LT(cold.v, normal.v - 5);
  s.white_balance = 6500;
  const Means warm = means(shot(s));
  EXPECT_LT(warm.u, normal.u - 2);
  EXPECT_GT(warm.v, normal.v + 2);
}

TEST(CameraEffect, AutomaticsPullTowardsTheirTargets) {
  CameraSettings s;
  s.exposure = 20;  // far too dark to start with
  s.auto_exposure = true;
  s.white_balance = 2700;
  s.auto_white_balance = true;
  const Means first = means(shot(s, 1));
  const Means later = means(shot(s, 30));
  EXPECT_LT(first.y, 40);
  EXPECT_NEAR(later.y, sim::CameraEffect::kAutoExposureTarget, 8);
  const Means normal = means(shot());
  EXPECT_NEAR(later.u, normal.u, 2);  // white balance back at the light's
}

}  // namespace
}  // namespace activa::platform

namespace activa::platform {
namespace {

TEST(CameraEffect, AnotherChangeKeepsWhereTheAutoExposureHasGot) {
  sim::CameraEffect e;
  CameraSettings s;
  s.exposure = 20;
  s.auto_exposure = true;
  e.set(s);
  Frame f;
  f.width = 4;
  f.height = 2;
  f.yuyv.assign(16, 0);
  for (std::size_t i = 0; i < 16; i += 2) {  // bright grey; at 0.2x: Y 40, far below the target
    f.yuyv[i] = 200;
    f.yuyv[i + 1] = 128;
  }
  e.apply(f);
  const double k = e.exposure_factor();
  EXPECT_GT(k, 0.2);
  s.hue = 30;
  e.set(s);
  EXPECT_EQ(e.exposure_factor(), k);
  s.auto_exposure = false;
  e.set(s);
  EXPECT_EQ(e.exposure_factor(), 0.2);
}

}  // namespace
}  // namespace activa::platform
