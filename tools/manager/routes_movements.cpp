// The fixed-movement tool (paper 6.3) over the network: the movement files (list, read, check,
// save with a diff against disk), their mirror, and trying one -- whole, one step, or up to a
// step -- through FixMove on the running robot (docs/manager-api.md, "Movements").
#include <cmath>

#include "platform/movement_file.hpp"
#include "platform/movement_mirror.hpp"
#include "platform/movement_steps.hpp"
#include "platform/angles.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/movement_store.hpp"
#include "tools/manager/movement_trial.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

namespace {

constexpr double kMaxBallOffset = 0.5;  // m from the foot: further is not "in front of" it

json sequence_json(const platform::JointSequence& s) {
  json angles = json::array();
  for (const auto& a : s.angles) {
    json row = json::array();
    // Degrees as the file has them: radians back to degrees gives 59.99999999999999 for 60.
    for (double v : a) row.push_back(std::round(platform::degrees(v) * 1e6) / 1e6);
    angles.push_back(row);
  }
  return {{"name", s.name}, {"joints", s.joints}, {"angles", angles}, {"times", s.times}, {"steps", platform::step_times(s)}};
}

json read_json(const platform::MovementRead& r) {
  return {{"ok", r.ok()},
          {"diagnostics", diagnostics_json(r.diagnostics)},
          {"text", to_text(r.diagnostics)},
          {"movement", r.sequence ? sequence_json(*r.sequence) : json(nullptr)}};
}

json robot_json(const platform::RobotConfig& cfg) {
  json joints = json::object();
  for (const auto& [name, r] : cfg.joints)
    joints[name] = {{"min", platform::degrees(r.min)}, {"max", platform::degrees(r.max)}, {"max_speed", r.max_speed}};
  json standing = json::object();
  for (const auto& [name, a] : cfg.standing) standing[name] = platform::degrees(a);
  const auto& b = cfg.body;
  return {{"name", cfg.name},
          {"joints", joints},
          {"standing", standing},
          // What the page's stick figures need (the leg chain of platform/kinematics.hpp).
          {"body", {{"neck_offset_z", b.neck_offset_z}, {"hip_offset_y", b.hip_offset_y}, {"hip_offset_z", b.hip_offset_z},
                    {"thigh_length", b.thigh_length}, {"tibia_length", b.tibia_length}, {"foot_height", b.foot_height},
                    {"toe_length", b.toe_length}, {"heel_length", b.heel_length}, {"height", b.height}}}};
}

int status_code(MovementSave::Status s) {
  switch (s) {
    case MovementSave::Status::Saved: return 200;
    case MovementSave::Status::Unchanged: return 200;
    case MovementSave::Status::Rejected: return 422;
    case MovementSave::Status::Conflict: return 409;
    case MovementSave::Status::BadName: return 400;
    case MovementSave::Status::Failed: return 500;
  }
  return 500;
}

}  // namespace

