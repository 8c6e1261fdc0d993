// Hostile Lua (issue 10): a file must not be able to corrupt memory, abort the process, freeze
// the control loop or the reload thread, or learn addresses, whatever its lua: block and
// expressions do.
#include <gtest/gtest.h>

#include <lua.hpp>

#include "engine/language/behavior_def.hpp"
#include "engine/language/internal/fsm_program.hpp"
#include "engine/language/internal/lua_sandbox.hpp"
#include "tests/behavior/fixture.hpp"
#include "tests/behavior/lua_run.hpp"
#include "tests/support/text.hpp"

namespace activa::test {
namespace {

using Hostile = BehaviorFixture;

TEST_F(Hostile, ALuaBlockCannotStandInForAComponentTheEngineBinds) {
  // Before: the binding wrote Sensor.x through the number (a segfault at an address the file
  // chose) or through the string (heap corruption).
  for (const std::string value : {"0x41414141", "'a string'", "{x = 1}"}) {
    SCOPED_TRACE(value);
    dir.write("clobber.yaml", "component: Clobber\nrate_hz: 100\nlua: |\n  Sensor = " + value +
                                  "\n  function f() return Sensor.x end\ninitial: A\nstates:\n  A:\n"
                                  "    activate: {Sensor: {}}\n    transitions: [{to: B, when: \"f() > 0.5\"}]\n  B: {}\n");
    library = std::make_unique<BehaviorLibrary>(engine, std::vector<std::string>{dir.path()}, frozen_lua_clock());
    const Diagnostics d = library->load();
    ASSERT_TRUE(has_errors(d));
    EXPECT_TRUE(contains(to_text(d), "clobber.yaml:4:3: error: the lua: block defines 'Sensor', which is the name of a component"))
        << to_text(d);
  }
}

TEST_F(Hostile, BoundNamesCannotBeAssignedOrChangedWhileRunning) {
  dir.write("guarded.yaml", R"Y(component: Guarded
rate_hz: 100
lua: |
  function clobber() _ENV.Sensor = 'x' return true end
  function poke() Sensor.x = 5 return true end
  function restate() _ENV.state = 'B' return true end
initial: A
states:
  A:
    activate: {Sensor: {}}
    transitions:
      - {to: B, when: "clobber()"}
      - {to: B, when: "poke()"}
      - {to: B, when: "restate()"}
      - {to: B, when: "Sensor.x > 0.5"}
  B: {}
)Y");
  load();
  engine.activate(fsm("Guarded"));
  cycles(3);
  EXPECT_EQ(fsm("Guarded").state_name(), "A") << "each failing guard counts as false";
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_TRUE(contains(reported[0], "cannot assign 'Sensor'")) << reported[0];
  EXPECT_TRUE(contains(reported[1], "component outputs are read-only")) << reported[1];
  EXPECT_TRUE(contains(reported[2], "cannot assign 'state'")) << reported[2];
  sensor->x.set(0.6);
  cycles(1);
  EXPECT_EQ(fsm("Guarded").state_name(), "B") << "Sensor is still the component's table";
}

TEST(HostileLua, NoAddressIsShown) {
  LuaSandbox lua;
  EXPECT_EQ(run_expression(lua, "tostring({})"), "ok:table");
  EXPECT_EQ(run_expression(lua, "tostring(math.abs)"), "ok:function");
  EXPECT_EQ(run_expression(lua, "tostring(12) .. tostring(nil) .. tostring(true)"), "ok:12niltrue");
  EXPECT_EQ(run_expression(lua, "string.format('%s and %s', {}, math.abs)"), "ok:table and function");
  EXPECT_EQ(run_expression(lua, "string.format('%d%%-%5.1f|%-3s|', 3, 2.25, 'x')"), "ok:3%-  2.2|x  |");
  for (const char* e : {"string.format('%p', {})", "string.format('%p', 'text')", "('%10p'):format(1)",
                        "string.format('%d %p', 1, {})"})
    EXPECT_TRUE(contains(run_expression(lua, e), "%p is not available")) << e << " -> " << run_expression(lua, e);
}

TEST(HostileLua, TheRandomGeneratorIsDeterministic) {
  LuaSandbox a, b;
  EXPECT_EQ(run_expression(a, "math.random(1, 1000000)"), run_expression(b, "math.random(1, 1000000)"));
  EXPECT_TRUE(contains(run_expression(a, "math.randomseed()"), "bad argument")) << "no reseeding from the time and an address";
  EXPECT_EQ(run_expression(a, "(function() math.randomseed(7) return math.random(1, 10) end)()"),
            run_expression(b, "(function() math.randomseed(7) return math.random(1, 10) end)()"));
}

TEST(HostileLua, StringRepIsBoundedByItsResult) {
  LuaSandbox lua;
  // Before: the C loop ran math.maxinteger times, out of the instruction limit's sight.
  EXPECT_EQ(run_expression(lua, "#string.rep('', math.maxinteger)"), "ok:0");
  EXPECT_EQ(run_expression(lua, "#string.rep('', math.maxinteger, '')"), "ok:0");
  EXPECT_TRUE(contains(run_expression(lua, "string.rep('x', math.maxinteger)"), "longer than 1048576 bytes"));
  EXPECT_TRUE(contains(run_expression(lua, "string.rep('', math.maxinteger, ',')"), "longer than 1048576 bytes"));
  EXPECT_EQ(run_expression(lua, "string.rep('ab', 3, ',')"), "ok:ab,ab,ab");
  EXPECT_EQ(run_expression(lua, "('ab'):rep(2)"), "ok:abab");
}

// A clock that moves 1 ms at every reading: the limit is reached after a known number of checks.
Nanos fake_now = 0;
Nanos fake_clock() { return fake_now += 1000000; }

TEST(HostileLua, WallTimeIsBoundedInsideLibraryFunctions) {
  LuaSandbox::Limits limits;
  limits.clock = &fake_clock;
  LuaSandbox lua(limits);
  // Few instructions, many C calls: the instruction limit alone never fires.
  const std::string r = run_expression(lua, "(function() local n = 0 for i = 1, 50 do n = n + #table.concat({'a', 'b'}) end return n end)()");
  EXPECT_TRUE(contains(r, "time limit exceeded (10 ms a call")) << r;
  EXPECT_EQ(run_expression(lua, "#table.concat({'a', 'b'})"), "ok:2") << "re-armed for the next call";
  const std::string slow_sort =
      run_expression(lua, "(function() local t = {3, 2, 1} for i = 1, 50 do table.sort(t) end return t[1] end)()");
  EXPECT_TRUE(contains(slow_sort, "time limit exceeded")) << slow_sort;
}

TEST(HostileLua, WallTimeIsBoundedInPureLuaLoopsToo) {
  LuaSandbox::Limits limits;
  limits.clock = &fake_clock;
  limits.instructions = 1000000000;  // the time limit alone must stop it
  LuaSandbox lua(limits);
  const std::string r = run_expression(lua, "(function() while true do end end)()");
  EXPECT_TRUE(contains(r, "time limit exceeded")) << r;
}

Catalogue test_catalogue() {
  Catalogue c;
  c.add(Catalogue::describe(Sensor()));
  c.add(Catalogue::describe(Motor()));
  return c;
}

TEST(HostileLua, RunningOutOfLuaMemoryWhileCompilingIsAnErrorNeverAnAbort) {
  // Many states and expressions against a cap swept from too small to enough: before, Lua
  // panicked (SIGABRT) in luaL_ref or in the table setup outside any protected call.
  std::string text = "component: Big\nlua: |\n  junk = string.rep('j', 20000)\ninitial: S0\nstates:\n";
  for (int i = 0; i < 60; ++i)
    text += "  S" + std::to_string(i) + ":\n    activate: {Sensor: {}}\n    transitions: [{to: S" +
            std::to_string((i + 1) % 60) + ", when: \"Sensor.x > " + std::to_string(i) + " and Sensor.seen\"}]\n";
  Diagnostics parse_diags;
  const BehaviorDef def = parse_behavior(text, "big.yaml", parse_diags);
  ASSERT_TRUE(parse_diags.empty()) << to_text(parse_diags);
  const Catalogue cat = test_catalogue();
  int failed = 0, compiled = 0;
  for (std::size_t cap = 8u << 10; cap <= 256u << 10; cap += 1u << 10) {
    LuaSandbox::Limits limits;
    limits.memory_bytes = cap;
    Diagnostics d;
    const auto p = compile_behavior(def, cat, d, limits);
    if (p) {
      ++compiled;
      EXPECT_TRUE(d.empty()) << to_text(d);
    } else {
      ++failed;
      ASSERT_TRUE(has_errors(d)) << cap;
      EXPECT_LE(d.size(), 2u) << "memory exhaustion is reported once: " << to_text(d);
      for (const auto& x : d) EXPECT_EQ(x.where.file, "big.yaml") << x.str();
    }
  }
  EXPECT_GT(failed, 0);
  EXPECT_GT(compiled, 0);
}

TEST_F(Hostile, AFileThatFillsItsMemoryKeepsRunning) {
  dir.write("hog.yaml", R"Y(component: Hog
rate_hz: 100
params:
  level: {type: enum, values: [low, high], default: high}
lua: |
  junk = {}
  function fill() local n = #junk for i = n + 1, n + 1e7 do junk[i] = i end return true end
initial: A
states:
  A:
    activate: {Sensor: {}}
    transitions:
      - {to: B, when: "fill()"}
      - {to: B, when: "Sensor.x > 0.5 and Sensor.side == 'left' and params.level == 'high' and state == 'A'"}
  B: {}
)Y");
  load();
  engine.activate(fsm("Hog"));
  cycles(20);  // fill() runs out of memory every step, and keeps what it got
  EXPECT_EQ(fsm("Hog").state_name(), "A");
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_TRUE(contains(reported[0], "not enough memory") || contains(reported[0], "instruction limit")) << reported[0];
  sensor->x.set(0.6);
  sensor->side.set(Side::Left);
  cycles(1);
  EXPECT_EQ(fsm("Hog").state_name(), "B") << "the snapshot was still bound";
}

TEST_F(Hostile, ARunawayLuaBlockIsRejectedWithItsPositionAndReloadsGoOn) {
  const std::string good = "component: Block\nrate_hz: 100\nlua: |\n  k = 1\ninitial: A\nstates:\n  A:\n    activate: {Motor: {speed: 0.5}}\n";
  dir.write("block.yaml", good);
  load();
  engine.activate(fsm("Block"));
  cycles(1);
  const FsmProgram* running = &fsm("Block").program();
  for (const std::string& runaway : {std::string("x = string.rep('ab', math.maxinteger)"), std::string("while true do end"),
                                     std::string("x = string.rep('', math.maxinteger, 'sep')")}) {
    SCOPED_TRACE(runaway);
    std::string bad = good;
    bad.replace(bad.find("k = 1"), 5, runaway);
    dir.write("block.yaml", bad);
    const Diagnostics d = library->reload();
    ASSERT_TRUE(has_errors(d));
    EXPECT_TRUE(contains(d.front().str(), "block.yaml:4:3: error: Lua: ")) << to_text(d);
    cycles(1);
    EXPECT_EQ(&fsm("Block").program(), running);
  }
  dir.write("block.yaml", good + "\n");  // a later edit is still applied
  EXPECT_FALSE(has_errors(library->reload()));
}

}  // namespace
}  // namespace activa::test
