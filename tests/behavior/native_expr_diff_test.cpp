// Guards at native speed (issue 17), differentially: every shipped expression the subset covers
// and 10^5 random expressions of the subset, evaluated natively and in the sandbox's Lua over
// random inputs, give the same value (integer or float, nil, the same operand of and/or), and
// the native tree says "error" exactly where Lua raises one (the engine then runs the
// expression in Lua, which reports it with its own message).
#include <gtest/gtest.h>

#include <lua.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/core/component.hpp"
#include "engine/language/behavior_check.hpp"
#include "engine/language/internal/fsm_program.hpp"
#include "engine/language/internal/native_expr.hpp"

namespace activa::test {
namespace {

using Status = NativeExpr::Status;
using Kind = NativeValue::Kind;

// The value Lua left on the stack, in the native representation (a string copied to `keep`).
NativeValue from_lua(lua_State* L, std::string& keep) {
  switch (lua_type(L, -1)) {
    case LUA_TNIL: return {};
    case LUA_TBOOLEAN: return NativeValue::boolean(lua_toboolean(L, -1) != 0);
    case LUA_TNUMBER:
      return lua_isinteger(L, -1) ? NativeValue::integer(lua_tointeger(L, -1)) : NativeValue::number(lua_tonumber(L, -1));
    case LUA_TSTRING: keep = lua_tostring(L, -1); return NativeValue::string(keep);
    default:  // a table or a function: never equal to a native value
      keep = std::string("<") + luaL_typename(L, -1) + ">";
      return NativeValue::string(keep);
  }
}

std::string show(const NativeValue& v) {
  switch (v.kind) {
    case Kind::Nil: return "nil";
    case Kind::Bool: return v.b ? "true" : "false";
    case Kind::Int: return std::to_string(v.i) + " (integer)";
    case Kind::Float: {
      char b[64];
      std::snprintf(b, sizeof b, "%.17g (float)", v.f);
      return b;
    }
    case Kind::String: return "'" + std::string(v.str()) + "'";
  }
  return "?";
}

// The same Lua value: the same type and subtype, floats bit for bit (NaN equals NaN, -0 is not 0).
bool same(const NativeValue& a, const NativeValue& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Kind::Nil: return true;
    case Kind::Bool: return a.b == b.b;
    case Kind::Int: return a.i == b.i;
    case Kind::Float: return (std::isnan(a.f) && std::isnan(b.f)) || std::memcmp(&a.f, &b.f, sizeof a.f) == 0;
    case Kind::String: return a.str() == b.str();
  }
  return false;
}

struct Tally {
  int values = 0, errors = 0, left_to_lua = 0;
};

// One evaluation both ways; the Lua function `ref` must be on the sandbox whose tables hold
// the same inputs as `frame`.
// `describe` names the inputs, for a failure's message only (building it each time would cost
// more than the evaluations).
template <class Describe>
void compare(LuaSandbox& lua, int ref, const NativeExpr& native, const NativeFrame& frame, const std::string& text,
             const Describe& describe, Tally& tally) {
  NativeValue n;
  const Status s = native.eval(frame, n);
  std::string error, keep;
  const bool ok = lua.call(ref, error);
  if (s == Status::Lua) {
    ++tally.left_to_lua;
    if (ok) lua_pop(lua.state(), 1);
    return;
  }
  if (s == Status::Error) {
    ++tally.errors;
    EXPECT_FALSE(ok) << "`" << text << "` with " << describe() << ": native says error, Lua gives "
                     << (ok ? show(from_lua(lua.state(), keep)) : "");
    if (ok) lua_pop(lua.state(), 1);
    return;
  }
  ++tally.values;
  if (!ok) {
    ADD_FAILURE() << "`" << text << "` with " << describe() << ": native gives " << show(n) << ", Lua raises " << error;
    return;
  }
  const NativeValue l = from_lua(lua.state(), keep);
  EXPECT_TRUE(same(n, l)) << "`" << text << "` with " << describe() << ": native " << show(n) << ", Lua " << show(l);
  lua_pop(lua.state(), 1);
}

// ---- 10^5 random expressions of the subset ----

// Inputs as the engine binds them: vars and params are ports (a number is a float, a bool,
// an enum its choice's name or false outside the choices), plus state and state_time; nil,
// integers and strings Lua may coerce come in as literals.
const std::vector<std::string> kSides = {"left", "right"};
const std::vector<std::string> kGoals = {"blue", "yellow"};
const std::string kStates[] = {"Idle", "Kick"};

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  std::string expression(int depth) {
    if (depth <= 0 || pick(10) < 2) return leaf();
    switch (pick(10)) {
      case 0: return (pick(2) ? "not " : "- ") + operand(depth - 1);
      case 1: {
        static const char* one[] = {"abs", "floor", "ceil", "rad", "deg"};
        return std::string("math.") + one[pick(5)] + "(" + expression(depth - 1) + ")";
      }
      case 2: {
        std::string s = std::string("math.") + (pick(2) ? "min" : "max") + "(" + expression(depth - 1);
        for (int k = pick(3); k > 0; --k) s += ", " + expression(depth - 1);
        return s + ")";
      }
      default: {
        static const char* ops[] = {"+", "-", "*", "/", "//", "%", "^", "==", "~=", "<", "<=", ">", ">=", "and", "or"};
        // Without parentheses half the time, so the priorities are compared too.
        return operand(depth - 1) + " " + ops[pick(15)] + " " + operand(depth - 1);
      }
    }
  }

