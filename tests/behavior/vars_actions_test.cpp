// Declared memory and actions (issue 17): vars are set only by on_enter / on_exit / do:
// actions, in order, once at the transition; guards, outputs and modulations are pure; vars
// survive a hot reload by name and type; each change is an event.
#include "engine/language/internal/lua_writes.hpp"
#include "tests/behavior/fixture.hpp"
#include "tests/support/text.hpp"

namespace activa::test {
namespace {

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}

const char* kCounter = R"Y(component: Counter
rate_hz: 100
vars:
  visits: {type: number, default: 0, min: 0, max: 100, doc: "times in Go"}
  side: {type: enum, values: [none, left, right], default: none}
  armed: {type: bool, default: false}
  trace: {type: number, default: 0}
outputs:
  twice: "visits * 2"
initial: Wait
states:
  Wait:
    activate: {Sensor: {}}
    on_exit: [{set: trace, to: "trace * 10 + 1"}]
    transitions:
      - {to: Go, when: "Sensor.x > 0.5", do: [{set: trace, to: "trace * 10 + 2"}, {set: armed, to: "true"}]}
  Go:
    activate:
      Sensor: {}
      Motor: {speed: "visits / 10"}
    on_enter:
      - {set: trace, to: "trace * 10 + 3"}
      - {set: visits, to: "visits + 1"}
      - {set: side, to: "Sensor.side"}
    transitions:
      - {to: Wait, when: "Sensor.x <= 0.5"}
)Y";

using Vars = BehaviorFixture;

TEST_F(Vars, ActionsRunOnceInOrderAtTheTransition) {
  dir.write("counter.yaml", kCounter);
  std::vector<std::string> changes;
  events.on_var = [&](const Component&, const std::string& var, const std::string& value) {
    changes.push_back(var + "=" + value);
  };
  load();
  FsmComponent& c = fsm("Counter");
  engine.activate(c);
  cycles(3);
  EXPECT_TRUE(changes.empty()) << "no action ran yet";
  sensor->x.set(0.6);
  sensor->side.set(Side::Left);
  cycles(5);
  ASSERT_EQ(c.state_name(), "Go");
  // on_exit of Wait, then the transition's do:, then on_enter of Go: 1, 2, 3.
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.trace")), 123);
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.visits")), 1) << "on_enter ran once, not every step";
  EXPECT_DOUBLE_EQ(c.output(c.output_index("twice")), 2) << "an output reads the var";
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.side")), 1) << "left";
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.armed")), 1);
  EXPECT_DOUBLE_EQ(motor->speed, 0.1) << "a modulation reads the var set in the same step";
  EXPECT_EQ(changes, (std::vector<std::string>{"trace=1", "trace=12", "armed=true", "trace=123", "visits=1", "side=left"}));
  sensor->x.set(0.4);
  cycles(2);
  sensor->x.set(0.6);
  cycles(2);
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.visits")), 2);
  EXPECT_TRUE(reported.empty()) << reported.front();
}

TEST_F(Vars, ReloadKeepsAVarByNameAndType) {
  dir.write("counter.yaml", kCounter);
  load();
  FsmComponent& c = fsm("Counter");
  engine.activate(c);
  sensor->x.set(0.6);
  sensor->side.set(Side::Right);
  cycles(2);
  ASSERT_DOUBLE_EQ(c.output(c.output_index("var.visits")), 1);
  // A new default does not overwrite the live value; a var whose type changed starts at its
  // default; an enum is carried by the name of its choice, the choices reordered.
  std::string edited = replace(kCounter, "default: 0, min: 0, max: 100", "default: 7, min: 0, max: 100");
  edited = replace(edited, "values: [none, left, right]", "values: [right, none, left]");
  edited = replace(edited, "armed: {type: bool, default: false}", "armed: {type: number, default: 5}");
  edited = replace(edited, "{set: armed, to: \"true\"}", "{set: armed, to: \"4\"}");
  dir.write("counter.yaml", edited);
  const Diagnostics d = library->reload();
  ASSERT_FALSE(has_errors(d)) << to_text(d);
  cycles(1);
  ASSERT_EQ(library->generation(), 2u);
  EXPECT_EQ(c.state_name(), "Go");
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.visits")), 1) << "kept, not the new default 7";
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.side")), 0) << "right, now the first choice";
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.armed")), 5) << "type changed: the new default";
  EXPECT_DOUBLE_EQ(c.output(c.output_index("var.trace")), 123);
  EXPECT_DOUBLE_EQ(c.output(c.output_index("twice")), 2) << "the Lua of the new version sees the kept value";
}

