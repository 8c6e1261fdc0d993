// The game (docs/manager-api.md): what the robot heard from the GameController, and the
// simulated GameController's buttons.
#include "tools/manager/game_panel.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;
namespace gc = gamecontroller;

void ManagerServer::Impl::game_routes() {
  auto panel = [this](Response& res) -> GamePanel* {
    if (!parts.game) fail(res, 404, "this robot has no GameController link (activa sim --game, or --gamecontroller listen)");
    return parts.game;
  };
  // The panel when its buttons may be pressed now, else a 404 or 409 answer and null.
  auto buttons = [panel](Response& res) -> GamePanel* {
    GamePanel* p = panel(res);
    if (!p) return nullptr;
    if (const std::string why = p->refuses_buttons(); !why.empty()) {
      fail(res, 409, why);
      return nullptr;
    }
    return p;
  };
  ManagerChannel& ch = *parts.channel;
  // Posts `press(game, now)` to run on the control loop at the next cycle boundary.
  auto press = [&ch](Response& res, GamePanel* p, std::function<void(platform::sim::SimGame&, double now)> f) {
    ManagerCommand c;
    c.kind = ManagerCommand::Kind::Host;
    c.host = [p, f = std::move(f)] {
      if (platform::sim::SimGame* g = p->game()) f(*g, p->now());
    };
    reply(res, 202, {{"command", ch.post(std::move(c))}, {"status", "queued"}});
  };

  http.Get("/api/v1/game", [panel](const Request&, Response& res) {
    if (GamePanel* p = panel(res)) reply(res, 200, game_json(p->view()));
  });
  // The referee's clock: on, the simulated GameController moves the states on by itself; off,
  // only the buttons below do.
  post("/api/v1/game/referee", [panel, press](const Request& req, Response& res) {
    GamePanel* p = panel(res);
    if (!p) return;
    if (!p->view().simulated) return fail(res, 409, p->refuses_buttons());
    const auto body = json_body(req, res);
    if (!body) return;
    const auto it = body->find("automatic");
    if (it == body->end() || !it->is_boolean()) return fail(res, 400, "expected \"automatic\": true or false");
    press(res, p, [on = it->get<bool>()](platform::sim::SimGame& g, double now) { g.set_automatic(on, now); });
  });
  post("/api/v1/game/next", [buttons, press](const Request&, Response& res) {
    if (GamePanel* p = buttons(res)) press(res, p, [](platform::sim::SimGame& g, double now) { g.press_next_state(now); });
  });
  post("/api/v1/game/state", [buttons, press](const Request& req, Response& res) {
    GamePanel* p = buttons(res);
    if (!p) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto s = gc::state_from_name(string_member(*body, "state"));
    if (!s) return fail(res, 400, "expected \"state\": initial, ready, set, playing, finished or standby");
    press(res, p, [s = *s](platform::sim::SimGame& g, double now) { g.press_state(s, now); });
  });
  post("/api/v1/game/penalty", [buttons, press](const Request& req, Response& res) {
    GamePanel* p = buttons(res);
    if (!p) return;
    const auto body = json_body(req, res, true);
    if (!body) return;
    const auto pen = gc::penalty_from_name(string_member(*body, "penalty", "pushing"));
    if (!pen || *pen == gc::Penalty::None) return fail(res, 400, "\"penalty\" must be one of the league's penalty names, e.g. pushing");
    const auto secs = number_member(*body, "secs", res, 45.0);
    if (!secs) return;
    if (*secs < 0 || *secs > 255) return fail(res, 400, "\"secs\" must be in [0, 255]");
    press(res, p, [pen = *pen, t = *secs](platform::sim::SimGame& g, double now) { g.press_penalise(pen, t, now); });
  });
  http.Delete("/api/v1/game/penalty", [buttons, press](const Request&, Response& res) {
    if (GamePanel* p = buttons(res)) press(res, p, [](platform::sim::SimGame& g, double now) { g.press_unpenalise(now); });
  });
  post("/api/v1/game/goal", [buttons, press](const Request& req, Response& res) {
    GamePanel* p = buttons(res);
    if (!p) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const std::string team = string_member(*body, "team");
    if (team != "ours" && team != "theirs") return fail(res, 400, "expected \"team\": \"ours\" or \"theirs\"");
    if (p->view().link.message.state != static_cast<std::uint8_t>(gc::State::Playing))
      return fail(res, 409, "a goal counts only while playing");
    press(res, p, [ours = team == "ours"](platform::sim::SimGame& g, double now) { g.press_goal(ours, now); });
  });
}

}  // namespace activa::manager
