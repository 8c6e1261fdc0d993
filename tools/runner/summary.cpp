#include "tools/runner/summary.hpp"

#include <cstdio>

namespace activa::tools {

std::string format_summary(const SimRunResult& r) {
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "simulated %.1f s, %llu engine cycles\n", r.sim_time,
                static_cast<unsigned long long>(r.cycles));
  s += buf;
  std::snprintf(buf, sizeof buf, "goals: %d scored, %d own\n", r.scored(), r.own_goals());
  s += buf;
  double prev = 0;
  for (const auto& g : r.goals) {
    std::snprintf(buf, sizeof buf, "  %s at %.1f s (%.1f s after the previous)\n", g.own ? "own goal" : "goal", g.t,
                  g.t - prev);
    s += buf;
    prev = g.t;
  }
  std::snprintf(buf, sizeof buf, "falls: %d   camera switches: %d   throw-ins: %d\n", r.falls, r.camera_switches,
                r.throw_ins);
  s += buf;
  if (const Spread c = spread_of(r.cost_per_frame_us); c.n > 0) {
    std::snprintf(buf, sizeof buf,
                  "sense-think-act CPU per 30 Hz camera cycle (perception included, rendering excluded): "
                  "median %.0f us, p99 %.0f us, max %.0f us over %zu frames\n",
                  c.median, c.p99, c.max, c.n);
    s += buf;
  }
  if (const Spread m = spread_of(r.pose_errors.position_m); m.n > 0) {
    const Spread d = spread_of(r.pose_errors.heading_deg);
    std::snprintf(buf, sizeof buf,
                  "goal-based pose: %zu estimates, off by median %.2f m (p99 %.2f, max %.2f) and %.1f deg (p99 %.1f)\n",
                  m.n, m.median, m.p99, m.max, d.median, d.p99);
    s += buf;
  }
  s += "per-component statistics (CPU per step; activations):\n";
  s += "component            runs      mean_us   max_us   activations\n";
  for (const auto& c : r.component_stats) {
    if (c.stats.runs == 0 && c.stats.activations == 0) continue;
    std::snprintf(buf, sizeof buf, "%-20.*s %-9llu %-9.2f %-8.2f %llu\n", static_cast<int>(c.name.size()), c.name.c_str(),
                  static_cast<unsigned long long>(c.stats.runs), c.stats.mean() / 1e3,
                  static_cast<double>(c.stats.max) / 1e3, static_cast<unsigned long long>(c.stats.activations));
    s += buf;
  }
  return s;
}

}  // namespace activa::tools
