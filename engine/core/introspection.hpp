// Introspection as data: the activation tree, every component's modulations and outputs and its
// statistics, in a plain snapshot that is cheap to take (storage is reused) and easy to serve.
// Names and port specs point into the engine's components: a snapshot is valid while they live.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/core/clock.hpp"
#include "engine/core/component.hpp"

namespace activa {

struct PortValue {
  const PortSpec* spec;
  double value;
};

struct ChildLink {
  int child;  // index into Snapshot::components
  Role role;
};

struct ComponentSnapshot {
  std::string_view name;
  bool active = false;
  int holders = 0;
  double rate_hz = 0;
  std::vector<ChildLink> children;
  std::vector<PortValue> inputs, outputs;
  StepStats stats;
};

struct Snapshot {
  Nanos time = 0;
  std::uint64_t cycle = 0, cycle_overruns = 0;
  std::vector<int> root;     // components the root holds
  std::vector<int> manager;  // components the manager holds
  std::vector<ComponentSnapshot> components;
};

// The activation tree as indented text, then a table of every component's stats.
std::string to_text(const Snapshot& s);
// The activation tree as Graphviz DOT: active components and who holds whom.
std::string to_dot(const Snapshot& s);

}  // namespace activa