void ManagerServer::Impl::movement_routes() {
  auto store = [this](Response& res) -> MovementStore* {
    if (!parts.movements) fail(res, 404, "this process serves no movement files");
    return parts.movements;
  };
  // The name in the path, checked, or a 400 answer.
  auto name = [](MovementStore& s, const Request& req, Response& res) -> std::optional<std::string> {
    std::string why;
    auto n = s.name_of(req.matches[1], why);
    if (!n) fail(res, 400, why);
    return n;
  };

  http.Get("/api/v1/movements", [store](const Request&, Response& res) {
    MovementStore* s = store(res);
    if (!s) return;
    json list = json::array();
    for (const auto& m : s->list()) list.push_back({{"name", m.name}, {"bytes", m.bytes}});
    reply(res, 200, {{"folder", s->folder().string()}, {"movements", list}, {"robot", robot_json(s->robot())}});
  });
  http.Get("/api/v1/movements/trial", [this](const Request&, Response& res) {
    if (!parts.trial) return fail(res, 404, "this process cannot try movements (no robot)");
    const TrialReport t = parts.trial->report();
    json j = {{"id", t.id}, {"state", t.state}, {"what", t.what}, {"started", t.started}, {"ended", t.ended}, {"fell", t.fell},
              {"lying_at_start", t.lying_at_start}, {"lying_at_end", t.lying_at_end}};
    if (!t.error.empty()) j["error"] = t.error;
    if (t.sim)
      j["ball"] = {{"from", {t.ball_from.x(), t.ball_from.y()}}, {"to", {t.ball_to.x(), t.ball_to.y()}},
                   {"distance", t.distance}, {"direction_deg", t.direction_deg}, {"replaced", t.ball_replaced}};
    reply(res, 200, j);
  });
  http.Get(R"(/api/v1/movements/([^/]+))", [store, name](const Request& req, Response& res) {
    MovementStore* s = store(res);
    if (!s) return;
    const auto n = name(*s, req, res);
    if (!n) return;
    std::string why;
    const auto text = s->read(*n, why);
    if (!text) return fail(res, 404, why);
    json j = read_json(s->check(*n, *text));
    j["name"] = *n;
    j["source"] = *text;
    j["digest"] = MovementStore::digest(*text);
    reply(res, 200, j);
  });
  post(R"(/api/v1/movements/([^/]+)/check)", [store, name](const Request& req, Response& res) {
    MovementStore* s = store(res);
    if (!s) return;
    const auto n = name(*s, req, res);
    if (n) reply(res, 200, read_json(s->check(*n, req.body)));
  });
  http.Put(R"(/api/v1/movements/([^/]+))", [store, name](const Request& req, Response& res) {
    MovementStore* s = store(res);
    if (!s) return;
    const auto n = name(*s, req, res);
    if (!n) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto text = body->find("text");
    const auto base = body->find("base");
    if (text == body->end() || !text->is_string() || (base != body->end() && !base->is_string() && !base->is_null()))
      return fail(res, 400, R"(expected {"text": "...", "base": "DIGEST of the version edited, or null for a new file"})");
    const std::optional<std::string> b =
        base == body->end() || base->is_null() ? std::nullopt : std::optional<std::string>(base->get<std::string>());
    const MovementSave r = s->save(*n, text->get<std::string>(), b);
    json j = {{"status", to_string(r.status)}, {"name", *n}, {"diff", r.diff}, {"digest", r.digest},
              {"diagnostics", diagnostics_json(r.diagnostics)}, {"text", to_text(r.diagnostics)}};
    if (!r.message.empty()) j["error"] = r.message;
    reply(res, status_code(r.status), j);
  });
  post("/api/v1/movements/mirror", [store](const Request& req, Response& res) {
    MovementStore* s = store(res);
    if (!s) return;
    const platform::MovementRead r = platform::read_movement(req.body, "movement.mov", s->robot().joints);
    if (!r.ok()) return reply(res, 422, read_json(r));
    const platform::JointSequence m = platform::mirrored(*r.sequence);
    // The mirror of a valid movement is valid (the Nao's limits are mirror images); checked all
    // the same, since the limits come from a file.
    const platform::MovementRead back = platform::read_movement(platform::format_movement(m), m.name + ".mov", s->robot().joints);
    json j = read_json(back);
    j["name"] = m.name;
    j["source"] = platform::format_movement(m);
    reply(res, back.ok() ? 200 : 422, j);
  });
  post("/api/v1/movements/try", [this, store](const Request& req, Response& res) {
    MovementStore* s = store(res);
    if (!s) return;
    if (!parts.trial) return fail(res, 404, "this process cannot try movements (no robot)");
    const auto body = json_body(req, res);
    if (!body) return;
    const auto text = body->find("text");
    if (text == body->end() || !text->is_string()) return fail(res, 400, R"(expected {"text": "the movement file", ...})");
    const platform::MovementRead r = platform::read_movement(text->get<std::string>(), "movement.mov", s->robot().joints);
    if (!r.ok()) return reply(res, 422, read_json(r));
    for (const char* key : {"mode", "ball"})
      if (body->contains(key) && !body->at(key).is_string()) return fail(res, 400, std::string(key) + " must be a string");
    const std::string mode = body->value("mode", std::string("all"));
    TrialRequest t;
    t.what = r.sequence->name;
    if (mode == "all") {
      t.sequence = r.sequence;
    } else if (mode == "step" || mode == "until") {
      const auto k = number_member(*body, "step", res);
      if (!k) return;
      const std::size_t steps = platform::step_times(*r.sequence).size();
      if (*k < 0 || *k >= static_cast<double>(steps) || *k != std::floor(*k))
        return fail(res, 400, "step must be a whole number in [0, " + std::to_string(steps - 1) + "]");
      const auto i = static_cast<std::size_t>(*k);
      t.sequence = std::make_shared<const platform::JointSequence>(mode == "step" ? platform::only_step(*r.sequence, i)
                                                                                : platform::until_step(*r.sequence, i));
      t.what += (mode == "step" ? " step " : " up to step ") + std::to_string(i + 1);
    } else {
      return fail(res, 400, "mode is all, step or until, not '" + mode + "'");
    }
    const std::string ball = body->value("ball", std::string("none"));
    if (ball == "left") t.ball = TrialBall::LeftFoot;
    else if (ball == "right") t.ball = TrialBall::RightFoot;
    else if (ball != "none") return fail(res, 400, "ball is left, right (in front of that foot, simulator only) or none");
    if (t.ball != TrialBall::Leave) {
      if (!parts.sim) return fail(res, 400, "the ball can be placed in the simulator only");
      const auto x = number_member(*body, "ball_x", res, t.ball_at.x());
      const auto y = x ? number_member(*body, "ball_y", res, t.ball_at.y()) : std::nullopt;
      if (!y) return;
      if (std::abs(*x) > kMaxBallOffset || std::abs(*y) > kMaxBallOffset)
        return fail(res, 400, "ball_x and ball_y are metres from the robot, at most 0.5");
      t.ball_at = {*x, *y};
    }
    MovementTrial* trial = parts.trial;
    const std::uint64_t id = trial->next_id();
    ManagerCommand c;
    c.kind = ManagerCommand::Kind::Host;
    c.host = [trial, id, t] { trial->start(id, t); };
    reply(res, 202, {{"trial", id}, {"command", parts.channel->post(std::move(c))}, {"what", t.what}, {"status", "queued"}});
  });
}

}  // namespace activa::manager
