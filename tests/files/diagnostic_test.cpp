// One Diagnostic: "file:line:col: error: message", one line whatever a name holds, and JSON
// that is always valid; Result<T> carries a value or the diagnostics.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/files/result.hpp"

namespace activa::test {
namespace {

TEST(DiagnosticText, FileLineColumnSeverityMessage) {
  EXPECT_EQ(error_at({"f.yaml", 3, 7}, "bad").str(), "f.yaml:3:7: error: bad");
  EXPECT_EQ(warning_at({"f.yaml", 3, 0}, "odd").str(), "f.yaml:3:1: warning: odd");
  EXPECT_EQ(error_at({"f.yaml", 0, 0}, "cannot open file").str(), "f.yaml: error: cannot open file");
}

// A newline or an ANSI escape in a name used to print a second, forged diagnostic line.
TEST(DiagnosticText, ControlCharactersAndBadBytesAreEscaped) {
  const Diagnostic d = error_at({"a\nb.yaml", 1, 1}, "state 'x\nf.yaml:1:1: error: forged\x1b[2K\t\xc2\x9b' \xff caf\xc3\xa9");
  EXPECT_EQ(d.str(), "a\\nb.yaml:1:1: error: state 'x\\nf.yaml:1:1: error: forged\\x1b[2K\\t\\u009b' \\xff caf\xc3\xa9");
  EXPECT_EQ(to_text({d}).find('\n'), to_text({d}).size() - 1);  // one line
  EXPECT_EQ(printable("plain text, \xe2\x82\xac 5"), "plain text, \xe2\x82\xac 5");
}

TEST(DiagnosticJson, AllFieldsAndAlwaysValid) {
  const Diagnostics d = {error_at({"f.yaml", 2, 3}, "duplicate key 'a'", "yaml.duplicate-key"),
                         warning_at({"caf\xe9.yaml", 0, 0}, "odd \xff")};
  const nlohmann::json j = nlohmann::json::parse(to_json(d));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["file"], "f.yaml");
  EXPECT_EQ(j[0]["line"], 2);
  EXPECT_EQ(j[0]["col"], 3);
  EXPECT_EQ(j[0]["severity"], "error");
  EXPECT_EQ(j[0]["code"], "yaml.duplicate-key");
  EXPECT_EQ(j[0]["message"], "duplicate key 'a'");
  EXPECT_EQ(j[1]["severity"], "warning");
  EXPECT_EQ(j[1]["file"], "caf\xef\xbf\xbd.yaml");  // replaced, never an abort
}

TEST(ResultTest, AValueOrTheDiagnostics) {
  const Result<int> good{3, {warning_at({"f", 1, 1}, "odd")}};
  EXPECT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  const auto bad = Result<int>::failure(error_at({"f", 1, 1}, "bad"));
  EXPECT_FALSE(bad);
  EXPECT_EQ(bad.message(), "f:1:1: error: bad\n");
  const Result<int> value_with_error{3, {error_at({"f", 1, 1}, "bad")}};
  EXPECT_FALSE(value_with_error.ok());
}

}  // namespace
}  // namespace activa::test
