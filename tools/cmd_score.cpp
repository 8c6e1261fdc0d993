// `activa score`: the closed-loop acceptance run. The forward player from N seeded random
// starts (robot anywhere in its half, ball anywhere), each until its first goal or the time
// limit; prints one line per start and the score with the median time to goal.
#include <cstdio>
#include <iostream>

#include "tools/command.hpp"
#include "tools/runner/sim_run.hpp"

namespace activa::tools {
namespace {

struct ScoreArgs {
  int starts = 20;
  std::uint64_t first_seed = 1;
  double limit = 120;
  std::vector<std::string> behaviors;
  std::string root = "Game";
};

int run(const ScoreArgs& a) {
  int scored = 0, own = 0;
  std::vector<double> times;
  std::vector<double> frame_costs;
  for (int i = 0; i < a.starts; ++i) {
    const std::uint64_t seed = a.first_seed + static_cast<std::uint64_t>(i);
    SimRunOptions o;
    o.behaviors = a.behaviors;
    o.root = a.root;
    o.stop_at_first_goal = true;
    const SimRunResult r = run_sim(platform::random_start(seed, a.limit), o);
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
  const double median = times.empty() ? -1 : spread_of(times).median;
  std::printf("scored %d of %d within %.0f s, %d own goals, median time to goal %.1f s\n", scored, a.starts, a.limit,
              own, median);
  if (const Spread c = spread_of(frame_costs); c.n > 0)
    std::printf("sense-think-act CPU per camera cycle: median %.0f us, max %.0f us over %zu frames\n", c.median, c.max,
                c.n);
  return 0;
}

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("score", "Closed-loop acceptance: goals from seeded random starts");
  auto a = std::make_shared<ScoreArgs>();
  sub->add_option("--starts", a->starts, "number of random starts")->capture_default_str();
  sub->add_option("--first-seed", a->first_seed, "seed of the first start")->capture_default_str();
  sub->add_option("--limit", a->limit, "simulated seconds per start")->capture_default_str();
  sub->add_option("--behaviors", a->behaviors, "behaviour folders or files (default: behaviors/)");
  sub->add_option("--root", a->root, "component the root activates (Game: under the rules; without a GameController it plays)")
      ->capture_default_str();
  sub->callback([a] { exit_code() = run(*a); });
});

}  // namespace
}  // namespace activa::tools
