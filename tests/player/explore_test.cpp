#include <gtest/gtest.h>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include "engine/engine.hpp"
#include "engine/behavior_library.hpp"
#include "tools/player_run.hpp"
using namespace activa;
TEST(Explore, Run) {
  const char* p = std::getenv("SC");
  if (!p) GTEST_SKIP();
  auto sc = platform::load_scenario(p);
  ASSERT_TRUE(sc.ok()) << sc.message();
  tools::PlayerRunOptions o;
  if (const char* b = std::getenv("BEH")) { o.behaviors = {tools::default_behaviors_dir(), b}; }
  if (const char* r = std::getenv("ROOT")) o.root = r;
  o.run.log_path = "/tmp/explore.jsonl";
  o.stop_at_first_goal = std::getenv("STOPGOAL") != nullptr;
  const char* pr = std::getenv("PRINT");
  o.on_cycle = [&](Engine& e, BehaviorLibrary&, double t) {
    if (!pr) return;
    static double next = 0;
    if (t < next) return;
    next = t + 0.5;
    auto* h = e.find("Head");
    auto* per = e.find("Perception");
    std::printf("t=%.2f pan=%.1f tilt=%.1f vis=%g cam=%g dist=%.2f\n", t, h->output(h->output_index("pan_deg")),
                h->output(h->output_index("tilt_deg")), per->output(per->output_index("ball_visible")),
                per->output(per->output_index("active_camera")), per->output(per->output_index("ball_distance")));
  };
  auto r = tools::run_player(*sc.value, o);
  ASSERT_TRUE(r.ran) << to_text(r.diagnostics);
  for (auto& t : r.transitions) std::cout << t << "\n";
  std::ifstream in("/tmp/explore.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    std::string ty = j["type"];
    if (ty == "camera_switch" || ty == "kick" || ty == "goal" || ty == "fall" || ty == "movement" || ty == "push" || ty == "getup" || ty=="movement_done" || ty=="getup_failed" || ty=="collision")
      std::cout << line << "\n";
  }
  std::cout << tools::format_summary(r);
}
