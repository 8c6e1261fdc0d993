#include "tools/manager/movement_trial.hpp"

#include <cmath>
#include <numbers>

#include "engine/core/engine.hpp"
#include "platform/sim/simulator.hpp"
#include "primitives/motion_library.hpp"

namespace activa::manager {

namespace {
// Field -> the robot's frame at `pose` (x, y, theta).
Eigen::Vector2d in_frame(const Eigen::Vector3d& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const Eigen::Vector2d d = p - pose.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}
Eigen::Vector2d in_field(const Eigen::Vector3d& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return pose.head<2>() + Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}

std::string output_choice(const Component& c, const char* port) {
  const int i = c.output_index(port);
  return i < 0 ? std::string() : c.outputs()[static_cast<std::size_t>(i)].format(c.output(i));
}
}  // namespace

MovementTrial::MovementTrial(Engine& engine, primitives::MotionLibrary& library, platform::Robot* robot,
                             platform::sim::Simulator* sim)
    : engine_(engine), library_(library), robot_(robot), sim_(sim) {
  push();
}

TrialReport MovementTrial::report() const {
  TrialReport r;
  published_.read([&](const TrialReport& t) { r = t; });
  return r;
}

Eigen::Vector3d MovementTrial::pose() const { return sim_ ? sim_->robot().body().pose : Eigen::Vector3d::Zero(); }

bool MovementTrial::fallen() const {
  if (sim_) return sim_->robot().stance() != platform::sim::Stance::Upright;
  return robot_ && std::abs(robot_->torso_angles().y()) > kFallenPitch;
}

void MovementTrial::start(std::uint64_t id, const TrialRequest& request) {
  if (now_.state == "playing" || now_.state == "settling") {
    // The one before ends here: its report would mix two movements.
    if (Component* fix = engine_.find("FixMove"); fix && engine_.manager_holds(*fix)) engine_.manager_release(*fix);
    library_.take_trial();
  }
  now_ = TrialReport{};
  now_.id = id;
  now_.what = request.what;
  now_.sim = sim_ != nullptr;
  now_.started = robot_ ? robot_->time() : 0;
  Component* fix = engine_.find("FixMove");
  if (!robot_ || !fix) return finish("failed", "this process has no robot with FixMove");
  if (engine_.manager_holds(*fix)) engine_.manager_release(*fix);
  if (fix->active()) return finish("failed", "FixMove is playing for the behaviour; try again when it is idle");
  now_.lying_at_start = now_.lying_at_end = fallen();
  start_pose_ = pose();
  if (sim_ && request.ball != TrialBall::Leave) {
    const double side = request.ball == TrialBall::LeftFoot ? 1.0 : -1.0;
    const Eigen::Vector2d at(request.ball_at.x(), side * std::abs(request.ball_at.y()));
    sim_->world().place_ball(in_field(start_pose_, at), Eigen::Vector2d::Zero());
  }
  if (sim_) ball_start_ = ball_last_ = sim_->world().ball().pos;
  duration_ = request.sequence->duration();
  library_.offer_trial(request.sequence);
  engine_.manager_hold(*fix);  // FixMove starts at once and takes the offer in its first step
  now_.state = "playing";
  push();
}

void MovementTrial::push() {
  published_.back() = now_;
  unpublished_ = !published_.publish();  // a reader held it: again at the next boundary
}

void MovementTrial::boundary() {
  if (unpublished_) push();
  if (now_.state != "playing" && now_.state != "settling") return;
  const double t = robot_->time();
  now_.lying_at_end = fallen();
  now_.fell = now_.fell || (!now_.lying_at_start && now_.lying_at_end);
  if (sim_) follow_ball();
  if (now_.state == "playing") {
    Component* fix = engine_.find("FixMove");
    const std::string phase = fix ? output_choice(*fix, "phase") : "failed";
    if (phase == "done" || phase == "failed" || t - now_.started > duration_ + kOverrun) {
      now_.ended = t;
      if (fix && engine_.manager_holds(*fix)) engine_.manager_release(*fix);
      library_.take_trial();  // never left for a later activation
      if (phase != "done") return finish("failed", phase == "failed" ? "FixMove failed (superseded, or aborted by a fall)"
                                                                    : "FixMove did not finish in time");
      if (!sim_) return finish("done");
      now_.state = "settling";
    }
  }
  if (now_.state == "settling") {
    const bool stopped = now_.ball_replaced || sim_->world().ball().vel.norm() < 1e-3;
    if (stopped || t - now_.ended > kSettle) return finish("done");
  }
  push();
}

void MovementTrial::follow_ball() {
  const Eigen::Vector2d& pos = sim_->world().ball().pos;
  if (!now_.ball_replaced) {
    if ((pos - ball_last_).norm() > kBallJump)
      now_.ball_replaced = true;  // the last position rolling stays the result
    else
      ball_last_ = pos;
  }
  now_.ball_from = in_frame(start_pose_, ball_start_);
  now_.ball_to = in_frame(start_pose_, ball_last_);
  const Eigen::Vector2d d = now_.ball_to - now_.ball_from;
  now_.distance = d.norm();
  now_.direction_deg = now_.distance > 1e-9 ? std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi : 0.0;
}

void MovementTrial::finish(const std::string& state, const std::string& error) {
  now_.state = state;
  now_.error = error;
  push();
}

}  // namespace activa::manager
