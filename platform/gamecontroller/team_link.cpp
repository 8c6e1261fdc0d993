#include "platform/gamecontroller/team_link.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace activa::gamecontroller {

double send_interval(int budget_left, double seconds_left, int players, double min_interval) {
  if (budget_left <= 0) return std::numeric_limits<double>::infinity();
  return std::max(min_interval, std::max(players, 1) * std::max(seconds_left, 0.0) / budget_left);
}

TeamLink::TeamLink(TeamLinkConfig config) : config_(config) {}

std::string TeamLink::open() {
  Endpoint at = config_.listen;
  if (at.port == 0) at.port = team_port(config_.team_number);
  return socket_.open(at);
}

void TeamLink::poll(double now) {
  if (!config_.stepped) receive(now);
  send_if_due(now);
}

void TeamLink::receive(double now) {
  if (!socket_.is_open()) return;
  std::array<std::uint8_t, kTeamMessageLimit + 1> buffer{};  // one more: an oversize one is told apart
  while (const auto d = socket_.receive(buffer)) {
    if (d->size > kTeamMessageLimit) {
      view_.counts.count(Rejection::WrongSize);
      continue;
    }
    const auto m = accept_team_message(std::span(buffer.data(), d->size), config_.team_number, view_.counts);
    if (!m) continue;
    if (m->player_number == config_.player_number) {
      ++view_.echoes;
      continue;
    }
    view_.mates[m->player_number - 1u] = Teammate{*m, now};
    ++team_messages_;
  }
}

void TeamLink::send_if_due(double now) {
  if (!socket_.is_open() || now < next_send_) return;
  const bool told = report_.budget_left >= 0 && report_.seconds_left >= 0;
  const int left = told ? report_.budget_left
                        : kGameMessageBudget - static_cast<int>(std::min<std::uint64_t>(team_messages_, kGameMessageBudget));
  const double interval = send_interval(left, told ? report_.seconds_left : kGameSeconds - now, config_.team_players,
                                        config_.min_interval_s);
  if (!std::isfinite(interval)) {  // sending with none left breaks the rules: wait for news
    ++view_.withheld;
    next_send_ = now + config_.min_interval_s;
    return;
  }
  TeamMessage m = report_.message;
  m.team_number = config_.team_number;
  m.player_number = config_.player_number;
  m.sequence = sequence_;
  const TeamMessageBytes bytes = write_team_message(m);
  if (socket_.send_to(bytes, {config_.broadcast, socket_.local().port})) {
    ++sequence_;
    ++view_.sent;
    ++team_messages_;
  }
  next_send_ = now + interval;
}

int TeamLink::mates_heard(double now) const {
  return static_cast<int>(std::count_if(view_.mates.begin(), view_.mates.end(), [&](const auto& t) {
    return t && now - t->heard_at <= config_.forget_after_s;
  }));
}

bool TeamLink::await(std::uint64_t total, double now, double timeout_s) {
  receive(now);
  while (datagrams() < total) {
    if (!socket_.wait(timeout_s)) return false;
    receive(now);
  }
  return true;
}

}  // namespace activa::gamecontroller
