// Scenarios, the event log, determinism and the replay pictures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "platform/event_log.hpp"
#include "platform/sim/run_pictures.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/run_scenario.hpp"
#include "sim_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::platform {
namespace {
using namespace testing;

const std::string kScenario = R"(seed: 3
duration: 20
robot: {x: -0.5, y: 0.2, theta: 0.1, head_pitch: 0.3}
ball: {x: 0.3, y: 0.0, vx: 0.5, vy: 0.1}
events:
  - {t: 4.0, push: {direction: front}}
  - {t: 1.0, add_robot: {x: 1.5, y: 0.3, theta: 3.14, team: blue}}
  - {t: 6.0, move_ball: {x: 1.0, y: -0.5}}
)";

TEST(Scenario, ParsesAndSortsEvents) {
  auto s = parse_scenario(kScenario, "s.yaml");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s.value->seed, 3u);
  EXPECT_DOUBLE_EQ(s.value->duration, 20);
  EXPECT_DOUBLE_EQ(s.value->robot_pose.y(), 0.2);
  EXPECT_DOUBLE_EQ(s.value->head_pitch, 0.3);
  ASSERT_EQ(s.value->events.size(), 3u);
  EXPECT_EQ(s.value->events[0].kind, ScenarioEvent::Kind::AddRobot);
  EXPECT_EQ(s.value->events[0].line, 7);
  EXPECT_EQ(s.value->events[1].kind, ScenarioEvent::Kind::Push);
  EXPECT_TRUE(s.value->events[1].fall_front);
}

TEST(Scenario, ErrorsHaveLineAndColumn) {
  auto s = parse_scenario("seed: 1\nrobot: {x: 1, yy: 2}\nevents:\n  - {t: 1, push: {direction: sideways}}\n", "s.yaml");
  ASSERT_FALSE(s.ok());
  ASSERT_EQ(s.diagnostics.size(), 2u) << s.message();
  EXPECT_EQ(s.diagnostics[0].str(), "s.yaml:2:15: error: unknown key 'yy' in robot (expected one of: x, y, theta, head_yaw, head_pitch)");
  EXPECT_EQ(s.diagnostics[1].str().rfind("s.yaml:4:30: error: direction must be front or back", 0), 0u) << s.diagnostics[1].str();
}

TEST(Scenario, SyntaxErrorAndBadNumbers) {
  auto s = parse_scenario("duration: [1\n", "s.yaml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.diagnostics[0].str().rfind("s.yaml:", 0), 0u);
  auto n = parse_scenario("duration: long\n", "s.yaml");
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.diagnostics[0].str(), "s.yaml:1:11: error: expected a number, found 'long'");
  auto e = parse_scenario("events:\n  - {t: 1}\n", "s.yaml");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.diagnostics[0].str().rfind("s.yaml:2:5: error: an event needs exactly one of", 0), 0u) << e.diagnostics[0].str();
}

TEST(Scenario, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(platform_dir() + "/scenarios")) {
    auto s = load_scenario(e.path().string());
    ASSERT_TRUE(s.ok()) << s.message();
    auto sim = sim::Simulator::from_scenario(*s.value);
    ASSERT_TRUE(sim.ok()) << sim.message();
    ++n;
  }
  EXPECT_GE(n, 1);
}

// A seed is the same start in every build: clang's (the ASan build) once drew the pose's
// coordinates in the other order, since a call's arguments are evaluated in an unspecified order,
// and played other starts than GCC's for the same seed. The values are GCC's, which the measured
// results (activa score) are of.
TEST(Scenario, ARandomStartIsTheSameInEveryBuild) {
  const Scenario s = random_start(1, 10);
  EXPECT_NEAR(s.robot_pose.x(), -2.0516, 1e-4);
  EXPECT_NEAR(s.robot_pose.y(), -1.7379, 1e-4);
  EXPECT_NEAR(s.robot_pose.z(), 0.3957, 1e-4);
  EXPECT_NEAR(s.ball.x(), 0.6981, 1e-4);
  EXPECT_NEAR(s.ball.y(), -0.6446, 1e-4);
}

std::string run_logged(const std::string& scenario_text, std::uint64_t seed_override = 0) {
  auto s = parse_scenario(scenario_text, "s.yaml");
  EXPECT_TRUE(s.ok()) << s.message();
  if (seed_override) s.value->seed = seed_override;
  auto sim = sim::Simulator::from_scenario(*s.value);
  EXPECT_TRUE(sim.ok()) << sim.message();
  std::ostringstream out;
  EventLog log(out);
  (*sim.value)->set_event_log(&log);
  auto& r = (*sim.value)->robot();
  r.walk(WalkCommand{1.0, 0.2, 0.1});
  for (int i = 0; i < 1000; ++i) {
    (*sim.value)->step(0.01);
    if (i == 100) r.select_camera(CameraId::Top);
    if (i == 500) r.play(motion("getup_front.mov", (*sim.value)->setup().robot));
  }
  return out.str();
}

