#include "tools/check/user_files.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "engine/language/behavior_check.hpp"
#include "engine/language/behavior_test.hpp"
#include "engine/language/catalogue.hpp"
#include "platform/camera_settings_file.hpp"
#include "platform/field_config.hpp"
#include "platform/gamecontroller/player_config.hpp"
#include "platform/movement_file.hpp"
#include "platform/paths.hpp"
#include "platform/robot_config.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/sim_params.hpp"
#include "primitives/vision/calibrate.hpp"
#include "primitives/vision/calibration.hpp"

namespace activa::tools {
namespace fs = std::filesystem;

namespace {

const std::vector<std::pair<std::string, FileKind>>& kinds() {
  static const std::vector<std::pair<std::string, FileKind>> k = {
      {"auto", FileKind::Auto},
      {"behavior", FileKind::Behavior},
      {"behavior-test", FileKind::BehaviorTest},
      {"movement", FileKind::Movement},
      {"scenario", FileKind::Scenario},
      {"calibration", FileKind::Calibration},
      {"annotations", FileKind::Annotations},
      {"robot", FileKind::RobotConfig},
      {"field", FileKind::FieldConfig},
      {"sim", FileKind::SimConfig},
      {"player", FileKind::PlayerConfig},
      {"camera-settings", FileKind::CameraSettings}};
  return k;
}

bool hidden(const fs::path& p) { return !p.filename().empty() && p.filename().string()[0] == '.'; }

bool checked_extension(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".yaml" || e == ".yml" || e == ".mov";
}

// Files under `dir`, sorted; hidden files and folders skipped.
std::vector<std::string> files_under(const std::string& dir, Diagnostics& d) {
  std::vector<std::string> out;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    if (hidden(it->path())) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec) && checked_extension(it->path())) out.push_back(it->path().string());
  }
  if (ec) d.push_back(error_at({dir, 0, 0}, "cannot read the folder: " + ec.message(), "file.open"));
  std::sort(out.begin(), out.end());
  return out;
}

// The scenario's own findings, then those of the configs it names (unreadable, invalid).
Diagnostics check_scenario(const std::string& text, const std::string& path) {
  auto sc = platform::parse_scenario(text, path);
  if (!sc) return std::move(sc.diagnostics);
  auto setup = platform::load_sim_setup(sc.value->robot_config, sc.value->field_config, sc.value->sim_config);
  Diagnostics d = std::move(sc.diagnostics);
  d.insert(d.end(), setup.diagnostics.begin(), setup.diagnostics.end());
  if (!sc.value->camera_settings.empty()) {
    const auto cams = platform::load_camera_settings(sc.value->camera_settings);
    d.insert(d.end(), cams.diagnostics.begin(), cams.diagnostics.end());
  }
  return d;
}

Diagnostics check_movement(const std::string& text, const std::string& path) {
  static const auto robot = platform::load_robot_config(platform::default_robot_config_path());
  if (!robot) return robot.diagnostics;
  return platform::parse_movement(text, path, robot.value->joints).diagnostics;
}

}  // namespace

std::optional<FileKind> parse_file_kind(std::string_view name) {
  for (const auto& [n, k] : kinds())
    if (n == name) return k;
  return std::nullopt;
}

const std::vector<std::string>& file_kind_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& [n, k] : kinds()) v.push_back(n);
    return v;
  }();
  return names;
}

