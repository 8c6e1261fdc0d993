// Guards at native speed (issue 17): what compiles natively and what stays in Lua, that an
// expression left in Lua still works, that an error in a native expression is reported as Lua
// reports it, and that the shipped behaviours' guards do run natively.
#include <regex>

#include "engine/language/behavior_check.hpp"
#include "tests/behavior/fixture.hpp"

namespace activa::test {
namespace {

// A file with vars `n` (number) and `side` (enum), param `gain`, and output Sensor.x.
NativeNames names() {
  NativeNames n;
  n.math = true;
  n.bare = [](std::string_view name, NativeLeaf& leaf) {
    if (name == "n") leaf = {NativeLeaf::From::Var, 0, PortType::Number, {}};
    else if (name == "side") leaf = {NativeLeaf::From::Var, 1, PortType::Enum, {"left", "right"}};
    else if (name == "state_time") leaf.from = NativeLeaf::From::StateTime;
    else return false;
    return true;
  };
  n.field = [](std::string_view name, std::string_view field, NativeLeaf& leaf) {
    if (name == "params" && field == "gain") leaf = {NativeLeaf::From::Param, 0, PortType::Number, {}};
    else if (name == "Sensor" && field == "x") leaf = {NativeLeaf::From::Output, 0, PortType::Number, {}};
    else return false;
    return true;
  };
  return n;
}

TEST(NativeExpr, TheSubsetCompiles) {
  for (const char* e : {"n > 1", "math.abs(Sensor.x) > params.gain and not (side == 'left')", "n // 2 % 3 ^ 2",
                        "math.min(n, 1, 2.5) <= math.max(-n, math.floor(n), math.ceil(n))", "math.rad(n) + math.deg(1)",
                        "state_time > 1.5 or nil", "- n ~= 1e3", "(n)", "side == \"right\""})
    EXPECT_NE(NativeExpr::compile(e, names()), nullptr) << e;
}

TEST(NativeExpr, OutsideTheSubsetStaysInLua) {
  for (const char* e : {"side .. 'x' == 'leftx'",     // concatenation
                        "string.len(side) > 1",        // another library
                        "math.sin(n) > 0",             // a math function outside the list
                        "math.pi > 3",                 // a math constant
                        "#side > 1",                   // length
                        "helper(n)",                   // a lua: helper
                        "unknown > 1",                 // a name the file does not bind natively
                        "Sensor.x.y", "Sensor['x']",   // tables the subset does not resolve
                        "n:foo()", "math.abs(n, 2)",   // a method; an argument Lua would drop
                        "math.min()", "n -- comment", "'a\\n' == side", "0x10 > n", "n & 1", "{}"})
    EXPECT_EQ(NativeExpr::compile(e, names()), nullptr) << e;
  NativeNames no_math = names();
  no_math.math = false;  // the file defined its own math
  EXPECT_EQ(NativeExpr::compile("math.abs(n) > 1", no_math), nullptr);
}

using NativeFsm = BehaviorFixture;

const char* kMixed = R"Y(component: Mixed
rate_hz: 100
params:
  gain: {type: number, default: 2, min: 0, max: 10}
vars:
  count: {type: number, default: 0}
lua: |
  function doubled(x) return 2 * x end
outputs:
  label: {type: enum, values: [low, high], value: "string.rep('h', 1) == 'h' and 'high' or 'low'"}
  scaled: "doubled(Sensor.x) * params.gain"
  plain: "Sensor.x * params.gain"
initial: A
states:
  A:
    activate: {Sensor: {}}
    transitions:
      - {to: B, when: "doubled(Sensor.x) > 1 and #tostring(Sensor.x) > 0", do: [{set: count, to: "count + 1"}]}
  B:
    activate: {Sensor: {}}
    transitions:
      - {to: A, when: "Sensor.x < 0.1"}
)Y";

// Each expression falls back on its own: the helper calls stay in Lua and still work, next to
// native ones in the same file.
TEST_F(NativeFsm, ExpressionsOutsideTheSubsetStillWork) {
  dir.write("mixed.yaml", kMixed);
  load();
  FsmComponent& m = fsm("Mixed");
  const FsmProgram& p = m.program();
  EXPECT_EQ(p.states[0].transitions[0].guard.native, nullptr);
  EXPECT_NE(p.states[0].transitions[0].actions[0].expr.native, nullptr);
  EXPECT_NE(p.states[1].transitions[0].guard.native, nullptr);
  EXPECT_EQ(p.output_exprs[0].native, nullptr);
  EXPECT_EQ(p.output_exprs[1].native, nullptr);
  EXPECT_NE(p.output_exprs[2].native, nullptr);
  engine.activate(m);
  sensor->x.set(0.75);
  cycles(2);
  EXPECT_EQ(m.state_name(), "B");
  EXPECT_EQ(m.vars()[0], 1.0);
  EXPECT_EQ(m.output(m.output_index("label")), 1.0);
  EXPECT_DOUBLE_EQ(m.output(m.output_index("scaled")), 3.0);
  EXPECT_DOUBLE_EQ(m.output(m.output_index("plain")), 1.5);
  sensor->x.set(0.05);
  cycles(1);
  EXPECT_EQ(m.state_name(), "A");
  EXPECT_TRUE(reported.empty());
}

const char* kFailing = R"Y(component: Failing
rate_hz: 100
params:
  limit: {type: number, default: 1, min: 0, max: 10}
outputs:
  ratio: "Sensor.x + (Sensor.seen and nil)"
initial: A
states:
  A:
    activate: {Sensor: {}}
    transitions:
      - {to: B, when: "Sensor.seen > params.limit"}
  B:
    activate: {Sensor: {}}
)Y";

