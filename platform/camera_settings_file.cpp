#include "platform/camera_settings_file.hpp"

#include <set>
#include <sstream>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"

namespace activa::platform {

namespace {

std::set<std::string> known_keys() {
  std::set<std::string> k;
  for (const auto& r : camera_setting_ranges()) k.insert(r.key);
  for (const char* s : kCameraSwitches) k.insert(s);
  return k;
}

CameraSettings read_camera(YamlReader& r, const YAML::Node& m, const std::string& what) {
  CameraSettings s;
  r.check_keys(m, known_keys(), what);
  if (!m.IsMap()) return s;
  for (const auto& range : camera_setting_ranges()) {
    if (!m[range.key]) continue;
    const int v = r.integer(m, range.key, range.fallback);
    if (v < range.min || v > range.max)
      r.error(m[range.key], std::string("'") + range.key + "' is " + std::to_string(v) + ", out of the camera's range [" +
                                std::to_string(range.min) + ", " + std::to_string(range.max) + "] (" + range.meaning + ")",
              "range");
    else
      s.*range.field = v;
  }
  for (const char* key : kCameraSwitches) s.*camera_switch(key) = r.boolean(m, key, s.*camera_switch(key));
  return s;
}

}  // namespace

Result<CameraSettingsFile> parse_camera_settings(const std::string& text, const std::string& file) {
  YamlReader r(file);
  const YAML::Node root = r.parse_map(text, "camera settings must be a map with 'top' and/or 'bottom'");
  if (!root) return r.result(CameraSettingsFile{});
  CameraSettingsFile f;
  r.check_keys(root, {"top", "bottom"});
  if (!root["top"] && !root["bottom"]) r.error(root, "camera settings need a 'top' or a 'bottom' camera", "key.missing");
  for (const CameraId id : {CameraId::Top, CameraId::Bottom}) {
    const char* name = camera_name(id);
    if (root[name]) f[id] = read_camera(r, r.map(root, name), name);
  }
  return r.result(std::move(f));
}

Result<CameraSettingsFile> load_camera_settings(const std::string& path) {
  return load_user_file(path, parse_camera_settings, "cannot open camera settings file");
}

std::string camera_settings_yaml(const CameraSettingsFile& f) {
  std::ostringstream o;
  o << "# Camera settings (platform/camera_settings.hpp: keys, units, ranges), read at start by\n"
       "# `activa sim --camera-settings FILE` and checked by `activa check`.\n";
  for (const CameraId id : {CameraId::Top, CameraId::Bottom}) {
    const CameraSettings& s = f[id];
    o << camera_name(id) << ":\n";
    for (const auto& r : camera_setting_ranges()) o << "  " << r.key << ": " << s.*r.field << "\n";
    for (const char* key : kCameraSwitches) o << "  " << key << ": " << (s.*camera_switch(key) ? "true" : "false") << "\n";
  }
  return o.str();
}

}  // namespace activa::platform
