// A state machine's declared memory: vars change only here, by actions run at a transition;
// each change goes to the file's Lua (read by the bare name), to the output var.NAME and to
// the host's event log; a reload carries them over by name and type.
#include <lua.hpp>

#include <string>

#include "engine/language/behavior_events.hpp"
#include "engine/language/fsm_component.hpp"

namespace activa {
namespace {

// An action's value as the var takes it: a number for a number var, a bool for a bool var, one
// of its choices by name for an enum var; otherwise false, with what was given, for the report.
// The same for a native result and for one Lua left on its stack.
bool var_value(const NativeValue& r, const PortSpec& spec, double& v, std::string& gave) {
  const bool is_string = r.kind == NativeValue::Kind::String;
  bool ok = false;
  switch (spec.type) {
    case PortType::Number:
      ok = r.is_number();
      v = ok ? spec.coerce(r.as_double()) : 0;
      break;
    case PortType::Bool:
      ok = r.kind == NativeValue::Kind::Bool;
      v = ok && r.b ? 1 : 0;
      break;
    case PortType::Enum:
      v = is_string ? spec.choice_index(r.str()) : -1;
      ok = v >= 0;
      break;
  }
  if (!ok) gave = spec.type == PortType::Enum && is_string ? "a string that is not one of its values" : r.type_name();
  return ok;
}

bool var_value(lua_State* L, const PortSpec& spec, double& v, std::string& gave) {
  const int type = lua_type(L, -1);
  bool ok = false;
  switch (spec.type) {
    case PortType::Number:
      ok = type == LUA_TNUMBER;
      v = ok ? spec.coerce(lua_tonumber(L, -1)) : 0;
      break;
    case PortType::Bool:
      ok = type == LUA_TBOOLEAN;
      v = ok && lua_toboolean(L, -1) ? 1 : 0;
      break;
    case PortType::Enum:
      v = type == LUA_TSTRING ? spec.choice_index(lua_tostring(L, -1)) : -1;
      ok = v >= 0;
      break;
  }
  if (!ok) gave = spec.type == PortType::Enum && type == LUA_TSTRING ? "a string that is not one of its values" : lua_typename(L, type);
  return ok;
}

}  // namespace

void FsmComponent::set_var(std::size_t i, double v, const Context* ctx) {
  const FsmProgram& p = *program_;
  const PortSpec& spec = p.vars[i];
  lua_State* L = p.lua->state();
  lua_rawgeti(L, LUA_REGISTRYINDEX, p.lua->bound_ref());
  lua_rawgeti(L, LUA_REGISTRYINDEX, p.var_key_refs[i]);
  push_port(L, spec, v, p.var_choice_refs[i]);  // the key exists: setting it allocates nothing
  lua_rawset(L, -3);
  lua_pop(L, 1);
  set_output(var_out_ + static_cast<int>(i), v);
  const bool changed = vars_[i] != v;
  vars_[i] = v;
  if (!changed || !ctx) return;
  if (const auto* events = ctx->find<BehaviorEvents>(); events && events->on_var) events->on_var(*this, spec.name, spec.format(v));
}

void FsmComponent::run_actions(const std::vector<FsmProgram::Action>& actions, const Context& ctx) {
  const FsmProgram& p = *program_;
  lua_State* L = p.lua->state();
  for (const auto& a : actions) {
    const auto i = static_cast<std::size_t>(a.var);
    if (a.constant) {
      set_var(i, a.value, &ctx);
      continue;
    }
    if (a.expr.ref < 0) continue;
    const PortSpec& spec = p.vars[i];
    double v = 0;
    bool ok = false;
    std::string gave;
    if (NativeValue r; native(a.expr, ctx, r)) {
      ok = var_value(r, spec, v, gave);
    } else if (!p.lua->call(a.expr.ref, error_)) {
      report(a.expr, error_, ctx, "the var keeps its value");
      continue;
    } else {
      ok = var_value(L, spec, v, gave);
      lua_pop(L, 1);
    }
    if (ok)
      set_var(i, v, &ctx);
    else
      report(a.expr, "gives " + gave + ", which var '" + spec.name + "' (" + std::string(spec.type_name()) + ") cannot take",
             ctx, "the var keeps its value");
  }
}

void FsmComponent::carry_vars(const FsmProgram& old) {
  const FsmProgram& p = *program_;
  std::vector<double> values;
  for (std::size_t i = 0; i < p.vars.size(); ++i) {
    const PortSpec& v = p.vars[i];
    double value = v.def;
    const int o = old.var_index(v.name);
    if (o >= 0 && static_cast<std::size_t>(o) < vars_.size() && old.vars[static_cast<std::size_t>(o)].type == v.type) {
      const double live = vars_[static_cast<std::size_t>(o)];
      if (v.type != PortType::Enum) {
        value = v.coerce(live);
      } else {
        const auto& choices = old.vars[static_cast<std::size_t>(o)].choices;
        const int c = live >= 0 && live < static_cast<double>(choices.size()) ? v.choice_index(choices[static_cast<std::size_t>(live)]) : -1;
        if (c >= 0) value = c;
      }
    }
    values.push_back(value);
  }
  vars_ = values;
  for (std::size_t i = 0; i < vars_.size(); ++i) set_var(i, vars_[i], nullptr);
}

}  // namespace activa
