#include "platform/gamecontroller/player_config.hpp"

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "platform/paths.hpp"

namespace activa::gamecontroller {

std::string default_player_config_path() { return platform::platform_dir() + "/config/player.yaml"; }

Result<LinkConfig> parse_player_config(const std::string& text, const std::string& file) {
  YamlReader r(file);
  const YAML::Node root = r.parse_map(text, "a player config must be a map (player_number, team_number, gamecontroller)");
  if (!root) return r.result(LinkConfig{});
  r.check_keys(root, {"player_number", "team_number", "gamecontroller"});
  LinkConfig c;
  const int player = r.integer(root, "player_number", 1);
  if (player < 1 || player > kMaxPlayers) r.error(root["player_number"], "player_number must be 1..20");
  if (!root["team_number"]) r.error(root, "missing key 'team_number'", "key.missing");
  const int team = r.integer(root, "team_number", 0);
  if (root["team_number"] && (team < 1 || team > 254)) r.error(root["team_number"], "team_number must be 1..254");
  c.player_number = static_cast<std::uint8_t>(player);
  c.team_number = static_cast<std::uint8_t>(team);
  if (root["gamecontroller"]) {
    const YAML::Node g = r.map(root, "gamecontroller");
    r.check_keys(g, {"address", "port", "return_port"}, "gamecontroller");
    const std::string address = r.string(g, "address", "0.0.0.0");
    if (const auto a = parse_ipv4(address))
      c.listen.address = *a;
    else
      r.error(g["address"], "address must be a dotted IPv4 address such as 0.0.0.0, found '" + address + "'");
    for (const auto& [key, port] : {std::pair{"port", &c.listen.port}, std::pair{"return_port", &c.return_port}}) {
      const int p = r.integer(g, key, *port);
      if (p < 0 || p > 65535) r.error(g[key], std::string(key) + " must be 0..65535");
      *port = static_cast<std::uint16_t>(p);
    }
  }
  return r.result(std::move(c));
}

Result<LinkConfig> load_player_config(const std::string& path) {
  return load_user_file(path, parse_player_config, "cannot open player config");
}

}  // namespace activa::gamecontroller
