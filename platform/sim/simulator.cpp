#include "platform/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "platform/camera_settings_file.hpp"

namespace activa::platform::sim {
namespace {
double r6(double v) { return std::round(v * 1e6) / 1e6; }
}  // namespace

Simulator::Simulator(const SimSetup& setup, std::uint64_t seed) : setup_(setup), world_(setup.field) {
  Body me;
  me.team = Team::Red;
  const std::size_t id = world_.add_body(me);
  robot_ = std::make_unique<SimRobot>(setup_.robot, setup_.sim, world_, id, seed);
}

Result<std::unique_ptr<Simulator>> Simulator::from_scenario(const Scenario& sc) {
  Result<std::unique_ptr<Simulator>> out;
  auto setup = load_sim_setup(sc.robot_config, sc.field_config, sc.sim_config);
  out.diagnostics = setup.diagnostics;
  if (!setup.ok()) return out;
  setup.value->sim.realism.apply(sc.camera_realism);
  std::optional<CameraSettingsFile> cameras;
  if (!sc.camera_settings.empty()) {
    auto loaded = load_camera_settings(sc.camera_settings);
    out.diagnostics.insert(out.diagnostics.end(), loaded.diagnostics.begin(), loaded.diagnostics.end());
    if (!loaded.ok()) return out;  // refused, with its file:line:col reasons: the run does not start
    cameras = *loaded.value;
  }
  auto sim = std::make_unique<Simulator>(*setup.value, sc.seed);
  if (cameras)
    for (const CameraId id : {CameraId::Top, CameraId::Bottom}) sim->robot().set_camera_settings(id, (*cameras)[id]);
  sim->robot().set_pose(sc.robot_pose);
  sim->robot().set_head_angles(sc.head_yaw, sc.head_pitch);
  sim->world().place_ball(sc.ball, sc.ball_velocity);
  for (const auto& e : sc.events) sim->schedule(e);
  out.value = std::move(sim);
  return out;
}

Result<std::unique_ptr<Simulator>> Simulator::with_defaults(std::uint64_t seed) {
  Result<std::unique_ptr<Simulator>> out;
  auto setup = load_default_sim_setup();
  out.diagnostics = setup.diagnostics;
  if (!setup.ok()) return out;
  out.value = std::make_unique<Simulator>(*setup.value, seed);
  return out;
}

void Simulator::schedule(const ScenarioEvent& e) {
  // Keep the not-yet-applied part sorted; same-time events in the order they were scheduled.
  auto it = std::upper_bound(pending_.begin() + static_cast<std::ptrdiff_t>(next_event_), pending_.end(), e,
                             [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t < b.t; });
  pending_.insert(it, e);
}

std::size_t Simulator::add_robot(const Eigen::Vector3d& pose, Team team) {
  Body b;
  b.pose = pose;
  b.team = team;
  b.radius = setup_.robot.body.collision_radius;
  b.height = setup_.robot.body.height;
  b.width = setup_.robot.body.width;
  b.depth = setup_.robot.body.depth;
  return world_.add_body(b);
}

void Simulator::apply(const ScenarioEvent& e) {
  switch (e.kind) {
    case ScenarioEvent::Kind::Push:
      world_.emit("push", {{"direction", e.fall_front ? "front" : "back"}});
      robot_->push(e.fall_front ? FallSide::Front : FallSide::Back);
      break;
    case ScenarioEvent::Kind::MoveBall:
      world_.place_ball(e.pose.head<2>(), e.velocity);
      world_.emit("move_ball", {{"x", e.pose.x()}, {"y", e.pose.y()}, {"vx", e.velocity.x()}, {"vy", e.velocity.y()}});
      break;
    case ScenarioEvent::Kind::AddRobot: {
      const std::size_t id = add_robot(e.pose, e.team);
      world_.emit("add_robot", {{"id", id},
                                {"x", e.pose.x()},
                                {"y", e.pose.y()},
                                {"theta", e.pose.z()},
                                {"team", e.team == Team::Red ? "red" : "blue"}});
      break;
    }
  }
}

void Simulator::set_event_log(EventLog* log) {
  log_ = log;
  if (log_) log_->set_clock([this] { return world_.time(); });
}

void Simulator::sample() {
  const Body& b = robot_->body();
  const BallState& ball = world_.ball();
  if (log_) {
    const HeadState h = robot_->head();
    log_->log_at(world_.time(), "pose",
                 {{"x", r6(b.pose.x())},
                  {"y", r6(b.pose.y())},
                  {"theta", r6(b.pose.z())},
                  {"head_yaw", r6(h.yaw)},
                  {"head_pitch", r6(h.pitch)},
                  {"ball_x", r6(ball.pos.x())},
                  {"ball_y", r6(ball.pos.y())},
                  {"ball_vx", r6(ball.vel.x())},
                  {"ball_vy", r6(ball.vel.y())},
                  {"fallen", b.fallen}});
  }
  if (replay_) {
    ReplaySample s{world_.time(), b.pose, ball.pos, b.fallen, {}};
    for (std::size_t i = 1; i < world_.bodies().size(); ++i) s.others.push_back(world_.bodies()[i].pose);
    replay_->add(std::move(s));
  }
}

void Simulator::step(double dt) {
  referee_.officiate(world_);  // between steps, where the controller's cycle left the world
  const double h_max = setup_.sim.physics_dt;
  double left = dt;
  while (left > 1e-12) {
    const double h = std::min(h_max, left);
    while (next_event_ < pending_.size() && pending_[next_event_].t <= world_.time() + 1e-9) apply(pending_[next_event_++]);
    robot_->step(h);
    world_.step(h);
    robot_->update_camera();
    auto events = world_.take_events();
    if (log_)
      for (const auto& e : events) log_->log_at(e.t, e.type, e.fields);
    if ((log_ || replay_) && world_.time() + 1e-9 >= next_sample_) {
      sample();
      next_sample_ += setup_.sim.pose_sample_period;
    }
    left -= h;
  }
}

}  // namespace activa::platform::sim
