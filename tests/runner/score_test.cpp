// The acceptance run at scale: shards that cover the range once, JSON lines that keep a start
// exactly, and the merge of shards that equals the run of the whole range.
#include "tools/runner/score.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tests/support/temp_dir.hpp"

namespace activa::tools {
namespace {

TEST(ScoreShards, EveryStartIsInExactlyOneShard) {
  for (const int n : {1, 2, 3, 4, 7, 25}) {
    std::multiset<std::uint64_t> seen;
    std::size_t largest = 0, smallest = 1000;
    for (int k = 1; k <= n; ++k) {
      const auto seeds = shard_seeds(21, 20, Shard{k, n});
      seen.insert(seeds.begin(), seeds.end());
      largest = std::max(largest, seeds.size());
      smallest = std::min(smallest, seeds.size());
    }
    ASSERT_EQ(seen.size(), 20u) << n << " shards";
    for (std::uint64_t s = 21; s < 41; ++s) EXPECT_EQ(seen.count(s), 1u) << "seed " << s << ", " << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n << " shards are balanced";
  }
}

TEST(ScoreShards, TheShardIsKOfN) {
  const auto s = parse_shard("3/4");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->index, 3);
  EXPECT_EQ(s->count, 4);
  for (const char* bad : {"0/4", "5/4", "1/0", "a/b", "1/4x", "14", "", "/", "-1/4", "1/100001"}) {
    const auto r = parse_shard(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.message().find("expected K/N"), std::string::npos) << r.message();
  }
}

TEST(ScoreLines, ARecordReadsBackExactly) {
  const test::TempDir dir;
  StartResult a{7, 120, 53.123456789012, 1, 2, 3, 251.5, 9876.25, 1600, 31.0625};
  StartResult b{8, 120, -1, 0, 0, 0, 0, 0, 0};
  const std::string path = dir.write("s.jsonl", to_json_line(a) + "\n" + to_json_line(b) + "\n");
  const auto read = read_start_lines({path});
  ASSERT_TRUE(read.ok()) << read.message();
  ASSERT_EQ(read->size(), 2u);
  const StartResult& r = (*read)[0];
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.goal_s, a.goal_s);  // exactly: the merge must print what the run printed
  EXPECT_EQ(r.own_goals, 1);
  EXPECT_EQ(r.falls, 2);
  EXPECT_EQ(r.camera_switches, 3);
  EXPECT_EQ(r.cpu_max_us, 9876.25);
  EXPECT_EQ(r.frames, 1600u);
  EXPECT_EQ(r.walk_to_ball_s, 31.0625);
  EXPECT_EQ((*read)[1].goal_s, -1);
  EXPECT_EQ((*read)[1].walk_to_ball_s, -1);
}

// Records written before the walk to the ball was kept still merge; the summary then says
// nothing of it rather than a median of unknowns.
TEST(ScoreLines, ARecordWithoutTheWalkToTheBallReadsAsUnknown) {
  const test::TempDir dir;
  const std::string old_line =
      R"({"seed":4,"limit_s":120,"goal_s":40.5,"own_goals":0,"falls":0,"camera_switches":2,)"
      R"("cpu_us":{"median":300,"max":900,"frames":1200}})";
  const auto read = read_start_lines({dir.write("old.jsonl", old_line + "\n")});
  ASSERT_TRUE(read.ok()) << read.message();
  ASSERT_EQ(read->size(), 1u);
  EXPECT_EQ((*read)[0].walk_to_ball_s, -1);
  EXPECT_EQ(score_summary(*read).find("walking to the ball"), std::string::npos) << score_summary(*read);
  StartResult known = (*read)[0];
  known.walk_to_ball_s = 12.5;
  EXPECT_NE(score_summary({known}).find("walking to the ball alone (turn to it, then straight, at the walk's limits): "
                                        "median 12.5 s over 1 starts"),
            std::string::npos)
      << score_summary({known});
  const std::string bad = dir.write("bad.jsonl", old_line.substr(0, old_line.size() - 1) + R"(,"walk_to_ball_s":"far"})" + "\n");
  const auto refused = read_start_lines({bad});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("'walk_to_ball_s' is not a number >= 0"), std::string::npos) << refused.message();
}

