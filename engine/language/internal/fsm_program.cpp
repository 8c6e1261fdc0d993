#include "engine/language/internal/fsm_program.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cctype>
#include <set>
#include <unordered_map>

#include "engine/core/engine.hpp"
#include "engine/language/internal/lua_library.hpp"
#include "engine/files/yaml_reader.hpp"
#include "engine/language/internal/lua_references.hpp"
#include "engine/language/internal/lua_writes.hpp"
#include "engine/language/limits.hpp"

namespace activa {

namespace {

std::string join(const std::vector<PortSpec>& ports) {
  std::string s;
  for (const auto& p : ports) s += (s.empty() ? "" : ", ") + p.name;
  return s.empty() ? "none" : s;
}

std::string join_choices(const PortSpec& p) {
  std::string s;
  for (const auto& c : p.choices) s += (s.empty() ? "" : ", ") + c;
  return s;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// Where a reference found in `text` (which starts at `m`) is in the file. Only a block scalar
// (| or >) keeps its line breaks, and all its lines share the indentation of the first.
SourceMark at_reference(const SourceMark& m, const LuaReference& r) {
  SourceMark at = m;
  at.line += static_cast<int>(r.line);
  at.col += static_cast<int>(r.column);
  return at;
}

// Characters, not bytes, as JSON Schema's maxLength counts them: the schema and the checker agree.
std::size_t characters(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

class Compiler {
 public:
  Compiler(const BehaviorDef& def, const Catalogue& cat, Diagnostics& d, LuaSandbox::Limits limits, bool structure_reported)
      : def_(def), cat_(cat), d_(d), structure_reported_(structure_reported) {
    p_ = std::make_shared<FsmProgram>();
    p_->lua = std::make_unique<LuaSandbox>(limits);
  }

  std::shared_ptr<FsmProgram> run() {
    const std::size_t errors_before = count_errors();
    FsmProgram& p = *p_;
    p.file = def_.file;
    p.component = def_.component;
    p.rate_hz = def_.rate_hz;
    for (const auto& pd : def_.params) p.params.push_back(pd.spec);
    p.reads_param.assign(p.params.size(), false);
    for (const auto& o : def_.outputs) p.outputs.push_back(o.spec);
    p.outputs.push_back(state_output_spec(def_));
    p.outputs.push_back(state_time_output_spec());
    for (const auto& vd : def_.vars) p.vars.push_back(vd.spec);
    for (const auto& v : p.vars) p.outputs.push_back(var_output_spec(v));
    load_started_ = p.lua->limits().clock();

    if (def_.states.size() > limits::kMaxStatesPerMachine) {
      d_.push_back(error_at(def_.states[limits::kMaxStatesPerMachine].mark,
                            "more than " + std::to_string(limits::kMaxStatesPerMachine) +
                                " states in one state machine (the limit): split it into components"));
      return nullptr;
    }
    for (std::size_t i = 0; i < def_.states.size(); ++i) state_indices_.emplace(def_.states[i].name, static_cast<int>(i));
    for (const auto& o : def_.outputs)
      if (o.spec.name == "state" || o.spec.name == "state_time")
        structural(error_at(o.mark, "output '" + o.spec.name +
                                        "' is reserved: every state machine has the outputs state and state_time"));

    check_vars();
    if (!preset_vars()) return nullptr;
    bool lua_ran = false;
    if (characters(def_.lua) > limits::kMaxLuaBlockChars) {
      structural(error_at(def_.lua_mark, "the lua: block is " + std::to_string(characters(def_.lua)) +
                                               " characters long; the limit is " + std::to_string(limits::kMaxLuaBlockChars)));
    } else if (!def_.lua.empty()) {
      const std::string err = p.lua->run_chunk(def_.lua, def_.file, def_.lua_mark.line);
      if (!err.empty()) lua_error_at(def_.lua_mark, err, "in lua:");
      lua_ran = err.empty();
    }
    collect_globals();
    check_helper_writes();
    if (std::string err; !p.lua->seal(err)) {
      d_.push_back(error_at(def_.lua_mark.line > 0 ? def_.lua_mark : def_.component_mark, "Lua: " + err + " (ending the load)"));
      return nullptr;
    }
    // Helper functions may read state, state_time, params and outputs where no expression
    // shows it: bind all of those they name.
    if (lua_ran) {
      p.reads_state = p.reads_state_time = true;
      p.reads_param.assign(p.params.size(), true);
      const std::vector<LuaReference> refs = lua_references(def_.lua);
      check_shadowing(refs);
      for (const auto& r : refs) {
        const ComponentInfo* c = r.field.empty() ? nullptr : find(r.name);
        if (!c) continue;
        if (c->output(r.field))
          bind(r.name, r.field);
        else
          d_.push_back(error_at(at_reference(def_.lua_mark, r),
                                r.name + " has no output '" + r.field + "' (outputs: " + join(c->outputs) + ")"));
      }
    }

    std::vector<std::string> all_activated;
    for (const auto& s : def_.states)
      for (const auto& a : s.activate) all_activated.push_back(a.component);
    const std::set<std::string> visible_anywhere = visible_from(all_activated);

    // No states at all was reported by the parser (at states:).
    p.initial = state_index(def_.initial);
    if (p.initial < 0 && !def_.initial.empty() && !def_.states.empty())  // no states: reported already
      d_.push_back(error_at(def_.initial_mark, "initial state '" + def_.initial + "' is not defined"));

    for (const auto& t : def_.any) {
      if (t.internal)
        d_.push_back(error_at(t.mark, "an internal transition (do: without to:) belongs to a state, not to any:"));
      p.any.push_back(transition(t, visible_anywhere, "any state"));
    }
    for (const auto& s : def_.states) {
      FsmProgram::State st;
      st.name = s.name;
      std::vector<std::string> activated;
      std::set<std::string> seen;
      for (const auto& a : s.activate) activated.push_back(a.component);
      const std::set<std::string> visible = visible_from(activated);
      for (const auto& a : s.activate) {
        if (a.component == def_.component) {
          d_.push_back(error_at(a.mark, "state '" + s.name + "' activates its own component"));
          continue;
        }
        st.activations.push_back(activation(a, visible, s.name));
      }
      for (const auto& t : s.transitions) st.transitions.push_back(transition(t, visible, "state '" + s.name + "'"));
      st.on_enter = actions(s.on_enter, visible, "on_enter of state '" + s.name + "'");
      st.on_exit = actions(s.on_exit, visible, "on_exit of state '" + s.name + "'");
      p.states.push_back(std::move(st));
    }
    for (const auto& o : def_.outputs)  // an output without value: was reported by the parser
      p.output_exprs.push_back(o.expr.empty() ? FsmProgram::Expr{} : expression(o.expr, o.expr_mark, visible_anywhere, "outputs"));
    if (count_errors() != errors_before || refused_) return nullptr;
    make_tables();
    return count_errors() == errors_before ? p_ : nullptr;
  }

 private:
  // A finding the schema also makes: reported unless the schema did (it refuses the file then).
  void structural(Diagnostic d) {
    if (structure_reported_) {
      refused_ = true;
      return;
    }
    d_.push_back(std::move(d));
  }

  std::size_t count_errors() const {
    return static_cast<std::size_t>(std::count_if(d_.begin(), d_.end(), [](const Diagnostic& x) { return x.is_error(); }));
  }

  void lua_error_at(const SourceMark& m, const std::string& lua_message, const std::string& context) {
    std::string msg;
    const int line = LuaSandbox::split_message(lua_message, msg);
    SourceMark at = m;
    if (line > 0 && line != m.line) {
      at.line = line;
      at.col = 1;
    }
    d_.push_back(error_at(at, "Lua: " + msg + " (" + context + ")"));
  }

  // Globals the file's own lua: chunk defined (helper functions, constants).
  void collect_globals() {
    lua_State* L = p_->lua->state();
    lua_rawgeti(L, LUA_REGISTRYINDEX, p_->lua->env_ref());
    lua_pushnil(L);
    while (lua_next(L, -2) != 0) {
      if (lua_type(L, -2) == LUA_TSTRING) globals_.insert(lua_tostring(L, -2));
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
    for (const char* g : {"params", "state", "state_time"}) globals_.insert(g);
    for (const auto& v : p_->vars) globals_.insert(v.name);
  }

  // A global of the lua: block named like a component would hide that component from every
  // expression of the file (and the checker could not see what they read).
  void check_shadowing(const std::vector<LuaReference>& refs) {
    for (const auto& g : globals_) {
      if (!find(g) || p_->var_index(g) >= 0) continue;  // a var named so is reported by check_vars
      SourceMark at = def_.lua_mark;
      for (const auto& r : refs)
        if (r.name == g) {
          at = at_reference(def_.lua_mark, r);
          break;
        }
      d_.push_back(error_at(at, "the lua: block defines '" + g + "', which is the name of a component: rename it"));
    }
  }

  FsmProgram::Expr expression(const std::string& text, const SourceMark& m, const std::set<std::string>& visible,
                              const std::string& where) {
    FsmProgram::Expr e;
    e.text = text;
    e.mark = m;
    if (text.find_first_not_of(" \t\n") == std::string::npos) {
      structural(error_at(m, "empty expression in " + where));
      return e;
    }
    if (characters(text) > limits::kMaxExpressionChars) {
      structural(error_at(m, "expression in " + where + " is " + std::to_string(characters(text)) +
                                   " characters long; the limit is " + std::to_string(limits::kMaxExpressionChars) +
                                   " (move the logic into a lua: helper function)"));
      return e;
    }
    if (stopped_) return e;  // out of memory or of time: reported once
    if (p_->lua->limits().clock() - load_started_ > limits::kWallTimePerLoad) {
      d_.push_back(error_at(m, "compiling this file took longer than " +
                                   std::to_string(limits::kWallTimePerLoad / 1000000) +
                                   " ms (the limit): it is too large or too complex"));
      stopped_ = true;
      return e;
    }
    std::string err;
    e.ref = p_->lua->compile_expression(text, def_.file, m.line, err);
    if (e.ref < 0) {
      if (p_->lua->out_of_memory()) {
        d_.push_back(error_at(m, "the file's Lua memory (" + std::to_string(p_->lua->limits().memory_bytes) + " bytes" +
                                     ") is full at this expression: the file is too large, or its lua: block keeps too much"));
        stopped_ = true;
        return e;
      }
      lua_error_at(m, err, where);
      return e;
    }
    for (const auto& r : lua_references(text)) {
      const SourceMark at = at_reference(m, r);
      if (r.name == "params") {
        if (r.field.empty()) {
          std::fill(p_->reads_param.begin(), p_->reads_param.end(), true);  // the whole table
          continue;
        }
        bool known = false;
        for (std::size_t i = 0; i < def_.params.size(); ++i)
          if (def_.params[i].spec.name == r.field) known = p_->reads_param[i] = true;
        if (!known)
          d_.push_back(error_at(at, "unknown param '" + r.field + "' (params: " + join(p_->params) + ")"));
        continue;
      }
      p_->reads_state = p_->reads_state || r.name == "state";
      p_->reads_state_time = p_->reads_state_time || r.name == "state_time";
      if (globals_.count(r.name)) continue;
      const ComponentInfo* c = find(r.name);
      if (!c) {
        d_.push_back(error_at(at, std::string(std::isupper(static_cast<unsigned char>(r.name[0])) ? "unknown component '"
                                                                                                   : "unknown name '") +
                                      r.name + "' in " + where));
        continue;
      }
      if (!visible.count(r.name)) {
        d_.push_back(error_at(at, "'" + r.name + "' is not visible from " + where +
                                      ": activate it, or a component that activates it, there"));
        continue;
      }
      if (r.field.empty()) {
        d_.push_back(error_at(at, "read an output of '" + r.name + "' as " + r.name + ".<output>"));
        continue;
      }
      if (!c->output(r.field)) {
        d_.push_back(error_at(at, r.name + " has no output '" + r.field + "' (outputs: " + join(c->outputs) + ")"));
        continue;
      }
      bind(r.name, r.field);
    }
    if (p_->lua->limits().native_expressions) e.native = NativeExpr::compile(text, native_names(visible));
    return e;
  }

  // The file's names as the sandbox resolves them, for the native subset: what a name means in
  // Lua (a var, a param, an output, state) is what it means natively, and anything else --
  // a helper, a library other than math, a name the lua: block redefined -- stays in Lua.
  NativeNames native_names(const std::set<std::string>& visible) {
    NativeNames n;
    n.math = !find("math") && p_->var_index("math") < 0 && p_->lua->math_is_library();
    n.bare = [this](std::string_view name, NativeLeaf& leaf) {
      if (name == "state") {
        leaf.from = NativeLeaf::From::State;
        return true;
      }
      if (name == "state_time") {
        leaf.from = NativeLeaf::From::StateTime;
        return true;
      }
      const int v = p_->var_index(std::string(name));
      if (v < 0 || !var_is_bound(v)) return false;
      const PortSpec& spec = p_->vars[static_cast<std::size_t>(v)];
      leaf = {NativeLeaf::From::Var, v, spec.type, spec.choices};
      return true;
    };
    n.field = [this, &visible](std::string_view name, std::string_view field, NativeLeaf& leaf) {
      if (name == "params") {
        for (std::size_t i = 0; i < p_->params.size(); ++i)
          if (p_->params[i].name == field) {
            leaf = {NativeLeaf::From::Param, static_cast<int>(i), p_->params[i].type, p_->params[i].choices};
            return true;
          }
        return false;
      }
      const std::string component(name);
      if (globals_.count(component) || !visible.count(component)) return false;
      const ComponentInfo* c = find(component);
      const PortSpec* o = c ? c->output(std::string(field)) : nullptr;
      if (!o) return false;
      for (std::size_t i = 0; i < p_->bindings.size(); ++i)
        if (p_->bindings[i].component == component && p_->bindings[i].output == field) {
          leaf = {NativeLeaf::From::Output, static_cast<int>(i), o->type, o->choices};
          return true;
        }
      return false;
    };
    return n;
  }

  // A var's name reaches its value in Lua unless a library name took it when the load ended
  // (seal() moves the library next to the vars): then the expression reads the library's.
  bool var_is_bound(int v) {
    lua_State* L = p_->lua->state();
    lua_rawgeti(L, LUA_REGISTRYINDEX, p_->lua->bound_ref());
    lua_rawgeti(L, LUA_REGISTRYINDEX, p_->var_key_refs[static_cast<std::size_t>(v)]);
    const int type = lua_rawget(L, -2);
    lua_pop(L, 2);
    return type == LUA_TNUMBER || type == LUA_TBOOLEAN || type == LUA_TSTRING;
  }

  void bind(const std::string& comp, const std::string& out) {
    for (const auto& b : p_->bindings)
      if (b.component == comp && b.output == out) return;
    FsmProgram::Binding b;
    b.component = comp;
    b.output = out;
    if (const ComponentInfo* c = find(comp))
      if (const PortSpec* o = c->output(out)) b.choice_refs.assign(o->choices.size(), -1);
    p_->bindings.push_back(b);
  }

  // The catalogue, with every name looked up recorded (the program's dependencies).
  const ComponentInfo* find(const std::string& name) {
    p_->looked_up.insert(name);
    return cat_.find(name);
  }
  std::set<std::string> visible_from(const std::vector<std::string>& activated) {
    std::set<std::string> v = cat_.visible_from(activated);
    p_->looked_up.insert(v.begin(), v.end());  // each of them was looked up for its children
    return v;
  }

  int state_index(const std::string& name) const {
    auto it = state_indices_.find(name);
    return it == state_indices_.end() ? -1 : it->second;
  }

  FsmProgram::Transition transition(const TransitionDef& t, const std::set<std::string>& visible, const std::string& where) {
    FsmProgram::Transition out;
    out.to = state_index(t.to);
    out.hold = t.hold;
    out.internal = t.internal;
    if (out.to < 0 && !t.to.empty())  // an empty target was reported by the parser
      d_.push_back(error_at(t.to_mark, "transition to undefined state '" + t.to + "'"));
    if (!t.when.empty() || t.when_mark.line > 0) out.guard = expression(t.when, t.when_mark, visible, "the guard of a transition in " + where);
    out.actions = actions(t.actions, visible, "the do: of a transition in " + where);
    return out;
  }

  // Vars are read by their bare name: one that is a component's, a bound name's or a Lua
  // keyword could not be.
  void check_vars() {
    static const std::set<std::string> lua_keywords{"and", "break", "do", "else", "elseif", "end", "false", "for",
                                                    "function", "goto", "if", "in", "local", "nil", "not", "or",
                                                    "repeat", "return", "then", "true", "until", "while"};
    for (const auto& vd : def_.vars) {
      const std::string& n = vd.spec.name;
      if (!is_identifier(n) || lua_keywords.count(n))
        d_.push_back(error_at(vd.mark, "var '" + n + "' must be a Lua name (letters, digits and _, not a keyword)"));
      else if (n == "params" || n == "state" || n == "state_time")
        d_.push_back(error_at(vd.mark, "var '" + n + "' is reserved: every state machine binds params, state and state_time"));
      else if (find(n))
        d_.push_back(error_at(vd.mark, "var '" + n + "' is the name of a component: rename it"));
    }
  }

  // Every var is in the bound table from the start, at its default, before the lua: block
  // runs (which may read it but not assign it).
  bool preset_vars() {
    FsmProgram& p = *p_;
    p.var_key_refs.assign(p.vars.size(), -1);
    p.var_choice_refs.resize(p.vars.size());
    for (std::size_t i = 0; i < p.vars.size(); ++i) p.var_choice_refs[i].assign(p.vars[i].choices.size(), -1);
    std::string err;
    const bool ok = p.lua->protect(
        [&p](lua_State* L) {
          luaL_checkstack(L, 8, nullptr);
          lua_rawgeti(L, LUA_REGISTRYINDEX, p.lua->bound_ref());
          for (std::size_t i = 0; i < p.vars.size(); ++i) {
            const PortSpec& v = p.vars[i];
            for (std::size_t c = 0; c < v.choices.size(); ++c) {
              lua_pushlstring(L, v.choices[c].data(), v.choices[c].size());
              p.var_choice_refs[i][c] = luaL_ref(L, LUA_REGISTRYINDEX);
            }
            lua_pushlstring(L, v.name.data(), v.name.size());
            p.var_key_refs[i] = luaL_ref(L, LUA_REGISTRYINDEX);
            lua_rawgeti(L, LUA_REGISTRYINDEX, p.var_key_refs[i]);
            push_port(L, v, v.def, p.var_choice_refs[i]);
            lua_rawset(L, -3);
          }
          lua_pop(L, 1);
        },
        err);
    if (!ok) d_.push_back(error_at(def_.component_mark, "Lua: " + err + " (setting up the vars)"));
    return ok;
  }

  void check_helper_writes() {
    for (const auto& w : lua_global_writes(def_.lua)) {
      SourceMark at = def_.lua_mark;
      at.line += static_cast<int>(w.line);
      at.col += static_cast<int>(w.column);
      const bool var = p_->var_index(w.name) >= 0;
      d_.push_back(error_at(at, "the lua: helper assigns the global '" + w.name +
                                    "': guards, outputs and modulations are pure (" +
                                    (var ? "'" + w.name + "' is a var: set it" : "declare it under vars: and set it") +
                                    " in an on_enter, on_exit or do: action)"));
    }
  }

  std::vector<FsmProgram::Action> actions(const std::vector<ActionDef>& defs, const std::set<std::string>& visible,
                                          const std::string& where) {
    std::vector<FsmProgram::Action> out;
    for (const auto& a : defs) {
      FsmProgram::Action act;
      act.var = p_->var_index(a.var);
      if (act.var < 0) {
        if (!a.var.empty())
          d_.push_back(error_at(a.var_mark, "set: of undeclared var '" + a.var + "' (vars: " + join(p_->vars) + ")"));
        continue;
      }
      const PortSpec& v = p_->vars[static_cast<std::size_t>(act.var)];
      const std::string target = "var '" + v.name + "'";
      const std::string& text = a.to;
      double number = 0;
      const std::optional<bool> boolean = a.to_plain ? read_bool(text) : std::nullopt;
      const bool is_number = a.to_plain && read_number(text, number) == NumberProblem::None;
      const bool is_string = !text.empty() && (text[0] == '\'' || text[0] == '"');
      auto wrong = [&](const char* what) {
        d_.push_back(error_at(a.to_mark, target + " is " + std::string(v.type_name()) + ", not " + what));
      };
      if (v.type == PortType::Enum && v.choice_index(text) >= 0) {
        act.constant = true;
        act.value = v.choice_index(text);
      } else if (v.type == PortType::Enum && is_identifier(text) && !globals_.count(text) && !find(text)) {
        d_.push_back(error_at(a.to_mark, "'" + text + "' is not one of " + target + "'s values (" + join_choices(v) + ")"));
        continue;
      } else if (is_number) {
        if (v.type != PortType::Number) {
          wrong("a number");
          continue;
        }
        if (number < v.min || number > v.max) {
          d_.push_back(error_at(a.to_mark, "value " + v.format(number) + " is outside " + target + "'s range [" +
                                               v.format(v.min) + ", " + v.format(v.max) + "]"));
          continue;
        }
        act.constant = true;
        act.value = number;
      } else if (boolean) {
        if (v.type != PortType::Bool) {
          wrong("a bool");
          continue;
        }
        act.constant = true;
        act.value = *boolean ? 1 : 0;
      } else if (is_string && v.type != PortType::Enum) {
        wrong("a string");
        continue;
      } else {
        act.expr = expression(text, a.to_mark, visible, where);
      }
      out.push_back(std::move(act));
    }
    return out;
  }

  FsmProgram::Activation activation(const ActivationDef& a, const std::set<std::string>& visible, const std::string& state) {
    FsmProgram::Activation out;
    out.component = a.component;
    out.rate_hz = a.rate_hz.value_or(0);
    out.restart = a.restart;
    const ComponentInfo* c = find(a.component);
    if (!c) {
      d_.push_back(error_at(a.mark, "unknown component '" + a.component + "'"));
      return out;
    }
    out.role = a.role ? (*a.role == "modulated" ? Role::Modulated : Role::Provider)
                      : (a.modulations.empty() ? Role::Provider : Role::Modulated);
    for (const auto& [name, v] : a.modulations) {
      const SourceMark key_mark = a.modulation_marks.at(name);
      const PortSpec* in = c->input(name);
      if (!in) {
        d_.push_back(error_at(key_mark, a.component + " has no input '" + name + "' (inputs: " + join(c->inputs) + ")"));
        continue;
      }
      FsmProgram::Modulation m;
      m.input = name;
      m.spec = *in;
      const std::string target = a.component + "." + name;
      switch (v.kind) {
        case ValueDef::Kind::Number:
          if (in->type != PortType::Number) {
            d_.push_back(error_at(v.mark, target + " is " + std::string(in->type_name()) + ", not a number"));
          } else if (v.number < in->min || v.number > in->max) {
            d_.push_back(error_at(v.mark, "value " + in->format(v.number) + " is outside " + target + "'s range [" +
                                              in->format(in->min) + ", " + in->format(in->max) + "]"));
          }
          m.value = v.number;
          break;
        case ValueDef::Kind::Bool:
          if (in->type != PortType::Bool)
            d_.push_back(error_at(v.mark, target + " is " + std::string(in->type_name()) + ", not a bool"));
          m.value = v.boolean ? 1 : 0;
          break;
        case ValueDef::Kind::String: {
          const int choice = in->type == PortType::Enum ? in->choice_index(v.text) : -1;
          if (choice >= 0) {
            m.value = choice;
          } else if (in->type == PortType::Enum && is_identifier(v.text) && !globals_.count(v.text) && !find(v.text)) {
            d_.push_back(error_at(v.mark, "'" + v.text + "' is not one of " + target + "'s values (" + join_choices(*in) + ")"));
          } else {
            m.constant = false;
            m.expr = expression(v.text, v.mark, visible, "state '" + state + "'");
          }
          break;
        }
      }
      out.modulations.push_back(std::move(m));
    }
    return out;
  }

  // One table per component read, behind a read-only view named after it, and the params
  // table, with every key the engine will bind already in them; field names and enum choices
  // pre-made as Lua strings, so binding allocates nothing and hashes no C strings. Protected:
  // the file's lua: block may have used up the memory, which makes this an error, not a panic.
  void make_tables() {
    FsmProgram& p = *p_;
    // Sized here: growing a vector inside the protected call could throw through Lua's C frames.
    p.param_key_refs.assign(p.params.size(), -1);
    p.param_choice_refs.resize(p.params.size());
    for (std::size_t i = 0; i < p.params.size(); ++i) p.param_choice_refs[i].assign(p.params[i].choices.size(), -1);
    p.state_name_refs.assign(p.states.size(), -1);
    p.params_ref = p.lua->params_ref();
    std::string err;
    const bool ok = p.lua->protect(
        [&p](lua_State* L) {
          luaL_checkstack(L, 16, nullptr);
          auto key_ref = [L](const std::string& k) {
            lua_pushlstring(L, k.data(), k.size());
            return luaL_ref(L, LUA_REGISTRYINDEX);
          };
          auto preset = [L](int table_ref, int key) {  // a key present from the start, never nil
            lua_rawgeti(L, LUA_REGISTRYINDEX, table_ref);
            lua_rawgeti(L, LUA_REGISTRYINDEX, key);
            lua_pushboolean(L, 0);
            lua_rawset(L, -3);
            lua_pop(L, 1);
          };
          lua_rawgeti(L, LUA_REGISTRYINDEX, p.lua->bound_ref());
          const int bound = lua_gettop(L);
          lua_newtable(L);  // component name -> its table, while building
          const int tables = lua_gettop(L);
          for (auto& b : p.bindings) {
            lua_pushlstring(L, b.component.data(), b.component.size());
            if (lua_rawget(L, tables) == LUA_TNIL) {
              lua_pop(L, 1);
              lua_newtable(L);
              lua_pushlstring(L, b.component.data(), b.component.size());
              lua_pushvalue(L, -2);
              lua_rawset(L, tables);
              lua_pushlstring(L, b.component.data(), b.component.size());
              push_read_only(L, -2, "component outputs are read-only");
              lua_rawset(L, bound);
            }
            b.table_ref = luaL_ref(L, LUA_REGISTRYINDEX);
            b.key_ref = key_ref(b.output);
            preset(b.table_ref, b.key_ref);
          }
          for (std::size_t i = 0; i < p.params.size(); ++i) {
            p.param_key_refs[i] = key_ref(p.params[i].name);
            preset(p.params_ref, p.param_key_refs[i]);
            for (std::size_t c = 0; c < p.params[i].choices.size(); ++c) p.param_choice_refs[i][c] = key_ref(p.params[i].choices[c]);
          }
          p.state_key_ref = key_ref("state");
          p.state_time_key_ref = key_ref("state_time");
          for (std::size_t i = 0; i < p.states.size(); ++i) p.state_name_refs[i] = key_ref(p.states[i].name);
          lua_settop(L, bound - 1);
        },
        err);
    if (!ok) {
      d_.push_back(error_at(def_.component_mark, "Lua: " + err + " (setting up the state machine's tables)"));
      return;
    }
    // Enum choices of the outputs read: pre-made once per binding (binding several outputs of
    // one component with the same choices is rare enough not to share them).
    for (auto& b : p.bindings) {
      const ComponentInfo* c = find(b.component);
      const PortSpec* o = c ? c->output(b.output) : nullptr;
      if (!o || o->choices.empty()) continue;
      const bool made = p.lua->protect(
          [&b, o](lua_State* L) {
            for (std::size_t i = 0; i < b.choice_refs.size() && i < o->choices.size(); ++i) {
              lua_pushlstring(L, o->choices[i].data(), o->choices[i].size());
              b.choice_refs[i] = luaL_ref(L, LUA_REGISTRYINDEX);
            }
          },
          err);
      if (!made) {
        d_.push_back(error_at(def_.component_mark, "Lua: " + err + " (setting up the state machine's tables)"));
        return;
      }
    }
  }

  const BehaviorDef& def_;
  const Catalogue& cat_;
  Diagnostics& d_;
  std::shared_ptr<FsmProgram> p_;
  std::set<std::string> globals_;
  std::unordered_map<std::string, int> state_indices_;
  Nanos load_started_ = 0;
  bool stopped_ = false;  // compiling stopped: out of Lua memory or of time (reported once)
  bool structure_reported_ = false;
  bool refused_ = false;  // a structural finding left to the schema
};

}  // namespace

// Allocates nothing (see FsmProgram::Binding): an enum is one of its pre-made strings, and a
// value outside the choices is false, never nil (nil would remove the key from the table).
void push_port(lua_State* L, const PortSpec& spec, double v, const std::vector<int>& choice_refs) {
  switch (spec.type) {
    case PortType::Number:
      lua_pushnumber(L, v);
      break;
    case PortType::Bool:
      lua_pushboolean(L, v != 0.0);
      break;
    case PortType::Enum: {
      const auto i = static_cast<std::size_t>(v);
      if (v >= 0 && i < choice_refs.size())
        lua_rawgeti(L, LUA_REGISTRYINDEX, choice_refs[i]);
      else
        lua_pushboolean(L, 0);
      break;
    }
  }
}

int FsmProgram::var_index(const std::string& name) const {
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].name == name) return static_cast<int>(i);
  return -1;
}

int FsmProgram::state_index(const std::string& name) const {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].name == name) return static_cast<int>(i);
  return -1;
}

