// What a host tells the Perception component: which colour calibration and which field.
// Provided as an engine service; without one, the simulator's calibration and the default
// field are used.
#pragma once

#include <string>

namespace activa::perception {

struct PerceptionSettings {
  std::string calibration;  // a calibration YAML (primitives/vision/calibration/*.yaml)
  std::string field;        // a field YAML (platform/config/field_*.yaml)
  // The robot attacks the field's -x goal (the blue team among several simulated robots): its
  // field frame is turned round, +x towards the goal it attacks, so its goal-based pose is too.
  bool attacks_minus_x = false;
};

std::string default_calibration_path();

}  // namespace activa::perception
