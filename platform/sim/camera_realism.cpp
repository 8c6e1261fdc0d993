#include "platform/sim/camera_realism.hpp"

#include <algorithm>
#include <string>

namespace activa::platform {
namespace {

std::set<std::string> effect_names() { return {kRealismNames.begin(), kRealismNames.end()}; }

Rgb read_rgb(YamlReader& r, const YAML::Node& parent, const char* key) {
  const auto n = r.numbers(parent, key, 3);
  if (std::any_of(n.begin(), n.end(), [](double v) { return v < 0 || v > 255; }))
    r.error(parent[key], std::string("colour '") + key + "' components must be 0..255");
  auto c = [](double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); };
  return Rgb{c(n[0]), c(n[1]), c(n[2])};
}

std::vector<Rgb> read_rgb_list(YamlReader& r, const YAML::Node& parent, const char* key) {
  std::vector<Rgb> out;
  const YAML::Node list = parent[key];
  if (!list || !list.IsSequence() || list.size() == 0) {
    r.error(list ? list : parent, std::string("'") + key + "' must be a non-empty list of [r, g, b]");
    return {Rgb{128, 128, 128}};
  }
  for (const YAML::Node& e : list) {
    if (!e.IsSequence() || e.size() != 3) {
      r.error(e, std::string("each entry of '") + key + "' must be [r, g, b]");
      continue;
    }
    std::array<std::uint8_t, 3> v{};
    for (std::size_t j = 0; j < 3; ++j) {
      const double x = r.number(e[j]);
      if (x < 0 || x > 255) r.error(e[j], std::string("colours in '") + key + "' must be 0..255");
      v[j] = static_cast<std::uint8_t>(std::clamp(x, 0.0, 255.0));
    }
    out.push_back(Rgb{v[0], v[1], v[2]});
  }
  if (out.empty()) out.push_back(Rgb{128, 128, 128});
  return out;
}

// A number in [lo, hi] (reported at the key otherwise).
double ranged(YamlReader& r, const YAML::Node& m, const char* key, double fallback, double lo, double hi) {
  const double v = r.number(m, key, fallback);
  if (YamlReader::has_number(m, key) && (v < lo || v > hi))
    r.error(m[key], std::string(key) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return std::clamp(v, lo, hi);
}

}  // namespace

void read_camera_realism(YamlReader& r, const YAML::Node& node, CameraRealism& c) {
  if (!node.IsMap()) {
    r.error(node, "camera_realism must be a map of effects (" + std::string(kRealismNames[0]) + ", ...)");
    return;
  }
  r.check_keys(node, effect_names(), "camera_realism");
  auto effect = [&](Realism e, std::initializer_list<const char*> params) -> YAML::Node {
    const char* name = kRealismNames[static_cast<int>(e)];
    if (!node[name]) return YAML::Node();
    const YAML::Node m = r.map(node, name);
    std::set<std::string> keys(params.begin(), params.end());
    keys.insert("on");
    r.check_keys(m, keys, name);
    c.on[static_cast<int>(e)] = r.boolean(m, "on", false);
    return m;
  };
  if (const YAML::Node m = effect(Realism::Shading, {"ball_underside", "specular", "shadow"}); m.IsMap()) {
    c.ball_underside = ranged(r, m, "ball_underside", c.ball_underside, 0.0, 1.0);
    c.specular = ranged(r, m, "specular", c.specular, 0.0, 1.0);
    c.shadow = ranged(r, m, "shadow", c.shadow, 0.0, 1.0);
  }
  if (const YAML::Node m = effect(Realism::Vignetting, {"corner_brightness"}); m.IsMap())
    c.corner_brightness = ranged(r, m, "corner_brightness", c.corner_brightness, 0.1, 1.0);
  if (const YAML::Node m = effect(Realism::MotionBlur, {"exposure_time", "max_blur_px"}); m.IsMap()) {
    c.exposure_time = ranged(r, m, "exposure_time", c.exposure_time, 0.0, 0.1);
    c.max_blur_px = ranged(r, m, "max_blur_px", c.max_blur_px, 0.0, 200.0);
  }
  if (const YAML::Node m = effect(Realism::Drift, {"exposure", "white_balance", "period"}); m.IsMap()) {
    c.exposure_drift = ranged(r, m, "exposure", c.exposure_drift, 0.0, 0.5);
    c.white_balance_drift = ranged(r, m, "white_balance", c.white_balance_drift, 0.0, 0.2);
    c.drift_period = ranged(r, m, "period", c.drift_period, 1.0, 3600.0);
  }
  if (const YAML::Node m = effect(Realism::Nets, {"colour", "mesh"}); m.IsMap()) {
    c.net = read_rgb(r, m, "colour");
    c.net_mesh = ranged(r, m, "mesh", c.net_mesh, 0.02, 1.0);
  }
  effect(Realism::Robots, {});
  if (const YAML::Node m = effect(Realism::People, {"count", "speed", "clothes", "trousers"}); m.IsMap()) {
    c.people = r.integer(m, "count", c.people);
    if (c.people < 0 || c.people > 32) r.error(m["count"], "count must be in [0, 32]");
    c.people = std::clamp(c.people, 0, 32);
    c.people_speed = ranged(r, m, "speed", c.people_speed, 0.0, 3.0);
    c.clothes = read_rgb_list(r, m, "clothes");
    c.trousers = read_rgb_list(r, m, "trousers");
  }
}

RealismSwitches read_realism_switches(YamlReader& r, const YAML::Node& node) {
  RealismSwitches s;
  if (!node.IsMap()) {
    r.error(node, "camera_realism must be a map like {shading: true, vignetting: false}");
    return s;
  }
  r.check_keys(node, effect_names(), "camera_realism");
  for (std::size_t i = 0; i < kRealismNames.size(); ++i)
    if (node[kRealismNames[i]]) s.on[i] = r.boolean(node, kRealismNames[i], false);
  return s;
}

}  // namespace activa::platform
