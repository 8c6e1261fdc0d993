// The camera settings file the robot loads at start (`activa sim --camera-settings FILE`, or a
// scenario's camera_settings:), checked by `activa check`. One map per camera, every key optional
// (its default when left out; keys, units and ranges in platform/camera_settings.hpp):
//
//   top: {exposure: 60, gain: 40, auto_white_balance: true}
//   bottom: {brightness: 70}
#pragma once

#include <array>
#include <string>

#include "engine/files/result.hpp"
#include "platform/camera_settings.hpp"
#include "platform/robot.hpp"

namespace activa::platform {

inline const char* camera_name(CameraId id) { return id == CameraId::Top ? "top" : "bottom"; }

// Both cameras' settings, indexed by CameraId.
struct CameraSettingsFile {
  std::array<CameraSettings, 2> cameras;
  CameraSettings& operator[](CameraId id) { return cameras[static_cast<int>(id)]; }
  const CameraSettings& operator[](CameraId id) const { return cameras[static_cast<int>(id)]; }
};

// Errors at file:line:col: not a map, unknown keys (a typo must not silently keep a default),
// not a whole number, out of range, not true/false.
Result<CameraSettingsFile> parse_camera_settings(const std::string& text, const std::string& file);
Result<CameraSettingsFile> load_camera_settings(const std::string& path);
// The file parse_camera_settings reads back to the same settings, every key written.
std::string camera_settings_yaml(const CameraSettingsFile& f);

}  // namespace activa::platform
