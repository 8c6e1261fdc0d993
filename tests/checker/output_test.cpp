// What `activa check` prints: one line per finding, sorted by file and line, as text or JSON.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>

#include "tests/checker/check_helpers.hpp"

namespace activa::test {
namespace {

std::vector<std::string> several_bad_files() {
  return {data_file("bad/unreachable.yaml"), data_file("bad/several_errors.yaml"), data_file("bad/unknown_input.yaml"),
          data_file("bad/duplicate_key.yaml")};
}

TEST(CheckOutput, FindingsAreSortedByFileThenLine) {
  const Diagnostics d = check_paths(several_bad_files());
  ASSERT_GE(d.size(), 6u) << to_text(d);
  for (std::size_t i = 1; i < d.size(); ++i) {
    const auto& a = d[i - 1].where;
    const auto& b = d[i].where;
    EXPECT_LE(std::tie(a.file, a.line, a.col), std::tie(b.file, b.line, b.col)) << to_text(d);
  }
}

TEST(CheckOutput, TextIsOneLinePerFindingWithFileLineColumn) {
  const Diagnostics d = check_paths(several_bad_files());
  std::istringstream lines(to_text(d));
  const std::regex shape(R"(^.+\.yaml:[0-9]+:[0-9]+: (error|warning): .+$)");
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line); ++n) EXPECT_TRUE(std::regex_match(line, shape)) << line;
  EXPECT_EQ(n, d.size());
}

TEST(CheckOutput, JsonParsesAndHasTheFields) {
  const Diagnostics d = check_paths(several_bad_files());
  const nlohmann::json j = nlohmann::json::parse(to_json(d));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), d.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    EXPECT_EQ(j[i]["file"], d[i].where.file);
    EXPECT_EQ(j[i]["line"], d[i].where.line);
    EXPECT_EQ(j[i]["col"], d[i].where.col);
    EXPECT_EQ(j[i]["severity"], d[i].is_error() ? "error" : "warning");
    EXPECT_EQ(j[i]["message"], d[i].message);
  }
}

TEST(CheckOutput, UnreadableFileIsAFinding) {
  const Diagnostics d = check_paths({data_file("bad/no_such_file.yaml")});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].is_error());
  EXPECT_NE(d[0].message.find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace activa::test
