// Simulator controls (sim backend only) and camera frames.
#include <algorithm>

#include "tools/manager/frame_tap.hpp"
#include "tools/manager/server_internal.hpp"
#include "tools/manager/sim_panel.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

namespace {

const char* stance_name(platform::sim::Stance s) {
  switch (s) {
    case platform::sim::Stance::Upright: return "upright";
    case platform::sim::Stance::Falling: return "falling";
    case platform::sim::Stance::Lying: return "lying";
    case platform::sim::Stance::GettingUp: return "getting_up";
  }
  return "?";
}

const char* colour_name(platform::GoalColour c) { return c == platform::GoalColour::Yellow ? "yellow" : "sky_blue"; }

json truth_json(const WorldTruth& t) {
  json others = json::array();
  for (const auto& b : t.others)
    others.push_back({{"x", b.pose.x()}, {"y", b.pose.y()}, {"theta", b.pose.z()}, {"radius", b.radius},
                      {"team", b.team == platform::sim::Team::Red ? "red" : "blue"}, {"fallen", b.fallen}});
  json goals = json::array();
  for (const auto& g : t.goals) goals.push_back({{"t", g.t}, {"side", g.side}});
  const auto& f = t.field;
  return {{"sim_time", t.time},
          {"paused", t.paused},
          {"speed", t.speed},
          {"ball", {{"x", t.ball.pos.x()}, {"y", t.ball.pos.y()}, {"vx", t.ball.vel.x()}, {"vy", t.ball.vel.y()}, {"out", t.ball.out}}},
          {"robot", {{"x", t.robot.x()}, {"y", t.robot.y()}, {"theta", t.robot.z()}, {"stance", stance_name(t.stance)}}},
          {"others", others},
          {"goals", goals},
          {"field",
           {{"length", f.length}, {"width", f.width}, {"border", f.border}, {"goal_width", f.goal_width},
            {"centre_circle_radius", f.centre_circle_radius}, {"penalty_depth", f.penalty_depth},
            {"penalty_width", f.penalty_width}, {"ball_diameter", f.ball_diameter},
            {"goal_colours", {{"plus_x", colour_name(f.plus_x_goal)}, {"minus_x", colour_name(f.minus_x_goal)}}}}}};
}

// Inside the carpet (the field and its border), where a person may put things.
bool on_carpet(const platform::FieldConfig& f, double x, double y) {
  return std::abs(x) <= f.half_length() + f.border && std::abs(y) <= f.half_width() + f.border;
}

}  // namespace

void ManagerServer::Impl::sim_routes() {
  auto sim = [this](Response& res) -> SimPanel* {
    if (!parts.sim) fail(res, 404, "no simulator in this process (backend: " + parts.backend + ")");
    return parts.sim;
  };
  ManagerChannel& ch = *parts.channel;
  // Posts `f` to run on the control loop at the next cycle boundary.
  auto later = [&ch](Response& res, std::function<void()> f) {
    ManagerCommand c;
    c.kind = ManagerCommand::Kind::Host;
    c.host = std::move(f);
    reply(res, 202, {{"command", ch.post(std::move(c))}, {"status", "queued"}});
  };

  http.Get("/api/v1/sim", [sim](const Request&, Response& res) {
    if (SimPanel* p = sim(res)) reply(res, 200, truth_json(p->truth()));
  });
  post("/api/v1/sim/ball", [sim, later](const Request& req, Response& res) {
    SimPanel* p = sim(res);
    if (!p) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto x = number_member(*body, "x", res), y = x ? number_member(*body, "y", res) : std::nullopt;
    const auto vx = y ? number_member(*body, "vx", res, 0.0) : std::nullopt;
    const auto vy = vx ? number_member(*body, "vy", res, 0.0) : std::nullopt;
    if (!vy) return;
    if (!on_carpet(p->truth().field, *x, *y)) return fail(res, 400, "the ball must go on the carpet");
    later(res, [p, pos = Eigen::Vector2d(*x, *y), vel = Eigen::Vector2d(*vx, *vy)] { p->place_ball(pos, vel); });
  });
  post("/api/v1/sim/robot", [sim, later](const Request& req, Response& res) {
    SimPanel* p = sim(res);
    if (!p) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto x = number_member(*body, "x", res), y = x ? number_member(*body, "y", res) : std::nullopt;
    const auto theta = y ? number_member(*body, "theta", res, 0.0) : std::nullopt;
    if (!theta) return;
    if (!on_carpet(p->truth().field, *x, *y)) return fail(res, 400, "the robot must go on the carpet");
    later(res, [p, pose = Eigen::Vector3d(*x, *y, *theta)] { p->place_robot(pose); });
  });
  post("/api/v1/sim/pause", [sim, later](const Request&, Response& res) {
    if (SimPanel* p = sim(res)) later(res, [p] { p->pause(); });
  });
  post("/api/v1/sim/resume", [sim, later](const Request&, Response& res) {
    if (SimPanel* p = sim(res)) later(res, [p] { p->resume(); });
  });
  post("/api/v1/sim/step", [sim, later](const Request& req, Response& res) {
    SimPanel* p = sim(res);
    if (!p) return;
    const auto body = json_body(req, res, true);
    if (!body) return;
    const auto n = number_member(*body, "cycles", res, 1.0);
    if (!n) return;
    if (*n < 1 || *n > 10000 || *n != std::floor(*n)) return fail(res, 400, "cycles must be a whole number in [1, 10000]");
    later(res, [p, k = static_cast<int>(*n)] { p->step(k); });
  });
  http.Put("/api/v1/sim/speed", [sim, later](const Request& req, Response& res) {
    SimPanel* p = sim(res);
    if (!p) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto s = number_member(*body, "speed", res);
    if (!s) return;
    if (*s < 0 || *s > 100) return fail(res, 400, "speed must be in [0, 100] times real time (0: as fast as it goes)");
    later(res, [p, v = *s] { p->set_speed(v); });
  });
}

