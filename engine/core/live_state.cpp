#include "engine/core/live_state.hpp"

#include <chrono>

#include "engine/core/engine.hpp"

namespace activa {

int ComponentShape::input(std::string_view n) const { return port_index(inputs, n); }
int ComponentShape::output(std::string_view n) const { return port_index(outputs, n); }

int EngineShape::find(std::string_view name) const {
  for (std::size_t i = 0; i < components.size(); ++i)
    if (components[i].name == name) return static_cast<int>(i);
  return -1;
}

std::shared_ptr<const EngineShape> EngineShape::of(const Engine& engine) {
  auto s = std::make_shared<EngineShape>();
  s->version = engine.shape_version();
  for (const auto& c : engine.components()) {
    ComponentShape& o = s->components.emplace_back();
    o.name = c->name();
    o.default_rate_hz = c->default_rate_hz();
    o.inputs = c->inputs();
    o.outputs = c->outputs();
    for (const auto& d : c->declared_children()) o.may_activate.push_back(d.name);
    o.is_machine = c->machine_structure(o.machine);
  }
  return s;
}

void LiveState::take(const Engine& e) {
  if (!shape || shape->version != e.shape_version()) shape = EngineShape::of(e);
  cycle = e.cycles();
  cycle_overruns = e.cycle_overruns();
  time = e.clock().now();
  wall_time = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const auto& all = e.components();
  components.resize(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Component& c = *all[i];
    ComponentLive& o = components[i];
    o.active = c.active();
    o.manager_holds = e.manager_holds(c);
    o.holders.clear();
    o.children.clear();
    for (const auto& edge : c.held()) o.children.push_back({edge.child->id(), edge.role});
    o.rate_hz = c.rate_hz();
    o.behavior_rate_hz = c.behavior_rate_hz();
    o.manager_rate_hz = c.manager_rate_hz();
    const std::size_t n_in = c.inputs().size();
    o.inputs.resize(n_in);
    o.writers.resize(n_in);
    o.overridden.resize(n_in);
    o.underneath.resize(n_in);
    for (std::size_t k = 0; k < n_in; ++k) {
      const int ki = static_cast<int>(k);
      o.inputs[k] = c.input(ki);
      o.writers[k] = c.input_writer(ki);
      o.overridden[k] = c.input_overridden(ki);
      o.underneath[k] = o.overridden[k] ? c.input_underneath(ki) : o.inputs[k];
    }
    o.outputs.resize(c.outputs().size());
    for (std::size_t k = 0; k < o.outputs.size(); ++k) o.outputs[k] = c.output(static_cast<int>(k));
    o.stats = c.stats();
    o.has_machine = c.machine_status(o.machine);
  }
  root.clear();
  for (const auto& edge : e.root_held()) {
    root.push_back(edge.child->id());
    components[static_cast<std::size_t>(edge.child->id())].holders.push_back(kHeldByRoot);
  }
  manager.clear();
  for (const auto& edge : e.manager().held()) {
    manager.push_back(edge.child->id());
    components[static_cast<std::size_t>(edge.child->id())].holders.push_back(kHeldByManager);
  }
  for (std::size_t i = 0; i < all.size(); ++i)
    for (const auto& ch : components[i].children)
      components[static_cast<std::size_t>(ch.id)].holders.push_back(static_cast<int>(i));
}

}  // namespace activa
