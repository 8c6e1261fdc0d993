#include "engine/language/fsm_component.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cstdio>
#include <utility>

#include "engine/language/behavior_events.hpp"
#include "engine/core/engine.hpp"

namespace activa {
namespace {

// A modulation's value as the input takes it: a number, a bool (as 0/1, also into a number
// input), an enum input's choice by name; false if the input cannot take it. The same for a
// native result and for one Lua left on its stack.
bool input_value(const NativeValue& r, const PortSpec& spec, double& v) {
  if (spec.type == PortType::Bool) {
    v = r.truthy() ? 1 : 0;
  } else if (r.is_number()) {
    v = r.as_double();
  } else if (r.kind == NativeValue::Kind::Bool && spec.type == PortType::Number) {
    v = r.b ? 1 : 0;
  } else if (r.kind == NativeValue::Kind::String && spec.type == PortType::Enum) {
    v = spec.choice_index(r.str());
    return v >= 0;
  } else {
    return false;
  }
  return true;
}

bool input_value(lua_State* L, const PortSpec& spec, double& v) {
  if (spec.type == PortType::Bool) {
    v = lua_toboolean(L, -1) ? 1 : 0;
  } else if (lua_type(L, -1) == LUA_TNUMBER) {
    v = lua_tonumber(L, -1);
  } else if (lua_type(L, -1) == LUA_TBOOLEAN && spec.type == PortType::Number) {
    v = lua_toboolean(L, -1) ? 1 : 0;
  } else if (lua_type(L, -1) == LUA_TSTRING && spec.type == PortType::Enum) {
    v = spec.choice_index(lua_tostring(L, -1));
    return v >= 0;
  } else {
    return false;
  }
  return true;
}

}  // namespace

FsmComponent::FsmComponent(std::shared_ptr<FsmProgram> program)
    : Component(program->component, program->rate_hz), program_(std::move(program)) {
  declare_ports(*program_, nullptr);
  // The program's Lua already holds every var at its default (compile_behavior put it there).
  for (const auto& v : program_->vars) vars_.push_back(v.def);
  for (std::size_t i = 0; i < vars_.size(); ++i) set_output(var_out_ + static_cast<int>(i), vars_[i]);
}

void FsmComponent::adopt_ports(const FsmProgram& program) {
  std::vector<double> params;
  for (std::size_t i = 0; i < inputs().size(); ++i) params.push_back(input(static_cast<int>(i)));
  declare_ports(program, &params);
}

void FsmComponent::declare_ports(const FsmProgram& program, const std::vector<double>* keep) {
  // Across a reload a param keeps a value someone set (a parent's modulation); one still at its
  // old default takes the new default, so editing a default takes effect.
  // A manager override stays in force across a reload, as it would across any other change.
  std::vector<std::pair<std::string, double>> old, overridden;
  if (keep)
    for (std::size_t i = 0; i < inputs().size(); ++i) {
      const int k = static_cast<int>(i);
      const double written = input_overridden(k) ? input_underneath(k) : (*keep)[i];
      if (written != inputs()[i].coerce(inputs()[i].def)) old.emplace_back(inputs()[i].name, written);
      if (input_overridden(k)) overridden.emplace_back(inputs()[i].name, (*keep)[i]);
    }
  clear_ports();
  for (const auto& p : program.params) declare_input(p);
  for (const auto& o : program.outputs) declare_output(o);
  for (const auto& [name, v] : old)
    if (const int i = input_index(name); i >= 0) set_input(i, v);
  for (const auto& [name, v] : overridden)
    if (const int i = input_index(name); i >= 0 && engine()) engine()->override_input(*this, i, v);
  ports_of_ = &program;
  state_out_ = output_index("state");
  state_time_out_ = output_index("state_time");
  var_out_ = program.vars.empty() ? -1 : output_index(var_output_spec(program.vars.front()).name);
}

const std::string& FsmComponent::state_name() const {
  static const std::string none;
  return state_ >= 0 ? program_->states[static_cast<std::size_t>(state_)].name : none;
}

void FsmComponent::report(const FsmProgram::Expr& e, const std::string& what, const Context& ctx, const char* effect) {
  if (e.reported) return;
  e.reported = true;
  std::string msg;
  const int line = LuaSandbox::split_message(what, msg);
  SourceMark at = e.mark;
  if (line > 0 && line != at.line) {
    at.line = line;
    at.col = 1;
  }
  const Diagnostic d = error_at(at, msg + " in `" + e.text + "` (" + effect + "; reported once)");
  const auto* events = ctx.find<BehaviorEvents>();
  if (events && events->on_diagnostic)
    events->on_diagnostic(d);
  else
    std::fprintf(stderr, "%s\n", d.str().c_str());
}

void FsmComponent::bind_state(const Context& ctx) {
  const FsmProgram& p = *program_;
  if (lua_stale_ || (!p.reads_state && !p.reads_state_time)) return;  // stale: bind() will bind it all
  lua_State* L = p.lua->state();
  lua_rawgeti(L, LUA_REGISTRYINDEX, p.lua->bound_ref());
  if (p.reads_state && state_ >= 0) {  // before the first state is entered it reads false
    lua_rawgeti(L, LUA_REGISTRYINDEX, p.state_key_ref);
    lua_rawgeti(L, LUA_REGISTRYINDEX, p.state_name_refs[static_cast<std::size_t>(state_)]);
    lua_rawset(L, -3);
  }
  if (p.reads_state_time) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, p.state_time_key_ref);
    lua_pushnumber(L, nanos_to_seconds(ctx.now() - entered_at_));
    lua_rawset(L, -3);
  }
  lua_pop(L, 1);
}


