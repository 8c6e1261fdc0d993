// What state machines tell their host: transitions and var changes (for event logs) and run-time diagnostics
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
  // A var an action changed (its new value as text: "3", "true", "kick_front_left").
  std::function<void(const Component& fsm, const std::string& var, const std::string& value)> on_var;
};

}  // namespace activa
