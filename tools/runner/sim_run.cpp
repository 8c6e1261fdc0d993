#include "tools/runner/sim_run.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>

#include "engine/core/engine.hpp"
#include "platform/sim/simulator.hpp"
#include "primitives/motion_library.hpp"
#include "tools/runner/engine_host.hpp"
#include "tools/runner/game_session.hpp"
#include "tools/runner/run_log.hpp"

namespace activa::tools {

std::string default_behaviors_dir() { return ACTIVA_SOURCE_DIR "/behaviors"; }

int SimRunResult::scored() const {
  return static_cast<int>(std::count_if(goals.begin(), goals.end(), [](const GoalRecord& g) { return !g.own; }));
}
int SimRunResult::own_goals() const { return static_cast<int>(goals.size()) - scored(); }
double SimRunResult::first_goal_time() const {
  for (const auto& g : goals)
    if (!g.own) return g.t;
  return -1;
}

SimRunResult run_sim(const platform::Scenario& scenario, const SimRunOptions& opt) {
  SimRunResult r;
  RunLog log;  // before the host: the engine reports to it until its very end
  std::optional<primitives::MotionLibrary> motions;  // likewise: FixMove reads it until the end
  std::atomic<manager::ManagerSession*> told{nullptr};  // the file watcher's thread tells the Manager too
  EngineHost host(EngineOptions{100.0});
  const std::vector<std::string> behaviors =
      opt.behaviors.empty() ? std::vector<std::string>{default_behaviors_dir()} : opt.behaviors;
  r.diagnostics = host.load_behaviors(behaviors);
  if (has_errors(r.diagnostics)) return r;
  Component* root = host.engine().find(opt.root);
  if (!root) {
    // Where it was looked for, not the missing name, is the "file" of this finding.
    r.diagnostics.push_back(error_at({behaviors.front(), 0, 0}, "no component named '" + opt.root + "' to run"));
    return r;
  }
  log.attach(host);
  if (!opt.motions.empty()) host.engine().provide(&motions.emplace(opt.motions));
  if (opt.watch)
    host.watch_behaviors([&told](const Diagnostics& d, bool applied_later) {
      print_reload(d, applied_later);
      if (auto* m = told.load()) m->reload_report(d);
    });

  platform::sim::Simulator* sim = nullptr;  // while run_scenario runs
  platform::EventLog* event_log = nullptr;   // likewise
  PoseCheck pose_check(host.engine());
  CameraCycleCost cost;
  platform::CameraId camera = platform::CameraId::Bottom;
  platform::sim::Stance stance = platform::sim::Stance::Upright;
  host.add_cycle_hook([&](EngineHost& h) {
    r.hook_calls++;
    auto& robot = sim->robot();
    cost.add(h.last_cycle_cpu(), robot.latest_frame());
    if (robot.selected_camera() != camera) {
      camera = robot.selected_camera();
      r.camera_switches++;
    }
    if (const platform::Frame* f = robot.latest_frame()) pose_check.sample(f->seq, robot.body().pose, sim->time(), event_log);
    if (robot.stance() != stance) {
      if (stance == platform::sim::Stance::Upright) r.falls++;
      stance = robot.stance();
    }
    if (opt.on_cycle) opt.on_cycle(h.engine(), *h.library(), sim->time());
  });

  platform::sim::RunOptions run = opt.run;
  run.cycle = nanos_to_seconds(host.engine().base_period());
  run.referee = opt.referee;
  if (opt.stop_at_first_goal) {
    run.referee.kickoff_after_goal = false;
    auto user_stop = run.stop;
    run.stop = [user_stop](const platform::sim::Simulator& s) {
      return !s.world().goals().empty() || (user_stop && user_stop(s));
    };
  }
  run.on_end = [&](platform::sim::Simulator& s, platform::EventLog*) {
    const int our_side = -1;  // we defend the -x goal and attack +x
    for (const auto& g : s.world().goals()) r.goals.push_back({g.t, g.side == our_side});
    r.throw_ins = s.referee().throw_ins();
    const Snapshot& snap = host.snapshot();  // before the tree stops: what was active at the end
    r.tree_at_end = to_text(snap);
    r.component_stats = component_stats(snap);
    told = nullptr;
    host.close_manager();  // its server stops and its holds go while the robot still exists
    host.stop();  // on_stop hooks still have their robot, and the log sees the tree stop
    log.set_event_log(nullptr);
    event_log = nullptr;
  };
  auto ran = platform::sim::run_scenario(scenario, run, [&](platform::sim::Simulator& s, platform::EventLog* l) {
    sim = &s;
    event_log = l;
    log.set_event_log(l);
    if (!host.started()) {
      host.attach(s.robot());
      if (opt.game) opt.game->attach(host.engine());
      camera = s.robot().selected_camera();
      host.start(*root, seconds_to_nanos(s.time()));
      if (opt.manager && !opt.manager->listen.off) {
        std::string error, note;
        if (auto* m = host.serve_manager(*opt.manager, &s, "sim", error, note)) {
          told = m;
          if (opt.on_manager) opt.on_manager(*m, note);
        } else {
          // The run goes on without it: said once, as it came (a token file's own diagnostic
          // line, or why it cannot listen), not wrapped again as a diagnostic of a file "--manager".
          std::fprintf(stderr, "%s\n", error.c_str());
        }
      }
    }
    auto* mgr = host.manager();
    if (mgr)
      while (!mgr->may_step()) mgr->idle();  // paused: neither the simulator nor the engine advances
    if (opt.game) opt.game->before_cycle(s, l);  // what the GameController says reaches this cycle
    host.cycle(seconds_to_nanos(s.time()));
    if (mgr) mgr->pace();
  });
  log.set_event_log(nullptr);
  r.diagnostics.insert(r.diagnostics.end(), log.diagnostics().begin(), log.diagnostics().end());
  r.transitions = log.transitions();
  r.cycles = host.cycles();
  r.cost_per_frame_us = cost.per_frame_us();
  r.pose_errors = pose_check.errors();
  if (!ran.ok()) {
    r.diagnostics.insert(r.diagnostics.end(), ran.diagnostics.begin(), ran.diagnostics.end());
    return r;
  }
  r.ran = true;
  r.sim_time = ran.value->sim_time;
  r.written = ran.value->written;
  return r;
}

}  // namespace activa::tools
