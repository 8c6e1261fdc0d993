// What a host tells the Perception component: which colour calibration and which field.
// Provided as an engine service; without one, the simulator's calibration and the default
// field are used.
#pragma once

#include <string>

namespace activa::perception {

struct PerceptionSettings {
  std::string calibration;  // a calibration YAML (primitives/vision/calibration/*.yaml)
  std::string field;        // a field YAML (platform/config/field_*.yaml)
};

std::string default_calibration_path();

}  // namespace activa::perception
