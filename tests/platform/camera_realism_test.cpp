// The simulator camera's realism effects (platform/sim/camera_realism.hpp): each does what it
// says where it should, is off when switched off, and the scenario switches them.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "platform/kinematics.hpp"
#include "platform/sim/image_effects.hpp"
#include "platform/sim/renderer.hpp"
#include "platform/sim/scenario.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

int luma(const Frame& f, int col, int row) { return f.yuyv[(static_cast<std::size_t>(row) * f.width + col) * 2]; }

// Renders one frame with only the effects in `on` (noise off), the robot at pose looking with
// the bottom or top camera at head angles (yaw, pitch).
struct Shot {
  explicit Shot(std::initializer_list<Realism> on, std::uint64_t seed = 1) : sim(make_sim(seed)) {
    SimSetup s = sim->setup();
    s.sim.realism.on.fill(false);
    for (Realism e : on) s.sim.realism.on[static_cast<int>(e)] = true;
    renderer = std::make_unique<sim::Renderer>(sim->world().geometry(), s.sim, seed);
  }
  const Frame& take(const Eigen::Vector3d& pose, double yaw, double pitch, CameraId cam = CameraId::Top, double t = 0) {
    sim->robot().set_pose(pose);
    sim->robot().set_head_angles(yaw, pitch);
    frame.stamp = t;
    frame.camera = cam;
    renderer->render(sim->robot().world_T_camera(cam), sim->robot().intrinsics(cam), sim->world().ball().pos,
                     sim->world().bodies(), 0, frame);
    return frame;
  }
  std::unique_ptr<sim::Simulator> sim;
  std::unique_ptr<sim::Renderer> renderer;
  Frame frame;
};

TEST(CameraRealism, TheSimConfigSwitchesEveryEffectOn) {
  const SimSetup s = default_setup();
  for (std::size_t i = 0; i < kRealismNames.size(); ++i) EXPECT_TRUE(s.sim.realism.on[i]) << kRealismNames[i];
}

TEST(CameraRealism, ScenarioSwitchesEffectsAndRefusesUnknownOnes) {
  auto ok = parse_scenario("camera_realism: {people: false, shading: true}\n", "s.yaml");
  ASSERT_TRUE(ok) << ok.message();
  EXPECT_EQ(ok.value->camera_realism.on[static_cast<int>(Realism::People)], std::optional<bool>(false));
  EXPECT_EQ(ok.value->camera_realism.on[static_cast<int>(Realism::Shading)], std::optional<bool>(true));
  EXPECT_FALSE(ok.value->camera_realism.on[static_cast<int>(Realism::Nets)].has_value());
  auto bad = parse_scenario("camera_realism: {peeple: false, nets: 3}\n", "s.yaml");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("s.yaml:1:18: error: unknown key 'peeple'"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("nets"), std::string::npos) << bad.message();
}

TEST(CameraRealism, TheScenarioSwitchesReachTheSimulatorsCamera) {
  auto sc = parse_scenario("camera_realism: {people: false, motion_blur: false}\n", "s.yaml");
  ASSERT_TRUE(sc) << sc.message();
  auto made = sim::Simulator::from_scenario(*sc.value);
  ASSERT_TRUE(made) << made.message();
  const CameraRealism& r = (*made.value)->robot().renderer().realism();
  EXPECT_FALSE(r[Realism::People]);
  EXPECT_FALSE(r[Realism::MotionBlur]);
  EXPECT_TRUE(r[Realism::Shading]);  // the sim config's
}

TEST(CameraRealism, SimConfigErrorsSayWhere) {
  std::ifstream in(default_sim_params_path());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  swap("corner_brightness: 0.8", "corner_brightness: 2.0");
  swap("robots: {on: true}", "robots: {on: true, legs: 3}");
  const auto r = parse_sim_params(text, "sim.yaml");
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("corner_brightness must be in"), std::string::npos) << r.message();
  EXPECT_NE(r.message().find("unknown key 'legs' in robots"), std::string::npos) << r.message();
  EXPECT_NE(r.message().find("sim.yaml:"), std::string::npos) << r.message();
}

