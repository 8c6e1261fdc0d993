#include "tools/runner/team_network.hpp"

#include <algorithm>
#include <cstdio>

namespace activa::tools {

namespace gc = gamecontroller;
using platform::sim::Team;

namespace {
constexpr std::uint32_t kLoopback = 0x7f000001;
constexpr std::uint32_t kLoopbackBroadcast = 0x7fffffff;  // 127.255.255.255
std::size_t team_index(Team t) { return t == Team::Red ? 0 : 1; }
}  // namespace

std::string TeamNetwork::open(const std::vector<Team>& teams) {
  teams_ = teams;
  sent_before_.assign(2, 0);
  std::uint16_t port[2] = {0, 0};
  int players[2] = {0, 0};
  for (Team t : teams) ++players[team_index(t)];
  int numbered[2] = {0, 0};
  for (Team t : teams) {
    const std::size_t k = team_index(t);
    if (port[k] == 0) {  // a port the system picks, then every teammate binds it too
      gc::UdpSocket probe;
      if (std::string err = probe.open({kLoopback, 0}); !err.empty()) return "team messages: " + err;
      port[k] = probe.local().port;
    }
    gc::TeamLinkConfig c;
    c.team_number = static_cast<std::uint8_t>(k + 1);
    c.player_number = static_cast<std::uint8_t>(++numbered[k]);
    c.listen = {0, port[k]};  // every address: broadcasts reach only sockets bound so
    c.broadcast = kLoopbackBroadcast;
    c.team_players = players[k];
    c.stepped = true;
    links_.push_back(std::make_unique<gc::TeamLink>(c));
    if (std::string err = links_.back()->open(); !err.empty()) return "team messages: " + err;
  }
  return {};
}

void TeamNetwork::after_cycle(double now) {
  std::uint64_t sent[2] = {0, 0};
  for (std::size_t i = 0; i < links_.size(); ++i) sent[team_index(teams_[i])] += links_[i]->view().sent;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const std::size_t k = team_index(teams_[i]);
    // Loopback delivers at once or, on a loaded machine, a moment later: wait for what was sent.
    links_[i]->await(links_[i]->datagrams() + (sent[k] - sent_before_[k]), now, 1.0);
  }
  for (std::size_t k = 0; k < 2; ++k) sent_before_[k] = sent[k];
}

std::string TeamNetwork::summary(std::size_t robot) const {
  const gc::TeamView& v = links_[robot]->view();
  char buf[200];
  std::snprintf(buf, sizeof buf, "team messages: %llu sent, %llu read from teammates, %llu dropped\n",
                static_cast<unsigned long long>(v.sent), static_cast<unsigned long long>(v.counts.accepted - v.echoes),
                static_cast<unsigned long long>(v.counts.ignored()));
  return buf;
}

}  // namespace activa::tools
