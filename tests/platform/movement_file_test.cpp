// The movement-file parser: every error with its exact line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "platform/angles.hpp"
#include "platform/movement_file.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

Result<JointSequence> parse(const std::string& text) { return parse_movement(text, "m.mov", default_setup().robot.joints); }

void expect_error(const std::string& text, const std::string& where_and_what) {
  const Result<JointSequence> p = parse(text);
  EXPECT_FALSE(p.ok());
  ASSERT_FALSE(p.diagnostics.empty()) << text;
  EXPECT_EQ(p.diagnostics.front().str().rfind(where_and_what, 0), 0u) << "got: " << p.diagnostics.front().str();
}

TEST(MovementFile, ParsesDegreesToRadians) {
  const Result<JointSequence> p = parse("look\nHeadYaw HeadPitch\n0 90\n-10\n0.5 1.0\n0.8\n");
  ASSERT_TRUE(p.ok()) << p.message();
  const JointSequence& s = *p.value;
  EXPECT_EQ(s.name, "look");
  ASSERT_EQ(s.joints.size(), 2u);
  EXPECT_NEAR(s.angles[0][1], 90 * kDeg, 1e-12);
  EXPECT_NEAR(s.angles[1][0], -10 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(s.times[0][1], 1.0);
  EXPECT_DOUBLE_EQ(s.duration(), 1.0);
}

TEST(MovementFile, EmptyFile) { expect_error("", "m.mov:1:1: error: empty movement file"); }

TEST(MovementFile, OnlyBlankAndCommentLinesIsEmpty) { expect_error("\n# nothing\n\n", "m.mov:1:1: error: empty"); }

TEST(MovementFile, MissingJointLine) { expect_error("kick\n", "m.mov:2:1: error: missing the line of joint names"); }

TEST(MovementFile, TooFewLinesForTheJoints) {
  expect_error("kick\nHeadYaw HeadPitch\n0 10\n0\n0.5 1\n", "m.mov:2:1: error: 2 joints need 4 lines");
}

TEST(MovementFile, TooManyLinesForTheJoints) {
  expect_error("kick\nHeadYaw\n0\n0.5\n1\n", "m.mov:5:1: error: extra line");
}

TEST(MovementFile, AngleAndTimeCountsDiffer) {
  expect_error("kick\nHeadYaw\n0 10\n0.5\n", "m.mov:4:1: error: HeadYaw has 2 angles (line 3) but 1 times");
}

TEST(MovementFile, TimesMustIncrease) {
  expect_error("kick\nHeadYaw\n0 10 20\n0.5 1.0 0.9\n", "m.mov:4:9: error: times of HeadYaw must increase");
}

TEST(MovementFile, FirstTimeMustBeAfterTheStart) {
  expect_error("kick\nHeadYaw\n0\n0\n", "m.mov:4:1: error: the first time of HeadYaw must be after the start");
}

TEST(MovementFile, UnknownJoint) { expect_error("kick\nHeadYaw Foo\n0\n0\n1\n1\n", "m.mov:2:9: error: unknown joint 'Foo'"); }

TEST(MovementFile, DuplicateJoint) {
  expect_error("kick\nHeadYaw HeadYaw\n0\n0\n1\n1\n", "m.mov:2:9: error: joint 'HeadYaw' listed twice");
}

TEST(MovementFile, AngleOutsideTheJointLimits) {
  expect_error("kick\nHeadPitch\n0 45\n0.5 1\n", "m.mov:3:3: error: angle 45 deg of HeadPitch is outside its range");
}

TEST(MovementFile, NonNumericAngle) {
  expect_error("kick\nHeadYaw\n0 abc\n0.5 1\n", "m.mov:3:3: error: expected an angle in degrees, found 'abc'");
}

TEST(MovementFile, NonNumericTime) {
  expect_error("kick\nHeadYaw\n0 1\n0.5 1s\n", "m.mov:4:5: error: expected a time in seconds, found '1s'");
}

TEST(MovementFile, CommentsAndBlankLinesKeepLineNumbers) {
  expect_error("# a comment\nkick\n\nHeadYaw\n0  x\n0.5 1\n", "m.mov:5:4: error: expected an angle");
}

TEST(MovementFile, ReportsEveryErrorNotOnlyTheFirst) {
  const Result<JointSequence> p = parse("kick\nHeadYaw HeadPitch\n0 a\n0 99\n1 2\n2 1\n");
  EXPECT_EQ(p.diagnostics.size(), 3u);
}

TEST(MovementFile, GarbageNeverCrashes) {
  for (const char* t : {"\x01\x02\x03", "a\nb c d\n\n\n", "x\nHeadYaw\n1e999\n1\n", "x\nHeadYaw\nnan\n1\n", "\n\n\r\n"}) {
    const Result<JointSequence> p = parse(t);
    EXPECT_FALSE(p.ok());
  }
}

TEST(MovementFile, AllShippedMotionsParseAndRoundTrip) {
  const JointTable joints = default_setup().robot.joints;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(motions_dir())) {
    if (e.path().extension() != ".mov") continue;
    const Result<JointSequence> p = load_movement(e.path().string(), joints);
    ASSERT_TRUE(p.ok()) << p.message();
    EXPECT_EQ(p.value->name, e.path().stem().string());
    const Result<JointSequence> again = parse_movement(format_movement(*p.value), "again.mov", joints);
    ASSERT_TRUE(again.ok()) << again.message();
    EXPECT_EQ(again.value->joints, p.value->joints);
    ++n;
  }
  EXPECT_EQ(n, 12);  // six kicks, two get-ups, the keeper's four blocks
}

// Found by fuzz_movement: fixed decimals wrote a time of 4e-8 s as 0.000, which the parser refuses.
TEST(MovementFile, WritesWhatReadsBackToTheSameValues) {
  const JointTable joints = default_setup().robot.joints;
  const double limit = degrees(joints.at("HeadYaw").max);
  std::ostringstream text;
  text << std::setprecision(17) << "m\nHeadYaw\n30 -0 " << limit << "\n0.00000004 0.5 1.2345678\n";
  const Result<JointSequence> p = parse_movement(text.str(), "m.mov", joints);
  ASSERT_TRUE(p.ok()) << p.message();
  const std::string written = format_movement(*p.value);
  const Result<JointSequence> again = parse_movement(written, "again.mov", joints);
  ASSERT_TRUE(again.ok()) << again.message() << "\n" << written;
  EXPECT_EQ(again.value->times, p.value->times);
  EXPECT_EQ(again.value->angles, p.value->angles);
  // Still what a person would write where that is exact.
  EXPECT_NE(written.find("\n30 0 "), std::string::npos) << written;
  EXPECT_NE(written.find("0.00000004 0.5 1.2345678\n"), std::string::npos) << written;
}

TEST(MovementFile, ParsesAgainstARobot) {
  auto sim = make_sim();
  const Result<JointSequence> p = parse_movement("kick\nRHipPitch\n-30\n0.5\n", "m.mov", sim->robot());
  EXPECT_TRUE(p.ok());
  const Result<JointSequence> bad = parse_movement("kick\nRWristYaw\n0\n0.5\n", "m.mov", sim->robot());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.diagnostics.front().str(), "m.mov:2:1: error: unknown joint 'RWristYaw'");
}

}  // namespace
}  // namespace activa::platform
