#include "platform/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "platform/camera_settings_file.hpp"

namespace activa::platform::sim {
namespace {
double r6(double v) { return std::round(v * 1e6) / 1e6; }

// Robot i's seed: the scenario's for robot 0 (as alone), its own stream for the others.
std::uint64_t robot_seed(std::uint64_t seed, std::size_t i) {
  if (i == 0) return seed;
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (i + 1000);  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

nlohmann::json pose_fields(const SimRobot& r, const BallState& ball) {
  const Body& b = r.body();
  const HeadState h = r.head();
  return {{"x", r6(b.pose.x())},
          {"y", r6(b.pose.y())},
          {"theta", r6(b.pose.z())},
          {"head_yaw", r6(h.yaw)},
          {"head_pitch", r6(h.pitch)},
          {"ball_x", r6(ball.pos.x())},
          {"ball_y", r6(ball.pos.y())},
          {"ball_vx", r6(ball.vel.x())},
          {"ball_vy", r6(ball.vel.y())},
          {"fallen", b.fallen}};
}
}  // namespace

Simulator::Simulator(const SimSetup& setup, std::uint64_t seed) : setup_(setup), world_(setup.field) {
  Body me;
  me.team = Team::Red;
  const std::size_t id = world_.add_body(me);
  robots_.push_back(std::make_unique<SimRobot>(setup_.robot, setup_.sim, world_, id, seed));
}

std::size_t Simulator::add_player(const Eigen::Vector3d& pose, Team team, std::uint64_t seed) {
  Body b;
  b.team = team;
  b.pushable = true;
  world_.bodies()[robot().body_index()].pushable = true;  // robot 0 plays among others now
  const std::size_t id = world_.add_body(b);
  robots_.push_back(std::make_unique<SimRobot>(setup_.robot, setup_.sim, world_, id, seed));
  robots_.back()->set_pose(pose);
  return robots_.size() - 1;
}

void Simulator::set_robot_log(std::size_t i, EventLog* log) {
  robot_logs_.resize(robots_.size(), nullptr);
  robot_logs_.at(i) = log;
  if (log) log->set_clock([this] { return world_.time(); });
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
  if (sc.robots.empty()) {
    sim->robot().set_pose(sc.robot_pose);
    sim->robot().set_head_angles(sc.head_yaw, sc.head_pitch);
  }
  for (std::size_t i = 0; i < sc.robots.size(); ++i) {
    const ScenarioRobot& r = sc.robots[i];
    if (i == 0) {
      sim->world().bodies()[sim->robot().body_index()].team = r.team;
      sim->robot().set_pose(r.pose);
    } else {
      sim->add_player(r.pose, r.team, robot_seed(sc.seed, i));
    }
    SimRobot& robot = sim->robot(i);
    robot.set_name(r.name);
    robot.set_head_angles(r.head_yaw, r.head_pitch);
    if (cameras)
      for (const CameraId id : {CameraId::Top, CameraId::Bottom}) robot.set_camera_settings(id, (*cameras)[id]);
  }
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
      robot().push(e.fall_front ? FallSide::Front : FallSide::Back);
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
  const Body& b = robot().body();
  const BallState& ball = world_.ball();
  if (log_ && robot_logs_.empty()) log_->log_at(world_.time(), "pose", pose_fields(robot(), ball));
  if (log_ && !robot_logs_.empty())
    log_->log_at(world_.time(), "ball",
                 {{"x", r6(ball.pos.x())}, {"y", r6(ball.pos.y())}, {"vx", r6(ball.vel.x())}, {"vy", r6(ball.vel.y())}});
  for (std::size_t i = 0; i < robot_logs_.size(); ++i)
    if (robot_logs_[i]) robot_logs_[i]->log_at(world_.time(), "pose", pose_fields(*robots_[i], ball));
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
    for (auto& r : robots_) r->step(h);
    world_.step(h);
    for (auto& r : robots_) r->update_camera();
    auto events = world_.take_events();
    if (log_)
      for (const auto& e : events) log_->log_at(e.t, e.type, e.fields);
    for (std::size_t i = 0; i < robot_logs_.size(); ++i)  // a robot's own events to its own log too
      if (robot_logs_[i])
        for (const auto& e : events)
          if (e.fields.contains("robot") && e.fields["robot"] == robots_[i]->name())
            robot_logs_[i]->log_at(e.t, e.type, e.fields);
    const bool logging = log_ || replay_ || !robot_logs_.empty();
    if (logging && world_.time() + 1e-9 >= next_sample_) {
      sample();
      next_sample_ += setup_.sim.pose_sample_period;
    }
    left -= h;
  }
}

}  // namespace activa::platform::sim