// The frozen snapshot: only the outputs this file reads, its params, its state. Nothing else
// runs during this component's step, so the values cannot change under its expressions.
void FsmComponent::bind(const Context& ctx) {
  const FsmProgram& p = *program_;
  lua_State* L = p.lua->state();
  lua_stale_ = false;
  for (const auto& b : p.bindings) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, b.table_ref);
    lua_rawgeti(L, LUA_REGISTRYINDEX, b.key_ref);
    push_port(L, b.target->outputs()[static_cast<std::size_t>(b.index)], b.target->output(b.index), b.choice_refs);
    lua_rawset(L, -3);
    lua_pop(L, 1);
  }
  if (!p.param_key_refs.empty()) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, p.params_ref);
    for (std::size_t i = 0; i < p.param_key_refs.size(); ++i) {
      if (!p.reads_param[i]) continue;
      lua_rawgeti(L, LUA_REGISTRYINDEX, p.param_key_refs[i]);
      push_port(L, inputs()[i], input(static_cast<int>(i)), p.param_choice_refs[i]);
      lua_rawset(L, -3);
    }
    lua_pop(L, 1);
  }
  bind_state(ctx);
}

NativeFrame FsmComponent::frame(const Context& ctx) const {
  const FsmProgram& p = *program_;
  NativeFrame f;
  f.params = input_values();
  f.vars = vars_.data();
  f.outputs = p.native_sources.data();
  f.state = state_ >= 0 ? &p.states[static_cast<std::size_t>(state_)].name : nullptr;
  f.state_time = nanos_to_seconds(ctx.now() - entered_at_);
  return f;
}

bool FsmComponent::native(const FsmProgram::Expr& e, const Context& ctx, NativeValue& out) {
  if (e.native && e.native->eval(frame(ctx), out) == NativeExpr::Status::Value) return true;
  // An error (Lua reports it, with its own message) or a case only Lua decides: run it there.
  if (lua_stale_) bind(ctx);
  return false;
}

bool FsmComponent::guard(const FsmProgram::Expr& e, const Context& ctx) {
  if (e.ref < 0) return false;
  if (NativeValue v; native(e, ctx, v)) return v.truthy();
  lua_State* L = program_->lua->state();
  if (!program_->lua->call(e.ref, error_)) {
    report(e, error_, ctx);
    return false;
  }
  const bool v = lua_toboolean(L, -1) != 0;
  lua_pop(L, 1);
  return v;
}

