// Files a careless or hostile user writes (issue 10): each is rejected by `activa check` with
// one finding at the right place, where before it crashed, hung or aborted the engine, or was
// silently accepted as nonsense.
#include <gtest/gtest.h>

#include "engine/core/engine.hpp"
#include "engine/language/behavior_library.hpp"
#include "engine/language/limits.hpp"
#include "tests/checker/check_helpers.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::test {
namespace {

struct Case {
  const char* what;
  std::string text;
  std::string where;    // "line:col" of the only finding
  std::string message;  // a part of its message
};


std::string many_or_terms(int n) {
  std::string s = "CheckSensor.seen";
  for (int i = 1; i < n; ++i) s += " or CheckSensor.x > " + std::to_string(i);
  return s;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"an output named state", "component: R\noutputs:\n  state: \"1\"\ninitial: A\nstates:\n  A: {}\n", "3:3",
       "output 'state' is reserved: every state machine has the outputs state and state_time"},
      {"an output named state_time", "component: R\noutputs:\n  state_time: {type: bool, value: \"true\"}\ninitial: A\nstates:\n  A: {}\n",
       "3:3", "output 'state_time' is reserved"},
      {"for: beyond a day", "component: H\ninitial: A\nstates:\n  A:\n    transitions: [{to: A, when: \"true\", for: 1e12}]\n", "5:46",
       "states.A.transitions[0].for must be at most 86400, not a number (1e+12)"},
      {"rate_hz near zero", "component: H\nrate_hz: 1e-12\ninitial: A\nstates:\n  A: {}\n", "2:10",
       "rate_hz must be at least 0.001, not a number (1e-12)"},
      {"rate_hz huge", "component: H\nrate_hz: 1e300\ninitial: A\nstates:\n  A: {}\n", "2:10", "rate_hz must be at most 10000"},
      {"$rate_hz near zero", "component: H\ninitial: A\nstates:\n  A:\n    activate: {CheckSensor: {$rate_hz: 1e-9}}\n", "5:40",
       "$rate_hz must be at least 0.001"},
      {"a list as a state name", "component: L\ninitial: A\nstates:\n  A: {}\n  [x, y]: {}\n", "5:3",
       "a key in states must be a name, not a list or a mapping"},
      {"a mapping as an input name", "component: L\ninitial: A\nstates:\n  A:\n    activate: {CheckMotor: {{a: 1}: 0.5}}\n", "5:29",
       "a key in an activation entry must be a name"},
      {"duplicate enum values", "component: D\nparams:\n  m: {type: enum, values: [a, b, a], default: a}\ninitial: A\nstates:\n  A: {}\n",
       "3:27", "params.m.values lists a value twice"},
      {"an unknown $ key", "component: U\ninitial: A\nstates:\n  A:\n    activate: {CheckMotor: {$rate: 5, speed: 0.5}}\n", "5:29",
       "unknown key '$rate' in states.A.activate.CheckMotor (expected $rate_hz, $restart, $role or an input)"},
      {"no states", "component: E\ninitial: A\nstates: {}\n", "3:9", "states needs at least 1 entry"},
      {"empty states", "component: E\ninitial: A\nstates:\n", "3:1", "states must be a mapping, not empty"},
      {"values on a number", "component: V\nparams:\n  p: {type: number, values: [a]}\ninitial: A\nstates:\n  A: {}\n", "3:13",
       "params.p.type must be enum where values: is given"},
      {"a bool default that is a number", "component: V\nparams:\n  p: {type: bool, default: 3}\ninitial: A\nstates:\n  A: {}\n",
       "3:28", "params.p.default must be true/false, not a number (3)"},
      {"a number default that is a string", "component: V\nparams:\n  p: {default: \"x\"}\ninitial: A\nstates:\n  A: {}\n", "3:16",
       "params.p.default must be a number, not a string ('x')"},
      {"an empty guard", "component: W\ninitial: A\nstates:\n  A:\n    transitions: [{to: A, when: \"\"}]\n", "5:33",
       "states.A.transitions[0].when must not be empty"},
      {"a blank guard", "component: W\ninitial: A\nstates:\n  A:\n    transitions: [{to: A, when: \"   \"}]\n", "5:33",
       "states.A.transitions[0].when must not be empty"},
      {"a guard of 8000 terms (quadratic in Lua's parser)",
       "component: Q\ninitial: A\nstates:\n  A:\n    activate: {CheckSensor: {}}\n    transitions:\n      - {to: A, when: \"" +
           many_or_terms(8000) + "\"}\n",
       "7:23", "states.A.transitions[0].when is longer than 4096 characters (the limit)"},
      {"20000 empty states", [] {
         std::string s = "component: Many\ninitial: S0\nstates:\n";
         for (int i = 0; i < 20000; ++i) s += "  S" + std::to_string(i) + ": {}\n";
         return s;
       }(),
       "4:3", "states has more than 1000 entries (the limit)"},
      // Two YAML nodes a state: the YAML layer stops reading at its node limit, before any tree.
      {"80000 empty states", [] {
         std::string s = "component: Many\ninitial: S0\nstates:\n";
         for (int i = 0; i < 80000; ++i) s += "  S" + std::to_string(i) + ": {}\n";
         return s;
       }(),
       "50000:11", "more than 100000 YAML nodes (the limit of one file)"},
  };
  return c;
}

