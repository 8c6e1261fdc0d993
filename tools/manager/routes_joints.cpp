// The joints for the fixed-movement tool (paper 6.3): where each is and how stiff, a joint's
// stiffness turned off or on, and -- in the simulator -- a limp joint moved by hand, so that its
// position can be read back into a step (docs/manager-api.md, "Joints").
#include <cmath>

#include "platform/angles.hpp"
#include "tools/manager/joint_panel.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

namespace {
constexpr int kReadWaitMs = 1000;  // the loop publishes at its next boundary: well within this
}  // namespace

void ManagerServer::Impl::joint_routes() {
  auto panel = [this](Response& res) -> JointPanel* {
    if (!parts.joints) fail(res, 404, "this process has no robot joints to show");
    return parts.joints;
  };
  // The joint in the path, or a 404 answer.
  auto joint = [](JointPanel& p, const Request& req, Response& res) -> std::optional<std::string> {
    const std::string j = req.matches[1];
    if (p.has(j)) return j;
    fail(res, 404, "the robot has no joint '" + j.substr(0, 64) + "'");
    return std::nullopt;
  };
  auto later = [this](Response& res, std::function<void()> f) {
    ManagerCommand c;
    c.kind = ManagerCommand::Kind::Host;
    c.host = std::move(f);
    reply(res, 202, {{"command", parts.channel->post(std::move(c))}, {"status", "queued"}});
  };

  http.Get("/api/v1/joints", [panel](const Request&, Response& res) {
    JointPanel* p = panel(res);
    if (!p) return;
    std::vector<JointReading> r;
    const bool fresh = p->read(r, kReadWaitMs);
    json list = json::array();
    for (const auto& x : r)
      list.push_back({{"name", x.joint}, {"angle", std::round(platform::degrees(x.angle) * 1e3) / 1e3}, {"stiffness", x.stiffness}});
    reply(res, 200, {{"joints", list}, {"fresh", fresh}, {"by_hand", p->can_move_by_hand()}});
  });
  http.Put(R"(/api/v1/joints/([^/]+)/stiffness)", [this, panel, joint, later](const Request& req, Response& res) {
    JointPanel* p = panel(res);
    if (!p) return;
    const auto j = joint(*p, req, res);
    if (!j) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto s = number_member(*body, "stiffness", res);
    if (!s) return;
    if (*s < 0 || *s > 1) return fail(res, 400, "stiffness is in [0, 1]: 0 limp, 1 following its targets");
    ManagerChannel* ch = parts.channel;
    later(res, [p, ch, name = *j, v = *s] {
      const bool applied = p->set_stiffness(name, v);
      ch->post_event("stiffness", json_text(json{{"joint", name}, {"stiffness", v}, {"applied", applied}}));
    });
  });
  post(R"(/api/v1/joints/([^/]+)/move)", [panel, joint, later](const Request& req, Response& res) {
    JointPanel* p = panel(res);
    if (!p) return;
    if (!p->can_move_by_hand()) return fail(res, 404, "only the simulator's joints can be moved from here; move the robot's by hand");
    const auto j = joint(*p, req, res);
    if (!j) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto a = number_member(*body, "angle", res);
    if (!a) return;
    std::vector<JointReading> r;
    p->read(r, 0);
    for (const auto& x : r)
      if (x.joint == *j && x.stiffness > 0)
        return fail(res, 409, *j + " is stiff: turn its stiffness off first (PUT /api/v1/joints/" + *j + "/stiffness)");
    later(res, [p, name = *j, rad = platform::radians(*a)] { p->move_by_hand(name, rad); });
  });
}

}  // namespace activa::manager
