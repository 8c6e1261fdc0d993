#include "platform/sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace activa::platform::sim {

World::World(const FieldConfig& field) : geom_(field) {}

void World::place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel) {
  ball_ = BallState{pos, vel, false, geom_.ball_out_of_field(pos)};
  goal_latched_ = false;
  last_touch_ = -1;
}

std::size_t World::add_body(const Body& b) {
  bodies_.push_back(b);
  return bodies_.size() - 1;
}

void World::emit(const std::string& type, nlohmann::json fields) {
  events_.push_back(WorldEvent{time_, type, std::move(fields)});
}

std::vector<WorldEvent> World::take_events() {
  std::vector<WorldEvent> out;
  out.swap(events_);
  return out;
}

bool World::collide_circle(const Eigen::Vector2d& c, double radius, const Eigen::Vector2d& surface_vel,
                           double restitution) {
  const double r = field().ball_radius();
  const Eigen::Vector2d d = ball_.pos - c;
  const double dist = d.norm();
  if (dist >= radius + r) return false;
  const Eigen::Vector2d n = dist > 1e-9 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1, 0);
  ball_.pos = c + n * (radius + r);
  const double vn = (ball_.vel - surface_vel).dot(n);
  if (vn < 0) ball_.vel -= (1 + restitution) * vn * n;
  return true;
}

void World::collide_segment(const Segment& s, double restitution) {
  const Eigen::Vector2d ab = s.b - s.a;
  const double k = std::clamp((ball_.pos - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  // A segment is a circle of zero radius at its closest point.
  collide_circle(s.a + k * ab, 0.0, Eigen::Vector2d::Zero(), restitution);
}

void World::step(double h) {
  const FieldConfig& f = field();
  if (!ball_.off_carpet) {
    const double speed = ball_.vel.norm();
    if (speed > 0) {
      // Move with the mean speed over the step, so friction stops the ball where it should.
      const double slowed = std::max(0.0, speed - (f.ball_deceleration + f.ball_damping * speed) * h);
      ball_.pos += ball_.vel * (0.5 * (speed + slowed) / speed) * h;
      ball_.vel *= slowed < f.ball_stop_speed ? 0.0 : slowed / speed;
    }
    for (const GoalShape& g : geom_.goals)
      for (const Post& p : g.posts) collide_circle(p.centre, p.radius, Eigen::Vector2d::Zero(), f.restitution_post);
    for (const Segment& s : geom_.nets) collide_segment(s, f.restitution_goal_net);
    for (std::size_t i = 0; i < bodies_.size(); ++i)
      if (collide_circle(bodies_[i].pose.head<2>(), bodies_[i].radius, bodies_[i].vel.head<2>(), f.restitution_robot))
        last_touch_ = static_cast<int>(i);
    if (!geom_.on_carpet(ball_.pos, f.ball_radius())) {
      // The carpet's edge (boards) stops the ball: it is out of play until someone places it.
      const double mx = f.half_length() + f.border - f.ball_radius(), my = f.half_width() + f.border - f.ball_radius();
      ball_.pos = Eigen::Vector2d(std::clamp(ball_.pos.x(), -mx, mx), std::clamp(ball_.pos.y(), -my, my));
      ball_.vel.setZero();
      ball_.off_carpet = true;
      emit("ball_off_carpet", {{"x", ball_.pos.x()}, {"y", ball_.pos.y()}});
    }
    check_goals_and_out();
  }
  time_ += h;
}

void World::check_goals_and_out() {
  for (const GoalShape& g : geom_.goals) {
    if (!goal_latched_ && geom_.ball_in_goal(g, ball_.pos)) {
      goal_latched_ = true;  // one goal per event: re-armed when the ball is back in play
      goals_.push_back(GoalEvent{time_, g.colour, g.side, last_touch_});
      emit("goal", {{"goal", g.colour == GoalColour::Yellow ? "yellow" : "sky_blue"}, {"side", g.side}});
    }
  }
  const bool out = geom_.ball_out_of_field(ball_.pos);
  if (out && !ball_.out && !goal_latched_) emit("ball_out", {{"x", ball_.pos.x()}, {"y", ball_.pos.y()}});
  ball_.out = out;
  if (goal_latched_ && std::abs(ball_.pos.x()) < field().half_length() - field().ball_radius()) goal_latched_ = false;
}

double World::resolve_body_contacts(std::size_t i) {
  Body& me = bodies_[i];
  double worst = 0.0;
  // `other`: a playing robot that gives way; it and `me` each move half the overlap apart, and it
  // is told how hard it was pushed (its robot decides whether that made it fall).
  auto push_out = [&](const Eigen::Vector2d& c, double radius, const Eigen::Vector2d& other_vel, Body* other) {
    const Eigen::Vector2d d = me.pose.head<2>() - c;
    const double dist = d.norm();
    if (dist >= radius + me.radius) return;
    const Eigen::Vector2d n = dist > 1e-9 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1, 0);
    const double approach = -(me.vel.head<2>() - other_vel).dot(n);
    if (other) {
      const double half = 0.5 * (radius + me.radius - dist);
      me.pose.head<2>() += n * half;
      other->pose.head<2>() -= n * half;
      if (approach > other->pushed_speed) {
        other->pushed_speed = approach;
        other->pushed_dir = -n;
      }
    } else {
      me.pose.head<2>() = c + n * (radius + me.radius);
    }
    worst = std::max(worst, approach);
    if (approach > 0) me.vel.head<2>() += approach * n;  // no velocity into the obstacle
  };
  for (std::size_t j = 0; j < bodies_.size(); ++j) {
    if (j == i) continue;
    Body* other = me.pushable && bodies_[j].pushable ? &bodies_[j] : nullptr;
    push_out(bodies_[j].pose.head<2>(), bodies_[j].radius, bodies_[j].vel.head<2>(), other);
  }
  for (const GoalShape& g : geom_.goals)
    for (const Post& p : g.posts) push_out(p.centre, p.radius, Eigen::Vector2d::Zero(), nullptr);
  return worst;
}

}  // namespace activa::platform::sim
