// Closed-loop player runs for tests: a scenario from tests/data/scenarios, the event log read
// back, and a per-cycle trace of what the behaviours and the simulated robot did.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <unistd.h>

#include "engine/language/behavior_library.hpp"
#include "engine/core/engine.hpp"
#include "engine/language/fsm_component.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/sim_robot.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/runner/sim_run.hpp"

namespace activa::test {

// One engine cycle as seen right after it ran.
struct Sample {
  double t = 0;
  std::uint64_t cycle = 0;
  std::string player, follow, search;  // FSM states ("" when inactive)
  std::string camera;                  // the robot's selected camera: "bottom" / "top"
  double pan_deg = 0;                  // Head.pan_deg
  bool ball_visible = false;           // Perception.ball_visible
  std::string kick;                    // Player.kick
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // ground truth x, y, theta
  bool upright = true;
};

struct LogEvent {
  double t;
  std::string type;
  nlohmann::json j;
};

struct PlayerRun {
  tools::SimRunResult result;
  std::vector<Sample> trace;
  std::vector<LogEvent> log;

  std::vector<LogEvent> of(const std::string& type) const {
    std::vector<LogEvent> out;
    for (const auto& e : log)
      if (e.type == type) out.push_back(e);
    return out;
  }
  // Time of the first transition `component: from -> to` at or after `after`; -1 if none.
  double transition(const std::string& component, const std::string& from, const std::string& to,
                    double after = -1) const {
    for (const auto& e : log)
      if (e.type == "transition" && e.t >= after && e.j.value("component", "") == component &&
          e.j.value("from", "") == from && e.j.value("to", "") == to)
        return e.t;
    return -1;
  }
  // The first sample at or after time t (the last one if none).
  const Sample& at(double t) const {
    for (const auto& s : trace)
      if (s.t >= t - 1e-4) return s;  // log times are rounded to microseconds
    return trace.back();
  }
  std::string transitions_text() const {
    std::string s;
    for (const auto& t : result.transitions) s += "  " + t + "\n";
    return s;
  }
};

inline std::string scenario_path(const std::string& name) {
  return std::string(ACTIVA_TEST_DATA) + "/scenarios/" + name + ".yaml";
}

inline platform::Scenario load_test_scenario(const std::string& name) {
  auto s = platform::load_scenario(scenario_path(name));
  EXPECT_TRUE(s.ok()) << s.message();
  return s.ok() ? *s.value : platform::Scenario{};
}

inline std::string state_of(Engine& e, const char* name) {
  auto* c = dynamic_cast<FsmComponent*>(e.find(name));
  return c && c->active() ? c->state_name() : std::string();
}

inline double output_of(Engine& e, const char* component, const char* port) {
  Component* c = e.find(component);
  if (!c) return std::nan("");
  const int i = c->output_index(port);
  return i < 0 ? std::nan("") : c->output(i);
}

inline std::string formatted_output(Engine& e, const char* component, const char* port) {
  Component* c = e.find(component);
  if (!c) return {};
  const int i = c->output_index(port);
  return i < 0 ? std::string() : c->outputs()[static_cast<std::size_t>(i)].format(c->output(i));
}

// Runs the player (options as given, plus the trace and a log in a temp folder).
inline PlayerRun run_traced(const platform::Scenario& scenario, tools::SimRunOptions options = {},
                            const std::string& log_dir = {}) {
  PlayerRun run;
  // Not a TempDir: the test may hold one (named after the test) for its behaviour files.
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path own = std::filesystem::temp_directory_path() /
                                    (std::string("activa-log-") + (info ? info->test_suite_name() : "x") + "-" +
                                     (info ? info->name() : "y") + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(own);
  const std::string dir = log_dir.empty() ? own.string() : log_dir;
  options.run.log_path = dir + "/run.jsonl";
  auto user = options.on_cycle;
  options.on_cycle = [&run, user](Engine& engine, BehaviorLibrary& library, double t) {
    Sample s;
    s.t = t;
    s.cycle = engine.cycles();
    s.player = state_of(engine, "Player");
    s.follow = state_of(engine, "FollowBall");
    s.search = state_of(engine, "SearchBall");
    s.pan_deg = output_of(engine, "Head", "pan_deg");
    s.ball_visible = output_of(engine, "Perception", "ball_visible") != 0;
    s.kick = formatted_output(engine, "Player", "kick");
    if (auto* robot = dynamic_cast<platform::sim::SimRobot*>(engine.services().find<platform::Robot>())) {
      s.camera = robot->selected_camera() == platform::CameraId::Top ? "top" : "bottom";
      s.pose = robot->body().pose;
      s.upright = robot->stance() == platform::sim::Stance::Upright;
    }
    run.trace.push_back(s);
    if (user) user(engine, library, t);
  };
  run.result = tools::run_sim(scenario, options);
  EXPECT_TRUE(run.result.ran) << to_text(run.result.diagnostics);
  std::ifstream in(options.run.log_path);
  std::string line;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    run.log.push_back({j.value("t", 0.0), j.value("type", ""), j});
  }
  std::error_code ec;
  std::filesystem::remove_all(own, ec);
  return run;
}

inline double distance(const Eigen::Vector3d& pose, const Eigen::Vector2d& p) { return (pose.head<2>() - p).norm(); }

}  // namespace activa::test