TEST(CameraRealism, SwitchedOffEffectsLeaveTheFlatImage) {
  Shot flat({}), none({});
  SimSetup s = flat.sim->setup();
  s.sim.realism.on.fill(false);
  s.sim.realism.corner_brightness = 0.2;  // parameters of effects that are off change nothing
  s.sim.realism.ball_underside = 0.1;
  none.renderer = std::make_unique<sim::Renderer>(none.sim->world().geometry(), s.sim, 1);
  flat.sim->world().place_ball(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero());
  none.sim->world().place_ball(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(flat.take({0, 0, 0}, 0, 0.3).yuyv, none.take({0, 0, 0}, 0, 0.3).yuyv);
  // And each one, switched on alone, changes it (this view shows the ball, a goal and people).
  const std::vector<std::uint8_t> base = flat.frame.yuyv;
  for (Realism e : {Realism::Shading, Realism::Vignetting, Realism::Drift}) {
    Shot one({e});
    one.sim->world().place_ball(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero());
    EXPECT_NE(one.take({0, 0, 0}, 0, 0.3).yuyv, base) << kRealismNames[static_cast<int>(e)];
  }
}

TEST(CameraRealism, VignettingDarkensTheCornersByTheConfiguredRatio) {
  std::vector<float> map;
  sim::vignetting_map(640, 480, 0.8, map);
  EXPECT_NEAR(map[0], 0.8, 0.01);
  EXPECT_NEAR(map[240 * 640 + 320], 1.0, 0.001);
  Shot flat({}), vig({Realism::Vignetting});
  const Frame a = flat.take({0, 0, 0}, 0, 0.5, CameraId::Bottom), &b = vig.take({0, 0, 0}, 0, 0.5, CameraId::Bottom);
  // Carpet fills the bottom camera's view: the same pixel, with and without.
  const double corner = vig.renderer->realism().corner_brightness;
  EXPECT_NEAR(static_cast<double>(luma(b, 1, 478)) / luma(a, 1, 478), corner, 0.03);
  EXPECT_NEAR(static_cast<double>(luma(b, 320, 240)) / luma(a, 320, 240), 1.0, 0.02);
}

TEST(CameraRealism, TheBallIsLitFromAboveAndCastsAShadow) {
  Shot shot({Realism::Shading});
  const Eigen::Vector2d ball(0.5, 0.0);
  shot.sim->world().place_ball(ball, Eigen::Vector2d::Zero());
  shot.sim->robot().set_pose({0, 0, 0});
  const double h = shot.sim->robot().camera_pose(CameraId::Bottom).translation().z();
  const Frame& f = shot.take({0, 0, 0}, 0, std::atan2(h, 0.5) - 40 * kDeg, CameraId::Bottom);
  const PinholeCamera cam(shot.sim->robot().intrinsics(CameraId::Bottom), shot.sim->robot().camera_pose(CameraId::Bottom));
  const double r = shot.sim->setup().field.ball_radius();
  Eigen::Vector2d top, bottom, centre, beside;
  ASSERT_TRUE(cam.project(Eigen::Vector3d(ball.x(), ball.y(), 1.6 * r), top));
  ASSERT_TRUE(cam.project(Eigen::Vector3d(ball.x(), ball.y(), 0.3 * r), bottom));
  ASSERT_TRUE(cam.project(Eigen::Vector3d(ball.x(), ball.y(), r), centre));
  // The shadow shows beside the ball (off to the side, still under the wider disc).
  ASSERT_TRUE(cam.project(Eigen::Vector3d(ball.x(), ball.y() + 1.05 * r, 0.0), beside));
  const int ytop = luma(f, static_cast<int>(top.x()), static_cast<int>(top.y()));
  const int ybot = luma(f, static_cast<int>(bottom.x()), static_cast<int>(bottom.y()));
  EXPECT_GT(ytop, ybot + 20) << "top " << ytop << " bottom " << ybot;
  const double carpet = rgb_to_yuv(shot.sim->setup().sim.colours.carpet).y;
  EXPECT_NEAR(luma(f, static_cast<int>(beside.x()), static_cast<int>(beside.y())), carpet * shot.renderer->realism().shadow, 3);
}

TEST(CameraRealism, MotionBlurIsZeroWhenStillAndGrowsWithTheTurn) {
  Shot shot({Realism::MotionBlur});
  const Eigen::Vector3d pose(0, 0, 0);
  shot.take(pose, 0.0, 0.3, CameraId::Top, 0.0);
  const std::vector<std::uint8_t> first = shot.frame.yuyv;
  shot.take(pose, 0.0, 0.3, CameraId::Top, 1 / 30.0);
  EXPECT_EQ(shot.renderer->blur_px(), Eigen::Vector2d::Zero());
  EXPECT_EQ(shot.frame.yuyv, first);
  double last = 0;
  const double fx = 320 / std::tan(shot.sim->robot().intrinsics(CameraId::Top).hfov / 2);
  for (const double rate : {1.0, 2.0, 4.0}) {  // rad/s of head yaw
    shot.sim->robot().set_head_angles(0.0, 0.3);
    shot.renderer->set_previous_camera(CameraId::Top, shot.sim->robot().world_T_camera(CameraId::Top), 1.0);
    shot.take(pose, rate / 30.0, 0.3, CameraId::Top, 1.0 + 1 / 30.0);
    const double blur = shot.renderer->blur_px().x();
    EXPECT_NEAR(blur, rate * fx * shot.renderer->realism().exposure_time, 0.05 * blur) << rate;
    EXPECT_LT(shot.renderer->blur_px().y(), 0.1 * blur);
    EXPECT_GT(blur, last);
    last = blur;
  }
}

TEST(CameraRealism, DriftIsSeededSlowAndBounded) {
  const sim::Drift a(7, 0.08, 0.03, 40), b(7, 0.08, 0.03, 40), c(8, 0.08, 0.03, 40);
  double lo = 2, hi = 0, step = 0;
  for (double t = 0; t < 600; t += 1 / 30.0) {
    EXPECT_EQ(a.exposure(t), b.exposure(t));
    lo = std::min(lo, a.exposure(t));
    hi = std::max(hi, a.exposure(t));
    EXPECT_LE(std::abs(a.u(t)), 0.03);
    EXPECT_LE(std::abs(a.v(t)), 0.03);
    step = std::max(step, std::abs(a.exposure(t + 1 / 30.0) - a.exposure(t)));
  }
  EXPECT_GE(lo, 0.92);
  EXPECT_LE(hi, 1.08);
  EXPECT_GT(hi - lo, 0.08);   // it does wander over a match
  EXPECT_LT(step, 0.002);     // but never visibly between two frames
  EXPECT_NE(a.exposure(10), c.exposure(10));
}

// The fraction of pixels in a box that differ between two frames.
double changed(const Frame& a, const Frame& b, int x0, int y0, int x1, int y1) {
  x0 = std::clamp(x0, 0, a.width), x1 = std::clamp(x1, 0, a.width), y0 = std::clamp(y0, 0, a.height), y1 = std::clamp(y1, 0, a.height);
  int n = 0, d = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) d += std::abs(luma(a, x, y) - luma(b, x, y)) > 8;
  return n ? static_cast<double>(d) / n : 0.0;
}

