// Which side a fixed movement can get the robot up from (documented in motions/README.md):
// the arms must push against the floor on that side (both ShoulderPitch joints reach the
// side's push angle) and the sequence must end with the legs' pitch joints in the standing
// posture (within a tolerance).
#pragma once

#include "platform/robot_config.hpp"
#include "platform/robot.hpp"

namespace activa::platform::sim {

struct GetUpSides {
  bool front = false;  // lying face down
  bool back = false;   // lying on the back
};

GetUpSides getup_sides(const JointSequence& seq, const RobotConfig& cfg);

}  // namespace activa::platform::sim
