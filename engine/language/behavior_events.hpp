// What state machines tell their host: transitions (for event logs) and run-time diagnostics
// (a failing guard, reported once). Provided as an engine service; without one, diagnostics go
// to stderr.
#pragma once

#include <functional>
#include <string>

#include "engine/files/diagnostic.hpp"

namespace activa {

class Component;

struct BehaviorEvents {
  std::function<void(const Component& fsm, const std::string& from, const std::string& to)> on_transition;
  std::function<void(const Diagnostic&)> on_diagnostic;
};

}  // namespace activa
