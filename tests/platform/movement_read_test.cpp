// The validator as the Manager and FixMove see it (platform/movement_read.hpp): the parser's
// errors as Diagnostics, each at its file, line and column.
#include <gtest/gtest.h>

#include "platform/movement_read.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

MovementRead read(const std::string& text) { return read_movement(text, "my:kick.mov", default_setup().robot.joints); }

void expect_at(const std::string& text, int line, int col, const std::string& message_start) {
  const MovementRead r = read(text);
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty()) << text;
  const Diagnostic& d = r.diagnostics.front();
  EXPECT_EQ(d.where.file, "my:kick.mov") << "a name with a colon in it stays whole";
  EXPECT_EQ(d.where.line, line) << d.str();
  EXPECT_EQ(d.where.col, col) << d.str();
  EXPECT_TRUE(d.is_error());
  EXPECT_EQ(d.message.rfind(message_start, 0), 0u) << d.str();
}

TEST(MovementRead, AGoodFileIsASequenceAndNoDiagnostics) {
  const MovementRead r = read("look\nHeadYaw\n10\n0.5\n");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_EQ(r.sequence->name, "look");
}

TEST(MovementRead, UnknownJoint) { expect_at("k\nHeadYaw Tail\n1\n2\n0.5\n0.5\n", 2, 9, "unknown joint 'Tail'"); }
TEST(MovementRead, AngleOutsideTheLimit) {
  expect_at("k\nHeadPitch\n0 45\n0.5 1.0\n", 3, 3, "angle 45 deg of HeadPitch is outside its range");
}
TEST(MovementRead, TimeNotPositive) { expect_at("k\nHeadYaw\n10\n0\n", 4, 1, "the first time of HeadYaw must be after the start"); }
TEST(MovementRead, TimesNotIncreasing) { expect_at("k\n# c\nHeadYaw\n10 20\n0.5 0.5\n", 5, 5, "times of HeadYaw must increase"); }
TEST(MovementRead, NotANumber) { expect_at("k\nHeadYaw\nten\n0.5\n", 3, 1, "expected an angle in degrees"); }

TEST(MovementRead, EveryErrorIsReported) {
  const MovementRead r = read("k\nHeadYaw HeadPitch\n0 200\n0 45\n0.5 0.4\n0.5 1.0\n");
  ASSERT_EQ(r.diagnostics.size(), 3u) << to_text(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].str(), "my:kick.mov:3:3: error: angle 200 deg of HeadYaw is outside its range [-119.5, 119.5] deg");
}

}  // namespace
}  // namespace activa::platform
