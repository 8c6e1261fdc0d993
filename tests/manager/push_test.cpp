// `activa push` and `activa status` end to end: the real binary, from a "laptop" folder,
// against the running engine's Manager on loopback while the test drives the loop.
#include <cstdio>
#include <filesystem>

#include "tests/manager/fixture.hpp"

namespace activa::test {
namespace {

namespace fs = std::filesystem;

struct Ran {
  int code = -1;
  std::string out;  // stdout and stderr
};

Ran run(const std::string& args) {
  Ran r;
  const std::string cmd = std::string(ACTIVA_BINARY) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

struct Push : ::testing::Test {
  ManagedSim m;
  std::string folder;  // the laptop's copy
  void SetUp() override {
    folder = m.dir.file("laptop");
    fs::copy(ACTIVA_SOURCE_DIR "/behaviors", folder);
    m.cycles(50);
  }
  std::string to() const { return "http://127.0.0.1:" + std::to_string(m.session->port()) + "/?token=" + kToken; }
  std::string edit(const std::string& name, const std::string& from, const std::string& to) {
    const std::string path = folder + "/" + name;
    std::ifstream in(path);
    std::string s(std::istreambuf_iterator<char>(in), {});
    const auto i = s.find(from);
    EXPECT_NE(i, std::string::npos);
    s.replace(i, from.size(), to);
    std::ofstream(path, std::ios::trunc) << s;
    return s;
  }
};

TEST_F(Push, ACleanFileIsSavedAndApplied) {
  const std::string text = edit("follow_ball.yaml", "default: 35", "default: 55");
  const std::uint64_t g = m.library->generation();
  const Ran r = m.while_cycling([&] { return run("push " + folder + "/follow_ball.yaml --to '" + to() + "'"); });
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("robot: saved follow_ball.yaml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("robot: applied"), std::string::npos) << r.out;
  EXPECT_EQ(m.read_behavior("follow_ball.yaml"), text);
  EXPECT_GT(m.library->generation(), g);
  EXPECT_EQ(ManagedSim::input(m.component("FollowBall"), "turn_threshold_deg")["value"], 55.0);
}

TEST_F(Push, ABrokenFilePrintsTheLocatedErrorAndTheRobotPlaysOn) {
  const std::string before = m.read_behavior("follow_ball.yaml");
  const std::string text = edit("follow_ball.yaml", "FaceBall: {}", "FaceBal: {}");
  const std::string where = folder + "/follow_ball.yaml:" + std::to_string(line_of(text, "FaceBal:")) + ":7: error:";
  const std::uint64_t g = m.library->generation(), cycles = m.engine.cycles();
  const Ran r = m.while_cycling([&] { return run("push " + folder + " --to '" + to() + "'"); });
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(where), std::string::npos) << r.out;
  EXPECT_EQ(m.read_behavior("follow_ball.yaml"), before);
  m.cycles(100);
  EXPECT_GE(m.engine.cycles(), cycles + 100);
  EXPECT_EQ(m.library->generation(), g);
  EXPECT_TRUE(m.engine.find("Player")->active());
}

TEST_F(Push, WhatOnlyTheRobotRejectsIsPrintedWithTheLocalPath) {
  // The laptop's folder has a behaviour the robot lacks: locally clean, rejected by the robot.
  std::ofstream(folder + "/extra.yaml") << "component: Extra\nrate_hz: 10\ninitial: Idle\nstates:\n  Idle:\n    activate: {}\n";
  edit("player.yaml", "FollowBall: {}", "FollowBall: {}\n      Extra: {}");
  const Ran r = m.while_cycling([&] { return run("push " + folder + "/player.yaml --to '" + to() + "'"); });
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(folder + "/player.yaml:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Extra"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rejected"), std::string::npos) << r.out;
}

TEST_F(Push, AWrongTokenIsSaid) {
  const Ran r = m.while_cycling([&] {
    return run("push " + folder + " --to http://127.0.0.1:" + std::to_string(m.session->port()) + " --token wrong-token-0123456789");
  });
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("token"), std::string::npos) << r.out;
}

TEST_F(Push, StatusPrintsTheTreeAndTheStatistics) {
  m.client().post("/api/v1/components/Turn/activate", "");
  m.cycle();
  const Ran r = m.while_cycling([&] { return run("status --to '" + to() + "'"); });
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.rfind("t=", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("Player @10Hz"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("held by the manager:\n  Turn"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("component            active  runs"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace activa::test
