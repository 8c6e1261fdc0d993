// The paper's movement file (section 5.2.3), as text:
//   line 1: the movement's name
//   line 2: the joint names, separated by blanks
//   then one line of angles per joint (degrees), in the order of line 2,
//   then one line of times per joint (seconds from the start, strictly increasing, > 0).
// Blank lines and lines starting with '#' are skipped (they still count for line numbers).
// Each error is "file:line:col: error: message" with 1-based line and column.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "platform/config.hpp"
#include "platform/robot.hpp"

namespace activa::platform {

struct MovementParse {
  std::optional<JointSequence> sequence;
  std::vector<std::string> errors;
  bool ok() const { return sequence.has_value(); }
};

// Looks up a joint's range; returns false if the robot has no such joint.
using JointLookup = std::function<bool(const std::string& joint, JointRange& range)>;

MovementParse parse_movement(const std::string& text, const std::string& filename, const JointLookup& joints);
MovementParse parse_movement(const std::string& text, const std::string& filename, const JointTable& joints);
MovementParse parse_movement(const std::string& text, const std::string& filename, const Robot& robot);

// Reads the file, then parses it; an unreadable file is one error at 1:1.
MovementParse load_movement(const std::string& path, const JointTable& joints);
MovementParse load_movement(const std::string& path, const Robot& robot);

// Writes the sequence back in the same format (degrees), e.g. to generate files.
std::string format_movement(const JointSequence& seq);

}  // namespace activa::platform
