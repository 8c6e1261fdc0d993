// The simulator's own parameters (time steps, image model, rendered colours), loaded from YAML
// (platform/config/sim_default.yaml), and the three configs a simulation needs.
#pragma once

#include <string>

#include "engine/files/result.hpp"
#include "platform/field_config.hpp"
#include "platform/robot_config.hpp"
#include "platform/sim/camera_realism.hpp"
#include "platform/yuv.hpp"

namespace activa::platform {

struct Colours {
  Rgb ball{}, carpet{}, line{}, yellow{}, sky_blue{}, wall{}, robot_body{}, robot_shade{}, team_red{}, team_blue{};
};

struct SimParams {
  double physics_dt = 0.005;
  double pose_sample_period = 0.5;
  double noise_sigma = 0.0;
  double gain = 1.0;
  Colours colours;
  CameraRealism realism;  // all off unless the config says (camera_realism.hpp)
};

struct SimSetup {
  RobotConfig robot;
  FieldConfig field;
  SimParams sim;
};

Result<SimParams> parse_sim_params(const std::string& text, const std::string& file);
Result<SimParams> load_sim_params(const std::string& path);
Result<SimSetup> load_sim_setup(const std::string& robot_path, const std::string& field_path, const std::string& sim_path);
Result<SimSetup> load_default_sim_setup();  // the shipped configs (paths.hpp)

}  // namespace activa::platform
