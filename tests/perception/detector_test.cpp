#include <gtest/gtest.h>

#include <random>

#include "primitives/vision/vision.hpp"
#include "synthetic_image.hpp"

namespace activa::perception {
namespace {

using testing::SyntheticImage;

struct DetectorTest : ::testing::Test {
  Vision vision;
  void SetUp() override {
    ASSERT_TRUE(vision.load_calibration(testing::sim_calibration()).empty());
  }
  static SyntheticImage field(int w = 640, int h = 480, int horizon = 160) {
    SyntheticImage img(w, h, testing::sky());
    img.rect(0, horizon, w - 1, h - 1, testing::green());
    return img;
  }
  const Detections& run(const SyntheticImage& img, Stimulus s = Stimulus::Everything) {
    return vision.process(img.yuyv.data(), img.yuyv.size(), img.width, img.height, s);
  }
};

TEST_F(DetectorTest, BallUnderTheHorizonIsFoundWithNormalisedCoordinates) {
  auto img = field();
  img.disc(480, 360, 20, testing::orange());
  const auto& d = run(img, Stimulus::Ball);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_NEAR(d.ball.cx, 480, 1.0);
  EXPECT_NEAR(d.ball.cy, 360, 1.0);
  EXPECT_NEAR(d.ball.x, 2.0 * 480.5 / 640 - 1, 0.01);  // right of centre: x > 0
  EXPECT_NEAR(d.ball.y, 2.0 * 360.5 / 480 - 1, 0.01);  // below centre: y > 0
  EXPECT_GT(d.ball.x, 0);
  EXPECT_GT(d.ball.y, 0);
  EXPECT_NEAR(d.ball.density, M_PI / 4, 0.08);
  EXPECT_FALSE(d.blue_goal.visible);
}

TEST_F(DetectorTest, NormalisedCoordinatesAtTheEdges) {
  EXPECT_DOUBLE_EQ(normalise(-0.5, 640), -1.0);   // left edge of pixel 0
  EXPECT_DOUBLE_EQ(normalise(639.5, 640), 1.0);   // right edge of the last pixel
  EXPECT_DOUBLE_EQ(normalise(319.5, 640), 0.0);   // centre between pixels 319 and 320
  auto img = field();
  img.disc(30, 300, 12, testing::orange());
  const auto& d = run(img, Stimulus::Ball);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_LT(d.ball.x, -0.85);  // far left
}

TEST_F(DetectorTest, BallAboveTheHorizonIsRejected) {
  auto img = field(640, 480, 240);
  img.disc(320, 100, 20, testing::orange());  // an orange thing in the audience
  EXPECT_FALSE(run(img, Stimulus::Ball).ball.visible);
  const Segmenter& s = vision.segmenter();
  ASSERT_EQ(s.blobs().size(), 1u);
  EXPECT_EQ(judge_ball(s.blobs()[0], s.image(), vision.detections().horizon, vision.calibration().detector),
            BallVerdict::AboveHorizon);
}

TEST_F(DetectorTest, TooSmallAndTooSparseBlobsAreRejected) {
  auto img = field();
  img.rect(100, 300, 101, 301, testing::orange());  // 4 pixels: noise
  EXPECT_FALSE(run(img, Stimulus::Ball).ball.visible);
  auto ring = field();
  ring.disc(320, 300, 30, testing::orange());
  ring.disc(320, 300, 26, testing::green());  // a ring: density far below a disc's
  EXPECT_FALSE(run(ring, Stimulus::Ball).ball.visible);
  EXPECT_EQ(judge_ball(vision.segmenter().blobs()[0], vision.segmenter().image(), vision.detections().horizon,
                       vision.calibration().detector),
            BallVerdict::TooSparse);
}

TEST_F(DetectorTest, ElongatedOrangeArmIsNotABall) {
  auto img = field();
  img.rect(200, 250, 420, 270, testing::orange());  // a red robot arm across the view
  EXPECT_FALSE(run(img, Stimulus::Ball).ball.visible);
  EXPECT_EQ(judge_ball(vision.segmenter().blobs()[0], vision.segmenter().image(), vision.detections().horizon,
                       vision.calibration().detector),
            BallVerdict::NotRound);
}

TEST_F(DetectorTest, BiggestValidBallWins) {
  auto img = field();
  img.disc(100, 300, 8, testing::orange());
  img.disc(400, 350, 25, testing::orange());
  const auto& d = run(img, Stimulus::Ball);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_NEAR(d.ball.cx, 400, 1.0);
}

TEST_F(DetectorTest, BallCutByTheBottomBorderIsStillABall) {
  auto img = field();
  img.disc(300, 470, 30, testing::orange());  // two thirds in view
  const auto& d = run(img, Stimulus::Ball);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_EQ(d.ball.y1, 479);
}

TEST_F(DetectorTest, OnlyTheRequestedStimulusIsComputed) {
  auto img = field();
  img.disc(300, 300, 20, testing::orange());
  img.rect(100, 80, 300, 90, testing::blue());
  img.rect(100, 80, 110, 170, testing::blue());
  img.rect(290, 80, 300, 170, testing::blue());
  EXPECT_FALSE(run(img, Stimulus::Ball).blue_goal.visible);
  EXPECT_FALSE(run(img, Stimulus::Goals).ball.visible);
  EXPECT_TRUE(run(img, Stimulus::Goals).blue_goal.visible);
}

TEST_F(DetectorTest, GoalWithBothPosts) {
  auto img = field();
  // Posts from y = 80 to 175 (bottoms under the carpet border at 160), crossbar on top.
  img.rect(100, 80, 300, 89, testing::yellow());
  img.rect(100, 80, 111, 175, testing::yellow());
  img.rect(289, 80, 300, 171, testing::yellow());
  const auto& d = run(img, Stimulus::Goals);
  ASSERT_TRUE(d.yellow_goal.visible);
  EXPECT_FALSE(d.blue_goal.visible);
  EXPECT_EQ(d.yellow_goal.x0, 100);
  EXPECT_NEAR(d.yellow_goal.x1, 300, 1.5);  // cell granularity (step 2)
  ASSERT_TRUE(d.yellow_goal.posts_visible);
  EXPECT_NEAR(d.yellow_goal.left_post.x, 105.5, 2.0);
  EXPECT_NEAR(d.yellow_goal.left_post.y, 175, 1.5);
  EXPECT_NEAR(d.yellow_goal.right_post.x, 294.5, 2.0);
  EXPECT_NEAR(d.yellow_goal.right_post.y, 171, 1.5);
}

TEST_F(DetectorTest, GoalWithoutCrossbarMergesItsPosts) {
  auto img = field();
  img.rect(100, 60, 111, 175, testing::blue());
  img.rect(289, 64, 300, 171, testing::blue());
  const auto& d = run(img, Stimulus::Goals);
  ASSERT_TRUE(d.blue_goal.visible);
  EXPECT_TRUE(d.blue_goal.posts_visible);
  EXPECT_EQ(d.blue_goal.x0, 100);
}

TEST_F(DetectorTest, GoalCutByTheBorderHasNoPosts) {
  auto img = field();
  img.rect(0, 80, 200, 89, testing::blue());
  img.rect(189, 80, 200, 175, testing::blue());
  const auto& d = run(img, Stimulus::Goals);
  ASSERT_TRUE(d.blue_goal.visible);
  EXPECT_FALSE(d.blue_goal.posts_visible);
}

TEST_F(DetectorTest, GoalFarFromTheHorizonIsRejected) {
  auto img = field(640, 480, 100);
  img.rect(200, 350, 300, 380, testing::blue());  // a blue patch lying on the carpet
  EXPECT_FALSE(run(img, Stimulus::Goals).blue_goal.visible);
}

TEST_F(DetectorTest, AnyBallFindsRoundBlobsOfAnyColourButNotLines) {
  auto img = field();
  img.disc(200, 350, 20, testing::blue());        // a blue ball
  img.rect(0, 250, 639, 256, testing::white());   // a line
  const auto& d = run(img, Stimulus::AnyBall);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_EQ(d.ball.cls, ColourClass::Blue);
  EXPECT_NEAR(d.ball.cx, 200, 1.0);
  auto none = field();
  none.rect(0, 250, 639, 256, testing::white());
  none.rect(300, 300, 400, 305, testing::yellow());
  EXPECT_FALSE(run(none, Stimulus::AnyBall).ball.visible);
}

TEST_F(DetectorTest, AnyBallOfAnUncalibratedColour) {
  auto img = field();
  img.disc(400, 300, 18, Yuv{90, 160, 160});  // purple-ish, no class
  const auto& d = run(img, Stimulus::AnyBall);
  ASSERT_TRUE(d.ball.visible);
  EXPECT_EQ(d.ball.cls, ColourClass::None);
}

TEST_F(DetectorTest, BadInputGivesAnErrorNotACrash) {
  std::vector<std::uint8_t> buf(100);
  EXPECT_NE(vision.process(nullptr, 0, 640, 480, Stimulus::Ball).error, "");
  EXPECT_NE(vision.process(buf.data(), buf.size(), 640, 480, Stimulus::Ball).error, "");
  EXPECT_NE(vision.process(buf.data(), buf.size(), 5, 10, Stimulus::Ball).error, "");
  EXPECT_NE(vision.process(buf.data(), buf.size(), -2, 25, Stimulus::Ball).error, "");
  EXPECT_FALSE(vision.detections().ball.visible);
  auto img = field();
  EXPECT_EQ(run(img).error, "");
}

TEST_F(DetectorTest, RandomImagesDoNotCrash) {
  std::mt19937 rng(5);
  for (int k = 0; k < 40; ++k) {
    const int w = 2 * (1 + static_cast<int>(rng() % 200)), h = 1 + static_cast<int>(rng() % 300);
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(w) * h * 2);
    for (auto& b : buf) b = static_cast<std::uint8_t>(rng());
    if (k % 3 == 0) {  // blocks of one colour make big blobs, some touching borders
      testing::SyntheticImage img(w, h, testing::green());
      for (int i = 0; i < 6; ++i)
        img.rect(int(rng() % w), int(rng() % h), int(rng() % w), int(rng() % h),
                 i % 2 ? testing::orange() : testing::blue());
      buf = img.yuyv;
    }
    for (Stimulus s : {Stimulus::Ball, Stimulus::Goals, Stimulus::AnyBall, Stimulus::Everything})
      EXPECT_EQ(vision.process(buf.data(), buf.size(), w, h, s).error, "");
  }
}

TEST_F(DetectorTest, TinyImagesDoNotCrash) {
  for (int w : {2, 4}) {
    for (int h : {1, 2, 3}) {
      SyntheticImage img(w, h, testing::orange());
      EXPECT_EQ(run(img, Stimulus::Everything).error, "");
      EXPECT_EQ(run(img, Stimulus::AnyBall).error, "");
    }
  }
}

}  // namespace
}  // namespace activa::perception

#include <nlohmann/json.hpp>

#include "primitives/vision/detections_json.hpp"

namespace activa::perception {
namespace {

TEST_F(DetectorTest, DetectionsAsAJsonLine) {
  auto img = field();
  img.disc(480, 360, 20, testing::orange());
  img.rect(100, 80, 300, 89, testing::yellow());
  img.rect(100, 80, 111, 175, testing::yellow());
  img.rect(289, 80, 300, 171, testing::yellow());
  const std::string line = detections_json(run(img), "a \"b\".yuyv");
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto j = nlohmann::json::parse(line);
  EXPECT_EQ(j["frame"], "a \"b\".yuyv");
  EXPECT_TRUE(j["ball"]["visible"]);
  EXPECT_NEAR(j["ball"]["cx"].get<double>(), 480, 1);
  EXPECT_EQ(j["balls"].size(), 1u);
  EXPECT_FALSE(j["blue_goal"]["visible"]);
  EXPECT_TRUE(j["yellow_goal"]["visible"]);
  EXPECT_EQ(j["yellow_goal"]["posts"]["left"].size(), 2u);
  EXPECT_TRUE(j["horizon"]["valid"]);
  EXPECT_FALSE(j.contains("error"));
}

}  // namespace
}  // namespace activa::perception
