// Hot reload during play: the forward plays closed loop from a copy of behaviors/ while the test
// edits follow_ball.yaml between cycles (as an editor would, then BehaviorLibrary::reload() as
// the watcher does). A valid edit is used from the next cycle on, without restarting anything
// and without a missed cycle; a broken edit is rejected with its file:line and play goes on
// with the version that was running.
#include <filesystem>

#include "tests/player/trace.hpp"
#include "tests/support/flat_camera.hpp"

namespace activa::test {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}

int line_of(const std::string& text, const std::string& what) {
  const auto i = text.find(what);
  return i == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(i), '\n'));
}

double input_of(Engine& e, const char* component, const char* port) {
  Component* c = e.find(component);
  if (!c) return std::nan("");
  const int i = c->input_index(port);
  return i < 0 ? std::nan("") : c->input(i);
}

struct Edit {
  double t = -1;
  std::uint64_t cycle = 0, generation = 0;
  std::uint64_t player_activations = 0;
  std::string follow_state, player_state;
  const FsmProgram* follow_program = nullptr;
  Diagnostics diagnostics;
};

// turn_at_35.yaml: the robot walks straight at a ball a little to its left; with the shipped
// threshold (35) FollowBall turns at about 8.5 s (PaperExperiments.FollowBallTurnsWhen...).
// At 5 s, while walking straight, the threshold's default in follow_ball.yaml becomes 60; at
// 12 s the file gets a Lua syntax error.
struct HotReloadDuringPlay : ::testing::Test {
  TempDir behaviors;
  std::string follow_path, original, edited, broken;
  int broken_line = -1;
  platform::Scenario sc;
  Edit good, bad;
  std::vector<std::uint64_t> cycles, generations;
  std::vector<double> thresholds;  // FollowBall's turn_threshold_deg after each cycle
  const FsmProgram* last_program = nullptr;
  PlayerRun run;

  void SetUp() override {
    for (const auto& f : fs::directory_iterator(tools::default_behaviors_dir()))
      if (f.path().extension() == ".yaml") fs::copy_file(f.path(), fs::path(behaviors.path()) / f.path().filename());
    follow_path = behaviors.file("follow_ball.yaml");
    original = read_text(follow_path);
    ASSERT_NE(original.find("turn_threshold_deg: {type: number, default: 35"), std::string::npos)
        << "the test edits this line of behaviors/follow_ball.yaml";
    edited = replaced(original, "default: 35", "default: 60");
    broken = replaced(edited, R"Y(when: "math.abs(Head.pan_deg) > params.turn_threshold_deg")Y",
                      R"Y(when: "math.abs(Head.pan_deg) > ")Y");
    broken_line = line_of(broken, R"Y(when: "math.abs(Head.pan_deg) > ")Y");
    ASSERT_GT(broken_line, 0);
    sc = flat_camera(load_test_scenario("turn_at_35"));  // about the reload, not perception
    sc.duration = 20;

    tools::SimRunOptions o;
    o.behaviors = {behaviors.path()};
    o.on_cycle = [this](Engine& engine, BehaviorLibrary& library, double t) {
      cycles.push_back(engine.cycles());
      generations.push_back(library.generation());
      thresholds.push_back(input_of(engine, "FollowBall", "turn_threshold_deg"));
      last_program = &library.find("FollowBall")->program();
      auto edit = [&](Edit& e, const std::string& text) {
        e.t = t;
        e.cycle = engine.cycles();
        e.generation = library.generation();
        e.player_activations = engine.find("Player")->stats().activations;
        e.follow_state = state_of(engine, "FollowBall");
        e.player_state = state_of(engine, "Player");
        e.follow_program = &library.find("FollowBall")->program();
        std::ofstream(follow_path, std::ios::binary | std::ios::trunc) << text;  // as an editor saves
        e.diagnostics = library.reload();                                        // as the watcher reloads
      };
      if (good.t < 0 && t >= 5.0) edit(good, edited);
      if (bad.t < 0 && t >= 12.0) edit(bad, broken);
    };
    run = run_traced(sc, o);
    ASSERT_FALSE(run.trace.empty());
    ASSERT_GE(good.t, 0);
    ASSERT_GE(bad.t, 0);
    ASSERT_EQ(cycles.size(), run.trace.size());
  }
  std::size_t index_of(const Edit& e) const { return static_cast<std::size_t>(e.cycle - cycles.front()); }
};

TEST_F(HotReloadDuringPlay, ValidEditIsSwappedInAtTheNextCycle) {
  EXPECT_FALSE(has_errors(good.diagnostics)) << to_text(good.diagnostics);
  EXPECT_EQ(good.player_state, "Approach") << run.transitions_text();
  EXPECT_EQ(good.follow_state, "Straight") << run.transitions_text();
  const std::size_t k = index_of(good);
  ASSERT_LT(k + 1, generations.size());
  EXPECT_EQ(generations[k], 1u);
  EXPECT_EQ(generations[k + 1], 2u) << "swapped in at the very next cycle boundary";
  EXPECT_NE(last_program, good.follow_program) << "FollowBall runs the new program";
}

