#include "tools/runner/player_run.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>

#include "engine/language/behavior_events.hpp"
#include "engine/language/behavior_library.hpp"
#include "engine/core/engine.hpp"
#include "engine/language/fsm_component.hpp"
#include "platform/sim/simulator.hpp"

namespace activa::tools {

std::string default_behaviors_dir() { return ACTIVA_SOURCE_DIR "/behaviors"; }

int PlayerRunResult::scored() const {
  return static_cast<int>(std::count_if(goals.begin(), goals.end(), [](const GoalRecord& g) { return !g.own; }));
}
int PlayerRunResult::own_goals() const { return static_cast<int>(goals.size()) - scored(); }
double PlayerRunResult::first_goal_time() const {
  for (const auto& g : goals)
    if (!g.own) return g.t;
  return -1;
}

namespace {

// CPU time of this thread: what the budget is about, unlike wall time on a shared machine.
Nanos thread_cpu_nanos() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<Nanos>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::string diag_line(const Diagnostic& d) { return d.str(); }

}  // namespace

PlayerRunResult run_player(const platform::Scenario& scenario, const PlayerRunOptions& opt) {
  PlayerRunResult r;
  SimClock clock;
  Engine engine(clock, EngineOptions{100.0});
  engine.add_registered();
  BehaviorLibrary library(engine, opt.behaviors.empty() ? std::vector<std::string>{default_behaviors_dir()} : opt.behaviors);
  r.diagnostics = library.load();
  if (has_errors(r.diagnostics)) return r;
  Component* root = engine.find(opt.root);
  if (!root) {
    r.diagnostics.push_back(error_at({opt.root, 0, 0}, "no component named '" + opt.root + "' to run"));
    return r;
  }

  platform::EventLog* log = nullptr;
  BehaviorEvents events;
  events.on_transition = [&](const Component& c, const std::string& from, const std::string& to) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %s -> %s @ %.2f", c.name().c_str(), from.c_str(), to.c_str(),
                  nanos_to_seconds(clock.now()));
    r.transitions.push_back(buf);
    if (log) {
      nlohmann::json outputs = nlohmann::json::object();  // what the machine shows at the moment it moves
      for (std::size_t i = 0; i < c.outputs().size(); ++i)
        if (c.outputs()[i].name != "state") outputs[c.outputs()[i].name] = c.outputs()[i].format(c.output(static_cast<int>(i)));
      log->log("transition", {{"component", c.name()}, {"from", from}, {"to", to}, {"outputs", outputs}});
    }
  };
  events.on_diagnostic = [&](const Diagnostic& d) {
    std::fprintf(stderr, "%s\n", diag_line(d).c_str());
    r.diagnostics.push_back(d);
    if (log) log->log("diagnostic", {{"message", d.str()}});
  };
  engine.provide(&events);
  engine.on_activation([&](const Component* holder, const Component& c, bool on) {
    if (log) log->log("activation", {{"holder", holder ? holder->name() : "root"}, {"component", c.name()}, {"active", on}});
  });
  engine.on_error([&](const Component& c, const char* what) {
    std::fprintf(stderr, "%s: %s\n", c.name().c_str(), what);
    if (log) log->log("error", {{"component", c.name()}, {"message", what}});
  });
  if (opt.watch)
    library.watch([](const Diagnostics& d, bool) {
      if (!d.empty()) std::fprintf(stderr, "%s", to_text(d).c_str());
      if (!has_errors(d)) std::fprintf(stderr, "reloaded behaviours\n");
    });

  bool started = false;
  std::uint64_t frame_seq = 0;
  double frame_cost = 0;
  platform::CameraId camera = platform::CameraId::Bottom;
  platform::sim::Stance stance = platform::sim::Stance::Upright;
  std::size_t goals_seen = 0;
  const int our_side = -1;  // we defend the -x goal and attack +x

  auto collect_goals = [&](platform::sim::Simulator& sim) {
    const auto& goals = sim.world().goals();
    for (; goals_seen < goals.size(); ++goals_seen) {
      r.goals.push_back({goals[goals_seen].t, goals[goals_seen].side == our_side});
      if (opt.kickoff_after_goal && !opt.stop_at_first_goal) sim.world().place_ball({0, 0}, {0, 0});
    }
  };

  platform::sim::RunOptions run = opt.run;
  run.cycle = nanos_to_seconds(engine.base_period());
  if (opt.stop_at_first_goal) {
    auto user_stop = run.stop;
    run.stop = [&, user_stop](const platform::sim::Simulator& s) {
      return !s.world().goals().empty() || (user_stop && user_stop(s));
    };
  }
  run.on_end = [&](platform::sim::Simulator& sim, platform::EventLog*) {
    collect_goals(sim);  // one may have fallen in the very last step
    Snapshot snap;  // before the tree stops: what was active at the end
    engine.snapshot(snap);
    r.tree_at_end = to_text(snap);
    for (const auto& c : snap.components) r.component_stats.push_back({std::string(c.name), c.stats});
    if (started) engine.release(*root);  // on_stop hooks still have their robot
    log = nullptr;
  };
  auto ran = platform::sim::run_scenario(scenario, run, [&](platform::sim::Simulator& sim, platform::EventLog* l) {
    log = l;
    auto& robot = sim.robot();
    clock.set(seconds_to_nanos(sim.time()));
    if (!started) {
      engine.provide<platform::Robot>(&robot);
      engine.prepare();  // calibration tables and the like, before the first measured cycle
      camera = robot.selected_camera();
      engine.activate(*root);
      started = true;
    }
    library.apply_pending();  // at the cycle boundary
    const Nanos t0 = thread_cpu_nanos();
    engine.cycle();
    frame_cost += static_cast<double>(thread_cpu_nanos() - t0) / 1e3;
    r.hook_calls++;
    if (const auto* f = robot.latest_frame(); f && f->seq != frame_seq) {
      if (frame_seq != 0) r.cost_per_frame_us.push_back(frame_cost);
      frame_cost = 0;
      frame_seq = f->seq;
    }
    if (robot.selected_camera() != camera) {
      camera = robot.selected_camera();
      r.camera_switches++;
    }
    if (robot.stance() != stance) {
      if (stance == platform::sim::Stance::Upright) r.falls++;
      stance = robot.stance();
    }
    collect_goals(sim);
    auto& ball = sim.world().ball();
    if (opt.throw_in && ball.out && ball.vel.norm() < 0.01) {
      const auto& f = sim.world().field();
      const double in_x = f.half_length() - 0.3;
      const double x = std::clamp(std::clamp(ball.pos.x(), -in_x, in_x) - 1.0, -in_x, in_x);
      const double y = std::clamp(ball.pos.y(), -f.half_width() + 0.3, f.half_width() - 0.3);
      sim.world().place_ball({x, y}, {0, 0});
      r.throw_ins++;
      if (log) log->log("throw_in", {{"x", x}, {"y", y}});
    }
    if (opt.on_cycle) opt.on_cycle(engine, library, sim.time());
  });
  log = nullptr;
  r.cycles = engine.cycles();
  if (!ran.ok()) {
    for (const auto& e : ran.errors) r.diagnostics.push_back(error_at({"", 0, 0}, e));
    return r;
  }
  r.ran = true;
  r.sim_time = ran.value->sim_time;
  r.written = ran.value->written;
  return r;
}

std::string format_summary(const PlayerRunResult& r) {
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
  if (!r.cost_per_frame_us.empty()) {
    std::vector<double> c = r.cost_per_frame_us;
    std::sort(c.begin(), c.end());
    std::snprintf(buf, sizeof buf,
                  "sense-think-act CPU per 30 Hz camera cycle (perception included, rendering excluded): "
                  "median %.0f us, p99 %.0f us, max %.0f us over %zu frames\n",
                  c[c.size() / 2], c[c.size() * 99 / 100], c.back(), c.size());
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
