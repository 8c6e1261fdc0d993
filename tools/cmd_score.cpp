// `activa score`: the closed-loop acceptance run. The forward player from N seeded random
// starts (robot anywhere in its half, ball anywhere), each until its first goal or the time
// limit; prints one line per start and the score with the median time to goal.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "tools/command.hpp"
#include "tools/runner/player_run.hpp"

namespace activa::tools {
namespace {

struct ScoreArgs {
  int starts = 20;
  std::uint64_t first_seed = 1;
  double limit = 120;
  std::vector<std::string> behaviors;
};

int run(const ScoreArgs& a) {
  int scored = 0, own = 0;
  std::vector<double> times;
  std::vector<double> frame_costs;
  for (int i = 0; i < a.starts; ++i) {
    const std::uint64_t seed = a.first_seed + static_cast<std::uint64_t>(i);
    PlayerRunOptions o;
    o.behaviors = a.behaviors;
    o.stop_at_first_goal = true;
    const PlayerRunResult r = run_player(platform::random_start(seed, a.limit), o);
    if (!r.ran) {
      std::cerr << to_text(r.diagnostics);
      return 1;
    }
    const double t = r.first_goal_time();
    scored += t >= 0;
    own += r.own_goals();
    if (t >= 0) times.push_back(t);
    frame_costs.insert(frame_costs.end(), r.cost_per_frame_us.begin(), r.cost_per_frame_us.end());
    std::printf("seed %3llu: %s%s  falls %d  camera switches %d\n", static_cast<unsigned long long>(seed),
                t >= 0 ? ("goal at " + std::to_string(t).substr(0, 5) + " s").c_str() : "no goal",
                r.own_goals() ? "  OWN GOAL" : "", r.falls, r.camera_switches);
    std::fflush(stdout);
  }
  std::sort(times.begin(), times.end());
  std::sort(frame_costs.begin(), frame_costs.end());
  const double median = times.empty() ? -1 : times[times.size() / 2];
  std::printf("scored %d of %d within %.0f s, %d own goals, median time to goal %.1f s\n", scored, a.starts, a.limit,
              own, median);
  if (!frame_costs.empty())
    std::printf("sense-think-act CPU per camera cycle: median %.0f us, max %.0f us over %zu frames\n",
                frame_costs[frame_costs.size() / 2], frame_costs.back(), frame_costs.size());
  return 0;
}

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("score", "Closed-loop acceptance: goals from seeded random starts");
  auto a = std::make_shared<ScoreArgs>();
  sub->add_option("--starts", a->starts, "number of random starts")->capture_default_str();
  sub->add_option("--first-seed", a->first_seed, "seed of the first start")->capture_default_str();
  sub->add_option("--limit", a->limit, "simulated seconds per start")->capture_default_str();
  sub->add_option("--behaviors", a->behaviors, "behaviour folders or files (default: behaviors/)");
  sub->callback([a] { exit_code() = run(*a); });
});

}  // namespace
}  // namespace activa::tools
