#include "platform/sim/sim_robot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "platform/angles.hpp"
#include "platform/sim/getup.hpp"

namespace activa::platform::sim {
namespace {

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

std::uint64_t mix(std::uint64_t seed, std::uint64_t stream) {
  // splitmix64: independent streams (walk noise, image noise) from one scenario seed.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Eigen::Vector3d to_world(const Eigen::Vector3d& pose, const Eigen::Vector3d& p) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return Eigen::Vector3d(pose.x() + c * p.x() - s * p.y(), pose.y() + s * p.x() + c * p.y(), p.z());
}

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

}  // namespace

SimRobot::SimRobot(const RobotConfig& cfg, const SimParams& sim, World& world, std::size_t body, std::uint64_t seed)
    : cfg_(cfg), world_(world), body_(body), rng_(mix(seed, 0)), renderer_(world.geometry(), sim, mix(seed, 1)) {
  for (const auto& [name, range] : cfg_.joints) {
    index_[name] = names_.size();
    names_.push_back(name);
    auto it = cfg_.standing.find(name);
    angles_.push_back(std::clamp(it == cfg_.standing.end() ? 0.0 : it->second, range.min, range.max));
  }
  standing_height_ = standing_torso_height(cfg_);
  torso_.height = standing_height_;
  Body& b = world_.bodies()[body_];
  b.radius = cfg_.body.collision_radius;
  b.height = cfg_.body.height;
  b.width = cfg_.body.width;
  b.depth = cfg_.body.depth;
  next_frame_ = world_.time();
}

void SimRobot::emit(const char* type, nlohmann::json fields) {
  if (!name_.empty()) fields["robot"] = name_;
  world_.emit(type, std::move(fields));
}

// ---------------------------------------------------------------- interface

void SimRobot::select_camera(CameraId id) {
  if (id == camera_) return;
  camera_ = id;
  frame_valid_ = false;  // no frame until the new camera delivers one
  next_frame_ = world_.time() + cfg_.switch_latency;
  emit("camera_switch", {{"camera", id == CameraId::Top ? "top" : "bottom"}});
}

void SimRobot::set_head_target(double yaw, double pitch) {
  const JointRange& y = cfg_.joints.at("HeadYaw");
  const JointRange& p = cfg_.joints.at("HeadPitch");
  head_target_yaw_ = std::clamp(yaw, y.min, y.max);
  head_target_pitch_ = std::clamp(pitch, p.min, p.max);
}

HeadState SimRobot::head() const {
  HeadState h;
  h.yaw = angles_[idx("HeadYaw")];
  h.pitch = angles_[idx("HeadPitch")];
  h.yaw_range = cfg_.joints.at("HeadYaw");
  h.pitch_range = cfg_.joints.at("HeadPitch");
  return h;
}

void SimRobot::walk(const WalkCommand& c) {
  cmd_.forward = std::clamp(c.forward, -1.0, 1.0);
  cmd_.sideways = std::clamp(c.sideways, -1.0, 1.0);
  cmd_.turn = std::clamp(c.turn, -1.0, 1.0);
}

bool SimRobot::walking() const {
  if (stance_ != Stance::Upright || status_.playing) return false;
  return cmd_.forward != 0 || cmd_.sideways != 0 || cmd_.turn != 0 || vel_.norm() > 1e-6;
}

void SimRobot::play(const JointSequence& seq) {
  seq_ = seq;
  seq_joints_.clear();
  seq_start_.clear();
  seq_moves_head_ = false;
  for (const auto& j : seq_.joints) {
    // The parser rejected unknown joints; a hand-built sequence with one is played without it.
    auto it = index_.find(j);
    seq_joints_.push_back(it == index_.end() ? names_.size() : it->second);
    seq_start_.push_back(it == index_.end() ? 0.0 : angles_[it->second]);
    if (j == "HeadYaw" || j == "HeadPitch") seq_moves_head_ = true;
  }
  seq_t0_ = world_.time();
  status_ = MovementStatus{true, 0.0, false, status_.id + 1};
  cmd_ = WalkCommand{};
  vel_.setZero();  // playing a movement stops the walk
  world_.bodies()[body_].vel.setZero();
  if (stance_ == Stance::Lying) {
    const GetUpSides s = getup_sides(seq_, cfg_);
    if ((side_ == FallSide::Front && s.front) || (side_ == FallSide::Back && s.back)) stance_ = Stance::GettingUp;
  }
  emit("movement", {{"name", seq_.name}, {"id", status_.id}, {"getting_up", stance_ == Stance::GettingUp}});
}

Sonar SimRobot::sonar() const {
  const Body& me = body();
  const SonarParams& sp = cfg_.sonar;
  Sonar out{sp.max_range, sp.max_range};
  auto see = [&](const Eigen::Vector2d& c, double radius) {
    const Eigen::Vector2d d = c - me.pose.head<2>();
    const double dist = std::max(sp.min_range, d.norm() - radius);
    const double bearing = wrap(std::atan2(d.y(), d.x()) - me.pose.z());
    if (std::abs(wrap(bearing - sp.angle)) <= sp.cone) out.left = std::min(out.left, dist);
    if (std::abs(wrap(bearing + sp.angle)) <= sp.cone) out.right = std::min(out.right, dist);
  };
  const auto& bodies = world_.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (i != body_) see(bodies[i].pose.head<2>(), bodies[i].radius);
  for (const GoalShape& g : world_.geometry().goals)
    for (const Post& p : g.posts) see(p.centre, p.radius);
  return out;
}

Bumpers SimRobot::bumpers() const {
  // Foot bumpers: pressed when something touches the front of a foot.
  const Body& me = body();
  Bumpers b;
  auto touch = [&](const Eigen::Vector2d& c, double radius) {
    const Eigen::Vector2d d = c - me.pose.head<2>();
    if (d.norm() > radius + me.radius + 0.01) return;
    const double bearing = wrap(std::atan2(d.y(), d.x()) - me.pose.z());
    if (std::abs(bearing) > std::numbers::pi / 2) return;
    (bearing >= 0 ? b.left : b.right) = true;
  };
  const auto& bodies = world_.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (i != body_) touch(bodies[i].pose.head<2>(), bodies[i].radius);
  for (const GoalShape& g : world_.geometry().goals)
    for (const Post& p : g.posts) touch(p.centre, p.radius);
  return b;
}

Eigen::Isometry3d SimRobot::camera_pose(CameraId id) const {
  return platform::camera_pose(cfg_, id, angles_[idx("HeadYaw")], angles_[idx("HeadPitch")], torso_);
}

Eigen::Isometry3d SimRobot::world_T_camera(CameraId id) const {
  const Eigen::Vector3d& p = body().pose;
  Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
  w.translate(Eigen::Vector3d(p.x(), p.y(), 0));
  w.rotate(Eigen::AngleAxisd(p.z(), Eigen::Vector3d::UnitZ()));
  return w * camera_pose(id);
}

// ---------------------------------------------------------------- set-up

void SimRobot::set_pose(const Eigen::Vector3d& pose) {
  Body& b = world_.bodies()[body_];
  b.pose = pose;
  b.vel.setZero();
  vel_.setZero();
  feet_valid_ = false;
}

void SimRobot::set_head_angles(double yaw, double pitch) {
  set_head_target(yaw, pitch);
  angles_[idx("HeadYaw")] = head_target_yaw_;
  angles_[idx("HeadPitch")] = head_target_pitch_;
}

void SimRobot::push(FallSide falls_on) {
  if (falls_on == FallSide::None || stance_ == Stance::Falling || stance_ == Stance::Lying) return;
  stance_ = Stance::Falling;
  side_ = falls_on;
  fall_t0_ = world_.time();
  fall_from_pitch_ = torso_.pitch;
  cmd_ = WalkCommand{};
  vel_.setZero();
  world_.bodies()[body_].vel.setZero();
  if (status_.playing) status_.playing = false;  // the movement is aborted, not done
  for (const auto& [joint, angle] : cfg_.lying) angles_[index_.at(joint)] = angle;  // limp
  emit("fall", {{"side", falls_on == FallSide::Front ? "front" : "back"}});
}

// ---------------------------------------------------------------- stepping

void SimRobot::step(double h) {
  const double t_end = world_.time() + h;
  step_fall(t_end);
  step_movement(t_end, h);
  step_head(h);
  step_walk(h);
  step_kicks(h);
}

void SimRobot::move_joint(std::size_t j, double target, double h) {
  if (j >= angles_.size()) return;
  const JointRange& r = cfg_.joints.at(names_[j]);
  // A softer motor follows slower; one turned off not at all (no gravity in this model).
  const double k = j < stiffness_.size() ? stiffness_[j] : 1.0;
  angles_[j] = std::clamp(approach(angles_[j], target, k * r.max_speed * h), r.min, r.max);
}

bool SimRobot::set_stiffness(const std::string& joint, double stiffness) {
  const auto it = index_.find(joint);
  if (it == index_.end() || !std::isfinite(stiffness)) return false;
  if (stiffness_.size() != angles_.size()) stiffness_.assign(angles_.size(), 1.0);
  stiffness_[it->second] = std::clamp(stiffness, 0.0, 1.0);
  return true;
}

double SimRobot::stiffness(const std::string& joint) const {
  const auto it = index_.find(joint);
  if (it == index_.end() || it->second >= stiffness_.size()) return 1.0;
  return stiffness_[it->second];
}

bool SimRobot::move_by_hand(const std::string& joint, double angle) {
  const auto it = index_.find(joint);
  if (it == index_.end() || !std::isfinite(angle) || stiffness(joint) > 0.0) return false;
  const JointRange& r = cfg_.joints.at(joint);
  angles_[it->second] = std::clamp(angle, r.min, r.max);
  return true;
}

void SimRobot::step_fall(double t_end) {
  const double lying_pitch = (side_ == FallSide::Front ? 1.0 : -1.0) * std::numbers::pi / 2;
  if (stance_ == Stance::Falling) {
    const double k = smoothstep((t_end - fall_t0_) / cfg_.fall.duration);
    torso_.pitch = fall_from_pitch_ + (lying_pitch - fall_from_pitch_) * k;
    torso_.height = standing_height_ + (cfg_.body.fallen_torso_height - standing_height_) * k;
    if (k >= 1.0) stance_ = Stance::Lying;
  }
  world_.bodies()[body_].fallen = stance_ != Stance::Upright;
}

void SimRobot::step_movement(double t_end, double h) {
  if (!status_.playing) return;
  const double t = t_end - seq_t0_;
  for (std::size_t j = 0; j < seq_joints_.size(); ++j) {
    const auto& times = seq_.times[j];
    const auto& angles = seq_.angles[j];
    if (times.empty() || angles.size() != times.size()) continue;
    // Linear between keyframes, starting from where the joint was when play() was called.
    double target = angles.back();
    double t_prev = 0.0, a_prev = seq_start_.empty() ? angles.front() : seq_start_[j];
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (t < times[k]) {
        const double span = times[k] - t_prev;
        target = a_prev + (angles[k] - a_prev) * (span > 0 ? (t - t_prev) / span : 1.0);
        break;
      }
      t_prev = times[k];
      a_prev = angles[k];
    }
    move_joint(seq_joints_[j], target, h);
  }
  const double d = seq_.duration();
  status_.progress = d > 0 ? std::clamp(t / d, 0.0, 1.0) : 1.0;
  if (stance_ == Stance::GettingUp) {
    // The torso rises over the second half of the get-up.
    const double lying_pitch = (side_ == FallSide::Front ? 1.0 : -1.0) * std::numbers::pi / 2;
    const double k = smoothstep((status_.progress - 0.5) / 0.5);
    torso_.pitch = lying_pitch * (1 - k);
    torso_.height = cfg_.body.fallen_torso_height + (standing_height_ - cfg_.body.fallen_torso_height) * k;
  }
  if (t >= d) {
    status_.playing = false;
    status_.done = true;
    status_.progress = 1.0;
    if (stance_ == Stance::GettingUp) {
      stance_ = Stance::Upright;
      side_ = FallSide::None;
      torso_ = TorsoPose{standing_height_, 0.0, 0.0};
      emit("getup", {{"name", seq_.name}});
    } else if (stance_ == Stance::Lying) {
      emit("getup_failed", {{"name", seq_.name}});
    }
    emit("movement_done", {{"name", seq_.name}, {"id", status_.id}});
  }
}

