// Perception accuracy against the simulator's ground truth (issue 5): seeded random scenes
// rendered by platform/sim with noise and lighting changes, calibration/sim.yaml, the
// real Vision pipeline and geometry. The figures are printed for the report and asserted
// against the targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdlib>
#include <random>

#include "platform/sim/simulator.hpp"
#include "primitives/vision/geometry.hpp"
#include "primitives/vision/vision.hpp"

namespace activa::perception {
namespace {

using platform::CameraId;
using platform::Frame;
using platform::sim::Simulator;

class SimAccuracy : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = Simulator::with_defaults(11);
    ASSERT_TRUE(loaded) << loaded.message();
    sim = std::move(*loaded.value);
    // Other robots on the field, both teams (their red bands must not look like a ball).
    sim->add_robot(Eigen::Vector3d(1.0, 0.5, 2.0), platform::sim::Team::Red);
    sim->add_robot(Eigen::Vector3d(-1.2, -0.6, 0.5), platform::sim::Team::Red);
    sim->add_robot(Eigen::Vector3d(0.3, 1.1, -1.0), platform::sim::Team::Blue);
    sim->add_robot(Eigen::Vector3d(2.2, -0.3, 3.0), platform::sim::Team::Blue);
    ASSERT_TRUE(vision.load_calibration(std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/sim.yaml").empty());
  }

  // Renders what camera `cam` sees with the robot at `pose` (x, y, theta) and the head at
  // (yaw, pitch), lighting gain `gain`.
  // At time `stamp` (the camera effects' drift and walking people), the head turning at
  // `yaw_rate` rad/s (motion blur; 0: a still camera).
  const Frame& render(const Eigen::Vector3d& pose, double yaw, double pitch, CameraId cam, double gain,
                      const Eigen::Vector2d& ball, double stamp = 0, double yaw_rate = 0) {
    auto& robot = sim->robot();
    robot.set_pose(pose);
    if (yaw_rate != 0) {
      robot.set_head_angles(yaw - yaw_rate / 30, pitch);
      robot.renderer().set_previous_camera(cam, robot.world_T_camera(cam), stamp - 1 / 30.0);
    }
    robot.set_head_angles(yaw, pitch);
    sim->world().place_ball(ball, Eigen::Vector2d::Zero());
    robot.renderer().set_gain(gain);
    frame.stamp = stamp;
    frame.camera = cam;
    robot.renderer().render(robot.world_T_camera(cam), robot.intrinsics(cam), ball, sim->world().bodies(), 0, frame);
    return frame;
  }

  struct BallStats {
    int frames = 0, qualifying = 0, found = 0, false_frames = 0, ground_n = 0;
    double ground_mean = 0, ground_p95 = 0;
  };
  // Seeded random scenes until `want` frames show the ball at least half in view, >= 8 px and not
  // behind a robot; `moving`: each frame a little later in a run (drift, people walking) and
  // the head turning in 4 of 10 (motion blur).
  BallStats ball_trial(std::uint32_t seed, int want, bool moving);

  std::unique_ptr<Simulator> sim;
  Vision vision;
  Frame frame;
};

// Fraction of the ball's image disc inside the image (sampled on a grid).
double fraction_in_view(const Eigen::Vector2d& c, double r, int w, int h) {
  int in = 0, all = 0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      if (i * i + j * j > 100) continue;
      ++all;
      const double x = c.x() + r * i / 10.0, y = c.y() + r * j / 10.0;
      in += x >= -0.5 && y >= -0.5 && x < w - 0.5 && y < h - 0.5;
    }
  return static_cast<double>(in) / all;
}

// Whether another robot's box hides the point p (world) from the camera at c (world).
bool hidden_by_robot(const std::vector<platform::sim::Body>& bodies, const Eigen::Vector3d& c, const Eigen::Vector3d& p) {
  for (std::size_t i = 1; i < bodies.size(); ++i) {  // 0 is the robot carrying the camera
    const auto& b = bodies[i];
    const Eigen::Vector2d fwd(std::cos(b.pose.z()), std::sin(b.pose.z())), left(-fwd.y(), fwd.x());
    for (int k = 1; k < 200; ++k) {
      const Eigen::Vector3d q = c + (p - c) * (k / 200.0);
      const Eigen::Vector2d d = q.head<2>() - b.pose.head<2>();
      if (std::abs(d.dot(fwd)) <= b.depth / 2 && std::abs(d.dot(left)) <= b.width / 2 && q.z() <= b.height) return true;
    }
  }
  return false;
}

Eigen::Vector2d to_robot(const Eigen::Vector3d& pose, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - pose.head<2>();
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

SimAccuracy::BallStats SimAccuracy::ball_trial(std::uint32_t seed, int want, bool moving) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  auto uni = [&](double a, double b) { return a + (b - a) * U(rng); };
  const double r = kBallRadius;
  int frames = 0, qualifying = 0, found = 0, false_frames = 0, ground_n = 0, occluded = 0;
  double ground_sum = 0, ground_max = 0;
  std::vector<double> ground_errs;
  std::vector<std::string> misses;
  while (qualifying < want) {
    const Eigen::Vector3d pose(uni(-2.5, 2.5), uni(-1.8, 1.8), uni(-std::numbers::pi, std::numbers::pi));
    const CameraId cam = U(rng) < 0.5 ? CameraId::Top : CameraId::Bottom;
    const double yaw = uni(-0.8, 0.8), pitch = uni(-0.2, 0.45), gain = uni(0.8, 1.2);
    // The ball in front of the camera's heading most of the time, anywhere on the field sometimes.
    Eigen::Vector2d ball;
    if (U(rng) < 0.85) {
      const double dist = uni(0.15, 4.0), bearing = pose.z() + yaw + uni(-0.5, 0.5);
      ball = pose.head<2>() + dist * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    } else {
      ball = Eigen::Vector2d(uni(-2.9, 2.9), uni(-1.9, 1.9));
    }
    ball.x() = std::clamp(ball.x(), -2.8, 2.8);
    ball.y() = std::clamp(ball.y(), -1.9, 1.9);
    if ((ball - pose.head<2>()).norm() < 0.12) continue;  // inside the robot's own feet
    const double stamp = moving ? frames * 0.37 : 0.0, rate = moving && U(rng) < 0.4 ? uni(-1.5, 1.5) : 0.0;
    const Frame& f = render(pose, yaw, pitch, cam, gain, ball, stamp, rate);
    ++frames;
    const auto& robot = sim->robot();
    const PinholeCamera pc = PinholeCamera::from(robot.intrinsics(cam), f.width, f.height);
    const Eigen::Vector3d c = robot.world_T_camera(cam).inverse() * Eigen::Vector3d(ball.x(), ball.y(), r);
    double frac = 0, diameter = 0;
    Eigen::Vector2d px(0, 0);
    if (c.z() > r) {
      px = pc.project(c);
      diameter = 2 * pc.fx * r / std::sqrt(c.squaredNorm() - r * r);
      frac = fraction_in_view(px, diameter / 2, f.width, f.height);
    }
    const Detections& d = vision.process(f, Stimulus::Ball);
    const Eigen::Vector3d cam_pos = robot.world_T_camera(cam).translation();
    const bool hidden = frac > 0 && hidden_by_robot(sim->world().bodies(), cam_pos, Eigen::Vector3d(ball.x(), ball.y(), r));
    occluded += hidden;
    const bool qualifies = frac >= 0.5 && diameter >= 8 && !hidden;
    qualifying += qualifies;
    if (d.ball.visible) {
      const double off = (Eigen::Vector2d(d.ball.cx, d.ball.cy) - px).norm();
      // A detection on the ball, even on a part of it peeking out behind a robot, is no false ball.
      const bool true_hit = frac > 0 && off <= std::max(diameter, 4.0);
      if (!true_hit) {
        ++false_frames;
        misses.push_back("false ball at " + std::to_string(d.ball.cx) + "," + std::to_string(d.ball.cy));
      } else if (qualifies) {
        ++found;
      }
      if (true_hit && frac >= 0.999 && !hidden) {
        const Eigen::Vector2d truth = to_robot(pose, ball);
        if (truth.norm() <= 3.0) {
          const auto g = ball_on_ground(d.ball, robot.camera_pose(cam), pc);
          if (g) {
            const double e = (*g - truth).norm() / truth.norm();
            ground_errs.push_back(e);
            ground_sum += e;
            ground_max = std::max(ground_max, e);
            ++ground_n;
          }
        }
      }
    } else if (qualifies) {
      misses.push_back("missed ball: diameter " + std::to_string(diameter) + " px, " + std::to_string(frac * 100) +
                       " % in view, at " + std::to_string(px.x()) + "," + std::to_string(px.y()));
    }
  }
  std::sort(ground_errs.begin(), ground_errs.end());
  const double p95 = ground_errs.empty() ? 0 : ground_errs[ground_errs.size() * 95 / 100];
  std::cout << "sim ball: " << frames << " frames, recall " << found << "/" << qualifying << " = "
            << 100.0 * found / std::max(qualifying, 1) << " % (>= half in view, >= 8 px, not behind a robot; "
            << occluded << " frames had it behind one), frames with a false ball "
            << false_frames << " = " << 100.0 * false_frames / frames << " %, ground error (fully in view, <= 3 m) over "
            << ground_n << " balls: mean " << 100 * ground_sum / std::max(ground_n, 1) << " %, 95th pct "
            << 100 * p95 << " %, max " << 100 * ground_max << " % of the distance\n";
  for (std::size_t i = 0; i < misses.size() && i < 10; ++i) std::cout << "  " << misses[i] << "\n";
  return {frames, qualifying, found, false_frames, ground_n, ground_sum / std::max(ground_n, 1), p95};
}

TEST_F(SimAccuracy, BallOnSeededNoisyFrames) {
  const BallStats b = ball_trial(2009, 500, false);
  EXPECT_GE(b.found, 0.98 * b.qualifying);
  EXPECT_LE(b.false_frames, 0.01 * b.frames);
  EXPECT_LE(b.ground_mean, 0.05);
  EXPECT_LE(b.ground_p95, 0.05);
}

// Issue 18's targets with every camera effect on (shaded ball, vignetting, motion blur, drift,
// nets, Naos, people): recall >= 97 %, false balls <= 0.5 % of frames, ground error <= 5 % within
// 3 m. 150 balls here (a few seconds); the measurement reported is over 1000:
//   ACTIVA_SIM_BALLS=1000 build/tests/activa_perception_tests --gtest_filter=SimAccuracy.BallWithEveryCameraEffect
TEST_F(SimAccuracy, BallWithEveryCameraEffect) {
  for (std::size_t i = 0; i < platform::kRealismNames.size(); ++i)
    ASSERT_TRUE(sim->robot().renderer().realism().on[i]) << platform::kRealismNames[i] << " is off in the sim config";
  const char* n = std::getenv("ACTIVA_SIM_BALLS");
  const BallStats b = ball_trial(1809, n ? std::max(std::atoi(n), 1) : 150, true);
  EXPECT_GE(b.found, 0.97 * b.qualifying);
  EXPECT_LE(b.false_frames, 0.005 * b.frames);
  EXPECT_LE(b.ground_mean, 0.05);
  EXPECT_LE(b.ground_p95, 0.05);
}

TEST_F(SimAccuracy, RobotPoseFromAGoalWithBothPosts) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> U(0, 1);
  auto uni = [&](double a, double b) { return a + (b - a) * U(rng); };
  const auto& geom = sim->world().geometry();
  int frames = 0, with_posts = 0, within = 0, near = 0, near_within = 0, hidden_posts = 0;
  double sum = 0, worst = 0;
  for (int i = 0; i < 300; ++i) {
    const int g = i % 2;  // goals[0] at +x, goals[1] at -x
    const auto& goal = geom.goals[g];
    const double side = goal.side;
    // Facing the goal from the field, its left post is the one at +y for the +x goal.
    const GoalPosts posts = side > 0 ? GoalPosts{goal.posts[1].centre, goal.posts[0].centre}
                                     : GoalPosts{goal.posts[0].centre, goal.posts[1].centre};
    const Eigen::Vector2d centre = (goal.posts[0].centre + goal.posts[1].centre) / 2;
    // Far enough for the whole goal (1.4 m) to fit the 47.8 degree view.
    const Eigen::Vector2d pos(centre.x() - side * uni(1.8, 3.5), uni(-1.0, 1.0));
    const double bearing = std::atan2(centre.y() - pos.y(), centre.x() - pos.x());
    const double theta = bearing + uni(-0.6, 0.6);
    const Eigen::Vector3d pose(pos.x(), pos.y(), theta);
    const double dist = (centre - pos).norm();
    // Look at the goal's foot: yaw to it, pitch so the post bottoms are in the upper half.
    const double yaw = std::remainder(bearing - theta, 2 * std::numbers::pi);
    const double pitch = std::atan2(0.5, dist) - 0.15;
    const Frame& f = render(pose, yaw, pitch, CameraId::Top, uni(0.85, 1.15), Eigen::Vector2d(0, 2.5));
    ++frames;
    const Detections& d = vision.process(f.yuyv.data(), f.yuyv.size(), f.width, f.height, Stimulus::Goals);
    const Detection& det = goal.colour == platform::GoalColour::Yellow ? d.yellow_goal : d.blue_goal;
    // The target is about goals whose posts are both in view: skip scenes where a robot
    // stands in front of a post's foot.
    const Eigen::Vector3d cam_pos = sim->robot().world_T_camera(CameraId::Top).translation();
    if (hidden_by_robot(sim->world().bodies(), cam_pos, Eigen::Vector3d(posts.left.x(), posts.left.y(), 0.02)) ||
        hidden_by_robot(sim->world().bodies(), cam_pos, Eigen::Vector3d(posts.right.x(), posts.right.y(), 0.02))) {
      --frames;
      ++hidden_posts;
      continue;
    }
    const auto& robot = sim->robot();
    if (!det.visible || !det.posts_visible) continue;
    ++with_posts;
    const auto r = pose_from_goal(det, robot.camera_pose(CameraId::Top),
                                  PinholeCamera::from(robot.intrinsics(CameraId::Top), f.width, f.height), posts);
    if (!r) continue;
    const double e = std::hypot(r->pose.x - pos.x(), r->pose.y - pos.y());
    sum += e;
    worst = std::max(worst, e);
    within += e <= 0.15;
    near += dist <= 3.0;
    near_within += dist <= 3.0 && e <= 0.15;
  }
  std::cout << "sim goal pose: " << frames << " frames (" << hidden_posts
            << " more skipped: a robot hides a post's foot), both posts seen in " << with_posts << ", position within 15 cm in "
            << within << " (" << 100.0 * within / std::max(with_posts, 1) << " %), mean error "
            << 100 * sum / std::max(with_posts, 1) << " cm, max " << 100 * worst << " cm; goal up to 3 m away: "
            << near_within << "/" << near << " within 15 cm\n";
  EXPECT_GE(with_posts, frames * 0.8);
  EXPECT_GE(within, 0.95 * with_posts);  // the target: within 15 cm
  EXPECT_GE(near_within, 0.95 * near);
}

}  // namespace
}  // namespace activa::perception