  // Values for the inputs (ports hold doubles).
  double number() {
    static const double special[] = {0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 3.0, 1e300, -1e300, 9007199254740993.0,
                                     9.2233720368547758e18, -9.2233720368547758e18, INFINITY, -INFINITY, NAN};
    if (pick(4) == 0) return special[pick(15)];
    return std::uniform_real_distribution<double>(-200, 200)(rng_);
  }
  double index(std::size_t choices) { return static_cast<double>(pick(static_cast<int>(choices) + 1)); }  // the last: out of range
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

 private:
  std::string operand(int depth) {
    const std::string e = expression(depth);
    return pick(2) ? "(" + e + ")" : e;
  }
  std::string leaf() {
    static const char* literals[] = {"nil", "true", "false", "0", "1", "-1", "2", "3", "7", "-7", "0.0", "-0.0", "0.5", "2.5",
                                     "1e308", "9007199254740993", "9223372036854775807", "(-9223372036854775807 - 1)",
                                     "9223372036854775808", "4611686018427387904", "'left'", "'right'", "'blue'", "'Kick'",
                                     "'10'", "''", "3e0", ".5"};
    static const char* names[] = {"n1", "n2", "b1", "e1", "params.p1", "params.g", "state", "state_time"};
    if (pick(2)) return literals[pick(static_cast<int>(std::size(literals)))];
    return names[pick(static_cast<int>(std::size(names)))];
  }
  std::mt19937_64 rng_;
};

// The names a file with vars n1, n2 (number), b1 (bool), e1 (enum) and params p1 (number),
// g (enum) would have.
NativeNames random_names(const LuaSandbox& lua) {
  NativeNames names;
  names.math = lua.math_is_library();
  names.bare = [](std::string_view name, NativeLeaf& leaf) {
    if (name == "state") leaf.from = NativeLeaf::From::State;
    else if (name == "state_time") leaf.from = NativeLeaf::From::StateTime;
    else if (name == "n1") leaf = {NativeLeaf::From::Var, 0, PortType::Number, {}};
    else if (name == "n2") leaf = {NativeLeaf::From::Var, 1, PortType::Number, {}};
    else if (name == "b1") leaf = {NativeLeaf::From::Var, 2, PortType::Bool, {}};
    else if (name == "e1") leaf = {NativeLeaf::From::Var, 3, PortType::Enum, kSides};
    else return false;
    return true;
  };
  names.field = [](std::string_view name, std::string_view field, NativeLeaf& leaf) {
    if (name != "params") return false;
    if (field == "p1") leaf = {NativeLeaf::From::Param, 0, PortType::Number, {}};
    else if (field == "g") leaf = {NativeLeaf::From::Param, 1, PortType::Enum, kGoals};
    else return false;
    return true;
  };
  return names;
}

void set_lua(lua_State* L, int table_ref, const char* key, PortType type, double v, const std::vector<std::string>& choices) {
  lua_rawgeti(L, LUA_REGISTRYINDEX, table_ref);
  switch (type) {
    case PortType::Number: lua_pushnumber(L, v); break;
    case PortType::Bool: lua_pushboolean(L, v != 0.0); break;
    case PortType::Enum:
      if (v >= 0 && v < static_cast<double>(choices.size()))
        lua_pushstring(L, choices[static_cast<std::size_t>(v)].c_str());
      else
        lua_pushboolean(L, 0);
      break;
  }
  lua_setfield(L, -2, key);
  lua_pop(L, 1);
}