TEST(HostileFiles, EachIsRejectedOnceAtItsPosition) {
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.what);
    const Diagnostics d = check_text(c.text, "h.yaml");
    ASSERT_EQ(d.size(), 1u) << to_text(d);
    EXPECT_TRUE(d.front().is_error());
    EXPECT_EQ(std::to_string(d.front().where.line) + ":" + std::to_string(d.front().where.col), c.where) << d.front().str();
    EXPECT_NE(d.front().message.find(c.message), std::string::npos) << d.front().str();
  }
}

// Without the schema (a robot whose binary lost its source tree) the parser and the compiler
// still refuse every one of them.
TEST(HostileFiles, TheCheckerRejectsThemWithoutTheSchemaToo) {
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.what);
    const CheckedSet set = check_behaviors({{"h.yaml", c.text}}, Catalogue::registered(), false);
    EXPECT_TRUE(has_errors(set.diagnostics)) << c.text.substr(0, 200);
  }
}

TEST(HostileFiles, LongExpressionsAndLuaBlocksAreBoundedInCharacters) {
  const std::string at_limit(limits::kMaxExpressionChars - 4, ' ');
  EXPECT_TRUE(check_text("component: Q\ninitial: A\nstates:\n  A:\n    transitions: [{to: A, when: \"true" + at_limit + "\"}]\n").empty());
  const Diagnostics d = check_text("component: Q\nlua: |\n" + std::string(20000, ' ') + "x = 1\n" + [] {
    std::string s;
    for (int i = 0; i < 3000; ++i) s += "  y" + std::to_string(i) + " = " + std::to_string(i) + "\n";
    return s;
  }() + "initial: A\nstates:\n  A: {}\n");
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d.size(), 1u) << to_text(d);
}

TEST(HostileFiles, PositionsInALongMultiLineGuardAreExact) {
  std::string guard;
  for (int i = 0; i < 120; ++i) guard += "          CheckSensor.x > " + std::to_string(i) + " or\n";
  guard += "          Nope.x > 1\n";
  const Diagnostics d =
      check_text("component: P\ninitial: A\nstates:\n  A:\n    activate: {CheckSensor: {}}\n    transitions:\n      - to: A\n"
                 "        when: |\n" + guard);
  ASSERT_EQ(d.size(), 1u) << to_text(d);
  EXPECT_EQ(d.front().where.line, 9 + 120);
  EXPECT_EQ(d.front().where.col, 11);
  EXPECT_NE(d.front().message.find("unknown component 'Nope'"), std::string::npos) << d.front().str();
}

TEST(HostileFiles, AReservedOutputNeverReachesTheEngine) {
  // Before: the checker passed it and the engine threw std::logic_error declaring the port.
  TempDir dir;
  dir.write("r.yaml", "component: R\noutputs:\n  state: \"1\"\ninitial: A\nstates:\n  A: {}\n");
  SimClock clock;
  Engine engine(clock);
  BehaviorLibrary library(engine, {dir.path()});
  Diagnostics d;
  EXPECT_NO_THROW(d = library.load());
  EXPECT_TRUE(has_errors(d));
  EXPECT_EQ(library.find("R"), nullptr);
}

}  // namespace
}  // namespace activa::test
