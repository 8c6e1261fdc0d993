// Camera settings (docs/manager-api.md, "Camera settings"; paper Fig. 27): what each camera uses,
// a change of some of its values, a whole settings file, and Save. Every value is checked here
// (keys, types, the Nao's ranges) before anything reaches the robot; the replay backend answers
// that its frames are fixed.
#include <cmath>

#include "tools/manager/camera_panel.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;
using platform::CameraId;
using platform::CameraSettings;

namespace {

json camera_json(const CameraSettings& s) {
  json j = json::object();
  for (const auto& r : platform::camera_setting_ranges()) j[r.key] = s.*r.field;
  for (const char* k : platform::kCameraSwitches) j[k] = s.*platform::camera_switch(k);
  return j;
}

json settings_json(const CameraPanel& p) {
  json ranges = json::array();
  for (const auto& r : platform::camera_setting_ranges())
    ranges.push_back({{"key", r.key}, {"min", r.min}, {"max", r.max}, {"default", r.fallback}, {"meaning", r.meaning}});
  json switches = json::array();
  for (const char* k : platform::kCameraSwitches) switches.push_back(k);
  const auto s = p.settings();
  return {{"supported", p.support().empty()}, {"reason", p.support()}, {"file", p.file()},
          {"ranges", ranges}, {"switches", switches},
          {"cameras", {{"top", camera_json(s[CameraId::Top])}, {"bottom", camera_json(s[CameraId::Bottom])}}}};
}

// `base` with the body's values: every key known, every number whole and in its range, every
// switch a boolean; else why not.
std::string merge(const json& body, CameraSettings& base) {
  for (const auto& [key, v] : body.items()) {
    if (const auto* r = platform::camera_setting_range(key)) {
      if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() != std::floor(v.get<double>()))
        return "\"" + key + "\" must be a whole number in [" + std::to_string(r->min) + ", " + std::to_string(r->max) + "]";
      const double x = v.get<double>();
      if (x < r->min || x > r->max)
        return "\"" + key + "\" is out of the camera's range [" + std::to_string(r->min) + ", " + std::to_string(r->max) +
               "] (" + r->meaning + ")";
      base.*r->field = static_cast<int>(x);
    } else if (auto sw = platform::camera_switch(key)) {
      if (!v.is_boolean()) return "\"" + key + "\" must be true or false";
      base.*sw = v.get<bool>();
    } else {
      std::string known;
      for (const auto& r : platform::camera_setting_ranges()) known += std::string(known.empty() ? "" : ", ") + r.key;
      for (const char* k : platform::kCameraSwitches) known += std::string(", ") + k;
      return "unknown camera setting \"" + key.substr(0, 64) + "\" (expected one of: " + known + ")";
    }
  }
  return {};
}

}  // namespace

void ManagerServer::Impl::camera_settings_routes() {
  auto panel = [this](Response& res) -> CameraPanel* {
    if (!parts.camera) fail(res, 404, "this process has no cameras");
    return parts.camera;
  };
  // A backend that cannot change its images says so, and nothing is taken.
  auto supported = [](CameraPanel& p, Response& res) {
    if (p.support().empty()) return true;
    reply(res, 409, {{"error", p.support()}, {"status", 409}, {"supported", false}});
    return false;
  };

  http.Get("/api/v1/camera/settings", [panel](const Request&, Response& res) {
    if (CameraPanel* p = panel(res)) reply(res, 200, settings_json(*p));
  });
  http.Put(R"(/api/v1/camera/settings/(top|bottom))", [panel, supported](const Request& req, Response& res) {
    CameraPanel* p = panel(res);
    if (!p || !supported(*p, res)) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const CameraId id = req.matches[1] == "top" ? CameraId::Top : CameraId::Bottom;
    CameraSettings s = p->settings()[id];
    if (const std::string why = merge(*body, s); !why.empty()) return fail(res, 400, why);
    if (const std::string why = p->set(id, s); !why.empty()) return fail(res, 400, why);
    json j = settings_json(*p);
    j["camera"] = req.matches[1];
    reply(res, 200, j);
  });
  // A whole settings file (YAML): refused with its file:line:col reasons, the settings in use stay.
  http.Put("/api/v1/camera/settings", [panel, supported](const Request& req, Response& res) {
    CameraPanel* p = panel(res);
    if (!p || !supported(*p, res)) return;
    const Diagnostics d = p->set_file(req.body, "camera_settings.yaml");
    if (has_errors(d))
      return reply(res, 422, {{"error", to_text(d)}, {"status", 422}, {"diagnostics", diagnostics_json(d)}});
    reply(res, 200, settings_json(*p));
  });
  post("/api/v1/camera/settings/save", [panel, supported](const Request&, Response& res) {
    CameraPanel* p = panel(res);
    if (!p || !supported(*p, res)) return;
    const auto saved = p->save();
    if (!saved) return reply(res, 500, {{"error", saved.message()}, {"status", 500}});
    reply(res, 200, {{"saved", *saved.value}});
  });
}

}  // namespace activa::manager
