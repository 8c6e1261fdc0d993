// Calibrating on site from a handful of frames (issue 18): a team at a new field annotates four
// frames and plays. The shipped dev annotations restricted to the regions on four dev frames must
// find the ball on the *other* dev frames nearly as well as the full dev calibration, keep the
// red arms out, and put the centre where the labels say. Skips without the shared dataset.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <set>

#include "platform/replay/frame_file.hpp"
#include "primitives/vision/calibrate.hpp"
#include "primitives/vision/vision.hpp"
#include "tests/support/nao2009_dataset.hpp"

namespace activa::perception {
namespace {

const std::string kAnnotations =
    std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/nao2009_lab.annotations.yaml";

// Three balls (far, middle, near and cut by the border), the blue goal, a red arm, the wall.
const std::set<std::string> kFewFrames = {"bh2009_img000", "bh2009_img008", "bh2009_img029", "bh2009_img042"};

// The annotation file with only the regions on `frames` (one region a line, as the file is).
std::string restricted_annotations(const std::set<std::string>& frames) {
  std::ifstream in(kAnnotations);
  std::string out, line;
  while (std::getline(in, line)) {
    const auto p = line.find("{frame: ");
    if (p != std::string::npos) {
      const std::string name = line.substr(p + 8, line.find(".yuyv") - p - 8);
      if (!frames.contains(name)) continue;
    }
    out += line + "\n";
  }
  return out;
}

struct Figures {
  int balls = 0, found = 0, within_3px = 0, free = 0, false_balls = 0;
  double max_err = 0;
  // Of the pixels inside the labelled balls (their boxes' inscribed ellipses shrunk to 90 %, so
  // the box's slack stays out but the blurred rim is in), the share classified orange: in the
  // lit upper half and in the shaded lower half.
  long upper = 0, upper_orange = 0, lower = 0, lower_orange = 0;
  long stray = 0;  // orange pixels away from any ball (past 1.5 radii of a label): the background
  double upper_share() const { return upper ? double(upper_orange) / upper : 0; }
  double lower_share() const { return lower ? double(lower_orange) / lower : 0; }
};

void count_stray_pixels(const Vision& v, const platform::Frame& img, const test::BallLabel* l, Figures& f) {
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (l && std::hypot((x - 0.5) / 2 - l->cx, y - l->cy) < 0.75 * (l->x1 - l->x0 + 1)) continue;
      const Yuv c = view_of(img).at(x, y);
      f.stray += v.table().classify(c.y, c.u, c.v) == ColourClass::Orange;
    }
}

void count_ball_pixels(const Vision& v, const platform::Frame& img, const test::BallLabel& l, Figures& f) {
  const double cx = l.cx, cy = l.cy, r = 0.45 * (l.x1 - l.x0 + 1);  // preview pixels
  for (int y = std::max(0, l.y0); y <= std::min(239, l.y1); ++y)
    for (int x = 2 * l.x0; x <= 2 * l.x1 + 1; ++x) {
      if (std::hypot((x - 0.5) / 2 - cx, y - cy) > r) continue;
      const Yuv c = view_of(img).at(x, y);
      const bool orange = v.table().classify(c.y, c.u, c.v) == ColourClass::Orange;
      (y < cy ? f.upper : f.lower) += 1;
      (y < cy ? f.upper_orange : f.lower_orange) += orange;
    }
}

// Dev frames outside `skip`: recall, centre error (640-wide grid, as tools/eval_nao2009.sh), balls
// on ball-free frames.
Figures score(Vision& v, const std::set<std::string>& skip) {
  Figures f;
  const auto labels = test::read_labels();
  for (const auto& r : test::read_index()) {
    if (r.split != "dev" || skip.contains(r.frame)) continue;
    const auto img = platform::read_frame_file(test::frame_path(r.frame), 640, 240);
    if (!img) continue;
    const Detections& d = v.process(img->yuyv.data(), img->yuyv.size(), 640, 240, Stimulus::Ball);
    const auto lab = labels.find(r.frame);
    count_stray_pixels(v, *img.value, lab != labels.end() && lab->second.visible ? &lab->second : nullptr, f);
    if (r.ball != "yes") {
      ++f.free;
      f.false_balls += d.ball.visible;
      continue;
    }
    const test::BallLabel& l = labels.at(r.frame);
    if (l.in_view() < 0.5) continue;
    ++f.balls;
    count_ball_pixels(v, *img.value, l, f);
    if (!d.ball.visible) continue;
    ++f.found;
    const double e = std::hypot(d.ball.cx - (2 * l.cx + 0.5), d.ball.cy - l.cy);
    f.max_err = std::max(f.max_err, e);
    f.within_3px += e <= 3.0;
  }
  return f;
}

TEST(Nao2009FewFrames, FourAnnotatedFramesFindTheBallNearlyAsWellAsAll) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  const std::string path = ::testing::TempDir() + "/nao2009_four_frames.annotations.yaml";
  std::ofstream(path) << restricted_annotations(kFewFrames);
  const auto few = calibrate_from_annotations(path, test::kData + "/frames");
  ASSERT_TRUE(few) << few.message();
  EXPECT_EQ(few->frames, 4);
  const auto all = calibrate_from_annotations(kAnnotations, test::kData + "/frames");
  ASSERT_TRUE(all) << all.message();

  Vision vf, va;
  vf.set_calibration(few->calibration);
  va.set_calibration(all->calibration);
  const Figures f = score(vf, kFewFrames), a = score(va, kFewFrames);
  std::cout << "other dev frames: 4-frame calibration finds " << f.found << "/" << f.balls << " balls (" << f.within_3px
            << " within 3 px, max " << f.max_err << " px), " << f.false_balls << "/" << f.free
            << " ball-free frames with a ball; full dev calibration " << a.found << "/" << a.balls << " ("
            << a.within_3px << " within 3 px, max " << a.max_err << " px), " << a.false_balls << "/" << a.free << "\n"
            << "ball pixels classified orange, upper / lower half: 4 frames " << f.upper_share() << " / "
            << f.lower_share() << ", full " << a.upper_share() << " / " << a.lower_share() << "; orange pixels elsewhere: 4 frames "
            << f.stray << ", full " << a.stray << "\n";
  ASSERT_GT(f.balls, 5);
  EXPECT_GE(f.found, a.found - 1);  // nearly as well: one ball more missed at most
  EXPECT_GE(f.within_3px, a.within_3px - 1);
  EXPECT_EQ(f.false_balls, 0);  // the red arm of img033 and img037 stays out though only img029's was annotated
  // The balls' shaded lower halves and rims are orange nearly as much as their lit halves, and
  // hardly anything else is (the red arms are where the rest lies).
  EXPECT_GE(f.upper_share(), 0.9);
  EXPECT_GE(f.lower_share(), 0.85);
  EXPECT_LE(f.stray, 0.001 * 640 * 240 * (f.balls + f.free));
}

}  // namespace
}  // namespace activa::perception
