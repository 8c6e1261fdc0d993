// The paper's movement file (section 5.2.3), as text:
//   line 1: the movement's name
//   line 2: the joint names, separated by blanks
//   then one line of angles per joint (degrees), in the order of line 2,
//   then one line of times per joint (seconds from the start, strictly increasing, > 0).
// Blank lines and lines starting with '#' are skipped (they still count for line numbers).
// Each error is "file:line:col: error: message" with 1-based line and column. Numbers are
// decimal and finite, as in the YAML files (0x10 is not 16 degrees).
#pragma once

#include <functional>
#include <string>

#include "engine/files/result.hpp"
#include "platform/robot_config.hpp"
#include "platform/robot.hpp"

namespace activa::platform {

// Looks up a joint's range; returns false if the robot has no such joint.
using JointLookup = std::function<bool(const std::string& joint, JointRange& range)>;

Result<JointSequence> parse_movement(const std::string& text, const std::string& filename, const JointLookup& joints);
Result<JointSequence> parse_movement(const std::string& text, const std::string& filename, const JointTable& joints);
Result<JointSequence> parse_movement(const std::string& text, const std::string& filename, const Robot& robot);

// Reads the file through the door (user_file.hpp), then parses it.
Result<JointSequence> load_movement(const std::string& path, const JointTable& joints);
Result<JointSequence> load_movement(const std::string& path, const Robot& robot);

// Writes the sequence back in the same format (degrees), e.g. to generate files.
std::string format_movement(const JointSequence& seq);

}  // namespace activa::platform
