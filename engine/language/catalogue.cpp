#include "engine/language/catalogue.hpp"

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"

namespace activa {

namespace {
const PortSpec* by_name(const std::vector<PortSpec>& ports, const std::string& n) {
  for (const auto& p : ports)
    if (p.name == n) return &p;
  return nullptr;
}
}  // namespace

const PortSpec* ComponentInfo::input(const std::string& n) const { return by_name(inputs, n); }
const PortSpec* ComponentInfo::output(const std::string& n) const { return by_name(outputs, n); }

ComponentInfo Catalogue::describe(const Component& comp) {
  ComponentInfo info;
  info.name = comp.name();
  info.inputs = comp.inputs();
  info.outputs = comp.outputs();
  for (const auto& d : comp.declared_children()) info.children.push_back(d.name);
  return info;
}

const Catalogue& Catalogue::registered() {
  static const Catalogue cat = [] {
    Catalogue c;
    for (const auto& r : registered_components()) c.add(describe(*r.make()));
    return c;
  }();
  return cat;
}


void Catalogue::add(ComponentInfo info) {
  const std::string name = info.name;
  components_[name] = std::move(info);
}

PortSpec state_output_spec(const BehaviorDef& def) {
  PortSpec p;
  p.name = "state";
  p.type = PortType::Enum;
  for (const auto& s : def.states) p.choices.push_back(s.name);
  p.min = 0;
  p.max = p.choices.empty() ? 0 : static_cast<double>(p.choices.size() - 1);
  p.doc = "the current state";
  return p;
}

PortSpec state_time_output_spec() {
  PortSpec p;
  p.name = "state_time";
  p.doc = "seconds in the current state";
  return p;
}

PortSpec var_output_spec(const PortSpec& var) {
  PortSpec p = var;
  p.name = "var." + var.name;
  if (p.doc.empty()) p.doc = "a var (declared memory)";
  return p;
}

void Catalogue::add_behavior(const BehaviorDef& def) {
  ComponentInfo info;
  info.name = def.component;
  info.behavior = &def;
  for (const auto& p : def.params) info.inputs.push_back(p.spec);
  for (const auto& o : def.outputs) info.outputs.push_back(o.spec);
  info.outputs.push_back(state_output_spec(def));
  info.outputs.push_back(state_time_output_spec());
  for (const auto& v : def.vars) info.outputs.push_back(var_output_spec(v.spec));
  std::set<std::string> kids;
  for (const auto& s : def.states)
    for (const auto& a : s.activate) kids.insert(a.component);
  info.children.assign(kids.begin(), kids.end());
  add(std::move(info));
}

const ComponentInfo* Catalogue::find(const std::string& name) const {
  auto it = components_.find(name);
  return it == components_.end() ? nullptr : &it->second;
}

std::set<std::string> Catalogue::visible_from(const std::vector<std::string>& activated) const {
  std::set<std::string> seen;
  std::vector<std::string> todo(activated.begin(), activated.end());
  while (!todo.empty()) {
    std::string n = std::move(todo.back());
    todo.pop_back();
    if (!seen.insert(n).second) continue;
    if (const ComponentInfo* c = find(n))
      for (const auto& k : c->children) todo.push_back(k);
  }
  return seen;
}

}  // namespace activa
