#include "tools/manager/json_view.hpp"

#include <cmath>

namespace activa::manager {

std::string json_text(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

using nlohmann::json;

namespace {
json finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double us(Nanos n) { return static_cast<double>(n) / 1e3; }
}  // namespace

json value_json(const PortSpec& spec, double v) {
  switch (spec.type) {
    case PortType::Bool:
      return v != 0.0;
    case PortType::Enum:
      return spec.format(v);
    case PortType::Number:
      break;
  }
  return finite(v);
}

std::optional<double> value_from_json(const PortSpec& spec, const json& j, std::string& why) {
  switch (spec.type) {
    case PortType::Bool:
      if (j.is_boolean()) return j.get<bool>() ? 1.0 : 0.0;
      if (j.is_number() && (j.get<double>() == 0.0 || j.get<double>() == 1.0)) return j.get<double>();
      why = spec.name + " is a bool: give true or false";
      return std::nullopt;
    case PortType::Enum:
      if (j.is_string()) {
        const int i = spec.choice_index(j.get<std::string>());
        if (i >= 0) return i;
      } else if (j.is_number_integer() && j.get<long long>() >= 0 &&
                 j.get<long long>() < static_cast<long long>(spec.choices.size())) {
        return static_cast<double>(j.get<long long>());
      }
      {
        std::string list;
        for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
        why = spec.name + " is one of: " + list;
      }
      return std::nullopt;
    case PortType::Number:
      break;
  }
  if (!j.is_number()) {
    why = spec.name + " is a number";
    return std::nullopt;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < spec.min || v > spec.max) {
    why = spec.name + " = " + json_text(j) + " is out of its range [" + spec.format(spec.min) + ", " + spec.format(spec.max) + "]";
    return std::nullopt;
  }
  return v;
}

json port_json(const PortSpec& spec) {
  json p = {{"name", spec.name}, {"type", spec.type_name()}, {"doc", spec.doc}};
  if (spec.type == PortType::Number) {
    p["min"] = finite(spec.min);
    p["max"] = finite(spec.max);
  }
  if (spec.type == PortType::Enum) p["choices"] = spec.choices;
  return p;
}

json stats_json(const StepStats& s) {
  return {{"runs", s.runs},
          {"overruns", s.overruns},
          {"late", s.late},
          {"errors", s.errors},
          {"activations", s.activations},
          {"cpu_us", {{"mean", s.mean() / 1e3}, {"min", us(s.min)}, {"max", us(s.max)}, {"last", us(s.last)}}},
          {"effective_hz", s.effective_hz()}};
}

json holder_name(const LiveState& s, int id) {
  if (id == kHeldByRoot) return "root";
  if (id == kHeldByManager) return "Manager";
  if (id >= 0 && s.shape && static_cast<std::size_t>(id) < s.shape->components.size())
    return s.shape->components[static_cast<std::size_t>(id)].name;
  return nullptr;
}

namespace {

// null: nobody wrote it since it was declared (its default).
json writer_name(const LiveState& s, int w) {
  if (w == Component::kWrittenByManager) return "Manager";
  return w >= 0 ? holder_name(s, w) : json(nullptr);
}

json machine_shape_json(const MachineStructure& m) {
  auto transition = [](const MachineStructure::Transition& t) {
    json o = {{"to", t.to}, {"when", t.when}, {"line", t.line}};
    if (t.hold > 0) o["for"] = t.hold;
    return o;
  };
  json states = json::array();
  for (const auto& st : m.states) {
    json ts = json::array();
    for (const auto& t : st.transitions) ts.push_back(transition(t));
    states.push_back({{"name", st.name}, {"activates", st.activates}, {"transitions", ts}});
  }
  json any = json::array();
  for (const auto& t : m.any) any.push_back(transition(t));
  return {{"file", m.file}, {"initial", m.initial}, {"any", any}, {"states", states}};
}

json guards_json(const std::vector<signed char>& v) {
  json a = json::array();
  for (const signed char g : v) a.push_back(g < 0 ? json(nullptr) : json(g != 0));
  return a;
}

json machine_status_json(const MachineStatus& m, Nanos now) {
  json recent = json::array();
  for (const auto& r : m.recent)
    recent.push_back({{"from", r.from.empty() ? json(nullptr) : json(r.from)}, {"to", r.to}, {"t", nanos_to_seconds(r.t)}});
  json o = {{"state", m.state >= 0 ? json(m.state_name) : json(nullptr)},
            {"time_in_state", m.state >= 0 ? json(nanos_to_seconds(now - m.entered_at)) : json(nullptr)},
            {"any_guards", guards_json(m.any_guards)},
            {"guards", guards_json(m.state_guards)},
            {"transitions", recent}};
  return o;
}

}  // namespace

json component_json(const LiveState& s, int id, bool shape) {
  const ComponentShape& cs = s.shape->components[static_cast<std::size_t>(id)];
  const ComponentLive& c = s.components[static_cast<std::size_t>(id)];
  json holders = json::array();
  for (int h : c.holders) holders.push_back(holder_name(s, h));
  json children = json::array();
  for (const auto& ch : c.children)
    children.push_back({{"name", holder_name(s, ch.id)}, {"role", ch.role == Role::Provider ? "provider" : "modulated"}});
  json inputs = json::array();
  for (std::size_t k = 0; k < cs.inputs.size() && k < c.inputs.size(); ++k) {
    json in = shape ? port_json(cs.inputs[k]) : json{{"name", cs.inputs[k].name}};
    in["value"] = value_json(cs.inputs[k], c.inputs[k]);
    in["written_by"] = writer_name(s, c.writers[k]);
    in["overridden"] = c.overridden[k] != 0;
    if (c.overridden[k]) in["underneath"] = value_json(cs.inputs[k], c.underneath[k]);
    if (shape) in["default"] = value_json(cs.inputs[k], cs.inputs[k].coerce(cs.inputs[k].def));
    inputs.push_back(std::move(in));
  }
  json outputs = json::array();
  for (std::size_t k = 0; k < cs.outputs.size() && k < c.outputs.size(); ++k) {
    json out = shape ? port_json(cs.outputs[k]) : json{{"name", cs.outputs[k].name}};
    out["value"] = value_json(cs.outputs[k], c.outputs[k]);
    outputs.push_back(std::move(out));
  }
  json rate = {{"set_hz", c.rate_hz},
               {"default_hz", cs.default_rate_hz},
               {"behavior_hz", c.behavior_rate_hz > 0 ? json(c.behavior_rate_hz) : json(nullptr)},
               {"manager_hz", c.manager_rate_hz > 0 ? json(c.manager_rate_hz) : json(nullptr)},
               {"effective_hz", c.stats.effective_hz()}};
  json o = {{"name", cs.name},
            {"kind", cs.is_machine ? "behavior" : "c++"},
            {"active", c.active},
            {"manager_holds", c.manager_holds},
            {"holders", holders},
            {"children", children},
            {"rate", rate},
            {"inputs", inputs},
            {"outputs", outputs},
            {"stats", stats_json(c.stats)}};
  if (shape) o["may_activate"] = cs.may_activate;
  if (cs.is_machine) {
    json m = c.has_machine ? machine_status_json(c.machine, s.time) : json::object();
    if (shape) m["structure"] = machine_shape_json(cs.machine);
    o["machine"] = std::move(m);
  }
  return o;
}

json components_json(const LiveState& s, bool shape) {
  json list = json::array();
  if (s.shape)
    for (std::size_t i = 0; i < s.components.size() && i < s.shape->components.size(); ++i)
      list.push_back(component_json(s, static_cast<int>(i), shape));
  json root = json::array(), manager = json::array();
  for (int r : s.root) root.push_back(holder_name(s, r));
  for (int m : s.manager) manager.push_back(holder_name(s, m));
  return {{"cycle", s.cycle},
          {"sim_time", nanos_to_seconds(s.time)},
          {"wall_time", s.wall_time},
          {"cycle_overruns", s.cycle_overruns},
          {"last_command", s.last_command},
          {"root", root},
          {"manager", manager},
          {"components", list}};
}

json stats_table_json(const LiveState& s) {
  json list = json::array();
  if (s.shape)
    for (std::size_t i = 0; i < s.components.size() && i < s.shape->components.size(); ++i) {
      json st = stats_json(s.components[i].stats);
      st["name"] = s.shape->components[i].name;
      st["active"] = s.components[i].active;
      st["rate_hz"] = s.components[i].rate_hz;
      list.push_back(std::move(st));
    }
  return {{"cycle", s.cycle}, {"sim_time", nanos_to_seconds(s.time)}, {"cycle_overruns", s.cycle_overruns}, {"components", list}};
}

json event_json(const ManagerEvent& e) {
  json fields = json::parse(e.fields.empty() ? std::string("{}") : e.fields, nullptr, false);
  if (fields.is_discarded()) fields = {{"text", e.fields}};
  return {{"seq", e.seq}, {"type", e.type}, {"sim_time", e.sim_time}, {"wall_time", e.wall_time}, {"fields", fields}};
}

json diagnostics_json(const Diagnostics& d) {
  json a = json::parse(to_json(d));  // the same shape as `activa check --format json`
  for (std::size_t i = 0; i < d.size() && i < a.size(); ++i) a[i]["text"] = d[i].str();
  return a;
}

}  // namespace activa::manager
