// Perception on the real 2009 Nao frames (issue 7). The frames stay in the shared folder
// (../shared/datasets/nao-2009 next to the repository); without it these tests skip.
// The calibration is built from the dev split only. Dev figures are asserted (the issue's
// targets); eval figures are printed for the report and never used to tune anything.
#include <gtest/gtest.h>


#include <cmath>
#include <functional>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "primitives/vision/calibrate.hpp"
#include "platform/replay/frame_file.hpp"
#include "primitives/vision/vision.hpp"
#include "tests/support/nao2009_dataset.hpp"

namespace activa::perception {
namespace {

namespace fs = std::filesystem;

const std::string kLab = std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/nao2009_lab.yaml";
const std::string kAnnotations =
    std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/nao2009_lab.annotations.yaml";

using test::BallLabel;
using test::IndexRow;
using test::kData;

class Nao2009 : public ::testing::Test {
 protected:
  void SetUp() override {
    ACTIVA_SKIP_WITHOUT_DATASET();
    const Diagnostics d = vision.load_calibration(kLab);
    ASSERT_TRUE(d.empty()) << to_text(d);
    index = test::read_index();
    labels = test::read_labels();
  }
  const Detections& run(const std::string& frame) {
    auto read = platform::read_frame_file(test::frame_path(frame), 640, 240);
    EXPECT_TRUE(read.ok()) << read.message();
    image = std::move(read.value);
    static const std::vector<std::uint8_t> none;
    const auto& bytes = image ? image->yuyv : none;
    return vision.process(bytes.data(), bytes.size(), 640, 240, Stimulus::Everything);
  }

  Vision vision;
  std::optional<platform::Frame> image;
  std::vector<IndexRow> index;
  std::map<std::string, BallLabel> labels;
};

struct Score {
  int ball_frames = 0, found = 0, no_ball_frames = 0, false_balls = 0, whole_goals = 0, whole_goals_found = 0;
  double max_err = 0, sum_err = 0;
  int with_err = 0;
  std::vector<std::string> misses;
  std::string str(const std::string& split) const {
    std::ostringstream o;
    o << split << ": ball recall " << found << "/" << ball_frames << ", false balls " << false_balls << "/"
      << no_ball_frames << " ball-free frames, whole blue goal with both posts " << whole_goals_found << "/"
      << whole_goals;
    if (with_err) o << ", centre error mean " << sum_err / with_err << " max " << max_err << " px (320-wide label grid)";
    for (const auto& m : misses) o << "\n  " << m;
    return o.str();
  }
};

Score evaluate(Nao2009& t, const std::vector<IndexRow>& rows, const std::string& split,
               const std::map<std::string, BallLabel>& labels, const std::function<const Detections&(const std::string&)>& run) {
  Score s;
  for (const auto& r : rows) {
    if (r.split != split) continue;
    const Detections& d = run(r.frame);
    const bool has_ball = r.ball == "yes";
    if (has_ball) {
      ++s.ball_frames;
      if (d.ball.visible) {
        ++s.found;
        auto it = labels.find(r.frame);
        if (it != labels.end() && it->second.visible) {
          // The label grid is the 320x240 preview: frame pixel x = 2 * preview x (+0.5 centre).
          const double ex = (d.ball.cx - 0.5) / 2.0 - it->second.cx, ey = d.ball.cy - it->second.cy;
          const double e = std::hypot(ex, ey);
          s.max_err = std::max(s.max_err, e);
          s.sum_err += e;
          ++s.with_err;
          if (e > 3) s.misses.push_back(r.frame + ": centre " + std::to_string(e) + " px off");
        }
      } else {
        s.misses.push_back(r.frame + ": ball missed (" + r.what + ")");
      }
    } else {
      ++s.no_ball_frames;
      if (d.ball.visible) {
        ++s.false_balls;
        s.misses.push_back(r.frame + ": false ball at " + std::to_string(d.ball.cx) + "," + std::to_string(d.ball.cy) +
                           " (" + r.what + ")");
      }
    }
    if (r.blue_goal == "yes") {
      ++s.whole_goals;
      if (d.blue_goal.visible && d.blue_goal.posts_visible) ++s.whole_goals_found;
      else s.misses.push_back(r.frame + ": whole blue goal without both posts");
    }
  }
  (void)t;
  return s;
}

TEST_F(Nao2009, DevSplitMeetsTheTargets) {
  const Score s = evaluate(*this, index, "dev", labels, [&](const std::string& f) -> const Detections& { return run(f); });
  std::cout << s.str("dev") << "\n";
  RecordProperty("dev", s.str("dev"));
  ASSERT_GT(s.ball_frames, 0);
  EXPECT_GE(s.found, 0.95 * s.ball_frames);
  EXPECT_EQ(s.false_balls, 0);
  EXPECT_LE(s.max_err, 3.0);
  EXPECT_EQ(s.whole_goals_found, s.whole_goals);
}

TEST_F(Nao2009, EvalSplitIsReportedNotTuned) {
  const Score s = evaluate(*this, index, "eval", labels, [&](const std::string& f) -> const Detections& { return run(f); });
  std::cout << s.str("eval") << "\n";
  RecordProperty("eval", s.str("eval"));
  EXPECT_GT(s.ball_frames, 0);  // figures only: the eval split is for the report
}

TEST_F(Nao2009, CalibrationFileIsReproducibleFromTheDevAnnotations) {
  const auto rep = calibrate_from_annotations(kAnnotations, "");
  ASSERT_TRUE(rep) << rep.message();
  std::cout << format_report(*rep);
  // Same samples as the shipped file: it was generated from these annotations.
  const auto shipped = load_calibration_file(kLab);
  ASSERT_TRUE(shipped);
  for (int c = 0; c < kColourClassCount; ++c)
    EXPECT_EQ(rep->calibration.classes[c].samples.size(), shipped->classes[c].samples.size()) << kColourClassNames[c];
  // Nothing of the eval split is named in the annotations.
  std::ifstream in(kAnnotations);
  std::string line;
  while (std::getline(in, line)) {
    const auto p = line.find("bh2009_img");
    if (p != std::string::npos && line.find("frame:") != std::string::npos) {
      EXPECT_LT(std::stoi(line.substr(p + 10, 3)), 44) << line;
    }
  }
}

}  // namespace
}  // namespace activa::perception