TEST(CameraRealism, NetsHangBetweenThePostsBehindTheGoalLine) {
  Shot flat({}), nets({Realism::Nets});
  // From the penalty spot, looking at the plus-x goal: the net fills the mouth.
  const Eigen::Vector3d pose(1.2, 0, 0);
  const Frame a = flat.take(pose, 0, 0.1), &b = nets.take(pose, 0, 0.1);
  const PinholeCamera cam(flat.sim->robot().intrinsics(CameraId::Top), flat.sim->robot().camera_pose(CameraId::Top));
  const auto& field = flat.sim->setup().field;
  Eigen::Vector2d l, r;
  ASSERT_TRUE(cam.project(Eigen::Vector3d(field.half_length(), field.goal_width / 2 - 0.1, 0.3), l));
  ASSERT_TRUE(cam.project(Eigen::Vector3d(field.half_length(), -field.goal_width / 2 + 0.1, 0.1), r));
  const int x0 = static_cast<int>(std::min(l.x(), r.x())), x1 = static_cast<int>(std::max(l.x(), r.x()));
  const int y0 = static_cast<int>(std::min(l.y(), r.y())), y1 = static_cast<int>(std::max(l.y(), r.y()));
  EXPECT_GT(changed(a, b, x0, y0, x1, y1), 0.05);        // strands in the mouth
  EXPECT_EQ(changed(a, b, 0, 470, 640, 480), 0.0);      // not on the carpet in front
}

