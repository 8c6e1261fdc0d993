// A movement file's text as FixMove's library and the Manager's routes keep it: the parsed
// sequence shared and immutable (a play in progress keeps its own while a newer version loads)
// and the parser's diagnostics (file:line:col).
#pragma once

#include <memory>
#include <string>

#include "engine/files/diagnostic.hpp"
#include "platform/robot.hpp"
#include "platform/robot_config.hpp"

namespace activa::platform {

struct MovementRead {
  std::shared_ptr<const JointSequence> sequence;  // null when the text has errors
  Diagnostics diagnostics;                        // named `file`, 1-based line and column
  bool ok() const { return sequence != nullptr; }
};

MovementRead read_movement(const std::string& text, const std::string& file, const JointTable& joints);
MovementRead read_movement(const std::string& text, const std::string& file, const Robot& robot);

}  // namespace activa::platform
