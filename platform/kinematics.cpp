#include "platform/kinematics.hpp"

#include <cmath>

namespace activa::platform {
namespace {

double posture(const RobotConfig& cfg, const char* joint) {
  auto it = cfg.standing.find(joint);
  return it == cfg.standing.end() ? 0.0 : it->second;
}

// Camera axes (x right, y down, z forward) expressed in a frame with x forward, y left, z up.
Eigen::Matrix3d optical_axes() {
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return r;
}

// Leg chain in the hip frame (x forward, z up): sagittal plane first, then the hip roll.
Eigen::Vector3d leg_point(const BodyDims& b, const LegAngles& a, const Eigen::Vector3d& in_foot) {
  const Eigen::AngleAxisd thigh(a.hip_pitch, Eigen::Vector3d::UnitY());
  const Eigen::AngleAxisd shank(a.hip_pitch + a.knee_pitch, Eigen::Vector3d::UnitY());
  const Eigen::AngleAxisd foot(a.hip_pitch + a.knee_pitch + a.ankle_pitch, Eigen::Vector3d::UnitY());
  const Eigen::Vector3d sagittal =
      thigh * Eigen::Vector3d(0, 0, -b.thigh_length) + shank * Eigen::Vector3d(0, 0, -b.tibia_length) + foot * in_foot;
  return Eigen::AngleAxisd(a.hip_roll, Eigen::Vector3d::UnitX()) * sagittal;
}

}  // namespace

double standing_torso_height(const RobotConfig& cfg) {
  LegAngles a;
  a.hip_pitch = posture(cfg, "LHipPitch");
  a.knee_pitch = posture(cfg, "LKneePitch");
  a.ankle_pitch = posture(cfg, "LAnklePitch");
  a.hip_roll = posture(cfg, "LHipRoll");
  const Eigen::Vector3d sole = leg_point(cfg.body, a, Eigen::Vector3d(0, 0, -cfg.body.foot_height));
  return cfg.body.hip_offset_z - sole.z();
}

Eigen::Isometry3d camera_pose(const RobotConfig& cfg, CameraId id, double head_yaw, double head_pitch,
                              const TorsoPose& torso) {
  const CameraMount& m = cfg.camera(id);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0, 0, torso.height));
  t.rotate(Eigen::AngleAxisd(torso.roll, Eigen::Vector3d::UnitX()));
  t.rotate(Eigen::AngleAxisd(torso.pitch, Eigen::Vector3d::UnitY()));
  t.translate(Eigen::Vector3d(0, 0, cfg.body.neck_offset_z));
  t.rotate(Eigen::AngleAxisd(head_yaw, Eigen::Vector3d::UnitZ()));
  t.rotate(Eigen::AngleAxisd(head_pitch, Eigen::Vector3d::UnitY()));  // +pitch turns x towards -z: looks down
  t.translate(m.position);
  t.rotate(Eigen::AngleAxisd(m.pitch, Eigen::Vector3d::UnitY()));
  t.rotate(optical_axes());
  return t;
}

FootSegment foot_segment(const BodyDims& b, bool left, const LegAngles& leg, double torso_height) {
  const Eigen::Vector3d hip(0, left ? b.hip_offset_y : -b.hip_offset_y, torso_height - b.hip_offset_z);
  // The foot's centre line runs at half the sole-to-ankle height above the sole.
  const double mid = -b.foot_height + b.foot_radius;
  FootSegment f;
  f.heel = hip + leg_point(b, leg, Eigen::Vector3d(-b.heel_length, 0, mid));
  f.toe = hip + leg_point(b, leg, Eigen::Vector3d(b.toe_length, 0, mid));
  f.sole_centre = hip + leg_point(b, leg, Eigen::Vector3d(0, 0, -b.foot_height));
  return f;
}

PinholeCamera::PinholeCamera(const CameraIntrinsics& in, const Eigen::Isometry3d& robot_T_camera)
    : in_(in), pose_(robot_T_camera), inv_(robot_T_camera.inverse()) {
  fx_ = (in.width / 2.0) / std::tan(in.hfov / 2.0);
  fy_ = (in.height / 2.0) / std::tan(in.vfov / 2.0);
  cx_ = in.width / 2.0;
  cy_ = in.height / 2.0;
}

Eigen::Vector3d PinholeCamera::ray_camera(const Eigen::Vector2d& px) const {
  return Eigen::Vector3d((px.x() - cx_) / fx_, (px.y() - cy_) / fy_, 1.0).normalized();
}

Eigen::Vector3d PinholeCamera::ray_robot(const Eigen::Vector2d& px) const { return pose_.linear() * ray_camera(px); }

bool PinholeCamera::project(const Eigen::Vector3d& p_robot, Eigen::Vector2d& px) const {
  const Eigen::Vector3d c = inv_ * p_robot;
  if (c.z() <= 1e-9) return false;
  px = Eigen::Vector2d(cx_ + fx_ * c.x() / c.z(), cy_ + fy_ * c.y() / c.z());
  return true;
}

bool PinholeCamera::pixel_to_plane(const Eigen::Vector2d& px, double h, Eigen::Vector3d& out) const {
  const Eigen::Vector3d d = ray_robot(px);
  const Eigen::Vector3d o = pose_.translation();
  if (std::abs(d.z()) < 1e-12) return false;
  const double s = (h - o.z()) / d.z();
  if (s <= 0) return false;
  out = o + s * d;
  return true;
}

bool PinholeCamera::in_image(const Eigen::Vector2d& px) const {
  return px.x() >= 0 && px.y() >= 0 && px.x() < in_.width && px.y() < in_.height;
}

}  // namespace activa::platform