TEST(CameraRealism, OtherRobotsAreNaosWithLegsAndATeamBand) {
  Shot box({}), nao({Realism::Robots});
  for (Shot* s : {&box, &nao}) s->sim->add_robot(Eigen::Vector3d(1.2, 0.0, std::numbers::pi), sim::Team::Blue);
  const Frame a = box.take({0, 0, 0}, 0, 0.3), &b = nao.take({0, 0, 0}, 0, 0.3);
  const PinholeCamera cam(box.sim->robot().intrinsics(CameraId::Top), box.sim->robot().camera_pose(CameraId::Top));
  const auto& body = box.sim->world().bodies()[1];
  Eigen::Vector2d gap, band;
  ASSERT_TRUE(cam.project(Eigen::Vector3d(1.2 - body.depth / 2, 0.0, 0.1 * body.height), gap));
  ASSERT_TRUE(cam.project(Eigen::Vector3d(1.2 - body.depth / 2, 0.0, 0.6 * body.height), band));
  for (const Eigen::Vector2d& p : {gap, band}) ASSERT_TRUE(p.x() >= 0 && p.y() >= 0 && p.x() < 640 && p.y() < 480) << p.transpose();
  const Yuv blue = rgb_to_yuv(box.sim->setup().sim.colours.team_blue);
  auto px = [](const Frame& f, const Eigen::Vector2d& p) {
    const std::size_t i = (static_cast<std::size_t>(p.y()) * f.width + (static_cast<int>(p.x()) & ~1)) * 2;
    return Yuv{f.yuyv[i], f.yuyv[i + 1], f.yuyv[i + 3]};
  };
  EXPECT_GT(px(b, band).u, 128 + 0.6 * (blue.u - 128));  // the band across the chest (lit or shaded side)
  const Yuv body_colour = rgb_to_yuv(box.sim->setup().sim.colours.robot_body);
  const Yuv shade = rgb_to_yuv(box.sim->setup().sim.colours.robot_shade), carpet = rgb_to_yuv(box.sim->setup().sim.colours.carpet);
  EXPECT_TRUE(std::abs(px(a, gap).y - body_colour.y) <= 4 || std::abs(px(a, gap).y - shade.y) <= 4) << int(px(a, gap).y);  // the box is solid there
  EXPECT_NEAR(px(b, gap).y, carpet.y, 4);  // the Nao shows the carpet between its legs
}

TEST(CameraRealism, PeopleStandOutsideTheCarpetOnly) {
  Shot flat({}), people({Realism::People}, 3);
  // Turn round on the spot: people show above the carpet's far edge, never on it.
  int views_with_people = 0;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d pose(0, 0, k * std::numbers::pi / 6);
    const Frame a = flat.take(pose, 0, 0.0), &b = people.take(pose, 0, 0.0);
    const PinholeCamera cam(flat.sim->robot().intrinsics(CameraId::Top), flat.sim->robot().camera_pose(CameraId::Top));
    // Rows that see carpet at most 2 m away cannot show anyone (everyone is beyond the border).
    Eigen::Vector2d near_row;
    const Eigen::Vector2d ahead(std::cos(pose.z()), std::sin(pose.z()));
    const int row = cam.project(Eigen::Vector3d(2 * ahead.x(), 2 * ahead.y(), 0.0), near_row) ? static_cast<int>(near_row.y()) : 480;
    EXPECT_EQ(changed(a, b, 0, row, 640, 480), 0.0) << k;
    views_with_people += changed(a, b, 0, 0, 640, row) > 0.001;
  }
  EXPECT_GE(views_with_people, 3);
}

TEST(CameraRealism, PeopleWalkSlowlyAndTheSameSeedGivesTheSameFrames) {
  Shot a({Realism::People, Realism::Drift}, 5), b({Realism::People, Realism::Drift}, 5);
  for (double t : {0.0, 20.0}) EXPECT_EQ(a.take({0, 0, 1.0}, 0, 0, CameraId::Top, t).yuyv, b.take({0, 0, 1.0}, 0, 0, CameraId::Top, t).yuyv);
  const std::vector<std::uint8_t> at0 = a.take({0, 0, 1.0}, 0, 0, CameraId::Top, 0.0).yuyv;
  EXPECT_NE(a.take({0, 0, 1.0}, 0, 0, CameraId::Top, 30.0).yuyv, at0);
}

}  // namespace
}  // namespace activa::platform
