// schemas/behavior.schema.json and its validation: YAML 1.2 scalars, messages that name the
// key, positions mapped back to file:line:col, and one finding per problem.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>

#include "engine/language/internal/schema_check.hpp"
#include "tests/checker/check_helpers.hpp"

namespace activa::test {
namespace {

Diagnostics schema_of(const std::string& text) {
  Diagnostics d;
  validate_behavior_schema(text, "s.yaml", d);
  sort_diagnostics(d);
  return d;
}

std::string only(const Diagnostics& d) {
  EXPECT_EQ(d.size(), 1u) << to_text(d);
  return d.empty() ? "" : d.front().str();
}

const std::string head = "component: S\ninitial: A\n";

TEST(Schema, IsDraft07AndEveryPropertyExplainsItself) {
  std::ifstream in(std::string(ACTIVA_SOURCE_DIR) + "/schemas/behavior.schema.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["$schema"], "http://json-schema.org/draft-07/schema#");
  // Editors show these descriptions as hover help and completion details.
  std::function<void(const nlohmann::json&, const std::string&)> walk = [&](const nlohmann::json& j, const std::string& at) {
    if (!j.is_object()) return;
    if (j.contains("properties")) {
      for (const auto& [k, v] : j["properties"].items()) {
        EXPECT_TRUE(v.contains("description") || v.contains("$ref")) << at << "/properties/" << k;
      }
    }
    for (const auto& [k, v] : j.items())
      if (k != "if") walk(v, at + "/" + k);  // an if: is a test, not a place a user writes
  };
  walk(s, "");
}

TEST(Schema, ValidFilesPass) {
  for (const char* f : {"good/drive.yaml", "good/patrol.yaml"}) {
    std::ifstream in(data_file(f));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(schema_of(text).empty()) << f << "\n" << to_text(schema_of(text));
  }
}

TEST(Schema, QuotedScalarsStayStrings) {
  EXPECT_TRUE(schema_of(head + "rate_hz: 5\nstates: {A: {}}\n").empty());
  EXPECT_EQ(only(schema_of(head + "rate_hz: \"5\"\nstates: {A: {}}\n")),
            "s.yaml:3:10: error: rate_hz must be a number, not a string ('5')");
}

TEST(Schema, OnlyTrueAndFalseAreBooleans) {  // YAML 1.2 core: yes/on are strings
  EXPECT_EQ(only(schema_of(head + "rate_hz: yes\nstates: {A: {}}\n")),
            "s.yaml:3:10: error: rate_hz must be a number, not a string ('yes')");
  EXPECT_EQ(only(schema_of(head + "rate_hz: true\nstates: {A: {}}\n")),
            "s.yaml:3:10: error: rate_hz must be a number, not true");
}

TEST(Schema, RangesNameTheKey) {
  EXPECT_EQ(only(schema_of(head + "rate_hz: 0\nstates: {A: {}}\n")),
            "s.yaml:3:10: error: rate_hz must be at least 0.001, not a number (0)");
  EXPECT_EQ(only(schema_of(head + "states:\n  A:\n    transitions:\n      - {to: A, when: \"true\", for: -1}\n")),
            "s.yaml:6:36: error: states.A.transitions[0].for must be at least 0, not a number (-1)");
}

TEST(Schema, EnumsListTheChoices) {
  EXPECT_EQ(only(schema_of(head + "params:\n  gain: {type: colour}\nstates: {A: {}}\n")),
            "s.yaml:4:16: error: params.gain.type must be number, bool or enum, not a string ('colour')");
  EXPECT_EQ(only(schema_of(head + "states:\n  A:\n    activate:\n      X: {$role: boss}\n")),
            "s.yaml:6:18: error: states.A.activate.X.$role must be provider or modulated, not a string ('boss')");
}

TEST(Schema, MissingKeysSayWhatTheyAreFor) {
  EXPECT_EQ(only(schema_of(head + "states:\n  A:\n    transitions:\n      - to: A\n")),
            "s.yaml:6:9: error: missing key 'when' in states.A.transitions[0] "
            "(a Lua guard over the outputs this state can see, params, state and state_time)");
  EXPECT_EQ(only(schema_of(head + "params:\n  side: {type: enum}\nstates: {A: {}}\n")),
            "s.yaml:4:9: error: missing key 'values' in params.side (the choices of an enum, in order)");
}

TEST(Schema, EveryUnknownKeyOfAMappingIsReportedAtTheKey) {
  const Diagnostics d = schema_of(head + "states:\n  A:\n    activte: {}\n    transition: []\n");
  ASSERT_EQ(d.size(), 2u) << to_text(d);
  EXPECT_EQ(d[0].str(), "s.yaml:5:5: error: unknown key 'activte' in states.A (expected activate, transitions, on_enter, on_exit, doc)");
  EXPECT_EQ(d[1].str(), "s.yaml:6:5: error: unknown key 'transition' in states.A (expected activate, transitions, on_enter, on_exit, doc)");
}

TEST(Schema, PositionsCountFromTheModelineComment) {
  const std::string text = "# yaml-language-server: $schema=../schemas/behavior.schema.json\n" + head +
                           "states:\n  A:\n    activate:\n      X: {speed: [1]}\n";
  EXPECT_EQ(only(schema_of(text)),
            "s.yaml:7:18: error: states.A.activate.X.speed must be a number, true/false or a string, not a list");
}

// yaml-cpp marks an empty value with the position of the next token, often a later line.
TEST(Schema, EmptyValuesAreReportedWhereTheyAre) {
  EXPECT_EQ(only(schema_of(head + "states:\n  A:\n    transitions:\n      - to: A\n        when: \"true\"\n        for:\n  B: {}\n")),
            "s.yaml:8:9: error: states.A.transitions[0].for must be a number, not empty");
  EXPECT_EQ(only(schema_of(head + "states:\n  A:\n    transitions:\n      - {to: A, when: \"true\"}\n      -\n      - {to: A, when: \"true\"}\n")),
            "s.yaml:7:7: error: states.A.transitions[1] must be a mapping, not empty");
}

TEST(Schema, SyntaxErrorsAreLeftToTheParser) {
  EXPECT_TRUE(schema_of("component: [\n").empty());
}

TEST(Schema, ANonMappingFileIsReportedOnce) {
  const Diagnostics d = check_text("- just\n- a list\n");
  EXPECT_EQ(only(d), "inline.yaml:1:1: error: the file must be a mapping, not a list");
}

TEST(Schema, TheParserDoesNotRepeatASchemaFinding) {
  const Diagnostics d = check_text(head + "states:\n  A:\n    transitions:\n      - to: A\n");
  EXPECT_EQ(only(d), "inline.yaml:6:9: error: missing key 'when' in states.A.transitions[0] "
                     "(a Lua guard over the outputs this state can see, params, state and state_time)");
}

}  // namespace
}  // namespace activa::test
