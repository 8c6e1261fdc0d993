#include "primitives/vision/geometry.hpp"

#include <cmath>

namespace activa::perception {

PinholeCamera PinholeCamera::from(const platform::CameraIntrinsics& in, int w, int h) {
  PinholeCamera c;
  c.width = w;
  c.height = h;
  c.fx = (w / 2.0) / std::tan(in.hfov / 2.0);
  c.fy = (h / 2.0) / std::tan(in.vfov / 2.0);
  c.cx = w / 2.0;
  c.cy = h / 2.0;
  return c;
}

std::optional<Eigen::Vector2d> ground_point(const Eigen::Isometry3d& camera_to_robot, const PinholeCamera& cam, double u,
                                            double v, double plane_z) {
  const Eigen::Vector3d origin = camera_to_robot.translation();
  const Eigen::Vector3d dir = camera_to_robot.linear() * cam.ray(u, v);
  // Rays nearly parallel to the ground would land absurdly far: treat as no intersection.
  if (dir.z() > -1e-6 * dir.norm()) return std::nullopt;
  const double s = (plane_z - origin.z()) / dir.z();
  if (s <= 0) return std::nullopt;  // plane above the camera
  const Eigen::Vector3d p = origin + s * dir;
  return Eigen::Vector2d(p.x(), p.y());
}

std::optional<Eigen::Vector2d> ball_on_ground(const Detection& ball, const Eigen::Isometry3d& camera_to_robot,
                                              const PinholeCamera& cam, double ball_radius) {
  if (!ball.visible) return std::nullopt;
  return ground_point(camera_to_robot, cam, ball.cx, ball.cy, ball_radius);
}

std::optional<PoseFromGoal> pose_from_posts(const Eigen::Vector2d& l_rob, const Eigen::Vector2d& r_rob,
                                            const GoalPosts& field) {
  const double a = l_rob.norm(), b = r_rob.norm();
  const Eigen::Vector2d L = field.left, R = field.right;
  const double d = (R - L).norm();
  if (d < 1e-6 || a < 1e-6 || b < 1e-6) return std::nullopt;
  // Circle around L of radius a, around R of radius b: the foot of the chord on the goal line
  // at `along` from L, the two solutions `h` either side of it.
  const double along = (a * a - b * b + d * d) / (2 * d);
  double h2 = a * a - along * along;
  if (h2 < 0) {
    // Noisy distances whose circles do not quite meet: take the tangent point, but refuse
    // distances that contradict the goal's width outright.
    if (a + b < 0.8 * d || std::abs(a - b) > 1.2 * d) return std::nullopt;
    h2 = 0;
  }
  const Eigen::Vector2d e = (R - L) / d;
  // Facing the goal from the field, the left post is on the left, so e (left to right post)
  // is the facing direction turned clockwise; turning e clockwise once more points back into
  // the field. The mirrored solution, behind the goal line, is rejected.
  const Eigen::Vector2d into_field(e.y(), -e.x());
  const Eigen::Vector2d foot = L + along * e;
  const double h = std::sqrt(h2);
  const Eigen::Vector2d in = foot + h * into_field, out = foot - h * into_field;

  auto heading = [&](const Eigen::Vector2d& pos) {
    // Bearing to each post in the field minus the bearing the robot sees: the robot's heading.
    const double tl = std::atan2((L - pos).y(), (L - pos).x()) - std::atan2(l_rob.y(), l_rob.x());
    const double tr = std::atan2((R - pos).y(), (R - pos).x()) - std::atan2(r_rob.y(), r_rob.x());
    return std::atan2(std::sin(tl) + std::sin(tr), std::cos(tl) + std::cos(tr));
  };
  PoseFromGoal out_pose;
  out_pose.pose = {in.x(), in.y(), heading(in)};
  out_pose.mirrored = {out.x(), out.y(), heading(out)};
  out_pose.distance_left = a;
  out_pose.distance_right = b;
  return out_pose;
}

std::optional<PoseFromGoal> pose_from_goal(const Detection& goal, const Eigen::Isometry3d& camera_to_robot,
                                           const PinholeCamera& cam, const GoalPosts& field) {
  if (!goal.visible || !goal.posts_visible) return std::nullopt;
  const auto l = ground_point(camera_to_robot, cam, goal.left_post.x, goal.left_post.y, 0.0);
  const auto r = ground_point(camera_to_robot, cam, goal.right_post.x, goal.right_post.y, 0.0);
  if (!l || !r) return std::nullopt;
  return pose_from_posts(*l, *r, field);
}

}  // namespace activa::perception
