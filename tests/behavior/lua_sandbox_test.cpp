// The Lua sandbox: escapes fail, runaway and memory-bomb expressions are stopped, and a
// failing guard counts as false, is reported once with its file:line, and the FSM stays.
#include <gtest/gtest.h>

#include <lua.hpp>

#include "engine/language/internal/lua_sandbox.hpp"
#include "tests/behavior/fixture.hpp"
#include "tests/behavior/lua_run.hpp"

namespace activa::test {
namespace {

TEST(LuaSandbox, EscapesFindNothing) {
  LuaSandbox lua;
  for (const char* e : {"os.exit(1)", "io.open('/etc/passwd')", "require('os')", "load('return 1')()",
                        "dofile('/etc/passwd')", "debug.getinfo(1)", "getmetatable('').__index",
                        "setmetatable({}, {})", "rawset(_G, 'x', 1)", "collectgarbage('count')",
                        "string.dump(print)", "package.path", "pcall(error)"}) {
    const std::string r = run_expression(lua, e);
    EXPECT_EQ(r.rfind("error:t.yaml:3: attempt to", 0), 0u) << e << " -> " << r;
  }
}

TEST(LuaSandbox, LibraryTablesAreReadOnly) {
  LuaSandbox lua;
  EXPECT_NE(run_expression(lua, "(function() math.pi = 3 end)()").find("read-only"), std::string::npos);
  EXPECT_NE(run_expression(lua, "(function() string.len = nil end)()").find("read-only"), std::string::npos);
  EXPECT_EQ(run_expression(lua, "math.pi > 3.14"), "ok:true");
  EXPECT_EQ(run_expression(lua, "('abc'):upper()"), "ok:ABC");
  EXPECT_NE(run_expression(lua, "('abc'):find('b')").find("error:"), std::string::npos) << "no pattern matching";
}

TEST(LuaSandbox, BytecodeIsRefused) {
  LuaSandbox lua;
  std::string err;
  const std::string bytecode = std::string("\x1bLua", 4) + "T";
  EXPECT_LT(lua.compile_expression(bytecode, "t.yaml", 1, err), 0);
  EXPECT_FALSE(err.empty());
}

TEST(LuaSandbox, RunawayExpressionIsStoppedEveryTime) {
  LuaSandbox lua(BehaviorFixture::frozen_lua_clock());  // the instruction limit, not the time limit
  std::string err;
  const int ref = lua.compile_expression("(function() while true do end end)()", "t.yaml", 7, err);
  ASSERT_GE(ref, 0) << err;
  for (int i = 0; i < 3; ++i) {  // the limit is re-armed before each call
    EXPECT_FALSE(lua.call(ref, err));
    EXPECT_NE(err.find("instruction limit"), std::string::npos) << err;
  }
  EXPECT_EQ(run_expression(lua, "1 + 1"), "ok:2");
}

TEST(LuaSandbox, MemoryBombIsStopped) {
  LuaSandbox lua;
  const std::string r = run_expression(lua, "(function() local s = string.rep('x', 2^20) for i = 1, 12 do s = s .. s end return #s end)()");
  EXPECT_NE(r.find("not enough memory"), std::string::npos) << r;
  const std::string r2 = run_expression(lua, "(function() local t = {} for i = 1, 1e8 do t[i] = i end return #t end)()");
  EXPECT_EQ(r2.rfind("error:", 0), 0u) << r2;
  EXPECT_LT(lua.memory_in_use(), 4u << 20);
  EXPECT_EQ(run_expression(lua, "2 * 21"), "ok:42") << "the state is usable afterwards";
}

TEST(LuaSandbox, ErrorsCarryTheYamlLine) {
  LuaSandbox lua;
  std::string err;
  EXPECT_LT(lua.compile_expression("1 +", "f.yaml", 12, err), 0);
  std::string msg;
  EXPECT_EQ(LuaSandbox::split_message(err, msg), 12) << err;
  EXPECT_EQ(run_expression(lua, "nothing.here"), "error:t.yaml:3: attempt to index a nil value (global 'nothing')");
}

using Guards = BehaviorFixture;

TEST_F(Guards, FailingGuardIsFalseReportedOnceAndTheStateMachineStays) {
  dir.write("bad_guard.yaml", R"Y(component: BadGuard
rate_hz: 100
lua: |
  function boom() error("no ball model") end
initial: A
states:
  A:
    activate: {Sensor: {}}
    transitions:
      - {to: B, when: "boom()"}
      - {to: C, when: "Sensor.seen"}
  B: {}
  C: {}
)Y");
  load();
  engine.activate(fsm("BadGuard"));
  cycles(5);
  EXPECT_EQ(fsm("BadGuard").state_name(), "A");
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_NE(reported[0].find("bad_guard.yaml:4:"), std::string::npos) << reported[0];
  EXPECT_NE(reported[0].find("no ball model"), std::string::npos) << reported[0];
  EXPECT_NE(reported[0].find("`boom()`"), std::string::npos) << reported[0];
  sensor->seen.set(true);
  cycles(1);
  EXPECT_EQ(fsm("BadGuard").state_name(), "C") << "later transitions still fire";
}

TEST_F(Guards, RunawayGuardDoesNotStopTheRobot) {
  dir.write("runaway.yaml", R"Y(component: Runaway
rate_hz: 100
initial: A
states:
  A:
    activate:
      Motor: {speed: 0.5}
    transitions:
      - {to: B, when: "(function() while true do end end)()"}
  B: {}
)Y");
  load();
  engine.activate(fsm("Runaway"));
  cycles(3);
  EXPECT_EQ(fsm("Runaway").state_name(), "A");
  EXPECT_EQ(motor->steps, 3) << "the cycle goes on";
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_NE(reported[0].find("runaway.yaml:9:"), std::string::npos) << reported[0];
  EXPECT_NE(reported[0].find("instruction limit"), std::string::npos) << reported[0];
}

TEST_F(Guards, ModulationOfTheWrongTypeKeepsThePreviousValue) {
  dir.write("wrong.yaml", R"Y(component: Wrong
rate_hz: 100
initial: A
states:
  A:
    activate:
      Sensor: {}
      Motor: {speed: "Sensor.seen and 0.5 or 'fast'"}
)Y");
  load();
  engine.activate(fsm("Wrong"));
  sensor->seen.set(true);
  cycles(1);
  EXPECT_DOUBLE_EQ(motor->speed, 0.5);
  sensor->seen.set(false);
  cycles(2);
  EXPECT_DOUBLE_EQ(motor->speed, 0.5);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_NE(reported[0].find("Motor.speed (number) cannot take"), std::string::npos) << reported[0];
}

}  // namespace
}  // namespace activa::test
