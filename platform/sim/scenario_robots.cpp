#include "platform/sim/scenario_robots.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "engine/files/yaml_reader.hpp"

namespace activa::platform {
namespace {

std::string resolve(const std::string& file, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

bool good_name(const std::string& n) {
  return !n.empty() && n.size() <= 40 &&
         std::all_of(n.begin(), n.end(), [](char c) {
           return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
         });
}

}  // namespace

void read_scenario_robots(YamlReader& r, const YAML::Node& list, const std::string& file,
                          std::vector<ScenarioRobot>& out) {
  if (!list.IsSequence() || list.size() == 0) {
    r.error(list, "robots must be a non-empty list like [{name: red-forward, team: red, x: -1, y: 0}]");
    return;
  }
  std::set<std::string> names;
  for (const YAML::Node& e : list) {
    if (!e.IsMap()) {
      r.error(e, "a robot must be a map like {name: red-forward, team: red, role: forward, x: -1, y: 0}");
      continue;
    }
    r.check_keys(e, {"name", "team", "role", "x", "y", "theta", "head_yaw", "head_pitch", "behaviors", "root", "manager"},
                 "a robot");
    ScenarioRobot b;
    b.line = r.mark(e).line;
    b.name = r.string(e, "name");
    if (e["name"] && !good_name(b.name))
      r.error(e["name"], "a robot's name must be 1-40 letters, digits, '-' or '_' (it names its log folder), found '" +
                             b.name + "'");
    else if (e["name"] && !names.insert(b.name).second)
      r.error(e["name"], "a second robot named '" + b.name + "'");
    const std::string team = r.string(e, "team");
    if (e["team"] && team != "red" && team != "blue") r.error(e["team"], "team must be red or blue, found '" + team + "'");
    b.team = team == "blue" ? sim::Team::Blue : sim::Team::Red;
    b.role = r.string(e, "role", "forward");
    if (b.role != "forward" && b.role != "keeper")
      r.error(e["role"], "role must be forward or keeper, found '" + b.role + "'");
    b.pose = Eigen::Vector3d(r.number(e, "x", 0.0), r.number(e, "y", 0.0), r.number(e, "theta", 0.0));
    b.head_yaw = r.number(e, "head_yaw", 0.0);
    b.head_pitch = r.number(e, "head_pitch", 0.0);
    if (const YAML::Node bs = e["behaviors"]) {
      if (!bs.IsSequence()) r.error(bs, "behaviors must be a list of folders or files");
      for (std::size_t i = 0; bs.IsSequence() && i < bs.size(); ++i) {
        if (!bs[i].IsScalar() || bs[i].Scalar().empty())
          r.error(bs[i], "a behaviours entry must be a folder or file name");
        else
          b.behaviors.push_back(resolve(file, bs[i].Scalar()));
      }
    }
    b.root = r.string(e, "root", b.role == "keeper" ? "Keeper" : "Game");
    if (b.root.empty()) r.error(e["root"], "root must name a component");
    b.manager = r.string(e, "manager", "");
    out.push_back(std::move(b));
  }
}

}  // namespace activa::platform
