// Issue 18's failure modes on real pixels: small and far balls, balls in the goal mouth, next to
// and half behind a robot's legs, and cut by the image border, each made from the nao-2009 dev
// frames (tests/support/nao2009_cases.hpp) and found with the shipped dev calibration. Skips
// without the shared dataset.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "primitives/vision/vision.hpp"
#include "tests/support/nao2009_cases.hpp"

namespace activa::perception {
namespace {

const std::string kLab = std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/nao2009_lab.yaml";

// The detected ball nearest the label, and its distance in the 640-wide grid (as the eval
// script measures it); infinity when no ball is near.
double nearest_ball(const Detections& d, const test::HardCase& c) {
  double best = INFINITY;
  for (int i = 0; i < d.ball_count; ++i)
    best = std::min(best, std::hypot(d.balls[i].cx - (2 * c.cx + 0.5), d.balls[i].cy - c.cy));
  return best;
}

class Nao2009HardCases : public ::testing::TestWithParam<test::HardCase> {
 protected:
  void SetUp() override {
    ACTIVA_SKIP_WITHOUT_DATASET();
    const Diagnostics d = vision.load_calibration(kLab);
    ASSERT_TRUE(d.empty()) << to_text(d);
  }
  Vision vision;
};

TEST_P(Nao2009HardCases, BallIsFoundAtItsCentre) {
  const test::HardCase& c = GetParam();
  const auto f = test::make_case(c);
  ASSERT_TRUE(f) << "cannot build the case from " << c.background << " and " << c.source;
  const Detections& d = vision.process(f->yuyv.data(), f->yuyv.size(), f->width, f->height, Stimulus::Ball);
  const double e = nearest_ball(d, c);
  std::cout << c.name << " (" << c.kind << ", " << c.diameter << " px across, " << std::lround(100 * c.in_view)
            << " % in view): " << (std::isfinite(e) && e < 8 ? "found, centre " + std::to_string(e) + " px off" : std::string("MISSED"))
            << "\n";
  EXPECT_LE(e, 3.0) << c.name;
  // Nothing else appears: every other ball is the background frame's own labelled one.
  const auto labels = test::read_labels();
  const auto bl = labels.at(c.background);
  for (int i = 0; i < d.ball_count; ++i) {
    const double own = bl.visible ? std::hypot(d.balls[i].cx - (2 * bl.cx + 0.5), d.balls[i].cy - bl.cy) : INFINITY;
    const double pasted = std::hypot(d.balls[i].cx - (2 * c.cx + 0.5), d.balls[i].cy - c.cy);
    EXPECT_TRUE(own < 8 || pasted < 8) << c.name << ": a ball at " << d.balls[i].cx << ", " << d.balls[i].cy;
  }
}

INSTANTIATE_TEST_SUITE_P(DevFrames, Nao2009HardCases, ::testing::ValuesIn(test::hard_cases()),
                         [](const ::testing::TestParamInfo<test::HardCase>& i) { return i.param.name; });

}  // namespace
}  // namespace activa::perception