// Without a missed cycle: the hook ran after every engine cycle, and the engine's cycle count
// went up by exactly one from each call to the next, through both edits.
TEST_F(HotReloadDuringPlay, NoCycleIsMissed) {
  EXPECT_EQ(run.result.cycles, run.result.hook_calls);
  EXPECT_EQ(run.result.cycles, cycles.size());
  for (std::size_t i = 1; i < cycles.size(); ++i) ASSERT_EQ(cycles[i], cycles[i - 1] + 1) << "at call " << i;
  const std::size_t k = index_of(good), b = index_of(bad);
  EXPECT_EQ(cycles[k + 1], good.cycle + 1);
  EXPECT_EQ(cycles[b + 1], bad.cycle + 1);
  EXPECT_NEAR(run.trace[k + 1].t - run.trace[k].t, 0.01, 1e-9) << "no simulated time lost either";
}

// Without restart: the Player entered its initial state once and was activated once; FollowBall,
// active across the swap, kept its state and was not re-entered.
TEST_F(HotReloadDuringPlay, NothingIsRestarted) {
  EXPECT_EQ(std::count_if(run.result.transitions.begin(), run.result.transitions.end(),
                          [](const std::string& t) { return t.rfind("Player:  -> ", 0) == 0; }),
            1)
      << run.transitions_text();
  EXPECT_EQ(good.player_activations, 1u);
  const auto& stats = run.result.component_stats;
  const auto player = std::find_if(stats.begin(), stats.end(), [](const auto& c) { return c.name == "Player"; });
  ASSERT_NE(player, stats.end());
  EXPECT_EQ(player->stats.activations, 1u);
  const std::size_t k = index_of(good);
  EXPECT_EQ(run.trace[k + 1].follow, "Straight");
  EXPECT_EQ(run.trace[k + 1].player, "Approach");
  double next_player = 1e9;  // FollowBall restarts legitimately when the Player leaves Approach
  for (const auto& e : run.log)
    if (e.type == "transition" && e.t > good.t && e.j.value("component", "") == "Player") {
      next_player = e.t;
      break;
    }
  const double reentered = run.transition("FollowBall", "", "Straight", good.t);
  EXPECT_TRUE(reentered < 0 || reentered >= next_player) << "re-entered at " << reentered << "\n" << run.transitions_text();
}

// The new value in effect: FollowBall's input is the new default from the swap on, and it walks
// straight on past a pan of 35 (where the old version turned); any turn starts beyond 60.
TEST_F(HotReloadDuringPlay, NewTurnThresholdIsInEffect) {
  const std::size_t k = index_of(good);
  ASSERT_LT(k + 1, thresholds.size());
  EXPECT_DOUBLE_EQ(thresholds[k], 35);
  EXPECT_DOUBLE_EQ(thresholds[k + 1], 60) << "FollowBall's turn_threshold_deg is the new default from the swap on";
  bool straight_past_old_threshold = false;
  for (std::size_t i = k + 1; i < run.trace.size() && run.trace[i].t < bad.t; ++i)
    if (run.trace[i].follow == "Straight" && std::abs(run.trace[i].pan_deg) > 40) straight_past_old_threshold = true;
  EXPECT_TRUE(straight_past_old_threshold) << run.transitions_text();
  for (double t = run.transition("FollowBall", "Straight", "Turn", good.t); t > 0 && t < bad.t;
       t = run.transition("FollowBall", "Straight", "Turn", t + 0.001))
    EXPECT_GT(std::abs(run.at(t).pan_deg), 60) << "turned at " << t << " s with the pan at " << run.at(t).pan_deg;
}

// The broken edit: rejected with its location; the running version stays and play goes on.
TEST_F(HotReloadDuringPlay, BrokenEditIsRejectedWithItsLocationAndPlayContinues) {
  ASSERT_TRUE(has_errors(bad.diagnostics)) << "a Lua syntax error must not load";
  const std::string where = follow_path + ":" + std::to_string(broken_line) + ":";
  EXPECT_NE(to_text(bad.diagnostics).find(where), std::string::npos)
      << "expected " << where << " in:\n" << to_text(bad.diagnostics);
  EXPECT_EQ(bad.generation, 2u);
  EXPECT_EQ(generations.back(), 2u) << "never swapped in";
  EXPECT_NE(bad.follow_program, good.follow_program) << "the valid edit had been swapped in";
  EXPECT_EQ(last_program, bad.follow_program) << "the broken one was not";
  const std::size_t b = index_of(bad);
  for (std::size_t i = b; i < thresholds.size(); ++i)
    ASSERT_DOUBLE_EQ(thresholds[i], thresholds[b]) << "the running version's value stays";
  int after = 0;
  for (const auto& e : run.log)
    if (e.type == "transition" && e.t > bad.t) ++after;
  EXPECT_GT(after, 0) << "play continues after the rejected edit\n" << run.transitions_text();
  EXPECT_GT(run.trace.back().t, sc.duration - 0.02) << "ran to the end";
}

}  // namespace
}  // namespace activa::test
