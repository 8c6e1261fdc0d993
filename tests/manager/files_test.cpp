// Behaviour files over the network: list, read, write, versions, revert. A write is checked as
// `activa check` checks the folder; a clean file is saved atomically and applied through the
// hot-reload path with the running states kept; a broken one is refused with its
// file:line:col and the robot plays on with what it had.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include "engine/language/behavior_check.hpp"
#include "tests/manager/fixture.hpp"

namespace activa::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}

TEST(ManagerFiles, ListAndRead) {
  ManagedSim m;
  const json list = m.get("/api/v1/behaviors");
  std::vector<std::string> names;
  for (const auto& f : list["files"]) names.push_back(f["name"]);
  // Every behaviour of the folder, sorted, and nothing else (not the .versions folder, not the
  // behaviours' unit tests beside them).
  std::vector<std::string> in_folder;
  for (const auto& e : std::filesystem::directory_iterator(m.behaviors))
    if (e.path().extension() == ".yaml" && !is_behavior_test_file(e.path().string()))
      in_folder.push_back(e.path().filename().string());
  std::sort(in_folder.begin(), in_folder.end());
  ASSERT_GE(in_folder.size(), 5u);
  EXPECT_EQ(names, in_folder);
  const manager::Answer a = m.client().get("/api/v1/behaviors/player.yaml");
  EXPECT_EQ(a.status, 200);
  EXPECT_EQ(a.body, m.read_behavior("player.yaml"));
  EXPECT_EQ(m.client().get("/api/v1/behaviors/nothing.yaml").status, 404);
}

// A FIFO named like a behaviour file is refused at once: opening it would wait for a writer and
// hold the request's thread for good (the name is refused, and the store reads through the door
// of every user file, which opens regular files only).
TEST(ManagerFiles, AFifoInTheFolderHoldsNoRequestUp) {
  ManagedSim m;
  const std::string fifo = m.behaviors + "/pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const manager::Answer a = m.client().get("/api/v1/behaviors/pipe.yaml");  // returns: nothing waits on the pipe
  EXPECT_EQ(a.status, 400) << a.body;
  EXPECT_EQ(a.json()["error"], "pipe.yaml is not a regular file");
  const nlohmann::json listed = m.get("/api/v1/behaviors");  // named: a range-for over get(...)[...] would walk a destroyed temporary
  for (const auto& f : listed["files"]) EXPECT_NE(f["name"], "pipe.yaml");
}

TEST(ManagerFiles, ACleanWriteIsSavedAndAppliedWithTheStateKept) {
  ManagedSim m;
  ASSERT_TRUE(m.cycle_until([&] { return m.state_of("Player") != "" && m.engine.find("FollowBall")->active(); }, 5000))
      << "play reaches FollowBall";
  const std::string state = m.state_of("Player");
  const std::uint64_t generation = m.library->generation();
  const std::string text = replaced(m.read_behavior("follow_ball.yaml"), "default: 35", "default: 50");
  const manager::Answer a = m.client().put("/api/v1/behaviors/follow_ball.yaml", text, "text/yaml");
  ASSERT_EQ(a.status, 200) << a.body;
  const json r = a.json();
  EXPECT_EQ(r["status"], "saved");
  EXPECT_TRUE(r["staged"].get<bool>());
  EXPECT_EQ(r["saved"], json::array({"follow_ball.yaml"}));
  EXPECT_EQ(m.read_behavior("follow_ball.yaml"), text);
  m.cycle();  // applied at this cycle's boundary
  EXPECT_EQ(m.library->generation(), generation + 1);
  EXPECT_EQ(m.get("/api/v1/behaviors")["generation"].get<std::uint64_t>(), generation + 1);
  EXPECT_EQ(ManagedSim::input(m.component("FollowBall"), "turn_threshold_deg")["value"], 50.0);
  EXPECT_EQ(m.state_of("Player"), state) << "the running state is kept";
  // No temporary file is left behind.
  for (const auto& e : fs::directory_iterator(m.behaviors))
    EXPECT_FALSE(e.path().filename().string().find(".tmp") != std::string::npos) << e.path();
}

