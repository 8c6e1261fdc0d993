// What makes the simulator's camera as hard as a real one (issue 18): each effect has a switch
// and its parameters in the sim config (platform/config/sim_default.yaml, `camera_realism:`),
// and a scenario can switch any of them (`camera_realism: {shading: false, people: false}`).
// All off, the renderer draws the flat-shaded field it always did.
//
//   shading      the ball lit from above (diffuse: its underside darker; a specular highlight)
//                and its shadow on the carpet
//   vignetting   light falling off towards the image corners (lens and sensor, cos^4-like)
//   motion_blur  the image smeared by the camera's turn during the exposure
//   drift        exposure and white balance wandering slowly over a run (seeded)
//   nets         goal nets (a mesh of strands) in front of the wall
//   robots       other robots drawn as white Naos (legs, torso, head) with a team-coloured band
//   people       legs and clothes of people standing or walking outside the carpet (seeded)
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "engine/files/yaml_reader.hpp"
#include "platform/yuv.hpp"

namespace activa::platform {

enum class Realism : int { Shading, Vignetting, MotionBlur, Drift, Nets, Robots, People, Count };
inline constexpr std::array<const char*, static_cast<int>(Realism::Count)> kRealismNames = {
    "shading", "vignetting", "motion_blur", "drift", "nets", "robots", "people"};

// A scenario's switches: unset ones keep the sim config's.
struct RealismSwitches {
  std::array<std::optional<bool>, kRealismNames.size()> on;
};

struct CameraRealism {
  std::array<bool, kRealismNames.size()> on{};  // default: all off
  bool operator[](Realism e) const { return on[static_cast<int>(e)]; }

  double ball_underside = 0.7;   // shading: brightness of the ball's underside, lit top = 1
  double specular = 0.5;         // shading: the highlight's mix towards white
  double shadow = 0.7;           // shading: carpet brightness in the ball's shadow
  double corner_brightness = 0.8;  // vignetting: brightness in the image corners, centre = 1
  double exposure_time = 0.006;  // motion_blur: seconds the shutter is open
  double max_blur_px = 40;       // motion_blur: the smear is cut at this length
  double exposure_drift = 0.08;  // drift: largest relative change of brightness
  double white_balance_drift = 0.03;  // drift: largest shift of U and V, relative to Y
  double drift_period = 40;      // drift: seconds, the slowest of its components
  Rgb net{};                     // nets: strand colour
  double net_mesh = 0.1;         // nets: metres between strands
  int people = 6;                // people: how many
  double people_speed = 0.3;     // people: m/s of the fastest walker (some stand)
  std::vector<Rgb> clothes;      // people: shirt colours, drawn in turn
  std::vector<Rgb> trousers;     // people: trouser colours, drawn in turn

  void apply(const RealismSwitches& s) {
    for (std::size_t i = 0; i < on.size(); ++i)
      if (s.on[i]) on[i] = *s.on[i];
  }
};

// `camera_realism:` of a sim config: a map of effects, each {on: bool, its parameters}.
void read_camera_realism(YamlReader& r, const YAML::Node& node, CameraRealism& out);
// `camera_realism:` of a scenario: a map of effect names to true/false.
RealismSwitches read_realism_switches(YamlReader& r, const YAML::Node& node);

}  // namespace activa::platform
