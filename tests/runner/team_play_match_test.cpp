// Two forwards of one team and one ball (issue 19): with team messages the one nearer the ball
// goes for it and the other stands and watches (Player's Support state); it reaches the ball no
// later than it would alone, and the other never kicks. Without team messages both chase it:
// the same measure then fails, which is what makes it a test.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "platform/sim/scenario.hpp"
#include "tools/runner/match_run.hpp"

namespace activa::tools {
namespace {

constexpr const char* kTwoForwards = R"(seed: 4
duration: 12
robots:
  - {name: near, team: red, x: -1.0, y: 0.3, theta: 0.0, head_pitch: 0.35, root: Player, manager: off}
  - {name: far, team: red, x: -1.9, y: -0.6, theta: 0.5, head_pitch: 0.35, root: Player, manager: off}
ball: {x: -0.45, y: 0.3}
)";

// The Player's state timeline from "Player: A -> B @ t" lines.
struct Timeline {
  std::vector<std::pair<double, std::string>> entered;  // (t, state)
  double first(const std::string& state) const {
    for (const auto& [t, s] : entered)
      if (s == state) return t;
    return -1;
  }
  int count(const std::string& state) const {
    return static_cast<int>(std::count_if(entered.begin(), entered.end(), [&](const auto& e) { return e.second == state; }));
  }
  std::string at(double t) const {
    std::string s = "LookForBall";
    for (const auto& [when, state] : entered)
      if (when <= t) s = state;
    return s;
  }
};

Timeline player_timeline(const SimRunResult& r) {
  Timeline tl;
  for (const std::string& line : r.transitions) {
    if (line.rfind("Player: ", 0) != 0) continue;
    const auto arrow = line.find(" -> "), at = line.find(" @ ");
    if (arrow == std::string::npos || at == std::string::npos) continue;
    tl.entered.emplace_back(std::stod(line.substr(at + 3)), line.substr(arrow + 4, at - arrow - 4));
  }
  return tl;
}

bool chasing(const std::string& state) {
  static const std::set<std::string> kChasing = {"Approach", "SeekNet", "Orbit", "Dribble", "Kick"};
  return kChasing.count(state) > 0;
}

struct Outcome {
  Timeline near, far;
  double both_chasing_s = 0;  // time both were going for the ball
};

Outcome play(const std::string& text, bool team_messages) {
  auto sc = platform::parse_scenario(text, "two_forwards.yaml");
  EXPECT_TRUE(sc.ok()) << sc.message();
  MatchRunOptions o;
  o.team_messages = team_messages;
  const MatchRunResult r = run_match(*sc.value, o);
  EXPECT_TRUE(r.ran) << to_text(r.diagnostics);
  Outcome out;
  std::map<std::string, Timeline> by_name;
  for (const auto& rb : r.robots) by_name[rb.name] = player_timeline(rb.run);
  out.near = by_name["near"];
  out.far = by_name["far"];
  if (out.far.entered.empty()) return out;  // one robot alone
  for (double t = 0; t < r.sim_time; t += 0.1)
    if (chasing(out.near.at(t)) && chasing(out.far.at(t))) out.both_chasing_s += 0.1;
  return out;
}

TEST(TeamPlayMatch, TheNearerForwardTakesTheBallAndTheOtherLeavesIt) {
  const Outcome team = play(kTwoForwards, true);
  std::string alone_text = kTwoForwards;
  alone_text.erase(alone_text.find("  - {name: far"), alone_text.find("ball:") - alone_text.find("  - {name: far"));
  const Outcome alone = play(alone_text, true);

  const double reached = team.near.first("SeekNet"), reached_alone = alone.near.first("SeekNet");
  ASSERT_GT(reached_alone, 0) << "alone, the near forward reaches the ball within the run";
  ASSERT_GT(reached, 0) << "with a teammate it still does";
  EXPECT_LE(reached, reached_alone + 0.5) << "no slower than alone";
  EXPECT_GT(team.far.first("Support"), 0) << "the far one leaves the ball to the near one";
  EXPECT_EQ(team.far.count("Kick"), 0) << "and never kicks";
  EXPECT_EQ(team.far.count("SeekNet"), 0);
  EXPECT_LT(team.both_chasing_s, 2.0) << "both go for the ball only until the first messages are heard";

  // The same measure without team messages: both chase, for longer than with them.
  const Outcome deaf = play(kTwoForwards, false);
  EXPECT_EQ(deaf.far.first("Support"), -1);
  EXPECT_GT(deaf.both_chasing_s, team.both_chasing_s + 1.0);
}

}  // namespace
}  // namespace activa::tools
