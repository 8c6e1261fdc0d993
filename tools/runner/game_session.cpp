#include "tools/runner/game_session.hpp"

#include <cstdio>

#include "engine/core/engine.hpp"
#include "platform/sim/simulator.hpp"

namespace activa::tools {

namespace gc = gamecontroller;

Result<std::unique_ptr<GameSession>> GameSession::open(GameMode mode, const gc::LinkConfig& player,
                                                       const platform::GameScript& script) {
  Result<std::unique_ptr<GameSession>> out;
  std::unique_ptr<GameSession> s(new GameSession);
  s->mode_ = mode;
  gc::LinkConfig link = player;
  if (mode == GameMode::Sim) {
    s->game_ = std::make_unique<platform::sim::SimGame>(script, player.team_number, player.player_number);
    if (const std::string err = s->game_->open(); !err.empty()) {
      out.diagnostics.push_back(error_at({"simulated GameController", 0, 0}, err));
      return out;
    }
    link.listen = {0x7f000001, 0};
    link.return_port = s->game_->return_endpoint().port;
  }
  s->link_ = std::make_unique<gc::RobotLink>(link);
  if (const std::string err = s->link_->open(); !err.empty()) {
    out.diagnostics.push_back(error_at({"GameController link on " + link.listen.str(), 0, 0}, err));
    return out;
  }
  if (s->game_) {
    s->game_->send_to(s->link_->local());
  } else {
    s->link_->start();
    // On a real network the team's messages too (the Team component polls them), on the port
    // every robot of the team shares.
    gc::TeamLinkConfig team;
    team.team_number = player.team_number;
    team.player_number = player.player_number;
    s->team_ = std::make_unique<gc::TeamLink>(team);
    if (const std::string err = s->team_->open(); !err.empty()) {
      out.diagnostics.push_back(
          error_at({"team link on port " + std::to_string(gc::team_port(team.team_number)), 0, 0}, err));
      return out;
    }
  }
  out.value = std::move(s);
  return out;
}

GameSession::~GameSession() {
  if (link_) link_->stop();
}

// The simulated GameController too, for whoever presses its buttons (the Manager).
void GameSession::attach(Engine& engine) {
  engine.provide<gc::RobotLink>(link_.get());
  if (team_) engine.provide<gc::TeamLink>(team_.get());
  engine.provide<platform::sim::SimGame>(game_.get());
}

void GameSession::before_cycle(platform::sim::Simulator& sim, platform::EventLog* log) {
  if (!game_) return;  // listening: the link's own thread
  const std::uint64_t sent = game_->controller().packets_sent();
  game_->step(sim, log);
  // Loopback usually delivers before sendto returns; waiting for the packet (never in vain: it
  // was sent) keeps a loaded machine's run the same as any other.
  if (game_->controller().packets_sent() != sent) link_->wait(1.0);
  link_->poll(sim.time());
}

std::string GameSession::summary() const {
  gc::LinkView v;
  link_->view(v);
  char buf[300];
  std::string s;
  if (game_) {
    const auto& c = game_->controller();
    const auto& m = c.message();
    std::snprintf(buf, sizeof buf, "GameController (simulated): %s, score %d:%d, %llu control messages sent\n",
                  gc::state_name(m.state), m.teams[0].score, m.teams[1].score,
                  static_cast<unsigned long long>(c.packets_sent()));
    s += buf;
    std::snprintf(buf, sizeof buf, "  return messages: %llu accepted, %llu dropped\n",
                  static_cast<unsigned long long>(c.return_counts().accepted),
                  static_cast<unsigned long long>(c.return_counts().ignored()));
    s += buf;
    for (const auto& r : game_->records()) {
      std::snprintf(buf, sizeof buf, "  %6.1f s  %s\n", r.t, r.what.c_str());
      s += buf;
    }
  } else {
    std::snprintf(buf, sizeof buf, "GameController (listening on %s): %s\n", link_->config().listen.str().c_str(),
                  v.counts.accepted ? gc::state_name(v.message.state) : "never heard");
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "  robot: %llu control messages accepted, %llu ignored, %llu answers sent\n",
                static_cast<unsigned long long>(v.counts.accepted), static_cast<unsigned long long>(v.counts.ignored()),
                static_cast<unsigned long long>(v.answers));
  s += buf;
  if (team_) {
    const gc::TeamView& t = team_->view();
    std::snprintf(buf, sizeof buf,
                  "  team messages: %llu sent, %llu withheld (budget), %llu read from teammates, %llu dropped\n",
                  static_cast<unsigned long long>(t.sent), static_cast<unsigned long long>(t.withheld),
                  static_cast<unsigned long long>(t.counts.accepted - t.echoes),
                  static_cast<unsigned long long>(t.counts.ignored()));
    s += buf;
  }
  return s;
}

}  // namespace activa::tools