bool FsmComponent::fires(const FsmProgram::Transition& t, Nanos& since, signed char& value, const Context& ctx) {
  const bool v = guard(t.guard, ctx);
  value = v ? 1 : 0;
  if (t.hold <= 0) return v;
  if (!v) {
    since = -1;
    return false;
  }
  if (since < 0) since = ctx.now();
  return ctx.now() - since >= seconds_to_nanos(t.hold);
}

void FsmComponent::transfer(const FsmProgram::State* from, const FsmProgram::State& to, bool entering) {
  Engine& e = *engine();
  if (from)
    for (const auto& a : from->activations) {
      if (!a.target) continue;
      bool kept = false;
      for (const auto& b : to.activations) kept = kept || b.target == a.target;
      if (!kept) {
        if (a.rate_hz > 0) e.set_rate(*a.target, 0);
        release(*a.target);
      }
    }
  for (const auto& a : to.activations) {
    if (!a.target) continue;
    if (entering && a.restart && holds(*a.target)) release(*a.target);
    activate(*a.target, a.role);
    if (a.rate_hz > 0) e.set_rate(*a.target, a.rate_hz);
  }
}

void FsmComponent::enter(int s, const Context& ctx, const FsmProgram::Transition* via) {
  const FsmProgram::State* from = state_ >= 0 ? &program_->states[static_cast<std::size_t>(state_)] : nullptr;
  enter_from(from, state_name(), s, ctx, from ? &from->on_exit : nullptr, via ? &via->actions : nullptr);
}

void FsmComponent::enter_from(const FsmProgram::State* from, const std::string& from_name, int s, const Context& ctx,
                              const std::vector<FsmProgram::Action>* exits, const std::vector<FsmProgram::Action>* via) {
  const FsmProgram& p = *program_;
  // Actions in order, at the moment of the transition: the old state's on_exit (still in it),
  // the transition's do:, then (in the new state) its on_enter.
  if (exits) run_actions(*exits, ctx);
  if (via) run_actions(*via, ctx);
  state_ = s;
  entered_at_ = ctx.now();
  hold_state_.assign(p.states[static_cast<std::size_t>(s)].transitions.size(), -1);
  state_values_.assign(hold_state_.size(), MachineStatus::kNotEvaluated);
  for (auto& h : hold_any_) h = -1;
  MachineStatus::Record& r = recent_[recent_count_++ % kRecent];
  r.from.assign(from_name);
  r.to.assign(p.states[static_cast<std::size_t>(s)].name);
  r.t = ctx.now();
  transfer(from, p.states[static_cast<std::size_t>(s)], true);
  if (const auto* events = ctx.find<BehaviorEvents>(); events && events->on_transition)
    events->on_transition(*this, from_name, state_name());
  set_output(state_out_, state_);
  set_output(state_time_out_, 0);
  const auto& entry = p.states[static_cast<std::size_t>(s)].on_enter;
  if (!entry.empty()) {
    bind_state(ctx);
    run_actions(entry, ctx);
  }
}

void FsmComponent::on_start(const Context& ctx) {
  bind(ctx);  // the initial state's on_enter reads the world as it is now
  state_ = -1;
  hold_any_.assign(program_->any.size(), -1);
  any_values_.assign(program_->any.size(), MachineStatus::kNotEvaluated);
  enter(program_->initial, ctx);
}

void FsmComponent::on_stop(const Context&) {
  // The engine releases the children next; rates this state overrode go back to their own.
  if (state_ < 0) return;
  for (const auto& a : program_->states[static_cast<std::size_t>(state_)].activations)
    if (a.target && a.rate_hz > 0) engine()->set_rate(*a.target, 0);
  state_ = -1;
  forced_ = -1;
}

bool FsmComponent::force_state(const std::string& state) {
  const int s = active() && program_ ? program_->state_index(state) : -1;
  if (s < 0) return false;
  forced_ = s;
  return true;
}

