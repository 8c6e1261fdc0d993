#include "platform/sim/sim_game.hpp"

#include <algorithm>
#include <cmath>

#include "platform/sim/simulator.hpp"

namespace activa::platform::sim {
namespace {

namespace gc = gamecontroller;

gc::GameControllerConfig controller_config(const GameScript& s, std::uint8_t our_team) {
  gc::GameControllerConfig c;
  c.our_team = our_team;
  c.their_team = s.opponent_team > 0 ? static_cast<std::uint8_t>(s.opponent_team)
                                     : static_cast<std::uint8_t>(our_team == 254 ? 1 : our_team + 1);
  c.initial_s = s.initial_s;
  c.ready_s = s.ready_s;
  c.set_s = s.set_s;
  c.half_s = s.half_s;
  c.kickoff_hold_s = s.kickoff_hold_s;
  c.we_kick_off = s.we_kick_off;
  c.bind = {0x7f000001, 0};
  return c;
}

}  // namespace

SimGame::SimGame(const GameScript& script, std::uint8_t our_team, std::uint8_t player)
    : script_(script), player_(player), controller_(controller_config(script, our_team)) {}

std::string SimGame::open() { return controller_.open(); }

void SimGame::note(double t, std::string what, EventLog* log) {
  if (log) log->log_at(t, "game", {{"event", what}});
  records_.push_back({t, std::move(what)});
}

void SimGame::step(Simulator& sim, EventLog* log) {
  const double t = sim.time();
  // The script first: what the referee decides at this moment.
  for (; next_event_ < script_.events.size() && script_.events[next_event_].t <= t + 1e-9; ++next_event_) {
    const GameEvent& e = script_.events[next_event_];
    switch (e.kind) {
      case GameEvent::Kind::Penalise:
        controller_.penalise(player_, e.penalty, e.secs, t);
        note(t, std::string("penalised ") + gc::penalty_name(static_cast<std::uint8_t>(e.penalty)), log);
        break;
      case GameEvent::Kind::Goal:
        if (controller_.state() == gc::State::Playing) note(t, e.ours ? "goal ours" : "goal theirs", log);
        controller_.goal(e.ours, t);
        break;
      case GameEvent::Kind::State:
        controller_.set_state(e.state, t);
        break;
    }
  }
  // Goals the world saw: +x is the goal we attack.
  for (const auto& goals = sim.world().goals(); goals_seen_ < goals.size(); ++goals_seen_) {
    const bool ours = goals[goals_seen_].side > 0;
    if (controller_.state() == gc::State::Playing) note(goals[goals_seen_].t, ours ? "goal ours" : "goal theirs", log);
    controller_.goal(ours, t);
  }
  // Leaving the field: the robot's centre well beyond a line while the game is on.
  const gc::State s = controller_.state();
  if (!removed_ && !controller_.penalised(player_) && (s == gc::State::Ready || s == gc::State::Set || s == gc::State::Playing)) {
    const Eigen::Vector3d& p = sim.robot().body().pose;
    const FieldConfig& f = sim.world().field();
    if (std::abs(p.x()) > f.half_length() + kLeaveMargin || std::abs(p.y()) > f.half_width() + kLeaveMargin) {
      controller_.penalise(player_, gc::Penalty::LeavingTheField, script_.penalty_s, t);
      note(t, "penalised leaving_the_field", log);
    }
  }
  if (controller_.penalised(player_) && !removed_) remove(sim);

  controller_.step(t);
  // The referee's hands follow the game: the ball is put back in only while playing (in READY
  // a ball in the net stays there), and the kick-off is ours to place, in SET.
  sim.referee().set_rules({false, controller_.state() == gc::State::Playing});
  for (const auto& change : controller_.take_state_changes()) {
    note(change.t, std::string("state ") + gc::state_name(static_cast<std::uint8_t>(change.to)), log);
    if (change.to == gc::State::Set) sim.world().place_ball({0, 0}, {0, 0});  // the kick-off
    if (change.to == gc::State::Finished) finished_at_ = change.t;
  }
  for (const std::uint8_t p : controller_.take_unpenalised())
    if (p == player_) {
      note(t, "unpenalised", log);
      put_back(sim);
    }
}

void SimGame::set_automatic(bool on, double now) {
  if (on == automatic()) return;
  controller_.set_automatic(on);
  note(now, on ? "referee automatic" : "referee manual", nullptr);
}

void SimGame::press_next_state(double now) { controller_.next_state(now); }

void SimGame::press_state(gc::State s, double now) { controller_.set_state(s, now); }

void SimGame::press_penalise(gc::Penalty p, double secs, double now) {
  if (p == gc::Penalty::None) return;
  controller_.penalise(player_, p, secs, now);
  note(now, std::string("penalised ") + gc::penalty_name(static_cast<std::uint8_t>(p)), nullptr);
}

void SimGame::press_unpenalise(double) {
  controller_.unpenalise(player_);
}

void SimGame::press_goal(bool ours, double now) {
  if (controller_.state() == gc::State::Playing) note(now, ours ? "goal ours" : "goal theirs", nullptr);
  controller_.goal(ours, now);
}

// Off the field beside the side line nearer to where it is, facing the field, out of play.
void SimGame::remove(Simulator& sim) {
  const FieldConfig& f = sim.world().field();
  const Eigen::Vector3d p = sim.robot().body().pose;
  const double side = p.y() >= 0 ? 1.0 : -1.0;
  sim.robot().set_pose({std::clamp(p.x(), -f.half_length(), f.half_length()), side * (f.half_width() + 0.5), -side * M_PI / 2});
  removed_ = true;
}

// Back on the side line of its own half, half way to its goal, on the side away from the ball,
// facing into the field (the SPL puts it at the penalty mark's height; the 2009 field has none).
void SimGame::put_back(Simulator& sim) {
  const FieldConfig& f = sim.world().field();
  const double side = sim.world().ball().pos.y() >= 0 ? -1.0 : 1.0;
  sim.robot().set_pose({-f.half_length() / 2, side * f.half_width(), -side * M_PI / 2});
  removed_ = false;
}

}  // namespace activa::platform::sim