TEST_F(Vars, ExpressionsCannotWriteGlobals) {
  // _ENV.x: a write the checker cannot see, refused by the sandbox when it runs.
  dir.write("impure.yaml", R"Y(component: Impure
rate_hz: 100
lua: |
  count = 0
  function bump() _ENV.count = 1 return true end
  function peek() return count == 0 end
initial: A
states:
  A:
    activate: {Sensor: {}}
    transitions:
      - {to: B, when: "bump()"}
      - {to: B, when: "not peek()"}
  B: {}
)Y");
  load();
  engine.activate(fsm("Impure"));
  cycles(3);
  EXPECT_EQ(fsm("Impure").state_name(), "A");
  ASSERT_EQ(reported.size(), 1u) << "reported once";
  EXPECT_TRUE(contains(reported[0], "impure.yaml:5:")) << reported[0];
  EXPECT_TRUE(contains(reported[0], "cannot assign 'count': guards, outputs and modulations are pure")) << reported[0];
}

TEST_F(Vars, BadVarsAndActionsAreLocatedErrors) {
  dir.write("bad.yaml", R"Y(component: Bad
rate_hz: 100
vars:
  n: {type: number, default: 0}
  pick: {type: enum, values: [a, b], default: a}
  Motor: {type: number, default: 0}
lua: |
  last = 0
  function remember(x)
    local y = x
    last = y
    return y
  end
initial: A
states:
  A:
    activate: {Sensor: {}}
    on_enter:
      - {set: nope, to: "1"}
      - {set: n, to: true}
      - {set: pick, to: c}
      - {set: n, to: "'text'"}
    transitions:
      - {to: A, when: "Sensor.x > 0", do: [{set: pick, to: "Sensor.nothing"}]}
)Y");
  library = std::make_unique<BehaviorLibrary>(engine, std::vector<std::string>{dir.path()}, frozen_lua_clock());
  const std::string t = to_text(library->load());
  EXPECT_TRUE(contains(t, "bad.yaml:6:3: error: var 'Motor' is the name of a component")) << t;
  EXPECT_TRUE(contains(t, "bad.yaml:11:5: error: the lua: helper assigns the global 'last'")) << t;
  EXPECT_TRUE(contains(t, "bad.yaml:19:15: error: set: of undeclared var 'nope'")) << t;
  EXPECT_TRUE(contains(t, "bad.yaml:20:22: error: var 'n' is number, not a bool")) << t;
  EXPECT_TRUE(contains(t, "bad.yaml:21:25: error: 'c' is not one of var 'pick''s values (a, b)")) << t;
  EXPECT_TRUE(contains(t, "bad.yaml:22:23: error: var 'n' is number, not a string")) << t;
  EXPECT_TRUE(contains(t, "error: Sensor has no output 'nothing'")) << t;
  EXPECT_EQ(library->find("Bad"), nullptr) << "nothing was added";
}

TEST(LuaGlobalWrites, FindsAssignmentsInFunctionBodiesOnly) {
  const auto w = lua_global_writes(R"(top = 1
local spot = {a = 1, b = {c = 2}}
function f(p, q)
  local a, b = 1, 2
  a = p; b = q
  spot.a = 3
  spot[1] = 4
  g, a = 5, 6
  for i, v in ipairs(spot) do i = v end
  local t = {k = function() h = 1 end}
  local function inner() return 1 end
  inner = nil
  function helper() end
  if p then local z = 1 z = 2 end
  z = 3
  s = "x = 1" -- y = 2
end
)");
  std::vector<std::string> names;
  for (const auto& x : w) names.push_back(x.name + "@" + std::to_string(x.line + 1) + ":" + std::to_string(x.column + 1));
  EXPECT_EQ(names, (std::vector<std::string>{"g@8:3", "h@10:29", "helper@13:12", "z@15:3", "s@16:3"}));
}

}  // namespace
}  // namespace activa::test
