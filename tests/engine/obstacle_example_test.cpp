// The paper's ultrasound obstacle detector, the first custom component of examples/.
#include <gtest/gtest.h>

#include "engine/core/engine.hpp"
#include "tests/support/fake_robot.hpp"

namespace activa {
namespace {

struct Obstacle : ::testing::Test {
  SimClock clock;
  test::FakeRobot robot;
  Engine engine{clock};
  Component* detector = nullptr;
  void SetUp() override {
    engine.add_registered();
    engine.provide<platform::Robot>(&robot);
    detector = engine.find("ObstacleDetector");
    ASSERT_NE(detector, nullptr) << "registered with one line";
    engine.activate(*detector);
  }
  std::string seen(double left, double right) {
    robot.sonars = {left, right};
    clock.advance(seconds_to_nanos(0.1));
    engine.cycle();
    const int o = detector->output_index("obstacle");
    return detector->outputs()[static_cast<std::size_t>(o)].format(detector->output(o));
  }
};

TEST_F(Obstacle, ReportsSideOfTheNearEcho) {
  detector->set_input(detector->input_index("distance_mm"), 500);
  EXPECT_EQ(seen(2.0, 2.0), "none");
  EXPECT_EQ(seen(0.3, 2.0), "left");
  EXPECT_EQ(seen(2.0, 0.3), "right");
  EXPECT_EQ(seen(0.3, 0.4), "front");
}

TEST_F(Obstacle, DistanceIsAModulation) {
  detector->set_input(detector->input_index("distance_mm"), 200);
  EXPECT_EQ(seen(0.3, 0.3), "none");
  detector->set_input(detector->input_index("distance_mm"), 350);
  EXPECT_EQ(seen(0.3, 0.3), "front");
}

}  // namespace
}  // namespace activa
