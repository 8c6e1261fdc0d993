// What the camera settings do to the simulator's image, so that a colour calibration made under
// one exposure can be seen to fail under another, as on the robot. Applied to the rendered YUYV
// frame, per pixel (each Y with its pair's U, V), in the order a camera does it:
//
//  1. sensor: the light in RGB (BT.601 full range) times exposure/100 x gain/32 x the white
//     balance gains, clipped at 255 (a full pixel), and back to YUV. The white balance gains are
//     R x sqrt(T/5000), B x sqrt(5000/T): the simulated light is 5000 K, so a camera that assumes
//     a warmer light (T < 5000) makes the image bluer, a colder one (T > 5000) redder.
//  2. processing: chroma turned by hue degrees and scaled by saturation/128, luminance
//     stretched around mid-grey (128) by contrast/32 and offset by brightness - 55; clipped to
//     [0, 255].
//
// auto_exposure replaces exposure x gain by a factor pulled, frame by frame, towards the one that
// makes the mean luminance after step 1 kAutoExposureTarget (halfway on the log scale each
// frame, within what the exposure range allows at that gain). auto_white_balance pulls the
// assumed temperature halfway to the light's each frame. Both depend on the frames alone, so
// a run stays deterministic; a change of other settings leaves an automatic where it has got to.
//
// The default settings change nothing (no pass over the image at all).
#pragma once

#include "platform/camera_settings.hpp"
#include "platform/robot.hpp"

namespace activa::platform::sim {

class CameraEffect {
 public:
  static constexpr double kLightKelvin = 5000.0;
  static constexpr double kAutoExposureTarget = 110.0;

  void set(const CameraSettings& s);
  const CameraSettings& settings() const { return s_; }
  // The sensor factor (exposure x gain) and white balance in use: the settings' own, or where
  // the automatics have brought them.
  double exposure_factor() const { return k_; }
  double white_balance() const { return wb_; }

  void apply(Frame& f);

 private:
  bool neutral() const;
  CameraSettings s_;
  double k_ = 1.0;
  double wb_ = kLightKelvin;
};

}  // namespace activa::platform::sim
