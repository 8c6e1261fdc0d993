// The YAML layer: one document under limits (anchors and aliases refused before anything
// expands), duplicate and non-scalar keys reported with their position, numbers and booleans
// read the same way in every format, and the reader's unknown keys and typed getters.
#include <gtest/gtest.h>

#include <string>

#include "engine/files/limits.hpp"
#include "engine/files/yaml_reader.hpp"

namespace activa::test {
namespace {

std::string first(const Result<YAML::Node>& r) { return r.diagnostics.empty() ? "" : r.diagnostics[0].str(); }

TEST(YamlLayer, ParsesOneDocumentWithOneBasedPositions) {
  const auto r = parse_yaml("a: 1\nb:\n  c: [1, 2]\n", "t.yaml");
  ASSERT_TRUE(r) << r.message();
  const SourceMark m = source_mark((*r)["b"]["c"].Mark(), "t.yaml");
  EXPECT_EQ(m.line, 3);
  EXPECT_EQ(m.col, 6);
  EXPECT_EQ(source_mark(YAML::Mark::null_mark(), "t.yaml").line, 0);  // no position, not 0:0 + 1
}

TEST(YamlLayer, SyntaxErrorsAreLocated) {
  const auto r = parse_yaml("a: [1, 2\nb: 3\n", "t.yaml");
  EXPECT_FALSE(r.value);
  EXPECT_EQ(first(r).rfind("t.yaml:", 0), 0u) << first(r);
  EXPECT_EQ(r.diagnostics[0].code, "yaml.syntax");
}

TEST(YamlLayer, TheDoorComesFirst) {
  const auto r = parse_yaml("a: caf\xe9\n", "t.yaml");
  EXPECT_FALSE(r.value);
  EXPECT_EQ(first(r), "t.yaml:1:7: error: invalid UTF-8 (byte 0xe9): a file must be UTF-8 text");
}

TEST(YamlLayer, DuplicateKeysAreErrorsEverywhere) {
  const auto r = parse_yaml("a: 1\nb:\n  x: 1\n  x: 2\na: 3\n", "t.yaml");
  ASSERT_TRUE(r.value);  // the tree stays readable, so the rest of the file is checked too
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 2u) << r.message();
  EXPECT_EQ(r.diagnostics[0].str(), "t.yaml:4:3: error: duplicate key 'x' (first at line 3)");
  EXPECT_EQ(r.diagnostics[1].str(), "t.yaml:5:1: error: duplicate key 'a' (first at line 1)");
  EXPECT_EQ(r.diagnostics[0].code, "yaml.duplicate-key");
  // In flow style and with quotes: the same key.
  EXPECT_EQ(first(parse_yaml("{a: 1, \"a\": 2}\n", "t.yaml")), "t.yaml:1:8: error: duplicate key 'a' (first at line 1)");
}

TEST(YamlLayer, AKeyMustBeAName) {
  const auto r = parse_yaml("? [1, 2]\n: x\n", "t.yaml");
  EXPECT_EQ(first(r), "t.yaml:1:3: error: a key must be a name, not a list or a mapping");
}

TEST(YamlLayer, ASecondDocumentIsAnError) {
  EXPECT_EQ(first(parse_yaml("a: 1\n---\nb: 2\n", "t.yaml")),
            "t.yaml:2:1: error: a second YAML document: a file holds one (remove the '---' line and what follows)");
  EXPECT_TRUE(parse_yaml("---\na: 1\n...\n", "t.yaml"));  // one document, marked
}

TEST(YamlLayer, AnchorsAndAliasesAreRefused) {
  EXPECT_EQ(first(parse_yaml("a: &x 1\n", "t.yaml")),
            "t.yaml:1:4: error: YAML anchors (&name) are not allowed: write the value out");
  const auto r = parse_yaml("a: *x\n", "t.yaml");  // an alias with no anchor: yaml-cpp's own error
  EXPECT_FALSE(r.value);
}

// 9 levels of 9 aliases: 9^9 strings once expanded. Refused at the first anchor, before any tree.
TEST(YamlLayer, ABillionLaughsIsRefusedAtOnce) {
  std::string text = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (char c = 'b', prev = 'a'; c <= 'i'; prev = c++) {
    text += std::string(1, c) + ": &" + c + " [";
    for (int i = 0; i < 9; ++i) text += std::string(i ? ", *" : "*") + prev;
    text += "]\n";
  }
  ASSERT_LT(text.size(), 900u);
  const auto r = parse_yaml(text, "t.yaml");
  EXPECT_FALSE(r.value);
  EXPECT_EQ(first(r), "t.yaml:1:4: error: YAML anchors (&name) are not allowed: write the value out");
  EXPECT_EQ(r.diagnostics[0].code, "yaml.anchor");
}

TEST(YamlLayer, TheDepthLimitHolds) {
  const int n = limits::kMaxYamlDepth;
  EXPECT_TRUE(parse_yaml(std::string(n, '[') + std::string(n, ']'), "t.yaml"));
  const auto r = parse_yaml(std::string(n + 1, '[') + std::string(n + 1, ']'), "t.yaml");
  EXPECT_FALSE(r.value);
  EXPECT_EQ(first(r), "t.yaml:1:33: error: lists and mappings nested deeper than 32 levels");
  // Far deeper than yaml-cpp's own recursion guard: refused as quickly.
  EXPECT_FALSE(parse_yaml(std::string(100000, '['), "t.yaml").value);
}

TEST(YamlLayer, TheNodeLimitHolds) {
  auto list = [](std::size_t items) {
    std::string s = "[";
    for (std::size_t i = 0; i < items; ++i) s += i ? ",0" : "0";
    return s + "]";
  };
  EXPECT_TRUE(parse_yaml(list(limits::kMaxYamlNodes - 1), "t.yaml"));  // the list is a node too
  const auto r = parse_yaml(list(limits::kMaxYamlNodes), "t.yaml");
  EXPECT_FALSE(r.value);
  EXPECT_EQ(first(r), "t.yaml:1:200000: error: more than 100000 YAML nodes (the limit of one file)");
  EXPECT_EQ(r.diagnostics[0].code, "limit.yaml-nodes");
}

TEST(YamlNumbers, DecimalAndFiniteOnly) {
  double v = 0;
  for (const auto& [text, want] : std::vector<std::pair<std::string, double>>{
           {"1", 1}, {"-2.5", -2.5}, {"+3", 3}, {".5", 0.5}, {"5.", 5}, {"1e3", 1000}, {"-1.5E-2", -0.015}, {"017", 17}}) {
    EXPECT_EQ(read_number(text, v), NumberProblem::None) << text;
    EXPECT_DOUBLE_EQ(v, want) << text;
  }
  for (const char* hex : {"0x10", "0X1f", "-0x1", "0o17", "0b101"}) EXPECT_EQ(read_number(hex, v), NumberProblem::Radix) << hex;
  for (const char* inf : {".inf", "-.inf", "+.INF", ".nan", ".NaN", "inf", "nan", "infinity", "1e999"})
    EXPECT_EQ(read_number(inf, v), NumberProblem::NotFinite) << inf;
  for (const char* no : {"", "+", "--1", "+-1", "1_000", "1,5", "one", " 1", "1 ", "0x"})
    EXPECT_EQ(read_number(no, v), NumberProblem::NotANumber) << no;
  EXPECT_EQ(number_hint(NumberProblem::Radix), " (write numbers in decimal: 0x, 0o and 0b are not read)");
  EXPECT_EQ(number_hint(NumberProblem::NotFinite), " (not a finite number)");
}

TEST(YamlNumbers, IntegersAndBooleans) {
  std::int64_t i = 0;
  EXPECT_EQ(read_integer("42", i), NumberProblem::None);
  EXPECT_EQ(i, 42);
  EXPECT_EQ(read_integer("+7", i), NumberProblem::None);
  EXPECT_EQ(i, 7);
  EXPECT_EQ(read_integer("0x10", i), NumberProblem::Radix);
  for (const char* no : {"1.0", "1e3", "99999999999999999999", "x"}) EXPECT_EQ(read_integer(no, i), NumberProblem::NotANumber) << no;
  EXPECT_EQ(read_bool("true"), true);
  EXPECT_EQ(read_bool("false"), false);
  for (const char* no : {"True", "TRUE", "yes", "no", "on", "off", "y", "1"}) EXPECT_FALSE(read_bool(no)) << no;
}

TEST(YamlReaderTest, UnknownKeysAndTypedGetters) {
  YamlReader r("c.yaml");
  const YAML::Node root = r.parse("a: 1\nb: {x: 0x10, y: .inf, z: \"5\", on: yes}\nc: [1, 2]\nd: 3\n");
  ASSERT_TRUE(root);
  r.check_keys(root, {"a", "b", "c"});
  const YAML::Node b = r.map(root, "b");
  EXPECT_EQ(r.number(b, "x"), 0.0);
  EXPECT_EQ(r.number(b, "y", 7.0), 7.0);  // an optional key: the fallback on error too
  r.number(b, "z");                       // quoted: a string, not a number
  r.boolean(b, "on", false);
  EXPECT_EQ(r.numbers(root, "c", 2), (std::vector<double>{1, 2}));
  r.number(root, "missing");
  r.map(root, "nothing");
  r.number(r.map(root, "nothing"), "x");  // inside a missing map: reported once, above
  r.number(root["a"], "x");               // a subscript of a scalar does not throw
  ASSERT_TRUE(r.failed());
  const std::vector<std::string> want = {
      "c.yaml:4:1: error: unknown key 'd' (expected one of: a, b, c)",
      "c.yaml:2:8: error: expected a number, found '0x10' (write numbers in decimal: 0x, 0o and 0b are not read)",
      "c.yaml:2:17: error: expected a finite number, found '.inf'",
      "c.yaml:2:26: error: expected a number, found '5'",
      "c.yaml:2:35: error: 'on' must be true or false",
      "c.yaml:1:1: error: missing key 'missing'",
      "c.yaml:1:1: error: missing key 'nothing'",
      "c.yaml:1:1: error: missing key 'nothing'",
      "c.yaml:1:4: error: missing key 'x'"};
  std::vector<std::string> got;
  for (const auto& d : r.diagnostics()) got.push_back(d.str());
  EXPECT_EQ(got, want);
  EXPECT_FALSE(r.result(1).value);  // an error: no value
}

}  // namespace
}  // namespace activa::test