void FsmComponent::apply_modulations(const Context& ctx) {
  const FsmProgram& p = *program_;
  lua_State* L = p.lua->state();
  for (const auto& a : p.states[static_cast<std::size_t>(state_)].activations) {
    if (!a.target) continue;
    for (const auto& m : a.modulations) {
      if (m.constant) {
        a.target->set_input(m.input_index, m.value);
        continue;
      }
      double v = 0;
      bool ok = false;
      if (NativeValue r; m.expr.ref >= 0 && native(m.expr, ctx, r)) {
        ok = input_value(r, m.spec, v);
      } else if (m.expr.ref < 0 || !p.lua->call(m.expr.ref, error_)) {
        if (m.expr.ref >= 0) report(m.expr, error_, ctx);
        continue;  // the input keeps its previous value
      } else {
        ok = input_value(L, m.spec, v);
        lua_pop(L, 1);
      }
      if (ok)
        a.target->set_input(m.input_index, v);
      else
        report(m.expr, "gives a value that " + a.component + "." + m.input + " (" + std::string(m.spec.type_name()) +
                           ") cannot take",
               ctx);
    }
  }
}

void FsmComponent::step(const Context& ctx) {
  const FsmProgram& p = *program_;
  // The Lua tables are bound when the first expression that runs in Lua needs them
  // (native()): a step whose expressions all ran natively binds nothing. Nothing else runs
  // during the step, so binding later in it binds the same values.
  lua_stale_ = true;
  // Any-state transitions first, so a safety transition (Fallen) cannot be shadowed.
  bool fired = false;
  for (auto& v : any_values_) v = MachineStatus::kNotEvaluated;
  for (auto& v : state_values_) v = MachineStatus::kNotEvaluated;
  if (forced_ >= 0) {  // the Manager's forced transition comes before every guard
    enter(std::exchange(forced_, -1), ctx);
    fired = true;
  }
  for (std::size_t i = 0; i < p.any.size() && !fired; ++i) {
    const auto& t = p.any[i];
    if (t.to == state_ || t.to < 0) {
      hold_any_[i] = -1;
      continue;  // already there: an any-transition does not re-enter its own target
    }
    if (fires(t, hold_any_[i], any_values_[i], ctx)) {
      enter(t.to, ctx, &t);
      fired = true;
    }
  }
  const auto& trans = p.states[static_cast<std::size_t>(state_)].transitions;
  for (std::size_t i = 0; i < trans.size() && !fired; ++i) {
    const auto& t = trans[i];
    if ((t.to < 0 && !t.internal) || !fires(t, hold_state_[i], state_values_[i], ctx)) continue;
    fired = true;
    if (t.internal)
      run_actions(t.actions, ctx);  // the state stays: never exited, its time goes on
    else
      enter(t.to, ctx, &t);
  }
  if (fired) bind_state(ctx);  // at most one transition per step: no A->B->A spin in a cycle
  apply_modulations(ctx);
  lua_State* L = p.lua->state();
  for (std::size_t i = 0; i < p.output_exprs.size(); ++i) {
    const auto& e = p.output_exprs[i];
    // As for a value from Lua, below; a string for a number output is Lua's to convert.
    if (NativeValue r; e.ref >= 0 && native(e, ctx, r) &&
                       (r.kind != NativeValue::Kind::String || outputs()[i].type == PortType::Enum)) {
      const PortSpec& spec = outputs()[i];
      const double v = r.kind == NativeValue::Kind::Bool     ? (r.b ? 1 : 0)
                       : r.kind == NativeValue::Kind::String ? spec.choice_index(r.str())
                       : r.is_number()                       ? r.as_double()
                                                             : 0;  // nil, as lua_tonumber reads it
      set_output(static_cast<int>(i), spec.coerce(v));
      continue;
    }
    if (lua_stale_) bind(ctx);
    if (e.ref < 0 || !p.lua->call(e.ref, error_)) {
      if (e.ref >= 0) report(e, error_, ctx);
      continue;
    }
    const PortSpec& spec = outputs()[i];
    double v = 0;
    if (lua_type(L, -1) == LUA_TBOOLEAN)
      v = lua_toboolean(L, -1) ? 1 : 0;
    else if (lua_type(L, -1) == LUA_TSTRING && spec.type == PortType::Enum)
      v = spec.choice_index(lua_tostring(L, -1));
    else
      v = lua_tonumber(L, -1);
    lua_pop(L, 1);
    set_output(static_cast<int>(i), spec.coerce(v));
  }
  set_output(state_out_, state_);
  set_output(state_time_out_, nanos_to_seconds(ctx.now() - entered_at_));
}

