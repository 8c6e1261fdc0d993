// GameState: what the GameController says about our game, as outputs a behaviour reads like any
// other (GameState.state == 'ready', GameState.penalised), and the robot's answer to it: fallen,
// the pose from the goals and the ball (robot_status.hpp).
//
// The link to the GameController is a service the host provides (platform/gamecontroller); it
// only ever tries its lock, so this step never waits on the network. Without a link, or when no
// control message came for 2 s, the robot plays on its own, as SPL robots do: state playing,
// not penalised.

#include "engine/core/component.hpp"
#include "engine/core/engine.hpp"
#include "engine/core/registry.hpp"
#include "platform/gamecontroller/robot_link.hpp"
#include "primitives/robot_status.hpp"

namespace activa::primitives {

namespace gc = gamecontroller;

enum class Kicking { None, Ours, Theirs };

struct GameState : Component {
  GameState() : Component(100.0) {}

  EnumOut<gc::State> state = enum_out<gc::State>("state", {"initial", "ready", "set", "playing", "finished", "standby"});
  EnumOut<gc::SetPlay> set_play = enum_out<gc::SetPlay>(
      "set_play", {"none", "goal_kick", "pushing_free_kick", "corner_kick", "kick_in", "penalty_kick"});
  EnumOut<gc::GamePhase> phase =
      enum_out<gc::GamePhase>("game_phase", {"normal", "penalty_shootout", "overtime", "timeout"});
  EnumOut<Kicking> kicking = enum_out<Kicking>("kicking", {"none", "ours", "theirs"}, "who kicks off or takes the set play");
  NumberOut our_score = number_out("our_score");
  NumberOut their_score = number_out("their_score");
  NumberOut secs_remaining = number_out("secs_remaining", "s left in the half");
  NumberOut secondary_time = number_out("secondary_time", "s, e.g. left in ready or of the kick-off hold");
  // The league's penalty names in code order, codes 12 and 13 (unused) and unknown ones as other.
  EnumOut<int> penalty = enum_out<int>(
      "penalty", {"none", "illegal_ball_contact", "pushing", "illegal_motion_in_set", "inactive_player",
                  "illegal_position", "leaving_the_field", "request_for_pickup", "local_game_stuck",
                  "illegal_position_in_set", "player_stance", "illegal_motion_in_standby", "substitute", "manual",
                  "other"},
      "our penalty");
  BoolOut penalised = bool_out("penalised");
  NumberOut secs_till_unpenalised = number_out("secs_till_unpenalised");
  BoolOut connected = bool_out("connected", "control messages of our game arrive (else: playing on our own)");

  void on_start(const Context& ctx) override {
    link_ = ctx.find<gc::RobotLink>();
    status_.attach(ctx.engine());
    publish(nullptr);
  }

  void step(const Context& ctx) override {
    if (!link_) return publish(nullptr);
    link_->view(view_);  // when the lock is busy: last cycle's view, a cycle old
    publish(view_.connected && view_.counts.accepted > 0 ? &view_.message : nullptr);
    link_->report(status(ctx.t()));
  }

 private:
  void publish(const gc::ControlMessage* m) {
    if (!m) {  // on our own: play
      state.set(gc::State::Playing);
      set_play.set(gc::SetPlay::None);
      phase.set(gc::GamePhase::Normal);
      kicking.set(Kicking::None);
      penalty.set(0);
      penalised.set(false);
      secs_till_unpenalised.set(0);
      connected.set(false);
      return;
    }
    const auto& cfg = link_->config();
    const int us = m->team_index(cfg.team_number);  // accepted messages always name our team
    const auto& ours = m->teams[static_cast<std::size_t>(us)];
    const auto& theirs = m->teams[static_cast<std::size_t>(1 - us)];
    state.set(static_cast<gc::State>(m->state));
    set_play.set(static_cast<gc::SetPlay>(m->set_play));
    phase.set(static_cast<gc::GamePhase>(m->game_phase));
    kicking.set(m->kicking_team == ours.team_number     ? Kicking::Ours
                : m->kicking_team == theirs.team_number ? Kicking::Theirs
                                                        : Kicking::None);
    our_score.set(ours.score);
    their_score.set(theirs.score);
    secs_remaining.set(m->secs_remaining);
    secondary_time.set(m->secondary_time);
    const gc::RobotInfo me = ours.players[static_cast<std::size_t>(cfg.player_number - 1)];
    penalty.set(me.penalty <= 11 ? me.penalty : me.penalty == 14 ? 12 : me.penalty == 15 ? 13 : 14);
    penalised.set(me.penalty != 0);
    secs_till_unpenalised.set(me.secs_till_unpenalised);
    connected.set(true);
  }

  // The return message's content: mm and rad, ball age -1 until the ball was seen.
  gc::RobotReport status(double now) {
    status_.update(now);
    gc::RobotReport r;
    r.fallen = status_.fallen();
    r.pose = status_.pose_mm();
    r.ball_age = static_cast<float>(status_.ball_age(now));
    r.ball = status_.ball_mm();
    return r;
  }

  gc::RobotLink* link_ = nullptr;
  gc::LinkView view_;
  RobotStatus status_;
};

ACTIVA_REGISTER_COMPONENT(GameState);

}  // namespace activa::primitives