FileKind kind_of(const std::string& path, const std::string& text) {
  if (fs::path(path).extension() == ".mov") return FileKind::Movement;
  if (is_behavior_test_file(path)) return FileKind::BehaviorTest;
  const Result<YAML::Node> doc = parse_yaml(text, path);
  if (!doc.value || !doc.value->IsMap()) return FileKind::Auto;
  const YAML::Node& root = *doc.value;
  auto any = [&](std::initializer_list<const char*> keys) {
    return std::any_of(keys.begin(), keys.end(), [&](const char* k) { return static_cast<bool>(root[k]); });
  };
  if (any({"component", "states", "initial"})) return FileKind::Behavior;
  if (any({"cases"})) return FileKind::BehaviorTest;
  if (any({"regions"})) return FileKind::Annotations;
  if (any({"classes", "detector"})) return FileKind::Calibration;
  if (any({"body", "cameras", "joints", "standing_posture"})) return FileKind::RobotConfig;
  if (any({"goal", "goals", "centre_circle_radius", "penalty_area"})) return FileKind::FieldConfig;
  if (any({"physics_dt", "colours", "image"})) return FileKind::SimConfig;
  if (any({"player_number", "team_number", "gamecontroller"})) return FileKind::PlayerConfig;
  if (any({"top", "bottom"})) return FileKind::CameraSettings;
  if (any({"events", "robot", "ball", "duration", "seed", "robot_config", "field_config", "sim_config", "camera_settings", "game"}))
    return FileKind::Scenario;
  return FileKind::Auto;
}

CheckReport check_user_files(const std::vector<std::string>& paths, FileKind kind) {
  CheckReport report;
  Diagnostics& d = report.diagnostics;
  std::vector<std::string> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      auto under = files_under(p, d);
      if (under.empty())
        d.push_back(error_at({p, 0, 0}, "no .yaml, .yml or .mov files in this folder (or its subfolders)", "check.empty"));
      files.insert(files.end(), under.begin(), under.end());
    } else if (fs::exists(p, ec) || fs::is_symlink(p, ec)) {
      files.push_back(p);
    } else {
      d.push_back(error_at({p, 0, 0}, "no such file or folder", "file.open"));
    }
  }
  std::vector<SourceFile> behaviours;  // checked as one set, below
  for (const auto& f : files) {
    auto text = read_user_file(f, "cannot read the file");
    if (!text) {
      d.insert(d.end(), text.diagnostics.begin(), text.diagnostics.end());
      continue;
    }
    ++report.files;
    const std::string& t = *text.value;
    const FileKind k = kind == FileKind::Auto ? kind_of(f, t) : kind;
    Diagnostics found;
    switch (k) {
      case FileKind::Auto: {
        // Not a kind we know: the YAML layer's findings if there are any, else say so.
        found = parse_yaml(t, f).diagnostics;
        if (!has_errors(found))
          found.push_back(error_at({f, 1, 1}, "cannot tell what kind of file this is from its top-level keys (use --kind)",
                                   "check.kind"));
        break;
      }
      case FileKind::Behavior: behaviours.push_back({f, t}); break;
      case FileKind::BehaviorTest: found = check_behavior_test(t, f, Catalogue::registered(), false).diagnostics; break;
      case FileKind::Movement: found = check_movement(t, f); break;
      case FileKind::Scenario: found = check_scenario(t, f); break;
      case FileKind::Calibration: found = perception::parse_calibration(t, f).diagnostics; break;
      case FileKind::Annotations: found = perception::calibrate_from_annotations(f, "").diagnostics; break;
      case FileKind::RobotConfig: found = platform::parse_robot_config(t, f).diagnostics; break;
      case FileKind::FieldConfig: found = platform::parse_field_config(t, f).diagnostics; break;
      case FileKind::SimConfig: found = platform::parse_sim_params(t, f).diagnostics; break;
      case FileKind::PlayerConfig: found = gamecontroller::parse_player_config(t, f).diagnostics; break;
      case FileKind::CameraSettings: found = platform::parse_camera_settings(t, f).diagnostics; break;
    }
    d.insert(d.end(), found.begin(), found.end());
  }
  if (!behaviours.empty()) {
    const CheckedSet set = check_behaviors(behaviours);
    d.insert(d.end(), set.diagnostics.begin(), set.diagnostics.end());
  }
  sort_diagnostics(d);
  return report;
}

}  // namespace activa::tools