std::shared_ptr<FsmProgram> FsmComponent::swap(std::shared_ptr<FsmProgram> program) {
  std::shared_ptr<FsmProgram> old = std::move(program_);
  program_ = std::move(program);
  lua_stale_ = true;  // the new program's tables were never bound
  forced_ = -1;  // an index into the old program's states
  if (ports_of_ != program_.get()) adopt_ports(*program_);  // the caller did not: do it now
  set_default_rate(program_->rate_hz);
  carry_vars(*old);
  if (!active()) {
    state_ = -1;
    return old;
  }
  const FsmProgram::State* from = state_ >= 0 ? &old->states[static_cast<std::size_t>(state_)] : nullptr;
  const int kept = from ? program_->state_index(from->name) : -1;
  hold_any_.assign(program_->any.size(), -1);
  any_values_.assign(program_->any.size(), MachineStatus::kNotEvaluated);
  if (kept >= 0) {
    state_ = kept;  // same state, same time in state: never exited and re-entered
    hold_state_.assign(program_->states[static_cast<std::size_t>(kept)].transitions.size(), -1);
    state_values_.assign(hold_state_.size(), MachineStatus::kNotEvaluated);
    transfer(from, program_->states[static_cast<std::size_t>(kept)], false);
  } else {
    const std::string from_name = from ? from->name : std::string();
    const Context ctx(*engine(), engine()->services(), engine()->clock().now(), 0);
    state_ = -1;  // an index into the old program's states
    bind(ctx);    // the new program's tables, for the new initial state's on_enter
    enter_from(from, from_name, program_->initial, ctx, nullptr, nullptr);  // the old on_exit is the old program's
  }
  set_output(state_out_, state_);
  return old;
}

bool FsmComponent::machine_structure(MachineStructure& out) const {
  const FsmProgram& p = *program_;
  auto transition = [&](const FsmProgram::Transition& t, const std::string& owner) {
    MachineStructure::Transition o;
    o.to = t.to >= 0 ? p.states[static_cast<std::size_t>(t.to)].name : std::string();
    if (t.internal) o.to = owner;  // drawn as a loop on its state
    o.when = t.guard.text;
    o.hold = t.hold;
    o.line = t.guard.mark.line;
    return o;
  };
  out = MachineStructure{};
  out.file = p.file;
  out.initial = p.states.empty() ? std::string() : p.states[static_cast<std::size_t>(p.initial)].name;
  for (const auto& t : p.any) out.any.push_back(transition(t, std::string()));
  for (const auto& s : p.states) {
    MachineStructure::State& o = out.states.emplace_back();
    o.name = s.name;
    for (const auto& a : s.activations) o.activates.push_back(a.component);
    for (const auto& t : s.transitions) o.transitions.push_back(transition(t, s.name));
  }
  return true;
}

// Every cycle for the Manager's snapshot: assignments reuse the storage, so once the strings
// and vectors have grown to their size this allocates nothing.
bool FsmComponent::machine_status(MachineStatus& out) const {
  out.state = active() ? state_ : -1;
  out.state_name.assign(out.state >= 0 ? state_name() : std::string_view());
  out.entered_at = entered_at_;
  out.any_guards.assign(any_values_.begin(), any_values_.end());
  out.state_guards.assign(state_values_.begin(), state_values_.end());
  const std::size_t n = std::min(recent_count_, kRecent);
  out.recent.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const MachineStatus::Record& r = recent_[(recent_count_ - n + i) % kRecent];
    out.recent[i].from.assign(r.from);
    out.recent[i].to.assign(r.to);
    out.recent[i].t = r.t;
  }
  return true;
}

}  // namespace activa
