// Head (paper 5.2.2): pan and tilt of the head, in position or in velocity.
//
// Velocity mode: `pan` and `tilt` in [-1, 1] are the errors a PID drives to zero, in the sense
// FaceBall feeds them (paper 5.3): the ball's normalised image x and y. pan = +1 (ball at the
// image's right edge) turns the head right (yaw decreases); tilt = +1 (ball at the bottom) looks
// down (pitch increases). The PID's output in [-1, 1] is a fraction of `max_speed_deg`; 0 stops
// the axis at once (integral cleared). Each step sets the joint target one period ahead of the
// measured angle, so the platform, which moves heads at full speed towards a target, ends up
// moving at the commanded velocity and never runs away from where the head really is.
//
// Position mode: `pan_deg` (left +) and `tilt_deg` (down +) are targets; `at_target` says the
// head is within 1 degree of both (after clamping to the joint limits).
#include <algorithm>
#include <cmath>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/angles.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

enum class HeadMode { Velocity, Position };

struct Head : Component {
  // The camera's frame rate: a faster loop would only act on the same image again.
  Head() : Component(30.0) {}

  EnumIn<HeadMode> mode = enum_in<HeadMode>("mode", {"velocity", "position"}, HeadMode::Velocity);
  NumberIn pan = number_in("pan", 0, -1, 1, "velocity mode: error, +1 = target at the image's right edge");
  NumberIn tilt = number_in("tilt", 0, -1, 1, "velocity mode: error, +1 = target at the image's bottom edge");
  NumberIn pan_target = number_in("pan_deg", 0, -180, 180, "position mode: yaw target, left +");
  NumberIn tilt_target = number_in("tilt_deg", 0, -90, 90, "position mode: pitch target, down +");
  NumberIn max_speed = number_in("max_speed_deg", 120, 0, 500, "velocity mode: head speed at PID output 1, deg/s");
  NumberIn kp = number_in("kp", 1.0, 0, 10, "PID proportional gain");
  NumberIn ki = number_in("ki", 0.8, 0, 10, "PID integral gain, 1/s");
  NumberIn kd = number_in("kd", 0.02, 0, 1, "PID derivative gain, s");

  NumberOut pan_deg = number_out("pan_deg", "current yaw, degrees, left +");
  NumberOut tilt_deg = number_out("tilt_deg", "current pitch, degrees, down +");
  BoolOut at_target = bool_out("at_target", "position mode: within 1 degree of the target");

  void on_start(const Context& ctx) override {
    yaw_pid_ = pitch_pid_ = {};
    last_mode_ = mode;
    report(ctx.get<platform::Robot>().head(), false);
  }

  void step(const Context& ctx) override {
    platform::Robot& robot = ctx.get<platform::Robot>();
    const platform::HeadState h = robot.head();
    if (mode != last_mode_) yaw_pid_ = pitch_pid_ = {};  // a PID's memory means nothing across modes
    last_mode_ = mode;
    if (mode == HeadMode::Position) {
      const double yaw = std::clamp(platform::radians(pan_target), h.yaw_range.min, h.yaw_range.max);
      const double pitch = std::clamp(platform::radians(tilt_target), h.pitch_range.min, h.pitch_range.max);
      robot.set_head_target(yaw, pitch);
      report(h, std::abs(h.yaw - yaw) < kTolerance && std::abs(h.pitch - pitch) < kTolerance);
      return;
    }
    const double period = nanos_to_seconds(this->period());
    const double dt = ctx.dt() > 0 ? ctx.dt() : period;
    const double speed = platform::radians(max_speed);
    const double yaw = axis(yaw_pid_, pan, -1.0, h.yaw, h.yaw_range, dt, speed, period);
    const double pitch = axis(pitch_pid_, tilt, +1.0, h.pitch, h.pitch_range, dt, speed, period);
    robot.set_head_target(yaw, pitch);
    report(h, false);
  }

  // Leave the head where it is rather than where the last velocity target pointed.
  void on_stop(const Context& ctx) override {
    platform::Robot& robot = ctx.get<platform::Robot>();
    const platform::HeadState h = robot.head();
    robot.set_head_target(h.yaw, h.pitch);
  }

 private:
  static constexpr double kTolerance = platform::radians(1.0);
  static constexpr double kDerivativeTau = 0.05;  // s: the image error moves in camera-frame steps

  struct Pid {
    double integral = 0, prev = 0, derivative = 0;
    bool primed = false;
  };

  // One axis: the PID's output as a velocity, turned into a target one period ahead.
  // `sign` maps a positive error to the joint's direction (pan +1 turns right: yaw -).
  double axis(Pid& p, double e, double sign, double angle, const platform::JointRange& range, double dt, double speed,
              double period) const {
    if (e == 0.0) {  // the paper: 0 stops the head in this axis
      p = {};
      return std::clamp(angle, range.min, range.max);
    }
    if (p.integral * e < 0) p.integral = 0;  // crossed zero: the old lag is gone, keeping it overshoots
    const double raw = p.primed ? (e - p.prev) / dt : 0.0;
    p.derivative += (raw - p.derivative) * dt / (dt + kDerivativeTau);
    p.prev = e;
    p.primed = true;
    const double unsat = kp * e + ki * p.integral + kd * p.derivative;
    const double u = std::clamp(unsat, -1.0, 1.0);
    const double rate = sign * u * speed;
    // Anti-windup: integrate only while neither the output nor the joint is saturated in the
    // direction the error pushes.
    const bool at_limit = (rate < 0 && angle <= range.min + 1e-3) || (rate > 0 && angle >= range.max - 1e-3);
    if (u == unsat && !at_limit) p.integral = std::clamp(p.integral + e * dt, -kMaxIntegral, kMaxIntegral);
    return std::clamp(angle + rate * period, range.min, range.max);
  }
  static constexpr double kMaxIntegral = 2.0;

  void report(const platform::HeadState& h, bool reached) {
    pan_deg.set(h.yaw / platform::kRadiansPerDegree);
    tilt_deg.set(h.pitch / platform::kRadiansPerDegree);
    at_target.set(reached);
  }

  Pid yaw_pid_, pitch_pid_;
  HeadMode last_mode_ = HeadMode::Velocity;
};

ACTIVA_REGISTER_COMPONENT(Head);

}  // namespace activa::primitives
