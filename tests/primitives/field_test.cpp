// Field: the field config's geometry as outputs, the goals' lines following their colours (so a
// keeper told its goal's colour finds it at either end), the penalty mark from the config.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "platform/paths.hpp"
#include "primitives/perception_settings.hpp"
#include "tests/primitives/fixture.hpp"
#include "tests/support/fake_robot.hpp"

namespace activa::test {
namespace {

std::string swapped_field() {
  std::ifstream in(platform::default_field_config_path());
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const auto swap = [&](const std::string& a, const std::string& b) { text.replace(text.find(a), a.size(), b); };
  swap("plus_x: sky_blue", "plus_x: yellow");
  swap("minus_x: yellow", "minus_x: sky_blue");
  swap("mark_distance: 1.8", "mark_distance: 1.3");
  const std::string path = ::testing::TempDir() + "field_swapped.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(Field, TheShippedFieldHasBlueAtPlusXAndTheMarkAt1_8) {
  FakeRobot robot;
  Rig rig{robot, {"Field"}};
  rig.engine.activate(rig.c("Field"));
  rig.cycle();
  EXPECT_DOUBLE_EQ(rig.out("Field", "length"), 6.0);
  EXPECT_DOUBLE_EQ(rig.out("Field", "width"), 4.0);
  EXPECT_DOUBLE_EQ(rig.out("Field", "goal_width"), 1.4);
  EXPECT_DOUBLE_EQ(rig.out("Field", "penalty_mark_m"), 1.8);
  EXPECT_DOUBLE_EQ(rig.out("Field", "blue_goal_x"), 3.0);
  EXPECT_DOUBLE_EQ(rig.out("Field", "yellow_goal_x"), -3.0);
  EXPECT_TRUE(rig.errors.empty());
}

TEST(Field, GoalsFollowTheirColoursWhenTheEndsSwap) {
  FakeRobot robot;
  Rig rig{robot, {"Field"}};
  perception::PerceptionSettings settings{{}, swapped_field()};
  rig.engine.provide<perception::PerceptionSettings>(&settings);
  rig.engine.activate(rig.c("Field"));
  rig.cycle();
  EXPECT_DOUBLE_EQ(rig.out("Field", "blue_goal_x"), -3.0);
  EXPECT_DOUBLE_EQ(rig.out("Field", "yellow_goal_x"), 3.0);
  EXPECT_DOUBLE_EQ(rig.out("Field", "penalty_mark_m"), 1.3);
  EXPECT_TRUE(rig.errors.empty());
}

}  // namespace
}  // namespace activa::test