// What the engine reports for the file's failing expressions, native or not (the folder's
// path taken out: each engine has its own).
struct Machine : BehaviorFixture {
  void TestBody() override {}
};
std::vector<std::string> failures(bool native) {
  Machine f;
  f.dir.write("failing.yaml", kFailing);
  LuaSandbox::Limits limits = BehaviorFixture::frozen_lua_clock();
  limits.native_expressions = native;
  f.library = std::make_unique<BehaviorLibrary>(f.engine, std::vector<std::string>{f.dir.path()}, limits);
  const Diagnostics d = f.library->load();
  EXPECT_FALSE(has_errors(d)) << to_text(d);
  FsmComponent& m = f.fsm("Failing");
  EXPECT_EQ(m.program().states[0].transitions[0].guard.native != nullptr, native);
  EXPECT_EQ(m.program().output_exprs[0].native != nullptr, native);
  f.sensor->seen.set(true);
  f.engine.activate(m);
  f.cycles(3);
  EXPECT_EQ(m.state_name(), "A") << "a failing guard counts as false";
  std::vector<std::string> out;
  for (std::string r : f.reported) {
    for (auto at = r.find(f.dir.path()); at != std::string::npos; at = r.find(f.dir.path())) r.erase(at, f.dir.path().size());
    out.push_back(r);
  }
  return out;
}

// A comparison of a bool with a number and arithmetic on nil, in native expressions: the same
// messages, at the same places, as when every expression runs in Lua.
TEST(NativeErrors, AreReportedAsLuaReportsThem) {
  const std::vector<std::string> lua_only = failures(false);
  ASSERT_EQ(lua_only.size(), 2u);
  EXPECT_NE(lua_only[0].find("attempt to compare number with boolean"), std::string::npos) << lua_only[0];
  EXPECT_NE(lua_only[1].find("attempt to perform arithmetic on a nil value"), std::string::npos) << lua_only[1];
  EXPECT_EQ(failures(true), lua_only);
}

// The shipped behaviours' guards run natively (all but those calling a lua: helper), so the
// fast path cannot silently go back to Lua.
TEST(NativeShipped, GuardsCompileNatively) {
  Diagnostics d;
  const CheckedSet set = check_behaviors(read_behavior_files({ACTIVA_SOURCE_DIR "/behaviors"}, d));
  ASSERT_TRUE(set.ok()) << to_text(set.diagnostics);
  int native = 0, files = 0;
  for (const auto& p : set.programs) {
    ++files;
    auto check = [&](const FsmProgram::Transition& t, const std::string& where) {
      if (t.guard.ref < 0) return;
      // A guard stays in Lua only when it calls one of the file's helpers (player.yaml's
      // ball_placed(), game.yaml's wants('playing')): a name, not math's, before a '('.
      static const std::regex helper_call(R"((^|[^.\w])(?!(and|or|not)\b)[A-Za-z_]\w*\s*\()");
      const bool calls_helper = std::regex_search(t.guard.text, helper_call);
      EXPECT_EQ(t.guard.native != nullptr, !calls_helper) << p->file << " " << where << ": `" << t.guard.text << "`";
      native += t.guard.native != nullptr;
    };
    for (const auto& t : p->any) check(t, "any");
    for (const auto& s : p->states)
      for (const auto& t : s.transitions) check(t, s.name);
  }
  EXPECT_GE(files, 8);
  EXPECT_GE(native, 20);
}

}  // namespace
}  // namespace activa::test
