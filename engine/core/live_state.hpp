// The engine as the Manager sees it, copied out of the control loop for other threads: the
// components' ports and machines (their shape, rebuilt only when it changes, shared between
// copies) and every cycle's values, activation tree and statistics. Plain data that owns all
// it holds, so it stays valid after a reload replaced the ports it was taken from.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/component.hpp"
#include "engine/core/machine.hpp"
#include "engine/core/port.hpp"

namespace activa {

class Engine;

struct ComponentShape {
  std::string name;
  double default_rate_hz = 0;
  std::vector<PortSpec> inputs, outputs;
  std::vector<std::string> may_activate;  // the children it declares
  bool is_machine = false;
  MachineStructure machine;  // is_machine only

  int input(std::string_view n) const;
  int output(std::string_view n) const;
};

struct EngineShape {
  std::uint64_t version = 0;  // Engine::shape_version() when it was taken
  std::vector<ComponentShape> components;  // by Component::id()

  int find(std::string_view name) const;
  static std::shared_ptr<const EngineShape> of(const Engine& engine);
};

// Holders besides components (ids >= 0).
constexpr int kHeldByRoot = -1;
constexpr int kHeldByManager = -2;

struct ComponentLive {
  bool active = false;
  bool manager_holds = false;
  std::vector<int> holders;  // component ids, kHeldByRoot, kHeldByManager
  struct Child {
    int id;
    Role role;
  };
  std::vector<Child> children;  // what it holds now
  double rate_hz = 0, behavior_rate_hz = 0, manager_rate_hz = 0;
  std::vector<double> inputs;
  std::vector<int> writers;  // Component::input_writer()
  std::vector<unsigned char> overridden;
  std::vector<double> underneath;  // while overridden: what the holders wrote
  std::vector<double> outputs;
  StepStats stats;
  bool has_machine = false;
  MachineStatus machine;
};

struct LiveState {
  std::shared_ptr<const EngineShape> shape;
  std::uint64_t cycle = 0, cycle_overruns = 0;
  Nanos time = 0;          // schedule clock
  double wall_time = 0;    // seconds since the epoch, when it was taken
  std::uint64_t last_command = 0;  // id of the last manager command applied
  std::vector<int> root, manager;  // what the root and the manager hold
  std::vector<ComponentLive> components;  // by id, parallel to shape->components

  // Fills from the engine, reusing the storage: no allocation once sizes are reached.
  void take(const Engine& engine);
};

}  // namespace activa
