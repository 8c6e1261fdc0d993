// Behaviour debugging through the Manager (issue 13): a forced transition, a breakpoint on
// entering a state that holds the loop between cycles, single cycles from there, and the
// heartbeat after which the robot releases every breakpoint (5 s, as Groot2 does).
#include <chrono>
#include <thread>

#include "tests/manager/fixture.hpp"
#include "tools/manager/debugger.hpp"

namespace activa::test {
namespace {

using nlohmann::json;
using manager::Breakpoint;
using manager::Debugger;
using Gate = Debugger::Gate;

constexpr std::int64_t kS = 1'000'000'000;

TEST(ManagerDebugger, ABreakpointPausesOnlyOnEnteringItsState) {
  Debugger d;
  d.add({"Player", "Kick"});
  d.add({"Player", "Kick"});  // once is enough
  d.publish();
  EXPECT_EQ(d.status().breakpoints.size(), 1u);
  EXPECT_FALSE(d.entered("Player", "Approach", 10));
  EXPECT_FALSE(d.entered("FollowBall", "Kick", 11)) << "another machine's state of that name";
  EXPECT_EQ(d.gate(), Gate::Run);
  EXPECT_TRUE(d.entered("Player", "Kick", 12));
  d.publish();
  const manager::DebugStatus s = d.status();
  EXPECT_TRUE(s.paused);
  EXPECT_TRUE(s.hit);
  EXPECT_EQ(s.at, (Breakpoint{"Player", "Kick"}));
  EXPECT_EQ(s.hit_cycle, 12u);
  EXPECT_EQ(d.gate(), Gate::Hold);
  EXPECT_EQ(d.gate(), Gate::Hold);
}

TEST(ManagerDebugger, StepLetsExactlyThatManyCyclesThrough) {
  Debugger d;
  d.step(2);  // from running: pauses first
  EXPECT_EQ(d.gate(), Gate::Step);
  EXPECT_EQ(d.gate(), Gate::Step);
  EXPECT_EQ(d.gate(), Gate::Hold);
  d.step(1);
  EXPECT_EQ(d.gate(), Gate::Step);
  EXPECT_EQ(d.gate(), Gate::Hold);
  d.resume();
  EXPECT_EQ(d.gate(), Gate::Run);
  d.pause();
  EXPECT_EQ(d.gate(), Gate::Hold);
}

TEST(ManagerDebugger, ReleasedWhenNoClientWasHeardForTheTimeout) {
  Debugger d(5 * kS);
  d.heard(100 * kS);
  EXPECT_FALSE(d.expire(200 * kS)) << "nothing to release";
  d.add({"Player", "Kick"});
  d.entered("Player", "Kick", 1);
  d.heard(200 * kS);
  EXPECT_FALSE(d.expire(205 * kS)) << "5 s exactly: still kept";
  EXPECT_EQ(d.gate(), Gate::Hold);
  d.heard(204 * kS);  // heard again: counts from here
  EXPECT_FALSE(d.expire(209 * kS));
  EXPECT_TRUE(d.expire(209 * kS + 1));
  d.publish();
  EXPECT_TRUE(d.status().breakpoints.empty());
  EXPECT_FALSE(d.status().paused);
  EXPECT_EQ(d.gate(), Gate::Run);
  EXPECT_FALSE(d.expire(300 * kS)) << "released once";
}

// SearchBall active (the Player starts by looking for the ball) in a known state.
void searching(ManagedSim& m) {
  ASSERT_TRUE(m.cycle_until([&] { return m.engine.find("SearchBall")->active(); }));
  ASSERT_EQ(m.client().post("/api/v1/components/SearchBall/activate", "").status, 202);  // held whatever the Player does
  m.cycle();
}

TEST(ManagerDebug, ForceATransition) {
  ManagedSim m;
  searching(m);
  const auto c = m.client();
  EXPECT_EQ(c.post("/api/v1/components/SearchBall/force", R"({"to": "BodySearch"})").status, 202);
  ASSERT_TRUE(m.cycle_until([&] { return m.state_of("SearchBall") == "BodySearch"; }, 20)) << "at its next step (10 Hz)";
  EXPECT_EQ(m.transitions.back(), "SearchBall: HeadSearch -> BodySearch");
  // BodySearch has no transition back; forced, it goes anyway.
  EXPECT_EQ(c.post("/api/v1/components/SearchBall/force", R"({"to": "HeadSearch"})").status, 202);
  ASSERT_TRUE(m.cycle_until([&] { return m.state_of("SearchBall") == "HeadSearch"; }, 20));
  m.cycle();
  EXPECT_EQ(m.component("SearchBall")["machine"]["state"], "HeadSearch");

  // Refused, and nothing changes.
  const std::uint64_t cmd = m.last_command();
  EXPECT_EQ(c.post("/api/v1/components/SearchBall/force", R"({"to": "Nowhere"})").status, 404);
  EXPECT_EQ(c.post("/api/v1/components/Turn/force", R"({"to": "HeadSearch"})").status, 404) << "not a state machine";
  EXPECT_EQ(c.post("/api/v1/components/SearchNet/force", R"({"to": "Done"})").status, 409) << "not active";
  EXPECT_EQ(c.post("/api/v1/components/SearchBall/force", R"({"to": 3})").status, 400);
  EXPECT_EQ(c.post("/api/v1/components/Nobody/force", R"({"to": "X"})").status, 404);
  m.cycles(20);
  EXPECT_EQ(m.last_command(), cmd);
  EXPECT_EQ(m.state_of("SearchBall"), "HeadSearch");
}

TEST(ManagerDebug, ABreakpointHoldsTheLoopAndStepRunsOneCycle) {
  ManagedSim m({.server = {}, .heartbeat_s = 3600});  // this test's own pace must not release it
  searching(m);
  const auto c = m.client();
  c.post("/api/v1/components/SearchBall/force", R"({"to": "BodySearch"})");
  ASSERT_TRUE(m.cycle_until([&] { return m.state_of("SearchBall") == "BodySearch"; }, 20));
  EXPECT_EQ(c.put("/api/v1/breakpoints/SearchBall/HeadSearch", "{}").status, 202);
  EXPECT_EQ(c.put("/api/v1/breakpoints/SearchBall/Nowhere", "{}").status, 404);
  EXPECT_EQ(c.put("/api/v1/breakpoints/Turn/HeadSearch", "{}").status, 404);
  m.cycle();
  EXPECT_EQ(m.get("/api/v1/debug")["breakpoints"], json::parse(R"([{"component": "SearchBall", "state": "HeadSearch"}])"));

  c.post("/api/v1/components/SearchBall/force", R"({"to": "HeadSearch"})");
  ASSERT_TRUE(m.cycle_until([&] { return m.state_of("SearchBall") == "HeadSearch"; }, 20));
  // Paused after the cycle that entered it: the loop skips the next ones.
  const std::uint64_t at = m.engine.cycles();
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(m.cycle());
  EXPECT_EQ(m.engine.cycles(), at);
  const json d = m.get("/api/v1/snapshot")["debug"];
  EXPECT_TRUE(d["paused"].get<bool>());
  EXPECT_EQ(d["hit"]["component"], "SearchBall");
  EXPECT_EQ(d["hit"]["state"], "HeadSearch");
  EXPECT_EQ(m.client().get("/api/v1/events").json()["events"].back()["type"], "breakpoint");

  // Commands still apply while it stands; a step runs exactly one cycle.
  EXPECT_EQ(c.post("/api/v1/engine/step", "").status, 202);
  int ran = 0;
  for (int i = 0; i < 10; ++i) ran += m.cycle();
  EXPECT_EQ(ran, 1);
  EXPECT_EQ(m.engine.cycles(), at + 1);
  EXPECT_EQ(c.post("/api/v1/engine/step", R"({"cycles": 0})").status, 400);
  EXPECT_EQ(c.post("/api/v1/engine/step", R"({"cycles": 3})").status, 202);
  ran = 0;
  for (int i = 0; i < 10; ++i) ran += m.cycle();
  EXPECT_EQ(ran, 3);

  EXPECT_EQ(c.post("/api/v1/engine/resume", "").status, 202);
  m.cycle();
  EXPECT_TRUE(m.cycle());
  EXPECT_FALSE(m.get("/api/v1/debug")["paused"].get<bool>());
  EXPECT_EQ(m.get("/api/v1/debug")["breakpoints"].size(), 1u) << "resuming keeps the breakpoints";
  EXPECT_EQ(c.del("/api/v1/breakpoints/SearchBall/HeadSearch").status, 202);
  m.cycle();
  EXPECT_TRUE(m.get("/api/v1/debug")["breakpoints"].empty());
}

TEST(ManagerDebug, NoClientHeardFromReleasesEveryBreakpoint) {
  ManagedSim m({.server = {}, .heartbeat_s = 0.3});  // wall-clock seconds without a client
  searching(m);
  const auto c = m.client();
  ASSERT_EQ(c.post("/api/v1/engine/pause", "").status, 202);  // each counts as hearing from it
  const auto heard = std::chrono::steady_clock::now();  // the robot hears the next one after this
  ASSERT_EQ(c.put("/api/v1/breakpoints/SearchBall/HeadSearch", "{}").status, 202);
  m.cycle();  // applied at this boundary
  EXPECT_FALSE(m.cycle()) << "the engine stands";
  EXPECT_TRUE(m.get("/api/v1/debug")["paused"].get<bool>());
  // Nobody is heard from (reads are no heartbeat): held until the time-out, then it plays on.
  bool ran = false;
  for (int i = 0; i < 2000 && !ran; ++i) {
    ran = m.cycle();
    if (!ran) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // as the loop's idle() does
  }
  ASSERT_TRUE(ran) << "never released";
  EXPECT_GE(std::chrono::steady_clock::now() - heard, std::chrono::milliseconds(300));
  m.cycle();
  const json d = m.get("/api/v1/debug");
  EXPECT_FALSE(d["paused"].get<bool>());
  EXPECT_TRUE(d["breakpoints"].empty());
  int told = 0;
  const json events = m.client().get("/api/v1/events?since=0").json()["events"];
  for (const auto& e : events) told += e["type"] == "breakpoints_released";
  EXPECT_EQ(told, 1) << events.dump();
}

TEST(ManagerDebug, CheckAFileWithoutSavingIt) {
  ManagedSim m;
  m.cycle();
  const std::string before = m.read_behavior("search_ball.yaml");
  std::string broken = before;
  const std::string guard = "state_time >= (params.first == 'far' and 2 or 3) * params.sweep_s";
  broken.replace(broken.find(guard), guard.size(), guard + " +");
  const manager::Answer bad = m.client().post("/api/v1/behaviors/search_ball.yaml/check", broken, "text/yaml");
  EXPECT_EQ(bad.status, 422);
  const json j = bad.json();
  EXPECT_EQ(j["status"], "rejected");
  ASSERT_FALSE(j["diagnostics"].empty());
  EXPECT_EQ(j["diagnostics"][0]["file"], "search_ball.yaml");
  EXPECT_EQ(j["diagnostics"][0]["line"], line_of(before, guard));
  std::string edited = before;
  edited.replace(edited.find(guard), guard.size(), "state_time >= 2 * params.sweep_s");
  const manager::Answer good = m.client().post("/api/v1/behaviors/search_ball.yaml/check", edited, "text/yaml");
  EXPECT_EQ(good.status, 200);
  EXPECT_EQ(good.json()["status"], "clean");
  EXPECT_TRUE(good.json()["saved"].empty());
  EXPECT_EQ(m.read_behavior("search_ball.yaml"), before) << "a check saves nothing";
}

}  // namespace
}  // namespace activa::test