TEST(Determinism, SameSeedSameLogByteForByte) {
  const std::string a = run_logged(kScenario), b = run_logged(kScenario);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, run_logged(kScenario, 99));
  // The log has the sim's events.
  for (const char* ev : {"\"type\":\"pose\"", "\"type\":\"push\"", "\"type\":\"fall\"", "\"type\":\"camera_switch\"",
                         "\"type\":\"add_robot\"", "\"type\":\"move_ball\"", "\"type\":\"getup\""})
    EXPECT_NE(a.find(ev), std::string::npos) << ev;
}

TEST(EventLog, OneJsonObjectPerLineWithTimeFirst) {
  std::ostringstream out;
  double now = 1.5;
  EventLog log(out, [&] { return now; });
  log.log("transition", {{"fsm", "Player"}, {"from", "Search"}, {"to", "Approach"}});
  now = 2.25;
  log.log("activation");
  EXPECT_EQ(out.str(),
            "{\"t\":1.5,\"type\":\"transition\",\"from\":\"Search\",\"fsm\":\"Player\",\"to\":\"Approach\"}\n"
            "{\"t\":2.25,\"type\":\"activation\"}\n");
  EXPECT_EQ(log.lines(), 2u);
}

TEST(EventLog, GoalsAndKicksAreLogged) {
  auto sim = make_sim();
  std::ostringstream out;
  EventLog log(out);
  sim->set_event_log(&log);
  sim->robot().set_pose(Eigen::Vector3d(2.0, 0, 0));
  sim->world().place_ball(Eigen::Vector2d(2.16, -0.05), Eigen::Vector2d::Zero());
  sim->robot().play(motion("kick_front_right.mov", sim->setup().robot));
  run(*sim, 5.0);
  const std::string s = out.str();
  // Fields follow the type in key order.
  EXPECT_NE(s.find("\"type\":\"kick\",\"direction_deg\":"), std::string::npos) << s.substr(0, 400);
  EXPECT_NE(s.find("\"leg\":\"right\""), std::string::npos);
  EXPECT_NE(s.find("\"type\":\"goal\",\"goal\":\"sky_blue\""), std::string::npos);
}

TEST(Replay, WritesPngFrames) {
  auto sim = make_sim();
  Replay replay(sim->setup().field, sim->setup().sim, 50.0);
  sim->set_replay(&replay);
  sim->world().place_ball(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0.3));
  sim->robot().walk(WalkCommand{1, 0, 0.3});
  run(*sim, 5.0);
  EXPECT_GE(replay.samples().size(), 10u);
  const test::TempDir tmp;
  const std::string path = tmp.file("replay.png");
  ASSERT_TRUE(replay.write_summary(path));
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
  std::filesystem::remove(path);
  EXPECT_FALSE(replay.write_frame("/nonexistent/dir/x.png"));
}

}  // namespace
}  // namespace activa::platform

namespace activa::platform {
namespace {

TEST(RunScenario, WritesLogReplayAndFrames) {
  namespace fs = std::filesystem;
  const test::TempDir tmp;
  const fs::path dir = tmp.file("run");
  auto s = load_scenario(platform_dir() + "/scenarios/push_and_obstacle.yaml");
  ASSERT_TRUE(s.ok()) << s.message();
  s.value->duration = 35;
  sim::RunOptions o;
  o.log_path = (dir / "run.jsonl").string();
  o.replay_dir = (dir / "replay").string();
  o.replay_every = 10;
  o.summary_png = (dir / "summary.png").string();
  o.frames_dir = (dir / "frames").string();
  o.frames_every = 10;
  fs::create_directories(dir);
  int calls = 0;
  auto r = sim::run_scenario(*s.value, o, [&](sim::Simulator& sim, EventLog* log) {
    if (calls++ == 0) {
      sim.robot().walk(WalkCommand{1, 0, 0});
      log->log("transition", {{"to", "Walk"}});
    }
  });
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(calls, 3500);
  EXPECT_NEAR(r.value->sim_time, 35.0, 1e-6);
  EXPECT_EQ(r.value->written.size(), 3u + 3u + 1u);
  EXPECT_TRUE(fs::exists(dir / "replay" / "replay_0002.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "camera_0000.png"));
  std::ifstream in(o.log_path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("{\"t\":0.0,\"type\":\"scenario\"", 0), 0u) << first;
  fs::remove_all(dir);
}

TEST(RunScenario, BadConfigPathIsADiagnostic) {
  auto s = parse_scenario("robot_config: nowhere.yaml\n", "/tmp/s.yaml");
  ASSERT_TRUE(s.ok());
  auto r = sim::run_scenario(*s.value, sim::RunOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].str(), "/tmp/nowhere.yaml: error: cannot open file");
}

}  // namespace
}  // namespace activa::platform
