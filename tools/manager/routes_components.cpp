// Component debugging (paper 6.1, Fig. 26): the catalogue, activation, modulation, rates and
// statistics. Names, inputs and values are checked against the last published state, so a
// bad request changes nothing; a good one becomes a command the loop applies next cycle.
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;
using Kind = ManagerCommand::Kind;

namespace {

void queued(Response& res, std::uint64_t id, const LiveState& s) {
  reply(res, 202, {{"command", id}, {"applies_after_cycle", s.cycle + 1}, {"status", "queued"}});
}

}  // namespace

void ManagerServer::Impl::routes() {
  http.Get("/api/v1", [this](const Request&, Response& res) {
    reply(res, 200,
          {{"api", "activa manager"},
           {"version", 1},
           {"backend", parts.backend},
           {"docs", "docs/manager-api.md"},
           {"has", {{"behaviors", parts.behaviors != nullptr}, {"cameras", parts.frames != nullptr}, {"calibration", parts.calibration != nullptr}, {"camera_settings", parts.camera != nullptr}, {"sim", parts.sim != nullptr},
                   {"game", parts.game != nullptr},
                   {"movements", parts.movements != nullptr}, {"trial", parts.trial != nullptr},
                    {"joints", parts.joints != nullptr}}}});
  });
  web_routes();
  component_routes();
  file_routes();
  movement_routes();
  joint_routes();
  sim_routes();
  game_routes();
  camera_routes();
  camera_settings_routes();
  calibration_routes();
  stream_routes();
  debug_routes();
}

void ManagerServer::Impl::component_routes() {
  ManagerChannel& ch = *parts.channel;

  http.Get("/api/v1/components", [this, &ch](const Request&, Response& res) {
    LiveState s;
    if (!published(ch, s, res)) return;
    json j = components_json(s, true);
    if (parts.behaviors_generation) j["behaviors_generation"] = parts.behaviors_generation();
    reply(res, 200, j);
  });
  http.Get(R"(/api/v1/components/([^/]+))", [&ch](const Request& req, Response& res) {
    LiveState s;
    if (!published(ch, s, res)) return;
    const int id = component_id(s, req.matches[1], res);
    if (id >= 0) reply(res, 200, component_json(s, id, true));
  });
  http.Get("/api/v1/snapshot", [this](const Request&, Response& res) {
    res.set_content(*snapshot_text(), "application/json");
  });

  auto activation = [&ch](Kind kind) {
    return [&ch, kind](const Request& req, Response& res) {
      LiveState s;
      if (!published(ch, s, res) || component_id(s, req.matches[1], res) < 0) return;
      ManagerCommand c;
      c.kind = kind;
      c.component = req.matches[1];
      queued(res, ch.post(std::move(c)), s);
    };
  };
  post(R"(/api/v1/components/([^/]+)/activate)", activation(Kind::Activate));
  post(R"(/api/v1/components/([^/]+)/deactivate)", activation(Kind::Deactivate));

  http.Put(R"(/api/v1/components/([^/]+)/inputs/([^/]+))", [&ch](const Request& req, Response& res) {
    LiveState s;
    if (!published(ch, s, res)) return;
    const int id = component_id(s, req.matches[1], res);
    if (id < 0) return;
    const ComponentShape& cs = s.shape->components[static_cast<std::size_t>(id)];
    const int input = cs.input(std::string(req.matches[2]));
    if (input < 0) return fail(res, 404, cs.name + " has no input '" + std::string(req.matches[2]) + "'");
    const auto body = json_body(req, res);
    if (!body) return;
    if (!body->contains("value")) return fail(res, 400, "expected {\"value\": ...}");
    std::string why;
    const auto v = value_from_json(cs.inputs[static_cast<std::size_t>(input)], body->at("value"), why);
    if (!v) return fail(res, 400, cs.name + "." + why);
    ManagerCommand c;
    c.kind = Kind::Override;
    c.component = cs.name;
    c.input = cs.inputs[static_cast<std::size_t>(input)].name;
    c.value = *v;
    queued(res, ch.post(std::move(c)), s);
  });
  auto release = [&ch](const Request& req, Response& res) {
    LiveState s;
    if (!published(ch, s, res)) return;
    const int id = component_id(s, req.matches[1], res);
    if (id < 0) return;
    const ComponentShape& cs = s.shape->components[static_cast<std::size_t>(id)];
    ManagerCommand c;
    c.kind = Kind::Release;
    c.component = cs.name;
    if (req.matches.size() > 2) {
      c.input = req.matches[2];
      if (cs.input(c.input) < 0) return fail(res, 404, cs.name + " has no input '" + c.input + "'");
    }
    queued(res, ch.post(std::move(c)), s);
  };
  http.Delete(R"(/api/v1/components/([^/]+)/inputs/([^/]+))", release);
  http.Delete(R"(/api/v1/components/([^/]+)/inputs)", release);

  auto rate = [&ch](bool set) {
    return [&ch, set](const Request& req, Response& res) {
      LiveState s;
      if (!published(ch, s, res)) return;
      const int id = component_id(s, req.matches[1], res);
      if (id < 0) return;
      double hz = 0;
      if (set) {
        const auto body = json_body(req, res);
        if (!body) return;
        const auto v = number_member(*body, "hz", res);
        if (!v) return;
        if (!(*v >= kMinRateHz && *v <= 1000))
          return fail(res, 400, "hz must be in [0.001, 1000]; DELETE the rate to restore the component's own");
        hz = *v;
      }
      ManagerCommand c;
      c.kind = Kind::SetRate;
      c.component = s.shape->components[static_cast<std::size_t>(id)].name;
      c.value = hz;
      queued(res, ch.post(std::move(c)), s);
    };
  };
  http.Put(R"(/api/v1/components/([^/]+)/rate)", rate(true));
  http.Delete(R"(/api/v1/components/([^/]+)/rate)", rate(false));

  http.Get("/api/v1/stats", [&ch](const Request&, Response& res) {
    LiveState s;
    if (published(ch, s, res)) reply(res, 200, stats_table_json(s));
  });
  post("/api/v1/stats/reset", [&ch](const Request& req, Response& res) {
    LiveState s;
    if (!published(ch, s, res)) return;
    const auto body = json_body(req, res, true);
    if (!body) return;
    ManagerCommand c;
    c.kind = Kind::ResetStats;
    if (body->contains("component")) {
      if (!body->at("component").is_string()) return fail(res, 400, "\"component\" must be a name");
      if (component_id(s, body->at("component").get<std::string>(), res) < 0) return;
      c.component = body->at("component").get<std::string>();
    }
    queued(res, ch.post(std::move(c)), s);
  });

  http.Get("/api/v1/events", [&ch](const Request& req, Response& res) {
    std::uint64_t since = 0;
    if (req.has_param("since")) {
      try {
        since = std::stoull(req.get_param_value("since"));
      } catch (const std::exception&) {
        return fail(res, 400, "since must be an event number");
      }
    }
    std::vector<ManagerEvent> events;
    const std::uint64_t last = ch.events_since(since, events);
    json list = json::array();
    for (const auto& e : events) list.push_back(event_json(e));
    reply(res, 200, {{"last", last}, {"events", list}});
  });
}

}  // namespace activa::manager
