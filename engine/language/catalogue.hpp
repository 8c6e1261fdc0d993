// What the checker and the compiler know about components without running them: every
// registered C++ component's ports and children, and every behaviour file's.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/language/behavior_def.hpp"
#include "engine/core/port.hpp"

namespace activa {

struct ComponentInfo {
  std::string name;
  std::vector<PortSpec> inputs, outputs;
  std::vector<std::string> children;  // components it may activate
  const BehaviorDef* behavior = nullptr;  // null for C++ components

  const PortSpec* input(const std::string& n) const;
  const PortSpec* output(const std::string& n) const;
};

class Catalogue {
 public:
  // The registered C++ components (instantiated once per process to read their declarations).
  static const Catalogue& registered();
  static ComponentInfo describe(const class Component& c);

  void add(ComponentInfo info);
  void add_behavior(const BehaviorDef& def);  // params, outputs + state/state_time, activations
  const ComponentInfo* find(const std::string& name) const;
  const std::map<std::string, ComponentInfo>& all() const { return components_; }

  // The components a set of activated ones brings into view: themselves and, transitively,
  // whatever they may activate.
  std::set<std::string> visible_from(const std::vector<std::string>& activated) const;

 private:
  std::map<std::string, ComponentInfo> components_;
};

// The outputs every state machine has besides its declared ones.
PortSpec state_output_spec(const BehaviorDef& def);
PortSpec state_time_output_spec();
// A var, shown as an output named "var.NAME" so that snapshots and the Manager show it (no
// other file can read it: `Player.var` is no output).
PortSpec var_output_spec(const PortSpec& var);

}  // namespace activa
