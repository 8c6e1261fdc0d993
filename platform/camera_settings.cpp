#include "platform/camera_settings.hpp"

namespace activa::platform {

const std::array<CameraSettingRange, 7>& camera_setting_ranges() {
  static const std::array<CameraSettingRange, 7> r = {{
      {"brightness", 0, 255, 55, &CameraSettings::brightness, "luminance offset (55 adds nothing)"},
      {"contrast", 16, 64, 32, &CameraSettings::contrast, "slope around mid-grey in 32nds (32: 1)"},
      {"saturation", 0, 255, 128, &CameraSettings::saturation, "chroma scale in 128ths (0: grey)"},
      {"hue", -180, 180, 0, &CameraSettings::hue, "degrees the chroma is turned by"},
      {"exposure", 1, 2500, 100, &CameraSettings::exposure, "tenths of a millisecond"},
      {"gain", 32, 255, 32, &CameraSettings::gain, "analogue gain in 32nds (32: 1x)"},
      {"white_balance", 2700, 6500, 5000, &CameraSettings::white_balance, "Kelvin the light is taken to be"},
  }};
  return r;
}

bool CameraSettings::*camera_switch(std::string_view key) {
  if (key == "auto_exposure") return &CameraSettings::auto_exposure;
  if (key == "auto_white_balance") return &CameraSettings::auto_white_balance;
  return nullptr;
}

const CameraSettingRange* camera_setting_range(std::string_view key) {
  for (const auto& r : camera_setting_ranges())
    if (key == r.key) return &r;
  return nullptr;
}

std::string check_camera_settings(const CameraSettings& s) {
  for (const auto& r : camera_setting_ranges()) {
    const int v = s.*r.field;
    if (v < r.min || v > r.max)
      return std::string(r.key) + " " + std::to_string(v) + " is out of range [" + std::to_string(r.min) + ", " +
             std::to_string(r.max) + "]";
  }
  return {};
}

}  // namespace activa::platform
