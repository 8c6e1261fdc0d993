// Issue 18's ball rules on synthetic frames (the simulator's colours): the size a ball must have
// at its row, carpet under a ball instead of carpet all around, and the centre of a ball cut by
// the border from its visible arc.
#include <gtest/gtest.h>

#include "primitives/vision/ball_centre.hpp"
#include "primitives/vision/ball_size.hpp"
#include "primitives/vision/vision.hpp"
#include "synthetic_image.hpp"

namespace activa::perception {
namespace {

using testing::SyntheticImage;

struct BallRules : ::testing::Test {
  Vision vision;
  void SetUp() override { ASSERT_TRUE(vision.load_calibration(testing::sim_calibration()).empty()); }
  static SyntheticImage field(int horizon = 160) {
    SyntheticImage img(640, 480, testing::sky());
    img.rect(0, horizon, 639, 479, testing::green());
    return img;
  }
  const Detections& run(const SyntheticImage& img) {
    return vision.process(img.yuyv.data(), img.yuyv.size(), img.width, img.height, Stimulus::Ball);
  }
  BallVerdict verdict_of_first_orange() {
    for (const Blob& b : vision.segmenter().blobs())
      if (b.cls == ColourClass::Orange)
        return judge_ball(b, vision.segmenter().image(), vision.detections().horizon, vision.params());
    return BallVerdict::TooSmall;
  }
};

TEST_F(BallRules, GeometryGivesTheLeastDiameterAtARow) {
  DetectorParams p;
  EXPECT_EQ(min_ball_diameter(150, 160, p), 0.0);  // above the carpet's top: no floor
  // 2 r (row - top) / (h - r) with r = 32.5 mm, h = 0.5 m, at half of it.
  EXPECT_NEAR(min_ball_diameter(460, 160, p), 0.5 * 0.065 * 300 / 0.4675, 1e-9);
  p.ball_camera_height = 0.03;  // a camera under the ball's centre: no floor rather than nonsense
  EXPECT_EQ(min_ball_diameter(460, 160, p), 0.0);
}

TEST_F(BallRules, AFewPixelsNearTheCarpetTopAreABall) {
  auto img = field();
  img.disc(320, 166, 3, testing::orange());  // 7 px across, just under the far border
  const auto& d = run(img);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_NEAR(d.ball.cx, 320, 1.0);
  EXPECT_NEAR(d.ball.cy, 166, 1.0);
}

TEST_F(BallRules, TheSameFewPixelsCloseByAreNotABall) {
  auto img = field();
  img.disc(320, 420, 3, testing::orange());  // a ball there would be ~18 px across at least
  EXPECT_FALSE(run(img).ball.visible);
  EXPECT_EQ(verdict_of_first_orange(), BallVerdict::TooSmallForRow);
}

TEST_F(BallRules, BallInTheGoalMouthWithCarpetUnderItIsABall) {
  auto img = field(200);
  img.rect(200, 100, 440, 203, testing::sky());  // net and wall behind, unclassified, to the carpet
  img.disc(320, 197, 6, testing::orange());      // standing on the carpet in front of them
  const auto& d = run(img);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_NEAR(d.ball.cy, 197, 1.0);
}

TEST_F(BallRules, OrangeSpeckAmidUnclassifiedColourIsNotABall) {
  auto img = field();
  img.rect(250, 300, 390, 420, testing::sky());  // a robot's arm close to the camera
  img.disc(320, 350, 12, testing::orange());     // an orange-looking glint on it
  EXPECT_FALSE(run(img).ball.visible);
  EXPECT_EQ(verdict_of_first_orange(), BallVerdict::AmidUnknown);
}

TEST_F(BallRules, CutBallCentreComesFromItsVisibleArc) {
  auto img = field();
  img.disc(300, 465, 30, testing::orange());  // the bottom border cuts a quarter off
  img.disc(12, 300, 24, testing::orange());   // the left border cuts a third off
  const auto& d = run(img);
  ASSERT_EQ(d.ball_count, 2);
  const Detection& bottom = d.balls[0].cy > d.balls[1].cy ? d.balls[0] : d.balls[1];
  const Detection& left = d.balls[0].cy > d.balls[1].cy ? d.balls[1] : d.balls[0];
  // The centre of mass of the visible parts would be ~5 px (bottom) and ~6 px (left) inside.
  EXPECT_NEAR(bottom.cx, 300, 1.5);
  EXPECT_NEAR(bottom.cy, 465, 1.5);
  EXPECT_NEAR(left.cx, 12, 1.5);
  EXPECT_NEAR(left.cy, 300, 1.5);
}

TEST_F(BallRules, ArcFitOfAWholeDiscIsItsCircle) {
  auto img = field();
  img.disc(321, 300, 20, testing::orange());
  run(img);
  const Blob* ball = nullptr;
  for (const Blob& b : vision.segmenter().blobs())
    if (b.cls == ColourClass::Orange) ball = &b;
  ASSERT_NE(ball, nullptr);
  const auto fit = fit_visible_arc(*ball, vision.segmenter().image(), 1.0, 0, 0);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->centre.x, 321, 1.0);
  EXPECT_NEAR(fit->centre.y, 300, 1.0);
  EXPECT_NEAR(fit->radius, 20, 1.5);
}

}  // namespace
}  // namespace activa::perception