TEST(ManagerFiles, ABrokenWriteIsRefusedWithItsLocationAndPlayGoesOn) {
  ManagedSim m;
  m.cycles(100);
  const std::string original = m.read_behavior("follow_ball.yaml");
  const std::string broken = replaced(original, "FaceBall: {}", "FaceBal: {}");
  const int line = line_of(broken, "FaceBal:");
  const int col = static_cast<int>(broken.find("FaceBal:") - broken.rfind('\n', broken.find("FaceBal:")));
  const std::uint64_t generation = m.library->generation();
  const std::uint64_t cycles = m.engine.cycles();

  const manager::Answer a = m.client().put("/api/v1/behaviors/follow_ball.yaml", broken, "text/yaml");
  EXPECT_EQ(a.status, 422);
  const json r = a.json();
  EXPECT_EQ(r["status"], "rejected");
  ASSERT_FALSE(r["diagnostics"].empty());
  const json& d = r["diagnostics"][0];
  EXPECT_EQ(d["file"], "follow_ball.yaml");
  EXPECT_EQ(d["line"], line);
  EXPECT_EQ(d["col"], col);
  EXPECT_EQ(d["severity"], "error");
  EXPECT_NE(d["message"].get<std::string>().find("FaceBal"), std::string::npos);
  const std::string where = "follow_ball.yaml:" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
  EXPECT_EQ(d["text"].get<std::string>().rfind(where, 0), 0u) << d["text"];
  EXPECT_NE(r["text"].get<std::string>().find(where), std::string::npos);

  // The same findings as `activa check` on that text.
  Diagnostics read;
  auto files = read_behavior_files({m.behaviors}, read);
  for (auto& f : files)
    if (fs::path(f.path).filename() == "follow_ball.yaml") f.text = broken;
  EXPECT_EQ(r["diagnostics"].size(), check_behaviors(files).diagnostics.size());

  // Nothing saved, nothing staged; the robot plays on with what it had.
  EXPECT_EQ(m.read_behavior("follow_ball.yaml"), original);
  m.cycles(100);
  EXPECT_EQ(m.engine.cycles(), cycles + 100);
  EXPECT_EQ(m.library->generation(), generation);
  EXPECT_TRUE(m.engine.find("Player")->active());
  EXPECT_EQ(m.client().get("/api/v1/behaviors/follow_ball.yaml").body, original);
}

TEST(ManagerFiles, AnOverrideOutlivesAReload) {
  ManagedSim m;
  m.cycles(5);
  ASSERT_EQ(m.client().put("/api/v1/components/FollowBall/inputs/turn_threshold_deg", R"({"value": 70})").status, 202);
  m.cycle();
  const std::string text = replaced(m.read_behavior("follow_ball.yaml"), "default: 35", "default: 50");
  ASSERT_EQ(m.client().put("/api/v1/behaviors/follow_ball.yaml", text, "text/yaml").status, 200);
  m.cycle();
  const json in = ManagedSim::input(m.component("FollowBall"), "turn_threshold_deg");
  EXPECT_EQ(in["value"], 70.0);
  EXPECT_TRUE(in["overridden"].get<bool>());
  EXPECT_EQ(in["underneath"], 50.0) << "the new default, in force once the override is released";
  m.client().del("/api/v1/components/FollowBall/inputs/turn_threshold_deg");
  m.cycle();
  EXPECT_EQ(ManagedSim::input(m.component("FollowBall"), "turn_threshold_deg")["value"], 50.0);
}

TEST(ManagerFiles, SeveralFilesAsOneSet) {
  ManagedSim m;
  m.cycles(5);
  const std::string face = m.read_behavior("face_ball.yaml") + "\n# a\n";
  const std::string follow = m.read_behavior("follow_ball.yaml") + "\n# b\n";
  const json body = {{"files", {{{"name", "face_ball.yaml"}, {"text", face}}, {{"name", "follow_ball.yaml"}, {"text", follow}}}}};
  const manager::Answer a = m.client().post("/api/v1/behaviors", body.dump());
  ASSERT_EQ(a.status, 200) << a.body;
  EXPECT_EQ(a.json()["saved"].size(), 2u);
  EXPECT_EQ(m.read_behavior("face_ball.yaml"), face);
  EXPECT_EQ(m.read_behavior("follow_ball.yaml"), follow);
}

TEST(ManagerFiles, RevertIsOneCallAndGoesBackOneVersionEachTime) {
  ManagedSim m;
  m.cycles(5);
  const std::string v0 = m.read_behavior("follow_ball.yaml");
  const std::string v1 = replaced(v0, "default: 35", "default: 40");
  const std::string v2 = replaced(v0, "default: 35", "default: 45");
  ASSERT_EQ(m.client().put("/api/v1/behaviors/follow_ball.yaml", v1, "text/yaml").status, 200);
  m.cycle();
  ASSERT_EQ(m.client().put("/api/v1/behaviors/follow_ball.yaml", v2, "text/yaml").status, 200);
  m.cycle();
  EXPECT_EQ(m.get("/api/v1/behaviors/follow_ball.yaml/versions")["versions"].size(), 2u);
  EXPECT_EQ(ManagedSim::input(m.component("FollowBall"), "turn_threshold_deg")["value"], 45.0);

  manager::Answer a = m.client().post("/api/v1/behaviors/follow_ball.yaml/revert", "");
  ASSERT_EQ(a.status, 200) << a.body;
  m.cycle();
  EXPECT_EQ(m.read_behavior("follow_ball.yaml"), v1);
  EXPECT_EQ(ManagedSim::input(m.component("FollowBall"), "turn_threshold_deg")["value"], 40.0);
  ASSERT_EQ(m.client().post("/api/v1/behaviors/follow_ball.yaml/revert", "").status, 200);
  m.cycle();
  EXPECT_EQ(m.read_behavior("follow_ball.yaml"), v0);
  a = m.client().post("/api/v1/behaviors/follow_ball.yaml/revert", "");
  EXPECT_EQ(a.status, 404);
  EXPECT_EQ(a.json()["status"], "no_version");
}

}  // namespace
}  // namespace activa::test
