// The game a scenario plays against the simulated GameController: its timing and scripted
// referee decisions. YAML, the `game:` section of a scenario:
//
//   game:
//     ready_s: 45            # the league's defaults; shorten them for quick tests
//     set_s: 5
//     half_s: 600            # the half's clock, which runs in playing only
//     kickoff: ours          # or theirs: who kicks off first
//     opponent_team: 2       # team number of the other team (our own comes from player.yaml)
//     events:
//       - {t: 30, penalise: {penalty: pushing, secs: 45}}   # our robot
//       - {t: 60, goal: theirs}                            # the other team scores
//       - {t: 90, state: finished}                         # the referee presses a button
#pragma once

#include <cstdint>
#include <vector>

#include "engine/files/yaml_reader.hpp"
#include "platform/gamecontroller/messages.hpp"

namespace activa::platform {

struct GameEvent {
  enum class Kind : std::uint8_t { Penalise, Goal, State };
  double t = 0;
  Kind kind = Kind::Goal;
  gamecontroller::Penalty penalty = gamecontroller::Penalty::Pushing;  // penalise
  double secs = 45;                                                    // penalise
  bool ours = false;                                                   // goal
  gamecontroller::State state = gamecontroller::State::Initial;        // state
  int line = 0;
};

struct GameScript {
  double initial_s = 2;
  double ready_s = 45;
  double set_s = 5;
  double half_s = 600;
  double kickoff_hold_s = 10;
  double penalty_s = 45;       // leaving the field (and scripted penalties without secs)
  bool we_kick_off = true;
  int opponent_team = 0;       // 0: a number other than ours
  std::vector<GameEvent> events;  // sorted by time
};

// Reads the `game:` node of a scenario; errors go to the reader.
GameScript read_game_script(YamlReader& r, const YAML::Node& node);

}  // namespace activa::platform
