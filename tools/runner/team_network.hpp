// The team messages of a match (several robots in one simulated world): one TeamLink per robot,
// every robot of a team bound to that team's port, broadcasting on loopback (127.255.255.255).
// The port is one the system picks, not 10000 + team number, so that parallel runs and tests
// never hear each other. The links are stepped: after every cycle each robot reads what its team
// sent in it (platform/gamecontroller/team_link.hpp), so a run is the same on any machine load.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "platform/gamecontroller/team_link.hpp"
#include "platform/sim/world.hpp"

namespace activa::tools {

class TeamNetwork {
 public:
  // `teams[i]`: robot i's team. Team numbers are 1 (red) and 2 (blue), player numbers the robot's
  // place among its team's in the list, from 1. Empty on success, else what went wrong.
  std::string open(const std::vector<platform::sim::Team>& teams);
  gamecontroller::TeamLink& link(std::size_t robot) { return *links_[robot]; }
  // After every robot's cycle: each link reads what its team sent in it.
  void after_cycle(double now);
  // "team messages: N sent, M read" for robot i's summary.
  std::string summary(std::size_t robot) const;

 private:
  std::vector<std::unique_ptr<gamecontroller::TeamLink>> links_;
  std::vector<platform::sim::Team> teams_;
  std::vector<std::uint64_t> sent_before_;  // per team (index 0 red, 1 blue)
};

}  // namespace activa::tools
