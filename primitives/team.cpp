// Team: the robot's part in its team's messages (platform/gamecontroller/team_link.hpp). Each
// step it tells the link what we know (ball, pose, fallen, whether we go for the ball and how
// long we would take: team_play.hpp) and publishes what the teammates said, so that a behaviour
// leaves the ball to a teammate who is nearer (Team.mate_has_ball) or looks where one sees it.
// Without a link (a robot playing alone) there are no teammates. The budget comes from the
// GameController when it is connected; otherwise the link counts it itself.
#include <algorithm>
#include <cmath>

#include "engine/core/component.hpp"
#include "engine/core/engine.hpp"
#include "engine/core/registry.hpp"
#include "platform/gamecontroller/robot_link.hpp"
#include "primitives/robot_status.hpp"
#include "primitives/team_play.hpp"

namespace activa::primitives {

namespace gc = gamecontroller;

struct Team : Component {
  // The message budget allows about one message a second per team: faster would only re-read.
  Team() : Component(10.0) {}

  BoolIn chasing = bool_in("chasing", false, "we go for the ball (set by the behaviour that approaches it)");
  NumberOut mates = number_out("mates", "teammates heard lately");
  BoolOut mate_has_ball = bool_out("mate_has_ball", "a teammate goes for the ball and would reach it sooner");
  NumberOut cost = number_out("ball_cost", "s: our estimate of the time to reach the ball");
  BoolOut mate_ball_seen = bool_out("mate_ball_seen", "a teammate with a pose saw the ball lately");
  NumberOut mate_ball_x = number_out("mate_ball_x", "m, field frame, where that teammate saw it");
  NumberOut mate_ball_y = number_out("mate_ball_y", "m, field frame");
  NumberOut sent = number_out("sent", "our messages so far");

  void on_start(const Context& ctx) override {
    link_ = ctx.find<gc::TeamLink>();
    game_ = ctx.find<gc::RobotLink>();
    walk_ = ctx.get<platform::Robot>().walk_limits();
    status_.attach(ctx.engine());
  }

  void step(const Context& ctx) override {
    const double now = ctx.t();
    status_.update(now);
    const auto& b = status_.ball();
    const double our_cost = ball_cost(status_.ball_seen(), status_.ball_age(now), std::hypot(b[0], b[1]),
                                      std::atan2(b[1], b[0]), status_.fallen(), walk_);
    cost.set(our_cost);
    if (!link_) return;
    link_->report(report(now, our_cost));
    link_->poll(now);
    const gc::TeamView& v = link_->view();
    const double forget = link_->config().forget_after_s;
    mates.set(link_->mates_heard(now));
    mate_has_ball.set(leave_ball_to_mate(v, link_->config().player_number, our_cost, now, forget));
    publish_mate_ball(v, now);
    sent.set(static_cast<double>(v.sent));
  }

 private:
  gc::TeamReport report(double now, double our_cost) {
    gc::TeamReport r;
    gc::TeamMessage& m = r.message;
    m.fallen = status_.fallen();
    m.pose_valid = status_.pose_valid();
    m.pose = status_.pose_mm();
    m.ball_seen = status_.ball_seen();
    m.ball_age = static_cast<float>(status_.ball_age(now));
    m.ball = status_.ball_mm();
    m.ball_cost = static_cast<float>(our_cost);
    m.chasing = chasing;
    if (game_ && game_->view(game_view_) && game_view_.connected) {
      const auto& gm = game_view_.message;
      if (const int us = gm.team_index(link_->config().team_number); us >= 0) {
        r.budget_left = gm.teams[static_cast<std::size_t>(us)].message_budget;
        // The budget is the game's; the clock is the half's.
        r.seconds_left = std::max(0, static_cast<int>(gm.secs_remaining)) + (gm.first_half ? gc::kGameSeconds / 2 : 0);
      }
    }
    return r;
  }

  // The freshest ball a teammate who knows where it stands saw, in the field frame.
  void publish_mate_ball(const gc::TeamView& v, double now) {
    double best_age = kBallFresh_s;
    bool found = false;
    for (const auto& mate : v.mates) {
      if (!mate || !mate->message.pose_valid || !mate->message.ball_seen) continue;
      const auto& m = mate->message;
      const double age = m.ball_age + (now - mate->heard_at);
      if (age > best_age) continue;
      best_age = age;
      found = true;
      const double c = std::cos(m.pose[2]), s = std::sin(m.pose[2]);
      const double bx = m.ball[0] / 1000.0, by = m.ball[1] / 1000.0;
      mate_ball_x.set(m.pose[0] / 1000.0 + c * bx - s * by);
      mate_ball_y.set(m.pose[1] / 1000.0 + s * bx + c * by);
    }
    mate_ball_seen.set(found);
  }

  gc::TeamLink* link_ = nullptr;
  gc::RobotLink* game_ = nullptr;
  gc::LinkView game_view_;
  platform::WalkLimits walk_;
  RobotStatus status_;
};

ACTIVA_REGISTER_COMPONENT(Team);

}  // namespace activa::primitives
