#include "tools/runner/match_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>

#include "engine/core/engine.hpp"
#include "platform/event_log.hpp"
#include "platform/sim/scenario_robots.hpp"
#include "platform/sim/simulator.hpp"
#include "primitives/motion_library.hpp"
#include "primitives/perception_settings.hpp"
#include "tools/runner/engine_host.hpp"
#include "tools/runner/run_log.hpp"
#include "tools/runner/summary.hpp"
#include "tools/runner/team_network.hpp"

namespace activa::tools {
namespace {

using platform::sim::Team;

const char* team_name(Team t) { return t == Team::Red ? "red" : "blue"; }

// The pose in the robot's own field frame (+x towards the goal it attacks), what its
// goal-based localisation estimates.
Eigen::Vector3d own_frame(const Eigen::Vector3d& world, Team t) {
  if (platform::attacked_side(t) > 0) return world;
  return Eigen::Vector3d(-world.x(), -world.y(), std::remainder(world.z() + std::numbers::pi, 2 * std::numbers::pi));
}

// One robot's side of the run: what run_sim keeps for its one robot. Declared in this order so
// that the log and the movements outlive the host (the engine reports to them until its end).
struct RobotSlot {
  const platform::ScenarioRobot* spec = nullptr;
  std::size_t index = 0;
  RunLog log;
  std::optional<primitives::MotionLibrary> motions;
  perception::PerceptionSettings perception;
  std::unique_ptr<platform::EventLog> event_log;
  EngineHost host{EngineOptions{100.0}};
  std::optional<PoseCheck> pose_check;
  CameraCycleCost cost;
  Component* root = nullptr;
  SimRunResult r;
  int own_goals_by_me = 0;
  platform::CameraId camera = platform::CameraId::Bottom;
  platform::sim::Stance stance = platform::sim::Stance::Upright;
};

std::optional<manager::ManagerOptions> manager_for(const MatchRunOptions& opt, const platform::ScenarioRobot& spec,
                                                   std::size_t index, Diagnostics& d) {
  if (spec.manager == "off" || (!opt.manager && spec.manager.empty())) return std::nullopt;
  manager::ManagerOptions m;
  if (opt.manager) m = *opt.manager;
  if (!spec.manager.empty()) {
    std::string error;
    const auto at = manager::parse_listen_address(spec.manager, error);
    if (!at) {
      d.push_back(error_at({spec.name, spec.line, 0}, error));
      return std::nullopt;
    }
    m.listen = *at;
  } else if (m.listen.port != 0) {
    m.listen.port += static_cast<int>(index);
  }
  if (m.listen.off) return std::nullopt;
  if (!m.calibration_dir.empty()) m.calibration_dir += "/robot-" + spec.name;
  return m;
}

}  // namespace

namespace {
void set_goal_param(Engine& engine, const char* component, const char* param, platform::GoalColour c) {
  Component* k = engine.find(component);
  const int i = k ? k->input_index(param) : -1;
  if (i < 0) return;
  const int choice =
      k->inputs()[static_cast<std::size_t>(i)].choice_index(c == platform::GoalColour::SkyBlue ? "blue" : "yellow");
  if (choice >= 0) k->set_input(i, choice);
}
}  // namespace

void tell_attacked_goal(Engine& engine, const platform::FieldConfig& field, Team team) {
  const bool plus_x = platform::attacked_side(team) > 0;
  set_goal_param(engine, "Player", "goal", plus_x ? field.plus_x_goal : field.minus_x_goal);
  set_goal_param(engine, "Keeper", "own_goal", plus_x ? field.minus_x_goal : field.plus_x_goal);
}

int MatchRunResult::score(Team t) const {
  int n = 0;
  for (const auto& g : goals) n += g.for_team == t ? 1 : 0;
  return n;
}

MatchGoal attribute_goal(const platform::sim::GoalEvent& g, const std::vector<std::string>& names,
                         const std::vector<Team>& teams) {
  MatchGoal m;
  m.t = g.t;
  m.for_team = platform::attacked_side(Team::Red) == g.side ? Team::Red : Team::Blue;
  if (g.by >= 0 && static_cast<std::size_t>(g.by) < names.size()) {
    m.by = names[static_cast<std::size_t>(g.by)];
    m.own = teams[static_cast<std::size_t>(g.by)] != m.for_team;
  }
  return m;
}

MatchRunResult run_match(const platform::Scenario& sc, const MatchRunOptions& opt) {
  MatchRunResult out;
  // Before the slots: their engines hold the links until the end.
  TeamNetwork team_net;
  {
    std::vector<Team> teams;
    for (const auto& r : sc.robots) teams.push_back(r.team);
    if (const std::string err = team_net.open(teams); !err.empty()) {
      out.diagnostics.push_back(error_at({sc.file, 0, 0}, err));
      return out;
    }
  }
  std::vector<std::unique_ptr<RobotSlot>> slots;
  for (std::size_t i = 0; i < sc.robots.size(); ++i) {
    auto s = std::make_unique<RobotSlot>();
    s->spec = &sc.robots[i];
    s->index = i;
    const std::vector<std::string> behaviors =
        s->spec->behaviors.empty() ? std::vector<std::string>{default_behaviors_dir()} : s->spec->behaviors;
    Diagnostics d = s->host.load_behaviors(behaviors);
    out.diagnostics.insert(out.diagnostics.end(), d.begin(), d.end());
    if (has_errors(d)) return out;
    s->root = s->host.engine().find(s->spec->root);
    if (!s->root) {
      out.diagnostics.push_back(error_at({sc.file, s->spec->line, 0}, "robot '" + s->spec->name +
                                                                          "': no component named '" + s->spec->root +
                                                                          "' to run"));
      return out;
    }
    s->log.attach(s->host);
    if (!opt.motions.empty()) s->host.engine().provide(&s->motions.emplace(opt.motions));
    s->perception.attacks_minus_x = platform::attacked_side(s->spec->team) < 0;
    s->host.engine().provide(&s->perception);
    if (opt.team_messages) s->host.engine().provide<gamecontroller::TeamLink>(&team_net.link(i));
    s->pose_check.emplace(s->host.engine());
    if (opt.watch) s->host.watch_behaviors([](const Diagnostics& dd, bool later) { print_reload(dd, later); });
    if (!opt.out.empty()) {
      const std::string dir = opt.out + "/robot-" + s->spec->name;
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      s->event_log = std::make_unique<platform::EventLog>(dir + "/run.jsonl");
      if (ec || !s->event_log->ok()) {
        out.diagnostics.push_back(error_at({dir + "/run.jsonl", 0, 0}, "cannot open log for writing"));
        return out;
      }
      s->r.written.push_back(dir + "/run.jsonl");
    }
    slots.push_back(std::move(s));
  }

  platform::sim::Simulator* sim = nullptr;  // while run_scenario runs
  for (auto& sp : slots) {
    RobotSlot& s = *sp;
    s.host.add_cycle_hook([&s, &sim](EngineHost& h) {
      s.r.hook_calls++;
      auto& robot = sim->robot(s.index);
      s.cost.add(h.last_cycle_cpu(), robot.latest_frame());
      if (robot.selected_camera() != s.camera) {
        s.camera = robot.selected_camera();
        s.r.camera_switches++;
      }
      if (const platform::Frame* f = robot.latest_frame())
        s.pose_check->sample(f->seq, own_frame(robot.body().pose, s.spec->team), sim->time(), s.event_log.get());
      if (robot.stance() != s.stance) {
        if (s.stance == platform::sim::Stance::Upright) s.r.falls++;
        s.stance = robot.stance();
      }
    });
  }

  platform::sim::RunOptions run = opt.run;
  run.cycle = nanos_to_seconds(slots.front()->host.engine().base_period());
  run.referee = opt.referee;
  if (!opt.out.empty()) run.log_path = opt.out + "/run.jsonl";
  run.on_end = [&](platform::sim::Simulator& s, platform::EventLog*) {
    std::vector<std::string> names(s.world().bodies().size());
    std::vector<Team> teams(names.size(), Team::Red);
    for (const auto& sp : slots) {
      const std::size_t b = s.robot(sp->index).body_index();
      names[b] = sp->spec->name;
      teams[b] = sp->spec->team;
    }
    for (const auto& g : s.world().goals()) out.goals.push_back(attribute_goal(g, names, teams));
    for (auto& sp : slots) {
      RobotSlot& slot = *sp;
      for (const auto& g : out.goals) {
        // Its team's goals, and the other team's that one of its team put in (own goals).
        if (g.for_team == slot.spec->team) slot.r.goals.push_back({g.t, false});
        else if (g.own) slot.r.goals.push_back({g.t, true});
        if (g.own && g.by == slot.spec->name) slot.own_goals_by_me++;
      }
      slot.r.throw_ins = s.referee().throw_ins();
      const Snapshot& snap = slot.host.snapshot();
      slot.r.tree_at_end = to_text(snap);
      slot.r.component_stats = component_stats(snap);
      slot.host.close_manager();
      slot.host.stop();
      slot.log.set_event_log(nullptr);
      s.set_robot_log(slot.index, nullptr);
    }
  };
  bool started = false;
  auto ran = platform::sim::run_scenario(sc, run, [&](platform::sim::Simulator& s, platform::EventLog*) {
    sim = &s;
    if (!started) {
      started = true;
      for (auto& sp : slots) {
        RobotSlot& slot = *sp;
        slot.log.set_event_log(slot.event_log.get());
        s.set_robot_log(slot.index, slot.event_log.get());
        if (slot.event_log)
          slot.event_log->log("robot", {{"name", slot.spec->name},
                                        {"team", team_name(slot.spec->team)},
                                        {"role", slot.spec->role},
                                        {"root", slot.spec->root}});
        slot.host.attach(s.robot(slot.index));
        tell_attacked_goal(slot.host.engine(), s.setup().field, slot.spec->team);
        slot.camera = s.robot(slot.index).selected_camera();
        slot.host.start(*slot.root, seconds_to_nanos(s.time()));
        if (auto m = manager_for(opt, *slot.spec, slot.index, out.diagnostics)) {
          std::string error, note;
          // The simulator's controls (its page, placing the robot, pacing) act on robot 0, so only
          // robot 0's Manager has them; every Manager has its own robot's engine and cameras.
          platform::sim::Simulator* controls = slot.index == 0 ? &s : nullptr;
          if (auto* session = slot.host.serve_manager(*m, controls, "sim", error, note)) {
            if (opt.on_manager) opt.on_manager(slot.spec->name, *session, note);
          } else {
            std::fprintf(stderr, "robot %s: %s\n", slot.spec->name.c_str(), error.c_str());
          }
        }
      }
    }
    for (auto& sp : slots)
      if (auto* mgr = sp->host.manager())
        while (!mgr->may_step()) mgr->idle();  // any robot's Manager pauses the whole world
    for (auto& sp : slots) sp->host.cycle(seconds_to_nanos(s.time()));
    team_net.after_cycle(s.time());
    for (auto& sp : slots)
      if (auto* mgr = sp->host.manager()) {
        mgr->pace();  // robot 0's Manager keeps the pace (the others have no simulator controls)
        break;
      }
  });
  for (auto& sp : slots) {
    RobotSlot& s = *sp;
    s.log.set_event_log(nullptr);
    s.r.diagnostics = s.log.diagnostics();
    s.r.transitions = s.log.transitions();
    s.r.cycles = s.host.cycles();
    s.r.cost_per_frame_us = s.cost.per_frame_us();
    s.r.pose_errors = s.pose_check->errors();
    s.r.ran = ran.ok();
    if (ran.ok()) s.r.sim_time = ran.value->sim_time;
    if (s.event_log) s.event_log->flush();
    out.robots.push_back({s.spec->name, s.spec->team, s.spec->role, s.spec->root, std::move(s.r), s.own_goals_by_me,
                          team_net.summary(s.index)});
  }
  if (!ran.ok()) {
    out.diagnostics.insert(out.diagnostics.end(), ran.diagnostics.begin(), ran.diagnostics.end());
    return out;
  }
  out.ran = true;
  out.sim_time = ran.value->sim_time;
  return out;
}

std::string format_match_summary(const MatchRunResult& r) {
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "match: red %d, blue %d (red attacks +x, blue -x)\n", r.score(Team::Red),
                r.score(Team::Blue));
  s += buf;
  for (const auto& g : r.goals) {
    std::snprintf(buf, sizeof buf, "  %s goal at %.1f s%s%s%s\n", team_name(g.for_team), g.t, g.by.empty() ? "" : ", last touched by ",
                  g.by.c_str(), g.own ? " (own goal)" : "");
    s += buf;
  }
  for (const auto& rb : r.robots) {
    std::snprintf(buf, sizeof buf, "--- robot %s (%s %s, root %s): %d own goal(s)\n", rb.name.c_str(),
                  team_name(rb.team), rb.role.c_str(), rb.root.c_str(), rb.own_goals_by_me);
    s += buf;
    s += format_summary(rb.run);
    s += rb.team_messages;
  }
  return s;
}

}  // namespace activa::tools
