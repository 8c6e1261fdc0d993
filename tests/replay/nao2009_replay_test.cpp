// Issue 7's quality targets, measured the way `activa perceive` runs: the registered Perception
// component in an Engine on a ReplayRobot fed with the shared nao-2009 frames. The calibration is
// the shipped one, built from the dev split only. Dev figures are asserted; eval figures are
// printed for the report and never used to tune anything. Skips without the shared folder.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "tests/replay/replay_support.hpp"

namespace activa::replay_test {
namespace {

const std::string kLab = kCalibrationDir + "/nao2009_lab.yaml";

struct Score {
  int ball_frames = 0, found = 0, trap_frames = 0, trap_balls = 0, no_ball_frames = 0, false_balls = 0;
  int whole_goals = 0, whole_goals_found = 0, labelled = 0;
  double max_err = 0, sum_err = 0;
  std::vector<std::string> notes;

  std::string str(const std::string& split) const {
    std::ostringstream o;
    o << split << ": ball recall " << found << "/" << ball_frames << "; ball on ball-free frames " << false_balls
      << "/" << no_ball_frames << " (of which red arm/foot frames " << trap_balls << "/" << trap_frames
      << "); whole blue goal with both posts " << whole_goals_found << "/" << whole_goals;
    if (labelled)
      o << "; centre error vs labels (640-wide grid) mean " << sum_err / labelled << " max " << max_err << " px over "
        << labelled << " frames";
    for (const auto& n : notes) o << "\n  " << n;
    return o.str();
  }
};

Score evaluate(const std::string& split) {
  const auto index = read_index();
  const auto labels = read_labels();
  std::vector<std::string> files;
  std::vector<IndexRow> rows;
  for (const auto& r : index)
    if (r.split == split) rows.push_back(r), files.push_back(frame_path(r.frame));
  PerceptionOnReplay replay(files, 640, 240, kLab);
  Score s;
  for (const auto& r : rows) {
    const auto d = replay.next();
    EXPECT_TRUE(d) << r.frame << ": " << replay.robot().error();
    if (!d) continue;
    EXPECT_EQ(d->width, 640);
    const auto l = labels.find(r.frame);
    const bool labelled = l != labels.end() && l->second.visible;
    // The recall target counts frames with at least half the ball in view (known where labelled).
    if (r.ball == "yes" && labelled && l->second.in_view() < 0.5) {
      s.notes.push_back(r.frame + ": less than half the ball in view, not counted");
    } else if (r.ball == "yes") {
      ++s.ball_frames;
      if (!d->ball.visible) {
        s.notes.push_back(r.frame + ": ball missed (" + r.what + ")");
      } else {
        ++s.found;
        if (labelled) {
          // README: x in the 640-wide frame = 2 x preview x. A preview pixel i covers frame pixels
          // 2i and 2i+1, whose centre is 2i + 0.5 in pixel-index coordinates.
          const double e = std::hypot(d->ball.cx - (2 * l->second.cx + 0.5), d->ball.cy - l->second.cy);
          ++s.labelled;
          s.sum_err += e;
          s.max_err = std::max(s.max_err, e);
          if (e > 3) s.notes.push_back(r.frame + ": centre " + std::to_string(e) + " px from the label");
        }
      }
    } else {
      ++s.no_ball_frames;
      const bool trap = r.what.find("arm") != std::string::npos || r.what.find("foot") != std::string::npos;
      s.trap_frames += trap;
      if (d->ball.visible) {
        ++s.false_balls;
        s.trap_balls += trap;
        s.notes.push_back(r.frame + ": false ball at " + std::to_string(d->ball.cx) + ", " + std::to_string(d->ball.cy) +
                          " (" + r.what + ")");
      }
    }
    if (r.blue_goal == "yes") {
      ++s.whole_goals;
      if (d->blue_goal.visible && d->blue_goal.posts_visible) ++s.whole_goals_found;
      else s.notes.push_back(r.frame + ": whole blue goal not found with both posts");
    }
  }
  EXPECT_TRUE(replay.errors().empty()) << replay.errors().front();
  return s;
}

TEST(Nao2009Replay, DevSplitMeetsTheTargets) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  const Score s = evaluate("dev");
  std::cout << s.str("dev") << "\n";
  ASSERT_GT(s.ball_frames, 0);
  EXPECT_GE(s.found, 0.95 * s.ball_frames);
  EXPECT_GT(s.trap_frames, 0);
  EXPECT_EQ(s.trap_balls, 0);
  EXPECT_EQ(s.false_balls, 0);
  EXPECT_EQ(s.labelled, s.found);
  EXPECT_LE(s.max_err, 3.0);
  EXPECT_GT(s.whole_goals, 0);
  EXPECT_EQ(s.whole_goals_found, s.whole_goals);
}

TEST(Nao2009Replay, EvalSplitIsReportedNotTuned) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  const Score s = evaluate("eval");
  std::cout << s.str("eval") << "\n(eval has no labels: centre accuracy cannot be measured there)\n";
  RecordProperty("eval", s.str("eval"));
  EXPECT_GT(s.ball_frames, 0);  // figures only
}

TEST(Nao2009Replay, ComponentOutputsAgreeWithTheDetections) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  PerceptionOnReplay replay({frame_path("bh2009_img008")}, 640, 240, kLab);
  const auto d = replay.next();
  ASSERT_TRUE(d);
  ASSERT_TRUE(d->ball.visible);
  EXPECT_TRUE(replay.output("ball_visible"));
  EXPECT_DOUBLE_EQ(replay.output("ball_x"), d->ball.x);
  EXPECT_DOUBLE_EQ(replay.output("ball_y"), d->ball.y);
  EXPECT_TRUE(replay.output("blue_goal_visible"));
  // The ball is below the horizon in front of a standing robot: on the ground ahead.
  EXPECT_TRUE(replay.output("ball_ground_valid"));
  EXPECT_GT(replay.output("ball_ground_x"), 0.2);
}

TEST(Nao2009Replay, YellowGoalImageCalibratedFromItselfShowsTheGoalAndBothBalls) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  PerceptionOnReplay replay({kData + "/previews/kouretes_yellow_goal.png"}, 0, 0,
                            kCalibrationDir + "/kouretes_yellow.yaml");
  const auto d = replay.next();
  ASSERT_TRUE(d) << replay.robot().error();
  EXPECT_EQ(d->width, 640);
  EXPECT_EQ(d->height, 480);
  ASSERT_TRUE(d->yellow_goal.visible);
  EXPECT_TRUE(d->yellow_goal.posts_visible);
  EXPECT_FALSE(d->blue_goal.visible);
  ASSERT_EQ(d->ball_count, 2);
  const auto labels = read_labels();
  const auto l = labels.find("kouretes_yellow_goal");
  ASSERT_NE(l, labels.end());  // labelled in its own 640x480 grid
  const auto& a = d->balls[0], &b = d->balls[1];
  const auto& labelled = std::hypot(a.cx - l->second.cx, a.cy - l->second.cy) < std::hypot(b.cx - l->second.cx, b.cy - l->second.cy) ? a : b;
  EXPECT_LE(std::hypot(labelled.cx - l->second.cx, labelled.cy - l->second.cy), 3.0);
  EXPECT_TRUE(replay.output("yellow_goal_visible"));
  EXPECT_TRUE(replay.output("ball_visible"));
}

}  // namespace
}  // namespace activa::replay_test