TEST(NativeExprDifferential, RandomExpressionsOfTheSubset) {
  LuaSandbox lua;
  lua_State* L = lua.state();
  const NativeNames names = random_names(lua);
  Generator gen(17);
  Tally tally;
  int compiled = 0;
  constexpr int kExpressions = 100000;
  for (int k = 0; k < kExpressions; ++k) {
    const std::string text = gen.expression(1 + gen.pick(4));
    std::string error;
    const int ref = lua.compile_expression(text, "random.yaml", 1, error);
    ASSERT_GE(ref, 0) << "`" << text << "` is not Lua: " << error;
    const auto native = NativeExpr::compile(text, names);
    ASSERT_NE(native, nullptr) << "`" << text << "` is in the subset but did not compile natively";
    ++compiled;
    for (int round = 0; round < 2; ++round) {
      double vars[4] = {gen.number(), gen.number(), static_cast<double>(gen.pick(2)), gen.index(kSides.size())};
      double params[2] = {gen.number(), gen.index(kGoals.size())};
      const int state = gen.pick(3) - 1;
      const double state_time = gen.pick(3) ? gen.number() : 0.0;
      set_lua(L, lua.bound_ref(), "n1", PortType::Number, vars[0], {});
      set_lua(L, lua.bound_ref(), "n2", PortType::Number, vars[1], {});
      set_lua(L, lua.bound_ref(), "b1", PortType::Bool, vars[2], {});
      set_lua(L, lua.bound_ref(), "e1", PortType::Enum, vars[3], kSides);
      set_lua(L, lua.params_ref(), "p1", PortType::Number, params[0], {});
      set_lua(L, lua.params_ref(), "g", PortType::Enum, params[1], kGoals);
      lua_rawgeti(L, LUA_REGISTRYINDEX, lua.bound_ref());
      if (state >= 0)
        lua_pushstring(L, kStates[state].c_str());
      else
        lua_pushboolean(L, 0);
      lua_setfield(L, -2, "state");
      lua_pushnumber(L, state_time);
      lua_setfield(L, -2, "state_time");
      lua_pop(L, 1);
      NativeFrame frame;
      frame.vars = vars;
      frame.params = params;
      frame.state = state >= 0 ? &kStates[state] : nullptr;
      frame.state_time = state_time;
      auto inputs = [&] {
        return "n1=" + std::to_string(vars[0]) + " n2=" + std::to_string(vars[1]) + " b1=" + std::to_string(vars[2]) +
               " e1=" + std::to_string(vars[3]) + " p1=" + std::to_string(params[0]) + " g=" + std::to_string(params[1]) +
               " state=" + std::to_string(state) + " state_time=" + std::to_string(state_time);
      };
      compare(lua, ref, *native, frame, text, inputs, tally);
      if (HasFailure()) return;  // the first difference is the one to read
    }
    lua.release(ref);
  }
  EXPECT_EQ(compiled, kExpressions);
  // Not vacuous: most cases are values, errors are common, and Lua decides only for strings.
  EXPECT_GT(tally.values, kExpressions / 2) << tally.values;
  EXPECT_GT(tally.errors, kExpressions / 20) << tally.errors;
  EXPECT_LT(tally.left_to_lua, kExpressions / 5) << tally.left_to_lua;
}

// ---- every shipped expression ----

// A component publishing one output per binding of a program, as numbers: the native tree
// and the Lua binding both read them by the binding's type.
struct Outputs : Component {
  explicit Outputs(std::size_t n) : Component("Outputs", 10) {
    for (std::size_t i = 0; i < n; ++i) {
      PortSpec spec;
      spec.name = "o" + std::to_string(i);
      declare_output(spec);
    }
  }
  void step(const Context&) override {}
  using Component::set_output;
};

double random_port(Generator& gen, const PortSpec& spec) {
  switch (spec.type) {
    case PortType::Number: return gen.number();
    case PortType::Bool: return gen.pick(2);
    case PortType::Enum: return gen.index(spec.choices.size());
  }
  return 0;
}

std::vector<const FsmProgram::Expr*> expressions(const FsmProgram& p) {
  std::vector<const FsmProgram::Expr*> out;
  auto actions = [&out](const std::vector<FsmProgram::Action>& as) {
    for (const auto& a : as)
      if (!a.constant) out.push_back(&a.expr);
  };
  auto transitions = [&](const std::vector<FsmProgram::Transition>& ts) {
    for (const auto& t : ts) {
      out.push_back(&t.guard);
      actions(t.actions);
    }
  };
  transitions(p.any);
  for (const auto& s : p.states) {
    transitions(s.transitions);
    actions(s.on_enter);
    actions(s.on_exit);
    for (const auto& a : s.activations)
      for (const auto& m : a.modulations)
        if (!m.constant) out.push_back(&m.expr);
  }
  for (const auto& e : p.output_exprs) out.push_back(&e);
  return out;
}

