#include "tools/manager/game_panel.hpp"

#include <algorithm>

namespace activa::manager {

namespace gc = gamecontroller;

GamePanel::GamePanel(gc::RobotLink& link, platform::sim::SimGame* game, const Clock& clock)
    : link_(link), game_(game), clock_(clock) {
  publish();
}

void GamePanel::publish(const std::function<void(const char*, const nlohmann::json&)>& say) {
  link_.view(heard_);  // busy: the last view stays, and the next boundary tries again
  GameView& v = view_.back();
  v.link = heard_;
  v.team = link_.config().team_number;
  v.player = link_.config().player_number;
  v.simulated = game_ != nullptr;
  v.automatic = game_ && game_->automatic();
  v.records.clear();
  if (game_) {
    const auto& r = game_->records();
    v.records.assign(r.end() - static_cast<long>(std::min(r.size(), GameView::kRecords)), r.end());
  }
  if (say && heard_.counts.accepted > 0) {
    const gc::ControlMessage& m = heard_.message;
    const gc::RobotInfo* ours = m.robot(v.team, v.player);
    const gc::RobotInfo me = ours ? *ours : gc::RobotInfo{};
    if (m.state != told_state_ || me.penalty != told_penalty_)
      say("game", {{"state", gc::state_name(m.state)},
                   {"penalty", gc::penalty_name(me.penalty)},
                   {"secs_till_unpenalised", me.secs_till_unpenalised}});
    told_state_ = m.state;
    told_penalty_ = me.penalty;
  }
  view_.publish();
}

GameView GamePanel::view() const {
  GameView v;
  view_.read([&v](const GameView& front) { v = front; });
  return v;
}

std::string GamePanel::refuses_buttons() const {
  const GameView v = view();
  if (!v.simulated) return "the robot follows a real GameController: its buttons are at the GameController";
  if (v.automatic) return "the simulated referee's clock runs the game: turn it off first (POST /api/v1/game/referee {\"automatic\": false})";
  return {};
}

nlohmann::json game_json(const GameView& v) {
  using nlohmann::json;
  const gc::ControlMessage& m = v.link.message;
  const bool heard = v.link.counts.accepted > 0;
  const int us = heard ? m.team_index(v.team) : -1;
  json teams = json::array();
  for (std::size_t t = 0; heard && t < m.teams.size(); ++t) {
    json penalties = json::array();
    const auto& team = m.teams[t];
    for (std::size_t i = 0; i < team.players.size(); ++i)
      if (team.players[i].penalty != 0)
        penalties.push_back({{"player", i + 1},
                             {"penalty", gc::penalty_name(team.players[i].penalty)},
                             {"secs_till_unpenalised", team.players[i].secs_till_unpenalised}});
    teams.push_back({{"team", team.team_number}, {"ours", static_cast<int>(t) == us}, {"score", team.score},
                     {"penalties", penalties}});
  }
  json me = nullptr;
  if (const gc::RobotInfo* r = heard ? m.robot(v.team, v.player) : nullptr)
    me = {{"penalty", gc::penalty_name(r->penalty)}, {"secs_till_unpenalised", r->secs_till_unpenalised}};
  json records = json::array();
  for (const auto& r : v.records) records.push_back({{"t", r.t}, {"what", r.what}});
  json out = {{"team", v.team},
              {"player", v.player},
              {"connected", v.link.connected},
              {"heard", heard},
              {"gamecontroller", v.simulated ? "simulated" : "network"},
              {"automatic", v.automatic},
              {"counts", {{"accepted", v.link.counts.accepted}, {"ignored", v.link.counts.ignored()}, {"answers", v.link.answers}}},
              {"records", records},
              {"me", me}};
  if (heard) {
    out["state"] = gc::state_name(m.state);
    out["set_play"] = gc::set_play_name(m.set_play);
    out["first_half"] = m.first_half != 0;
    out["kicking_team"] = m.kicking_team;
    out["we_kick_off"] = us >= 0 && m.kicking_team == v.team;
    out["secs_remaining"] = m.secs_remaining;
    out["secondary_time"] = m.secondary_time;
    out["teams"] = teams;
  }
  return out;
}

}  // namespace activa::manager
