// Who the robot is in a game (player and team number) and where it hears the GameController:
// platform/config/player.yaml.
#pragma once

#include <string>

#include "engine/files/result.hpp"
#include "platform/gamecontroller/robot_link.hpp"

namespace activa::gamecontroller {

// Loaded as the link's configuration; the timing (answer every 1 s, silent after 2 s) is the
// league's and stays in LinkConfig's defaults.
Result<LinkConfig> load_player_config(const std::string& path);
Result<LinkConfig> parse_player_config(const std::string& text, const std::string& file);
std::string default_player_config_path();

}  // namespace activa::gamecontroller
