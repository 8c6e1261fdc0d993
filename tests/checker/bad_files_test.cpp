// One file per kind of bad input under tests/data/bad/, each with the exact first finding
// expected (file, line, column, severity, message) and how many findings there are in all:
// one problem is reported once, not again in other words by the next layer.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "tests/checker/check_helpers.hpp"

namespace activa::test {
namespace {

struct BadCase {
  std::vector<std::string> files;  // checked together
  std::string where;               // "file:line:col" of the first finding
  const char* severity;
  std::string message;             // a substring of its message
  std::size_t count;               // findings in all
};

const std::vector<BadCase>& cases() {
  static const std::vector<BadCase> c = {
      {{"unknown_component.yaml"}, "unknown_component.yaml:7:7", "error", "unknown component 'NoSuchThing'", 1},
      {{"unknown_input.yaml"}, "unknown_input.yaml:9:9", "error", "CheckMotor has no input 'torque' (inputs: speed, on, mode)", 1},
      {{"unknown_output.yaml"}, "unknown_output.yaml:10:15", "error", "CheckSensor has no output 'distance' (outputs: x, seen)", 1},
      {{"wrong_type.yaml"}, "wrong_type.yaml:8:13", "error", "CheckMotor.on is bool, not a number", 1},
      {{"out_of_range.yaml"}, "out_of_range.yaml:8:16", "error", "value 2 is outside CheckMotor.speed's range [-1, 1]", 1},
      {{"undefined_state.yaml"}, "undefined_state.yaml:7:13", "error", "transition to undefined state 'Nowhere'", 1},
      {{"missing_initial.yaml"}, "missing_initial.yaml:1:1", "error", "missing key 'initial'", 1},
      {{"undefined_initial.yaml"}, "undefined_initial.yaml:3:10", "error", "initial state 'Start' is not defined", 1},
      {{"duplicate_key.yaml"}, "duplicate_key.yaml:6:3", "error", "duplicate key 'A' (first at line 5)", 1},
      {{"lua_syntax.yaml"}, "lua_syntax.yaml:10:15", "error", "Lua: unexpected symbol near <eof> (the guard of a transition in state 'A')", 1},
      {{"not_visible.yaml"}, "not_visible.yaml:10:15", "error",
       "'CheckSensor' is not visible from the guard of a transition in state 'A'", 1},
      {{"cycle_a.yaml", "cycle_b.yaml"}, "cycle_b.yaml:7:7", "error", "activation cycle: CycleA -> CycleB -> CycleA", 1},
      {{"unreachable.yaml"}, "unreachable.yaml:8:3", "warning", "state 'Orphan' is unreachable from 'A'", 1},
      {{"malformed.yaml"}, "malformed.yaml:6:1", "error", "end of map flow not found", 1},
      {{"schema_violation.yaml"}, "schema_violation.yaml:3:10", "error", "rate_hz must be a number, not a string ('fast')", 1},
      {{"unknown_key.yaml"}, "unknown_key.yaml:3:1", "error",
       "unknown key 'ouputs' (expected component, rate_hz, params, vars, outputs, lua, initial, any, states, doc)", 1},
      {{"several_errors.yaml"}, "several_errors.yaml:8:16", "error", "value 5 is outside CheckMotor.speed's range [-1, 1]", 3},
  };
  return c;
}

std::string where(const Diagnostic& d) {
  return file_name(d) + ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.col);
}

TEST(BadFiles, EachReportsItsFindingAtTheRightPlace) {
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.files.front());
    std::vector<std::string> paths;
    for (const auto& f : c.files) paths.push_back(data_file("bad/" + f));
    const Diagnostics d = check_paths(paths);
    ASSERT_FALSE(d.empty());
    EXPECT_EQ(where(d.front()), c.where) << to_text(d);
    EXPECT_EQ(d.front().is_error() ? "error" : "warning", std::string(c.severity)) << to_text(d);
    EXPECT_NE(d.front().message.find(c.message), std::string::npos) << to_text(d);
    EXPECT_EQ(d.size(), c.count) << to_text(d);
  }
}

TEST(BadFiles, EveryFileInTheFolderHasAnExpectation) {
  std::set<std::string> covered;
  for (const auto& c : cases()) covered.insert(c.files.begin(), c.files.end());
  for (const auto& e : std::filesystem::directory_iterator(data_file("bad"))) {
    if (e.is_directory()) continue;  // the other kinds of file: user_files_test.cpp
    EXPECT_TRUE(covered.count(e.path().filename().string())) << e.path() << " is not in the table";
  }
}

TEST(BadFiles, AllFindingsOfAFileAreReportedNotJustTheFirst) {
  const Diagnostics d = check_paths({data_file("bad/several_errors.yaml")});
  ASSERT_EQ(d.size(), 3u) << to_text(d);
  EXPECT_EQ(where(d[0]), "several_errors.yaml:8:16");
  EXPECT_EQ(where(d[1]), "several_errors.yaml:9:15");
  EXPECT_NE(d[1].message.find("'medium' is not one of CheckMotor.mode's values (slow, fast)"), std::string::npos) << d[1].str();
  EXPECT_EQ(where(d[2]), "several_errors.yaml:11:13");
  EXPECT_NE(d[2].message.find("transition to undefined state 'Missing'"), std::string::npos) << d[2].str();
}

TEST(BadFiles, UnreachableStateIsOnlyAWarning) {
  const Diagnostics d = check_paths({data_file("bad/unreachable.yaml")});
  EXPECT_FALSE(has_errors(d)) << to_text(d);
}

}  // namespace
}  // namespace activa::test
