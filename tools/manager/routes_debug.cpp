// Behaviour debugging: force a transition, breakpoints on entering a state, pause / step /
// resume of the engine, and the heartbeat that keeps them (docs/manager-api.md). Names are
// checked against the published machines; the changes run on the loop at a cycle boundary.
#include <cmath>

#include "tools/manager/debugger.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

namespace {

// The machine `name` of the published state and its state `state` exist, or a 404 answer.
bool machine_state(const LiveState& s, const std::string& name, const std::string& state, Response& res) {
  const int id = component_id(s, name, res);
  if (id < 0) return false;
  const ComponentShape& cs = s.shape->components[static_cast<std::size_t>(id)];
  if (!cs.is_machine) {
    fail(res, 404, name + " is not a state machine");
    return false;
  }
  for (const auto& st : cs.machine.states)
    if (st.name == state) return true;
  fail(res, 404, name + " has no state '" + state + "'");
  return false;
}

}  // namespace

void ManagerServer::Impl::debug_routes() {
  ManagerChannel& ch = *parts.channel;
  Debugger* dbg = parts.debugger;
  // Runs `f` on the loop at the next cycle boundary; a debugging command also counts as
  // hearing from the client.
  auto later = [&ch, dbg](Response& res, std::function<void()> f) {
    dbg->heard(steady_now_ns());
    ManagerCommand c;
    c.kind = ManagerCommand::Kind::Host;
    c.host = std::move(f);
    reply(res, 202, {{"command", ch.post(std::move(c))}, {"status", "queued"}});
  };

  post(R"(/api/v1/components/([^/]+)/force)", [&ch](const Request& req, Response& res) {
    LiveState s;
    if (!published(ch, s, res)) return;
    const auto body = json_body(req, res);
    if (!body) return;
    if (!body->contains("to") || !body->at("to").is_string()) return fail(res, 400, "expected {\"to\": \"STATE\"}");
    const std::string name = req.matches[1], to = body->at("to").get<std::string>();
    if (!machine_state(s, name, to, res)) return;
    const int id = s.shape->find(name);
    if (!s.components[static_cast<std::size_t>(id)].active) return fail(res, 409, name + " is not active: nothing to force");
    ManagerCommand c;
    c.kind = ManagerCommand::Kind::Force;
    c.component = name;
    c.input = to;
    reply(res, 202, {{"command", ch.post(std::move(c))}, {"applies_after_cycle", s.cycle}, {"status", "queued"}});
  });

  if (!dbg) return;
  http.Get("/api/v1/debug", [dbg](const Request&, Response& res) { reply(res, 200, debug_json(dbg->status())); });
  http.Put(R"(/api/v1/breakpoints/([^/]+)/([^/]+))", [&ch, dbg, later](const Request& req, Response& res) {
    LiveState s;
    if (!published(ch, s, res) || !machine_state(s, req.matches[1], req.matches[2], res)) return;
    later(res, [dbg, b = Breakpoint{req.matches[1], req.matches[2]}] { dbg->add(b); });
  });
  http.Delete(R"(/api/v1/breakpoints/([^/]+)/([^/]+))", [dbg, later](const Request& req, Response& res) {
    later(res, [dbg, b = Breakpoint{req.matches[1], req.matches[2]}] { dbg->remove(b); });
  });
  http.Delete("/api/v1/breakpoints", [dbg, later](const Request&, Response& res) { later(res, [dbg] { dbg->clear(); }); });
  post("/api/v1/engine/pause", [dbg, later](const Request&, Response& res) { later(res, [dbg] { dbg->pause(); }); });
  post("/api/v1/engine/resume", [dbg, later](const Request&, Response& res) { later(res, [dbg] { dbg->resume(); }); });
  post("/api/v1/engine/step", [dbg, later](const Request& req, Response& res) {
    const auto body = json_body(req, res, true);
    if (!body) return;
    const auto n = number_member(*body, "cycles", res, 1.0);
    if (!n) return;
    if (*n < 1 || *n > 10000 || *n != std::floor(*n)) return fail(res, 400, "cycles must be a whole number in [1, 10000]");
    later(res, [dbg, k = static_cast<int>(*n)] { dbg->step(k); });
  });
  post("/api/v1/heartbeat", [dbg](const Request&, Response& res) {
    dbg->heard(steady_now_ns());
    reply(res, 200, {{"status", "heard"}});
  });
}

}  // namespace activa::manager
