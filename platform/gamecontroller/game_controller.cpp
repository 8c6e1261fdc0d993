#include "platform/gamecontroller/game_controller.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace activa::gamecontroller {
namespace {

std::int16_t whole_seconds(double s) { return static_cast<std::int16_t>(std::clamp(std::ceil(s - 1e-9), -32768.0, 32767.0)); }

}  // namespace

GameController::GameController(GameControllerConfig config)
    : config_(config), half_left_(config.half_s), we_kick_next_(config.we_kick_off) {
  msg_.players_per_team = config_.players_per_team;
  msg_.state = static_cast<std::uint8_t>(State::Initial);
  msg_.first_half = 1;
  msg_.kicking_team = kNoTeam;
  msg_.secs_remaining = whole_seconds(config_.half_s);
  msg_.teams[0].team_number = config_.our_team;
  msg_.teams[1].team_number = config_.their_team;
  // Colours as the league draws them: different for the two teams and their goalkeepers.
  msg_.teams[0].field_player_colour = 0;  // blue
  msg_.teams[0].goalkeeper_colour = 4;    // white
  msg_.teams[1].field_player_colour = 1;  // red
  msg_.teams[1].goalkeeper_colour = 3;    // black
  for (auto& t : msg_.teams) {
    t.goalkeeper = 1;
    t.message_budget = 1200;
  }
}

std::string GameController::open() { return socket_.open(config_.bind); }

void GameController::step(double now) {
  if (!started_) {
    started_ = true;
    now_ = state_since_ = next_send_ = now;
  }
  tick(std::max(0.0, now - now_));
  now_ = std::max(now_, now);
  const double in_state = now_ - state_since_;
  switch (config_.automatic ? state() : State::Standby) {
    case State::Initial:
      if (in_state >= config_.initial_s) enter(State::Ready, now_);
      break;
    case State::Ready:
      if (in_state >= config_.ready_s) enter(State::Set, now_);
      break;
    case State::Set:
      if (in_state >= config_.set_s) enter(State::Playing, now_);
      break;
    case State::Playing:
      if (msg_.secs_remaining <= 0) enter(State::Finished, now_);
      break;
    case State::Finished:
    case State::Standby:
      break;
  }
  receive(now_);
  if (now_ >= next_send_) send();
}

void GameController::tick(double dt) {
  const double in_state = now_ + dt - state_since_;
  switch (state()) {
    case State::Ready:
      msg_.secondary_time = whole_seconds(std::max(0.0, config_.ready_s - in_state));
      break;
    case State::Playing:
      half_left_ -= dt;
      msg_.secs_remaining = whole_seconds(std::max(0.0, half_left_));
      msg_.secondary_time = whole_seconds(std::max(0.0, config_.kickoff_hold_s - in_state));
      break;
    default:
      msg_.secondary_time = 0;
      break;
  }
  if (state() == State::Initial || state() == State::Finished) return;  // penalties wait for the game
  auto& players = msg_.teams[0].players;
  for (std::size_t i = 0; i < players.size(); ++i) {
    if (players[i].penalty == 0 || penalty_left_[i] <= 0) continue;
    penalty_left_[i] -= dt;
    if (penalty_left_[i] <= 0) {
      unpenalise(static_cast<std::uint8_t>(i + 1));
    } else {
      players[i].secs_till_unpenalised = static_cast<std::uint8_t>(std::clamp(std::ceil(penalty_left_[i]), 0.0, 255.0));
    }
  }
}

void GameController::enter(State s, double now) {
  const State from = state();
  if (from == s) return;
  changes_.push_back({now, from, s});
  msg_.state = static_cast<std::uint8_t>(s);
  state_since_ = now;
  msg_.set_play = static_cast<std::uint8_t>(SetPlay::None);  // a kick-off is sent as set play none
  if (s == State::Ready) {
    msg_.kicking_team = we_kick_next_ ? config_.our_team : config_.their_team;
    msg_.secondary_time = whole_seconds(config_.ready_s);
  } else if (s == State::Playing) {
    msg_.secondary_time = whole_seconds(config_.kickoff_hold_s);
  } else {
    msg_.secondary_time = 0;
  }
  if (s == State::Finished) msg_.kicking_team = kNoTeam;
  next_send_ = now;  // the robots hear of it at once
}

void GameController::goal(bool ours, double now) {
  if (state() != State::Playing) return;
  auto& team = msg_.teams[ours ? 0 : 1];
  team.score = static_cast<std::uint8_t>(team.score + 1);
  we_kick_next_ = !ours;  // the team that conceded kicks off
  enter(State::Ready, now);
}

void GameController::penalise(std::uint8_t player, Penalty p, double secs, double now) {
  if (player < 1 || player > kMaxPlayers || p == Penalty::None) return;
  const std::size_t i = player - 1u;
  auto& info = msg_.teams[0].players[i];
  info.penalty = static_cast<std::uint8_t>(p);
  penalty_left_[i] = secs;
  info.secs_till_unpenalised = static_cast<std::uint8_t>(std::clamp(std::ceil(secs), 0.0, 255.0));
  next_send_ = now;
}

void GameController::unpenalise(std::uint8_t player) {
  if (player < 1 || player > kMaxPlayers) return;
  auto& info = msg_.teams[0].players[player - 1u];
  if (info.penalty != 0) unpenalised_.push_back(player);  // the referee puts it back on the field
  info = RobotInfo{};
  penalty_left_[player - 1u] = 0;
  next_send_ = std::min(next_send_, now_);
}

bool GameController::penalised(std::uint8_t player) const {
  return player >= 1 && player <= kMaxPlayers && msg_.teams[0].players[player - 1u].penalty != 0;
}

void GameController::next_state(double now) {
  switch (state()) {
    case State::Initial: enter(State::Ready, now); break;
    case State::Ready: enter(State::Set, now); break;
    case State::Set: enter(State::Playing, now); break;
    case State::Playing: enter(State::Finished, now); break;
    case State::Finished:
    case State::Standby: break;
  }
}

void GameController::set_state(State s, double now) { enter(s, now); }

void GameController::send() {
  next_send_ = now_ + config_.send_every_s;
  if (silent_) return;
  msg_.packet_number = static_cast<std::uint8_t>(msg_.packet_number + 1);
  const ControlBytes bytes = write_control(msg_);
  if (socket_.send_to(bytes, config_.robots)) sent_++;
}

void GameController::receive(double now) {
  std::array<std::uint8_t, 256> buffer{};
  while (const auto d = socket_.receive(buffer)) {
    if (d->size > buffer.size()) {
      return_counts_.count(Rejection::WrongSize);
      continue;
    }
    ReceiveCounts counts;
    auto m = accept_return(std::span(buffer.data(), d->size), counts);
    if (m && m->team_number != config_.our_team && m->team_number != config_.their_team) {
      counts = {};
      counts.count(Rejection::OtherTeams);
      m.reset();
    }
    return_counts_ += counts;
    if (m) returns_.push_back({now, *m});
  }
}

std::vector<StateChange> GameController::take_state_changes() { return std::exchange(changes_, {}); }
std::vector<std::uint8_t> GameController::take_unpenalised() { return std::exchange(unpenalised_, {}); }

}  // namespace activa::gamecontroller
