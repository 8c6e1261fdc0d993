// A closed-loop run of the Game behaviour against the simulated GameController: the scenario's
// game over loopback UDP, with a per-cycle sample of what the Game and the robot did.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "platform/gamecontroller/player_config.hpp"
#include "platform/sim/sim_robot.hpp"
#include "tests/player/trace.hpp"
#include "tests/support/flat_camera.hpp"
#include "tools/runner/game_session.hpp"

namespace activa::test {

struct GameSample {
  double t = 0;
  std::string game;          // the Game's state
  std::string gc_state;      // GameState.state
  bool penalised = false;    // GameState.penalised
  bool arrived = false;      // WalkToPose.arrived, while it runs
  bool walking = false;      // the robot's walk (command or still moving)
  bool upright = true;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // ground truth
};

struct GameRun {
  PlayerRun run;
  std::vector<GameSample> samples;
  std::vector<platform::sim::GameRecord> records;
  std::vector<gamecontroller::ReceivedReturn> returns;
  gamecontroller::ReceiveCounts return_counts;
  gamecontroller::LinkView link;

  // Time of the first record `what` at or after `after`; -1 if none.
  double record(const std::string& what, double after = -1) const {
    for (const auto& r : records)
      if (r.what == what && r.t >= after) return r.t;
    return -1;
  }
  const GameSample& at(double t) const {
    for (const auto& s : samples)
      if (s.t >= t - 1e-6) return s;
    return samples.back();
  }
  std::string records_text() const {
    std::string s;
    for (const auto& r : records) s += "  " + std::to_string(r.t).substr(0, 6) + " " + r.what + "\n";
    return s;
  }
};

// `during(session, t)` runs after every cycle (a test switches the GameController off, say).
// These games are about the rules and the link, so they run on the flat camera.
inline GameRun run_game(const platform::Scenario& scenario,
                        const std::function<void(tools::GameSession&, double)>& during = {}) {
  GameRun g;
  auto player = gamecontroller::load_player_config(gamecontroller::default_player_config_path());
  EXPECT_TRUE(player.ok()) << player.message();
  if (!player.ok()) return g;
  auto session = tools::GameSession::open(tools::GameMode::Sim, *player.value, scenario.game.value_or(platform::GameScript{}));
  EXPECT_TRUE(session.ok()) << session.message();
  if (!session.ok()) return g;
  tools::GameSession& s = **session.value;
  tools::SimRunOptions o;
  o.root = "Game";
  o.game = &s;
  o.on_cycle = [&](Engine& engine, BehaviorLibrary&, double t) {
    GameSample x;
    x.t = t;
    x.game = state_of(engine, "Game");
    x.gc_state = formatted_output(engine, "GameState", "state");
    x.penalised = output_of(engine, "GameState", "penalised") != 0;
    x.arrived = engine.find("WalkToPose")->active() && output_of(engine, "WalkToPose", "arrived") != 0;
    if (auto* robot = dynamic_cast<platform::sim::SimRobot*>(engine.services().find<platform::Robot>())) {
      x.walking = robot->walking();
      x.upright = robot->stance() == platform::sim::Stance::Upright;
      x.pose = robot->body().pose;
    }
    g.samples.push_back(x);
    if (during) during(s, t);
  };
  g.run = run_traced(flat_camera(scenario), o);
  g.records = s.game()->records();
  g.returns = s.game()->controller().returns();
  g.return_counts = s.game()->controller().return_counts();
  s.link().view(g.link);
  return g;
}

// A random start (robot anywhere in its own half facing anywhere, ball anywhere) playing the
// given game.
inline platform::Scenario game_start(std::uint64_t seed, double duration, const platform::GameScript& game) {
  platform::Scenario sc = platform::random_start(seed, duration);
  sc.game = game;
  return sc;
}

}  // namespace activa::test
