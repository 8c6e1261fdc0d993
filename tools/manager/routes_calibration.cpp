// Colour calibration (docs/manager-api.md, "Colour calibration"): frames from the cameras,
// brush strokes, undo/redo, previews, settings, Apply and Save. The table is built on these
// request threads, never on the control loop.
#include <cmath>

#include "tools/manager/calibration_session.hpp"
#include "tools/manager/frame_tap.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

namespace {

json status_json(const CalibrationSession::Status& s) {
  json frames = json::array();
  for (const auto& f : s.frames)
    frames.push_back({{"name", f.name}, {"camera", f.camera == platform::CameraId::Top ? "top" : "bottom"},
                      {"width", f.width}, {"height", f.height}, {"strokes", f.strokes}});
  json classes = json::object();
  for (int c = 0; c < perception::kColourClassCount; ++c)
    classes[std::string(perception::kColourClassNames[c])] = {
        {"pixels", s.pixels[c]}, {"cells", s.table.cells[c]}, {"contested", s.table.contested[c]}};
  return {{"frames", frames},     {"strokes", s.strokes},   {"undo", s.undoable}, {"redo", s.redoable},
          {"classes", classes},   {"contested", s.table.contested_total},         {"build_ms", s.build_ms},
          {"applied", s.applied}, {"offered", s.offered},   {"folder", s.dir}};
}

// A whole number member in [lo, hi], or a 400 answer.
std::optional<int> whole_member(const json& body, const char* key, int lo, int hi, httplib::Response& res,
                                std::optional<double> otherwise = std::nullopt) {
  const auto v = number_member(body, key, res, otherwise);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || *v < lo || *v > hi) {
    fail(res, 400, std::string("\"") + key + "\" must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

void refused(Response& res, int status, const Diagnostics& d) {
  reply(res, status, {{"error", to_text(d)}, {"status", status}, {"diagnostics", diagnostics_json(d)}});
}

}  // namespace

void ManagerServer::Impl::calibration_routes() {
  auto session = [this](Response& res) -> CalibrationSession* {
    if (!parts.calibration) fail(res, 404, "this process has no cameras to calibrate");
    return parts.calibration;
  };

  http.Get("/api/v1/calibration", [session](const Request&, Response& res) {
    if (CalibrationSession* s = session(res)) reply(res, 200, status_json(s->status()));
  });
  http.Delete("/api/v1/calibration", [session](const Request&, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    s->reset();
    reply(res, 200, status_json(s->status()));
  });
  post("/api/v1/calibration/frames", [this, session](const Request& req, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    const auto body = json_body(req, res, true);
    if (!body) return;
    const std::string cam = string_member(*body, "camera", "top");
    if (cam != "top" && cam != "bottom") return fail(res, 400, "\"camera\" must be \"top\" or \"bottom\"");
    if (!parts.frames) return fail(res, 404, "this process has no cameras");
    auto f = parts.frames->frame(cam == "top" ? platform::CameraId::Top : platform::CameraId::Bottom, options.frame_wait_ms);
    if (!f) return fail(res, 503, "no frame from the " + cam + " camera yet (one camera delivers at a time); try again");
    auto name = s->add_frame(std::move(*f));
    if (!name) return refused(res, 409, name.diagnostics);
    json j = status_json(s->status());
    j["name"] = *name.value;
    reply(res, 200, j);
  });
  http.Get(R"(/api/v1/calibration/frames/([A-Za-z0-9_-]{1,64})\.png)", [session](const Request& req, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    const auto png = s->preview(req.matches[1]);
    if (!png) return fail(res, 404, "no frame '" + std::string(req.matches[1]) + "' in the session");
    res.set_content(std::string(png->begin(), png->end()), "image/png");
  });
  post("/api/v1/calibration/strokes", [session](const Request& req, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const std::string frame = string_member(*body, "frame");
    if (frame.empty()) return fail(res, 400, "expected \"frame\": the name of a frame of the session");
    const std::string cname = string_member(*body, "class");
    const auto cls = perception::parse_colour_class(cname);
    if (!cls) return fail(res, 400, "\"class\" must be one of orange, green, white, yellow, blue, none");
    const auto x = whole_member(*body, "x", 0, 1 << 16, res);
    const auto y = x ? whole_member(*body, "y", 0, 1 << 16, res) : std::nullopt;
    const auto r = y ? whole_member(*body, "radius", 0, perception::kMaxBrushRadius, res, 4.0) : std::nullopt;
    const auto g = r ? whole_member(*body, "grow", 0, perception::kMaxBrushGrow, res, 0.0) : std::nullopt;
    if (!g) return;
    // A drag: "drag": [[x, y], ...], the points the pointer went through after (x, y).
    std::vector<perception::Pixel> drag;
    if (const auto d = body->find("drag"); d != body->end()) {
      if (!d->is_array() || d->size() > perception::kMaxDragPoints)
        return fail(res, 400, "\"drag\" must be a list of at most " + std::to_string(perception::kMaxDragPoints) + " points [x, y]");
      for (const auto& p : *d) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() || !p[1].is_number_integer() ||
            p[0].get<std::int64_t>() < 0 || p[1].get<std::int64_t>() < 0 || p[0].get<std::int64_t>() > (1 << 16) ||
            p[1].get<std::int64_t>() > (1 << 16))
          return fail(res, 400, "each \"drag\" point must be [x, y], whole pixels of the frame");
        drag.push_back({static_cast<std::int32_t>(p[0].get<std::int64_t>()), static_cast<std::int32_t>(p[1].get<std::int64_t>())});
      }
    }
    auto n = s->stroke(frame, *cls, {*x, *y, *r, *g}, drag);
    if (!n) return refused(res, 400, n.diagnostics);
    json j = status_json(s->status());
    j["pixels"] = *n.value;
    reply(res, 200, j);
  });
  post("/api/v1/calibration/undo", [session](const Request&, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    if (!s->undo()) return fail(res, 409, "nothing to undo");
    reply(res, 200, status_json(s->status()));
  });
  post("/api/v1/calibration/redo", [session](const Request&, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    if (!s->redo()) return fail(res, 409, "nothing to redo");
    reply(res, 200, status_json(s->status()));
  });
  http.Put("/api/v1/calibration/settings", [session](const Request& req, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    const Diagnostics d = s->set_settings(req.body, "settings.yaml");
    if (has_errors(d)) return refused(res, 422, d);
    reply(res, 200, status_json(s->status()));
  });
  post("/api/v1/calibration/apply", [session](const Request&, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    const auto n = s->apply();
    if (!n) return refused(res, 409, n.diagnostics);
    reply(res, 202, {{"offer", *n.value}, {"status", "offered"}});
  });
  // A whole calibration file, checked and applied; a bad one leaves the running table alone.
  http.Put(R"(/api/v1/calibration/table(?:/([A-Za-z0-9_.-]{1,64}))?)", [session](const Request& req, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    const std::string file = req.matches[1].length() ? std::string(req.matches[1]) : std::string("calibration.yaml");
    const auto n = s->apply_file(req.body, file);
    if (!n) return refused(res, 422, n.diagnostics);
    reply(res, 202, {{"offer", *n.value}, {"status", "offered"}});
  });
  post("/api/v1/calibration/save", [session](const Request& req, Response& res) {
    CalibrationSession* s = session(res);
    if (!s) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto saved = s->save(string_member(*body, "name"));
    if (!saved) return refused(res, 400, saved.diagnostics);
    reply(res, 200, {{"calibration", saved->calibration}, {"annotations", saved->annotations},
                     {"frames", saved->frames_dir}, {"report", saved->report}});
  });
}

}  // namespace activa::manager