TEST(NativeExprDifferential, EveryShippedExpression) {
  Diagnostics d;
  const CheckedSet set = check_behaviors(read_behavior_files({ACTIVA_SOURCE_DIR "/behaviors"}, d));
  ASSERT_TRUE(set.ok()) << to_text(set.diagnostics);
  Catalogue cat = Catalogue::registered();
  for (const auto& def : set.defs) cat.add_behavior(def);
  Generator gen(2017);
  Tally tally;
  int native = 0, in_lua = 0;
  for (const auto& program : set.programs) {
    FsmProgram& p = *program;
    Outputs outputs(p.bindings.size());
    std::vector<const PortSpec*> specs;
    p.native_sources.clear();
    for (std::size_t i = 0; i < p.bindings.size(); ++i) {
      const ComponentInfo* c = cat.find(p.bindings[i].component);
      ASSERT_NE(c, nullptr) << p.bindings[i].component;
      specs.push_back(c->output(p.bindings[i].output));
      ASSERT_NE(specs.back(), nullptr) << p.bindings[i].component << "." << p.bindings[i].output;
      p.native_sources.push_back({&outputs, static_cast<int>(i)});
    }
    lua_State* L = p.lua->state();
    for (const FsmProgram::Expr* e : expressions(p)) {
      if (e->ref < 0) continue;
      if (!e->native) {
        ++in_lua;
        continue;
      }
      ++native;
      for (int round = 0; round < 200; ++round) {
        // The inputs, bound as FsmComponent::bind binds them.
        std::string inputs;
        for (std::size_t i = 0; i < p.bindings.size(); ++i) {
          const double v = random_port(gen, *specs[i]);
          outputs.set_output(static_cast<int>(i), v);
          lua_rawgeti(L, LUA_REGISTRYINDEX, p.bindings[i].table_ref);
          lua_rawgeti(L, LUA_REGISTRYINDEX, p.bindings[i].key_ref);
          push_port(L, *specs[i], v, p.bindings[i].choice_refs);
          lua_rawset(L, -3);
          lua_pop(L, 1);
          inputs += p.bindings[i].component + "." + p.bindings[i].output + "=" + std::to_string(v) + " ";
        }
        std::vector<double> params, vars;
        lua_rawgeti(L, LUA_REGISTRYINDEX, p.params_ref);
        for (std::size_t i = 0; i < p.params.size(); ++i) {
          params.push_back(random_port(gen, p.params[i]));
          lua_rawgeti(L, LUA_REGISTRYINDEX, p.param_key_refs[i]);
          push_port(L, p.params[i], params.back(), p.param_choice_refs[i]);
          lua_rawset(L, -3);
          inputs += "params." + p.params[i].name + "=" + std::to_string(params.back()) + " ";
        }
        lua_pop(L, 1);
        lua_rawgeti(L, LUA_REGISTRYINDEX, p.lua->bound_ref());
        for (std::size_t i = 0; i < p.vars.size(); ++i) {
          vars.push_back(random_port(gen, p.vars[i]));
          lua_rawgeti(L, LUA_REGISTRYINDEX, p.var_key_refs[i]);
          push_port(L, p.vars[i], vars.back(), p.var_choice_refs[i]);
          lua_rawset(L, -3);
          inputs += p.vars[i].name + "=" + std::to_string(vars.back()) + " ";
        }
        const int state = gen.pick(static_cast<int>(p.states.size()));
        const double state_time = std::abs(gen.number());
        lua_rawgeti(L, LUA_REGISTRYINDEX, p.state_key_ref);
        lua_rawgeti(L, LUA_REGISTRYINDEX, p.state_name_refs[static_cast<std::size_t>(state)]);
        lua_rawset(L, -3);
        lua_rawgeti(L, LUA_REGISTRYINDEX, p.state_time_key_ref);
        lua_pushnumber(L, state_time);
        lua_rawset(L, -3);
        lua_pop(L, 1);
        NativeFrame frame;
        frame.params = params.data();
        frame.vars = vars.data();
        frame.outputs = p.native_sources.data();
        frame.state = &p.states[static_cast<std::size_t>(state)].name;
        frame.state_time = state_time;
        compare(*p.lua, e->ref, *e->native, frame, p.file + ": " + e->text,
                [&] { return inputs + "state=" + *frame.state + " state_time=" + std::to_string(state_time); }, tally);
        if (HasFailure()) return;
      }
    }
  }
  // The shipped files are mostly in the subset; the rest call the files' lua: helpers.
  EXPECT_GT(native, in_lua) << native << " native, " << in_lua << " in Lua";
  EXPECT_GT(tally.values, 0);
}

}  // namespace
}  // namespace activa::test
