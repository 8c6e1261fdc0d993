// Camera settings (paper Fig. 27: "camera values (brightness, contrast, ...)"): what a person
// turns on the robot's camera so that the colours stay where the calibration put them when the
// light changes. Per camera (top, bottom), in the units and ranges of the Nao's MT9M114 as
// NAOqi's ALVideoDevice takes them (kCameraBrightnessID ... kCameraWhiteBalanceID):
//
//   key                 range        default  meaning
//   brightness          0 .. 255      55      luminance offset (the default adds nothing)
//   contrast            16 .. 64      32      slope around mid-grey: 16 is 0.5, 32 is 1, 64 is 2
//   saturation          0 .. 255     128      chroma scale: 0 grey, 128 as is, 255 about 2x
//   hue                 -180 .. 180    0      degrees the chroma (U, V) is turned by
//   exposure            1 .. 2500    100      tenths of a millisecond (100: 10 ms)
//   gain                32 .. 255     32      analogue gain in 32nds (32: 1x, 255: ~8x)
//   white_balance       2700 .. 6500 5000     Kelvin the camera assumes the light to be
//   auto_exposure       true/false   false    exposure follows the image's mean luminance
//   auto_white_balance  true/false   false    white balance follows the light
//
// The defaults are a neutral camera: the simulator's image is then exactly what it renders (the
// Nao itself starts with auto exposure and auto white balance on). On the real camera hue is
// disabled and brightness is the auto exposure's target; the simulator's renderer gives each a
// visible effect of its own (platform/sim/camera_effect.hpp).
//
// The camera settings file: platform/camera_settings_file.hpp.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace activa::platform {

struct CameraSettings {
  int brightness = 55;
  int contrast = 32;
  int saturation = 128;
  int hue = 0;
  int exposure = 100;
  int gain = 32;
  int white_balance = 5000;
  bool auto_exposure = false;
  bool auto_white_balance = false;

  bool operator==(const CameraSettings&) const = default;
};

// One whole-number setting: its key, its range, its default and what it is.
struct CameraSettingRange {
  const char* key;
  int min, max, fallback;
  int CameraSettings::*field;
  const char* meaning;
};
const std::array<CameraSettingRange, 7>& camera_setting_ranges();
// The two switches' keys, in file order.
inline constexpr std::array<const char*, 2> kCameraSwitches = {"auto_exposure", "auto_white_balance"};
bool CameraSettings::*camera_switch(std::string_view key);  // nullptr if not a switch
const CameraSettingRange* camera_setting_range(std::string_view key);  // nullptr if not a number

// Empty if every value is in its range, else why not ("exposure 3000 is out of range [1, 2500]").
std::string check_camera_settings(const CameraSettings& s);

}  // namespace activa::platform
