#include "tools/manager/sim_panel.hpp"

#include <thread>

namespace activa::manager {

SimPanel::SimPanel(platform::sim::Simulator& sim, double speed) : sim_(sim), speed_(speed) {
  restart_pacing();
  truth_.back().field = sim.setup().field;
  publish();
  truth_.back().field = sim.setup().field;  // both buffers carry the field; it never changes
}

bool SimPanel::may_step() {
  if (!paused_) return true;
  if (steps_ > 0) {
    --steps_;
    return true;
  }
  return false;
}

void SimPanel::publish(const std::function<void(const char*, const nlohmann::json&)>& say) {
  WorldTruth& t = truth_.back();
  const auto& w = sim_.world();
  if (say) {
    for (; goals_told_ < w.goals().size(); ++goals_told_)
      say("goal", {{"t", w.goals()[goals_told_].t}, {"side", w.goals()[goals_told_].side}});
    const auto stance = sim_.robot().stance();
    if (stance != stance_ && stance_ == platform::sim::Stance::Upright)
      say("fall", {{"t", sim_.time()}});
    stance_ = stance;
  }
  t.time = sim_.time();
  t.paused = paused_;
  t.speed = speed_;
  t.ball = w.ball();
  t.robot = sim_.robot().body().pose;
  t.stance = sim_.robot().stance();
  t.others.clear();
  for (std::size_t i = 0; i < w.bodies().size(); ++i)
    if (&w.bodies()[i] != &sim_.robot().body()) t.others.push_back(w.bodies()[i]);
  t.goals.assign(w.goals().begin(), w.goals().end());
  truth_.publish();
}

void SimPanel::restart_pacing() {
  wall0_ = std::chrono::steady_clock::now();
  sim0_ = sim_.time();
}

void SimPanel::pace() {
  if (speed_ <= 0 || paused_) return;
  std::this_thread::sleep_until(wall0_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>((sim_.time() - sim0_) / speed_)));
}

void SimPanel::place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel) { sim_.world().place_ball(pos, vel); }
void SimPanel::place_robot(const Eigen::Vector3d& pose) { sim_.robot().set_pose(pose); }

void SimPanel::pause() {
  paused_ = true;
  steps_ = 0;
}

void SimPanel::resume() {
  paused_ = false;
  steps_ = 0;
  restart_pacing();
}

void SimPanel::step(int cycles) {
  paused_ = true;  // a step is taken from a paused simulator and leaves it paused
  steps_ += cycles;
}

void SimPanel::set_speed(double speed) {
  speed_ = speed > 0 ? speed : 0;
  restart_pacing();
}

WorldTruth SimPanel::truth() const {
  WorldTruth out;
  truth_.read([&](const WorldTruth& t) { out = t; });
  return out;
}

}  // namespace activa::manager
