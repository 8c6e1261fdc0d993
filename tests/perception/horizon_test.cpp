#include <gtest/gtest.h>

#include "primitives/vision/horizon.hpp"
#include "synthetic_image.hpp"

namespace activa::perception {
namespace {

using testing::SyntheticImage;

struct HorizonTest : ::testing::Test {
  ColourTable table;
  Segmenter seg;
  HorizonFinder finder;
  Horizon hz;
  DetectorParams p;
  void SetUp() override {
    auto cal = load_calibration_file(testing::sim_calibration());
    ASSERT_TRUE(cal);
    table.build(*cal);
  }
  void run(const SyntheticImage& img) {
    seg.classify(img.view(), table, p.step_x, p.step_y);
    finder.find(seg.image(), p, hz);
  }
};

TEST_F(HorizonTest, FlatCarpetBorder) {
  SyntheticImage img(320, 240, testing::sky());
  img.rect(0, 100, 319, 239, testing::green());
  run(img);
  ASSERT_TRUE(hz.valid);
  for (double x : {0.0, 100.0, 319.0}) EXPECT_NEAR(hz.at(x), 100, 2.0);
}

TEST_F(HorizonTest, SlopedBorderFollowsTheLine) {
  SyntheticImage img(320, 240, testing::sky());
  for (int x = 0; x < 320; ++x) img.rect(x, 60 + x / 4, x, 239, testing::green());  // y = 60 + x/4
  run(img);
  ASSERT_TRUE(hz.valid);
  EXPECT_NEAR(hz.at(10), 62.5, 3.0);
  EXPECT_NEAR(hz.at(300), 135, 3.0);
}

TEST_F(HorizonTest, RobotInFrontDoesNotPullTheHorizonDown) {
  SyntheticImage img(320, 240, testing::sky());
  img.rect(0, 80, 319, 239, testing::green());
  img.rect(120, 40, 180, 200, testing::white());  // a robot standing on the carpet
  run(img);
  ASSERT_TRUE(hz.valid);
  EXPECT_NEAR(hz.at(150), 80, 2.0);
}

TEST_F(HorizonTest, GreenSpeckAboveTheBorderIsIgnored) {
  SyntheticImage img(320, 240, testing::sky());
  img.rect(0, 120, 319, 239, testing::green());
  img.rect(200, 10, 203, 11, testing::green());   // too short a run: noise
  img.rect(60, 20, 61, 40, testing::green());     // one tall thin column: median-filtered
  run(img);
  ASSERT_TRUE(hz.valid);
  EXPECT_NEAR(hz.at(200), 120, 2.0);
  EXPECT_NEAR(hz.at(60), 120, 2.0);
}

TEST_F(HorizonTest, NoCarpetNoHorizon) {
  SyntheticImage img(320, 240, testing::sky());
  img.rect(0, 200, 20, 239, testing::green());  // a corner only
  run(img);
  EXPECT_FALSE(hz.valid);
  EXPECT_EQ(hz.at(100), 240);  // nothing is under it
}

TEST_F(HorizonTest, CarpetEverywhereHorizonAtTheTop) {
  SyntheticImage img(320, 240, testing::green());
  run(img);
  ASSERT_TRUE(hz.valid);
  EXPECT_NEAR(hz.at(160), 0, 1.0);
}

}  // namespace
}  // namespace activa::perception