bool FsmProgram::link(Engine& engine, Diagnostics& diags) {
  bool ok = true;
  const SourceMark m{file, 0, 0};
  for (auto& s : states)
    for (auto& a : s.activations) {
      a.target = engine.find(a.component);
      if (!a.target) {
        diags.push_back(error_at(m, "component '" + a.component + "' is not in the engine"));
        ok = false;
        continue;
      }
      for (auto& mod : a.modulations) {
        mod.input_index = a.target->input_index(mod.input);
        if (mod.input_index < 0) {
          diags.push_back(error_at(m, a.component + " has no input '" + mod.input + "'"));
          ok = false;
        }
      }
    }
  native_sources.assign(bindings.size(), NativeSource{});
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    auto& b = bindings[i];
    b.target = engine.find(b.component);
    b.index = b.target ? b.target->output_index(b.output) : -1;
    if (b.index < 0) {
      diags.push_back(error_at(m, b.component + "." + b.output + " is not in the engine"));
      ok = false;
    } else if (b.target->outputs()[static_cast<std::size_t>(b.index)].choices.size() != b.choice_refs.size()) {
      diags.push_back(error_at(m, b.component + "." + b.output + " has other choices in the engine than when compiled"));
      ok = false;
    } else {
      native_sources[i] = {b.target, b.index};
    }
  }
  return ok;
}

std::shared_ptr<FsmProgram> compile_behavior(const BehaviorDef& def, const Catalogue& catalogue, Diagnostics& diags,
                                             LuaSandbox::Limits limits, bool structure_reported) {
  try {
    return Compiler(def, catalogue, diags, limits, structure_reported).run();
  } catch (const std::exception& e) {  // the sandbox could not be built (its memory limit)
    diags.push_back(error_at(def.component_mark, std::string("Lua: ") + e.what()));
    return nullptr;
  }
}

}  // namespace activa
