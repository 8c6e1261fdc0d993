// The one place outside platform/movement_file.* that knows how the movement parser reports
// (MovementParse: a sequence or "file:line:col: error: ..." strings). Everything else -- FixMove's
// library, the Manager's movement routes -- gets the result as a sequence and Diagnostics, so a
// change of the parser's result type is a change here only.
#pragma once

#include <memory>
#include <string>

#include "engine/files/diagnostic.hpp"
#include "platform/config.hpp"
#include "platform/robot.hpp"

namespace activa::platform {

struct MovementRead {
  std::shared_ptr<const JointSequence> sequence;  // null when the text has errors
  Diagnostics diagnostics;                        // named `file`, 1-based line and column
  bool ok() const { return sequence != nullptr; }
};

MovementRead read_movement(const std::string& text, const std::string& file, const JointTable& joints);
MovementRead read_movement(const std::string& text, const std::string& file, const Robot& robot);

}  // namespace activa::platform