namespace activa::perception {
namespace {

// The other lab's image (issue 7): calibrated from that image alone, the yellow goal with both
// posts and both balls are found.
TEST(KouretesYellowGoal, CalibratedFromItselfFindsTheGoalAndBothBalls) {
  const std::string png = kData + "/previews/kouretes_yellow_goal.png";
  if (!fs::exists(png)) GTEST_SKIP() << "shared dataset not found at " << kData << ": skipping";
  Vision v;
  ASSERT_TRUE(v.load_calibration(std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/kouretes_yellow.yaml")
                  .empty());
  const auto img = platform::read_frame_file(png, 0, 0);
  ASSERT_TRUE(img) << img.message();
  const Detections& det = v.process(img->yuyv.data(), img->yuyv.size(), img->width, img->height, Stimulus::Everything);
  ASSERT_TRUE(det.yellow_goal.visible);
  EXPECT_TRUE(det.yellow_goal.posts_visible);
  EXPECT_NEAR(det.yellow_goal.left_post.x, 236, 6);
  EXPECT_NEAR(det.yellow_goal.right_post.x, 393, 6);
  EXPECT_FALSE(det.blue_goal.visible);
  ASSERT_EQ(det.ball_count, 2);
  // The labelled ball (labels-dev.tsv: centre 481.9, 276.6) and the one left of it.
  const Detection& labelled = det.balls[0].cx > det.balls[1].cx ? det.balls[0] : det.balls[1];
  const Detection& other = det.balls[0].cx > det.balls[1].cx ? det.balls[1] : det.balls[0];
  EXPECT_NEAR(labelled.cx, 481.9, 3);
  EXPECT_NEAR(labelled.cy, 276.6, 3);
  EXPECT_NEAR(other.cx, 398, 6);
}

}  // namespace
}  // namespace activa::perception