void SimRobot::step_head(double h) {
  if (status_.playing && seq_moves_head_) return;
  move_joint(idx("HeadYaw"), head_target_yaw_, h);
  move_joint(idx("HeadPitch"), head_target_pitch_, h);
}

void SimRobot::step_walk(double h) {
  Body& b = world_.bodies()[body_];
  const WalkParams& w = cfg_.walk;
  const bool can_walk = stance_ == Stance::Upright && !status_.playing;
  const Eigen::Vector3d target =
      can_walk ? Eigen::Vector3d(cmd_.forward * w.limits.max_forward, cmd_.sideways * w.limits.max_sideways,
                                 cmd_.turn * w.limits.max_turn)
               : Eigen::Vector3d::Zero();
  if (!can_walk) {
    vel_.setZero();  // a fall or a movement ends the walk at once
  } else {
    vel_.x() = approach(vel_.x(), target.x(), w.max_accel_forward * h);
    vel_.y() = approach(vel_.y(), target.y(), w.max_accel_sideways * h);
    vel_.z() = approach(vel_.z(), target.z(), w.max_accel_turn * h);
  }
  const double now = world_.time();
  if (now >= next_noise_) {
    // Foot slip: the executed velocity differs from the commanded one by a factor per period.
    // Drawn one by one, last component first: the order in which a call's arguments are evaluated
    // is unspecified (GCC went right to left, clang left to right, so a seed walked differently
    // in clang's builds); this is the order GCC drew, which the measured results are of.
    const double drift = w.noise_turn_drift * rng_.gaussian(), turn = 1 + w.noise_relative * rng_.gaussian(),
                 sideways = 1 + w.noise_relative * rng_.gaussian(), forward = 1 + w.noise_relative * rng_.gaussian();
    noise_ = Eigen::Vector4d(forward, sideways, turn, drift);
    next_noise_ = now + w.noise_period;
  }
  const bool moving = vel_.norm() > 1e-9;
  const double vf = vel_.x() * noise_[0], vs = vel_.y() * noise_[1];
  const double om = moving ? vel_.z() * noise_[2] + noise_[3] : 0.0;
  const double th = b.pose.z();
  b.vel = Eigen::Vector3d(std::cos(th) * vf - std::sin(th) * vs, std::sin(th) * vf + std::cos(th) * vs, om);
  b.pose += b.vel * h;
  b.pose.z() = wrap(b.pose.z());
  const double hit = world_.resolve_body_contacts(body_);
  if (hit > cfg_.fall.collision_speed && stance_ == Stance::Upright) {
    // Ran into something hard: falls backwards off it.
    push(FallSide::Back);
    emit("collision", {{"speed", hit}});
  }
  if (b.pushed_speed > cfg_.fall.collision_speed && stance_ == Stance::Upright) {
    // Another robot ran into this one hard: it falls the way it was pushed.
    const double along = b.pushed_dir.dot(Eigen::Vector2d(std::cos(b.pose.z()), std::sin(b.pose.z())));
    push(along >= 0 ? FallSide::Front : FallSide::Back);
    emit("pushed", {{"speed", b.pushed_speed}});
  }
  b.pushed_speed = 0.0;
}

