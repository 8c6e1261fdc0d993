// Files a careless or hostile user writes (issue 10): each is rejected by `activa check` with
// one finding at the right place, where before it crashed, hung or aborted the engine, or was
// silently accepted as nonsense.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/engine.hpp"
#include "engine/language/behavior_library.hpp"
#include "engine/language/limits.hpp"
#include "tests/checker/check_helpers.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::test {
namespace {

struct Case {
  const char* what;  // or the file's name
  std::string text;
  std::string where;    // "line:col" of the only finding
  std::string message;  // a part of its message
  std::string file = {};
};


std::string many_or_terms(int n) {
  std::string s = "CheckSensor.seen";
  for (int i = 1; i < n; ++i) s += " or CheckSensor.x > " + std::to_string(i);
  return s;
}

// tests/data/structural/: what the schema rejects as well (tests/schema/ajv_check.mjs runs them
// through ajv), each file's first line "# expect LINE:COL MESSAGE"; and generated or
// YAML-level cases.
std::vector<Case> cases() {
  std::vector<Case> c = {
      {"a list as a state name", "component: L\ninitial: A\nstates:\n  A: {}\n  [x, y]: {}\n", "5:3",
       "a key in states must be a name, not a list or a mapping"},
      {"a mapping as an input name", "component: L\ninitial: A\nstates:\n  A:\n    activate: {CheckMotor: {{a: 1}: 0.5}}\n", "5:29",
       "a key in an activation entry must be a name"},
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
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(data_file("structural"))) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream text;
    text << in.rdbuf();
    const std::string t = text.str();
    const std::string first = t.substr(0, t.find('\n'));
    EXPECT_EQ(first.rfind("# expect ", 0), 0u) << f;
    const std::size_t sp = first.find(' ', 9);
    c.push_back({nullptr, t, first.substr(9, sp - 9), first.substr(sp + 1)});
    c.back().file = f.filename().string();
  }
  return c;
}

TEST(HostileFiles, EachIsRejectedOnceAtItsPosition) {
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.what ? c.what : c.file.c_str());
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
    SCOPED_TRACE(c.what ? c.what : c.file.c_str());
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
