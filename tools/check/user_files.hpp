// `activa check`: every kind of file a user writes, checked exactly as the engine, the simulator
// and Perception read it -- behaviour files (as one set: cycles across files), movement files
// (against the default robot's joints), scenarios (and the configs they name), calibrations,
// annotation files, robot, field, sim and player configs, camera settings. Folders are searched recursively.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/files/diagnostic.hpp"

namespace activa::tools {

enum class FileKind { Auto, Behavior, BehaviorTest, Movement, Scenario, Calibration, Annotations, RobotConfig, FieldConfig, SimConfig, PlayerConfig, CameraSettings };

// "auto", "behavior", "movement", "scenario", "calibration", "annotations", "robot", "field", "sim", "player", "camera-settings".
std::optional<FileKind> parse_file_kind(std::string_view name);
const std::vector<std::string>& file_kind_names();

// Auto: `.mov` is a movement file; a YAML file is known by its top-level keys.
FileKind kind_of(const std::string& path, const std::string& text);

struct CheckReport {
  Diagnostics diagnostics;  // sorted; a path that names nothing and "no files" are errors too
  std::size_t files = 0;    // files read and checked
};

// `paths`: files (any name) and folders (every *.yaml, *.yml and *.mov inside, recursively,
// hidden ones skipped). A folder without any such file is an error, so is a path that names
// nothing: checking no file at all never passes.
CheckReport check_user_files(const std::vector<std::string>& paths, FileKind kind = FileKind::Auto);

}  // namespace activa::tools