LegAngles SimRobot::leg(bool left) const {
  const char* p = left ? "L" : "R";
  auto a = [&](const char* j) { return angles_[index_.at(std::string(p) + j)]; };
  return LegAngles{a("HipRoll"), a("HipPitch"), a("KneePitch"), a("AnklePitch")};
}

FootSegment SimRobot::foot(bool left) const { return foot_segment(cfg_.body, left, leg(left), standing_height_); }

void SimRobot::step_kicks(double h) {
  if (stance_ != Stance::Upright) {
    feet_valid_ = false;
    return;
  }
  const Body& me = body();
  BallState& ball = world_.ball();
  const double r = world_.field().ball_radius();
  const Eigen::Vector3d bc(ball.pos.x(), ball.pos.y(), r);
  for (int i = 0; i < 2; ++i) {
    const bool left = i == 0;
    FootSegment f = foot(left);
    f.heel = to_world(me.pose, f.heel);
    f.toe = to_world(me.pose, f.toe);
    f.sole_centre = to_world(me.pose, f.sole_centre);
    const FootSegment prev = feet_valid_ ? prev_feet_[i] : f;
    prev_feet_[i] = f;
    const Eigen::Vector3d ab = f.toe - f.heel;
    const double k = std::clamp((bc - f.heel).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector3d closest = f.heel + k * ab;
    const Eigen::Vector3d d = bc - closest;
    const double reach = r + cfg_.body.foot_radius;
    if (d.norm() >= reach) {
      touching_[i] = false;
      continue;
    }
    const Eigen::Vector3d prev_closest = prev.heel + k * (prev.toe - prev.heel);
    const Eigen::Vector2d v_foot = ((closest - prev_closest) / h).head<2>();
    Eigen::Vector2d n = d.head<2>();
    n = n.norm() > 1e-9 ? Eigen::Vector2d(n.normalized()) : Eigen::Vector2d(std::cos(me.pose.z()), std::sin(me.pose.z()));
    const double foot_speed = v_foot.norm();
    if (!touching_[i] && foot_speed >= cfg_.kick.min_foot_speed && v_foot.dot(n) > 0) {
      // A kick: the ball leaves along the foot's velocity, faster the faster the foot.
      const double speed = std::min(cfg_.kick.gain * foot_speed, cfg_.kick.max_ball_speed);
      const Eigen::Vector2d dir = v_foot / foot_speed;
      if (ball.vel.dot(dir) < speed) ball.vel = dir * speed;
      const double rel = wrap(std::atan2(dir.y(), dir.x()) - me.pose.z());
      emit("kick", {{"leg", left ? "left" : "right"},
                           {"speed", speed},
                           {"direction_deg", degrees(rel)},
                           {"foot_speed", foot_speed}});
    } else {
      // A slow touch pushes the ball along without a kick.
      const double vn = (ball.vel - v_foot).dot(n);
      if (vn < 0) ball.vel -= vn * n;
    }
    // Keep the ball outside the foot.
    const double dz = d.z();
    const double horiz = std::sqrt(std::max(0.0, reach * reach - dz * dz));
    if (d.head<2>().norm() < horiz) ball.pos = closest.head<2>() + n * horiz;
    touching_[i] = true;
    world_.touch_ball(body_);
  }
  feet_valid_ = true;
}

std::string SimRobot::set_camera_settings(CameraId id, const CameraSettings& s) {
  std::string why = check_camera_settings(s);
  if (why.empty()) effects_[static_cast<int>(id)].set(s);
  return why;
}

void SimRobot::update_camera() {
  const double now = world_.time();
  if (now + 1e-9 < next_frame_) return;
  const double period = 1.0 / cfg_.fps;
  while (next_frame_ <= now + 1e-9) next_frame_ += period;
  frame_.stamp = now;  // before render: its drift, walkers and motion blur read them
  frame_.camera = camera_;
  renderer_.render(world_T_camera(camera_), cfg_.camera(camera_).intrinsics, world_.ball().pos, world_.bodies(), body_,
                   frame_);
  effects_[static_cast<int>(camera_)].apply(frame_);
  frame_.seq = ++seq_counter_;
  frame_valid_ = true;
}

}  // namespace activa::platform::sim
