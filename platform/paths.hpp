// Where the shipped configs and movement files are (absolute paths, found from any working
// directory).
#pragma once

#include <string>

namespace activa::platform {

std::string platform_dir();
std::string motions_dir();
std::string default_robot_config_path();  // config/nao_v32.yaml
std::string default_field_config_path();  // config/field_spl2009.yaml
std::string default_sim_params_path();    // config/sim_default.yaml

}  // namespace activa::platform