void ManagerServer::Impl::camera_routes() {
  http.Get("/api/v1/cameras", [this](const Request&, Response& res) {
    if (!parts.frames) return fail(res, 404, "this process has no cameras");
    parts.frames->want();
    json list = json::array();
    for (const auto& c : parts.frames->cameras())
      list.push_back({{"camera", c.camera == platform::CameraId::Top ? "top" : "bottom"}, {"seq", c.seq}, {"stamp", c.stamp},
                      {"width", c.width}, {"height", c.height}, {"overlay", c.overlay}});
    reply(res, 200, {{"cameras", list}});
  });
  http.Get(R"(/api/v1/cameras/(top|bottom)(\.png)?)", [this](const Request& req, Response& res) {
    if (!parts.frames) return fail(res, 404, "this process has no cameras");
    const auto cam = req.matches[1] == "top" ? platform::CameraId::Top : platform::CameraId::Bottom;
    // overlay=1: all of it; overlay=classes,blobs,horizon,detections: those layers.
    const std::string want = req.has_param("overlay") ? req.get_param_value("overlay") : "0";
    const bool overlay = want != "0" && !want.empty();
    unsigned layers = perception::kAllLayers;
    if (overlay && want != "1") {
      layers = 0;
      for (std::size_t at = 0; at <= want.size();) {
        const std::size_t end = std::min(want.find(',', at), want.size());
        const std::string layer = want.substr(at, end - at);
        if (layer == "classes") layers |= perception::kLayerClasses;
        else if (layer == "blobs") layers |= perception::kLayerBlobs;
        else if (layer == "horizon") layers |= perception::kLayerHorizon;
        else if (layer == "detections") layers |= perception::kLayerDetections;
        else return fail(res, 400, "overlay is 1, 0 or a list of classes, blobs, horizon, detections; got '" + layer + "'");
        at = end + 1;
      }
    }
    FrameTap::Info info{};
    const auto png = parts.frames->png(cam, overlay, options.frame_wait_ms, &info, layers);
    if (!png)
      return fail(res, 503, std::string("no frame from the ") + std::string(req.matches[1]) +
                                " camera yet (one camera delivers at a time: the one Perception selects); try again");
    res.set_header("X-Frame-Seq", std::to_string(info.seq));
    res.set_header("X-Frame-Stamp", std::to_string(info.stamp));
    res.set_header("X-Frame-Overlay", overlay && info.overlay ? "1" : "0");
    res.set_content(std::string(png->begin(), png->end()), "image/png");
  });
}

}  // namespace activa::manager