// The yardstick: the turn to face the ball (the short way round) at max_turn, then straight at
// max_forward.
TEST(ScoreYardstick, TheWalkToTheBallTurnsTheShortWayThenWalksStraight) {
  platform::WalkLimits walk;
  walk.max_forward = 0.1;
  walk.max_sideways = 0.05;
  walk.max_turn = 0.5;
  platform::Scenario s;
  s.robot_pose = Eigen::Vector3d(1, 1, 0);
  s.ball = Eigen::Vector2d(2, 1);
  EXPECT_NEAR(walk_to_ball_s(s, walk), 10.0, 1e-9);  // ahead, 1 m
  s.ball = Eigen::Vector2d(1, 2);
  EXPECT_NEAR(walk_to_ball_s(s, walk), M_PI / 2 / 0.5 + 10.0, 1e-9);  // to the left
  s.robot_pose.z() = 3.0;                                               // facing back, a little left
  s.ball = Eigen::Vector2d(1 + std::cos(-3.0), 1 + std::sin(-3.0));     // behind it, a little right
  EXPECT_NEAR(walk_to_ball_s(s, walk), (2 * M_PI - 6.0) / 0.5 + 10.0, 1e-9);
}

TEST(ScoreLines, WhatIsNotARecordIsALocatedError) {
  const test::TempDir dir;
  const std::string good = to_json_line(StartResult{1, 120, 10, 0, 0, 0, 1, 2, 3});
  const std::string a = dir.write("a.jsonl", good + "\n{\"seed\": 2}\nnot json\n" +
                                                to_json_line(StartResult{3, 60, 10, 0, 0, 0, 1, 2, 3}) + "\n");
  const std::string b = dir.write("b.jsonl", "\n" + good + "\n");
  const auto read = read_start_lines({a, b, dir.file("missing.jsonl")});
  ASSERT_FALSE(read.ok());
  const std::string m = read.message();
  EXPECT_NE(m.find(a + ":2:1: error: not a start's record of activa score --jsonl: no 'limit_s'"), std::string::npos) << m;
  EXPECT_NE(m.find(a + ":3:1: error: not a start's record of activa score --jsonl: not JSON"), std::string::npos) << m;
  EXPECT_NE(m.find(a + ":4:1: error: limit 60.0 s, but 120.0 s at " + a + ":1"), std::string::npos) << m;
  EXPECT_NE(m.find(b + ":2:1: error: seed 1 again (first at " + a + ":1)"), std::string::npos) << m;
  EXPECT_NE(m.find("missing.jsonl: error: cannot open file"), std::string::npos) << m;
}

// What a start reports but its CPU, which is measured and so differs between two runs.
std::string played(const StartResult& s) { return start_line(s) + " " + std::to_string(s.frames); }
std::string without_cpu(const std::string& summary) { return summary.substr(0, summary.find("sense-think-act")); }

TEST(ScoreMerge, FourShardsMergedEqualTheSingleRun) {
  // Short starts: the merge is what is compared, so how the starts end does not matter (which
  // seeds score within a limit depends on the compiler's floating point; both kinds of record
  // are read back exactly in ScoreLines.ARecordReadsBackExactly).
  constexpr std::uint64_t kFirst = 12, kStarts = 4;
  constexpr double kLimit = 15;
  const SimRunOptions o;
  std::vector<StartResult> single;
  for (const std::uint64_t seed : shard_seeds(kFirst, kStarts, Shard{})) {
    const auto r = run_start(seed, kLimit, o);
    ASSERT_TRUE(r.ok()) << r.message();
    single.push_back(*r);
  }
  const test::TempDir dir;
  std::vector<std::string> files;
  for (int k = 4; k >= 1; --k) {  // in any order
    std::string lines;
    for (const std::uint64_t seed : shard_seeds(kFirst, kStarts, Shard{k, 4})) {
      const auto r = run_start(seed, kLimit, o);
      ASSERT_TRUE(r.ok()) << r.message();
      lines += to_json_line(*r) + "\n";
    }
    files.push_back(dir.write("shard" + std::to_string(k) + ".jsonl", lines));
  }
  const auto merged = read_start_lines(files);
  ASSERT_TRUE(merged.ok()) << merged.message();
  ASSERT_EQ(merged->size(), single.size());
  std::vector<StartResult> sorted = *merged;
  std::sort(sorted.begin(), sorted.end(), [](const StartResult& a, const StartResult& b) { return a.seed < b.seed; });
  for (std::size_t i = 0; i < single.size(); ++i) EXPECT_EQ(played(sorted[i]), played(single[i]));
  EXPECT_EQ(without_cpu(score_summary(*merged)), without_cpu(score_summary(single)));
  EXPECT_NE(score_summary(single).find("sense-think-act CPU per camera cycle: median "), std::string::npos);
}

}  // namespace
}  // namespace activa::tools
