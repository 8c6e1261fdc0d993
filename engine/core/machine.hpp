// What a component that is a state machine shows of itself, for tools (the Manager): its shape,
// which changes only when it is reloaded, and where it is now, taken every cycle. The core knows
// nothing of how machines are written; a component that is one overrides Component's
// machine_structure() and machine_status().
#pragma once

#include <string>
#include <vector>

#include "engine/core/clock.hpp"

namespace activa {

struct MachineStructure {
  struct Transition {
    std::string to;
    std::string when;  // the guard as written
    double hold = 0;   // seconds the guard must stay true ("for")
    int line = 0;      // of the transition in its file
  };
  struct State {
    std::string name;
    std::vector<std::string> activates;  // the state's activation set, by component name
    std::vector<Transition> transitions;
  };
  std::string file;
  std::string initial;
  std::vector<Transition> any;  // checked from every state, before the state's own
  std::vector<State> states;
};

struct MachineStatus {
  // Guard values of the last step: 1 true, 0 false, -1 not evaluated (a transition fired
  // before it, or the state was entered after the guards ran).
  static constexpr signed char kNotEvaluated = -1;
  struct Record {
    std::string from, to;
    Nanos t = 0;  // schedule clock
  };
  int state = -1;  // index into MachineStructure::states; -1 while inactive
  std::string state_name;
  Nanos entered_at = 0;
  std::vector<signed char> any_guards;    // one per MachineStructure::any
  std::vector<signed char> state_guards;  // one per transition of the current state
  std::vector<Record> recent;             // the last transitions, oldest first
};

}  // namespace activa
