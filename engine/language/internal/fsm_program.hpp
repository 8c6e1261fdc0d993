// A behaviour file compiled: states, activations and transitions with every Lua expression
// compiled once into its own sandbox, names resolved against a catalogue. Compiling touches
// nothing shared, so it runs off the control loop; link() then binds it to an engine's
// components by name, at the cycle boundary where it is swapped in.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/language/behavior_def.hpp"
#include "engine/language/catalogue.hpp"
#include "engine/core/component.hpp"
#include "engine/files/diagnostic.hpp"
#include "engine/language/internal/lua_sandbox.hpp"
#include "engine/language/internal/native_expr.hpp"

namespace activa {

class Engine;

struct FsmProgram {
  struct Expr {
    int ref = -1;
    // The same expression as a native tree, when it is in the subset (native_expr.hpp); the
    // Lua function stays, for what the tree leaves to Lua (errors, strings Lua may coerce).
    std::shared_ptr<const NativeExpr> native;
    std::string text;
    SourceMark mark;
    mutable bool reported = false;  // run-time failures are reported once per expression
  };
  struct Modulation {
    std::string input;
    int input_index = -1;  // resolved by link()
    PortSpec spec;          // the target input, as compiled against
    bool constant = true;
    double value = 0;
    Expr expr;
  };
  struct Activation {
    std::string component;
    Component* target = nullptr;  // resolved by link()
    Role role = Role::Provider;
    double rate_hz = 0;  // 0: the component's own rate
    bool restart = false;
    std::vector<Modulation> modulations;
  };
  // `set: var, to: ...`: a constant (an enum var's choice) or an expression of the var's type.
  struct Action {
    int var = -1;
    bool constant = false;
    double value = 0;
    Expr expr;
  };
  struct Transition {
    int to = -1;
    Expr guard;
    double hold = 0;
    std::vector<Action> actions;
    bool internal = false;  // no target: the actions run, the state stays
  };
  struct State {
    std::string name;
    std::vector<Activation> activations;
    std::vector<Transition> transitions;
    std::vector<Action> on_enter, on_exit;
  };
  // One output of another component that this file's expressions read.
  // Binding never allocates in Lua (so it needs no protected call on the control loop): every
  // key exists from compile time in a table only the engine can reach (the file reads it
  // through a read-only view), values are numbers, booleans or pre-made strings, never nil.
  struct Binding {
    std::string component, output;
    Component* target = nullptr;
    int index = -1;
    int table_ref = -1;  // the table behind the read-only view named after the component
    int key_ref = -1;    // the field name, as a Lua string
    std::vector<int> choice_refs;  // an enum output's choices, as Lua strings
  };
  // Where native expressions read each binding's output (one per binding, set by link()).
  std::vector<NativeSource> native_sources;


  std::string file;
  std::string component;
  double rate_hz = 10;
  std::vector<PortSpec> params;
  std::vector<PortSpec> vars;     // declared memory, read in Lua by its bare name
  std::vector<PortSpec> outputs;  // declared ones, then state, state_time, then one per var ("var.NAME")
  std::vector<Expr> output_exprs;  // one per declared output
  std::vector<State> states;
  std::vector<Transition> any;
  int initial = 0;
  std::vector<Binding> bindings;
  int params_ref = -1;  // the table behind the params view
  std::vector<int> param_key_refs;
  std::vector<std::vector<int>> param_choice_refs;  // per param: its enum choices as Lua strings
  int state_key_ref = -1, state_time_key_ref = -1;
  std::vector<int> var_key_refs;                  // each var's name, as a Lua string (a key of the bound table)
  std::vector<std::vector<int>> var_choice_refs;  // per var: its enum choices as Lua strings
  std::vector<int> state_name_refs;  // each state's name as a Lua string
  // What the expressions read, so a step binds only that.
  bool reads_state = false, reads_state_time = false;
  std::vector<bool> reads_param;
  std::unique_ptr<LuaSandbox> lua;
  // Every component name the compile looked up (found or not): what else the program depends
  // on besides its own file, so a reload can reuse it while none of those changed.
  std::set<std::string> looked_up;

  int state_index(const std::string& name) const;
  int var_index(const std::string& name) const;
  std::size_t declared_outputs() const { return output_exprs.size(); }
  // Resolves components and port indices by name in `engine`; false with diagnostics if one
  // is missing (the set checker makes that impossible for a checked set).
  bool link(Engine& engine, Diagnostics& diags);
};

// Pushes a port's value (or a var's) as the file's Lua sees it; allocates nothing.
void push_port(lua_State* L, const PortSpec& spec, double v, const std::vector<int>& choice_refs);

// Compiles a parsed file. Reports unknown components, inputs and outputs, values of the wrong
// type or out of range, undefined states, Lua syntax errors, and expressions naming components
// their state cannot see. Returns null if there were errors.
// `structure_reported`: the schema found errors in the file, so an empty or too long expression
// is refused without a finding of its own (the schema reported it).
std::shared_ptr<FsmProgram> compile_behavior(const BehaviorDef& def, const Catalogue& catalogue, Diagnostics& diags,
                                             LuaSandbox::Limits limits = {}, bool structure_reported = false);

}  // namespace activa
