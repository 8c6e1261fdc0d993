#include "platform/paths.hpp"

namespace activa::platform {

std::string platform_dir() { return ACTIVA_PLATFORM_DIR; }
std::string motions_dir() { return ACTIVA_MOTIONS_DIR; }
std::string default_robot_config_path() { return platform_dir() + "/config/nao_v32.yaml"; }
std::string default_field_config_path() { return platform_dir() + "/config/field_spl2009.yaml"; }
std::string default_sim_params_path() { return platform_dir() + "/config/sim_default.yaml"; }

}  // namespace activa::platform
