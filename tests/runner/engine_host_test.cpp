// The engine host: the cycle hooks are the cycle boundary (in order, after each cycle, and what
// they change is seen by the next cycle), the snapshot is the cycle just run, behaviour files
// staged by a reload are swapped in at the start of the next cycle, and what start() activated
// is stopped by stop() or, at the latest, by the host's end.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "engine/language/behavior_library.hpp"
#include "tests/support/fake_robot.hpp"
#include "tests/support/probe.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/runner/engine_host.hpp"

namespace activa::test {
namespace {

constexpr Nanos kMs = 1'000'000;

struct Host : ::testing::Test {
  FakeRobot robot;  // outlives the host
  Journal journal;
  std::unique_ptr<tools::EngineHost> host = std::make_unique<tools::EngineHost>();
  Probe* probe = nullptr;

  void SetUp() override {
    probe = static_cast<Probe*>(&host->engine().add(std::make_unique<Probe>("Probe", 100, &journal)));
    host->attach(robot);
  }
};

TEST_F(Host, HooksRunAfterEveryCycleInTheOrderAdded) {
  std::vector<std::string> calls;
  host->add_cycle_hook([&](tools::EngineHost& h) { calls.push_back("a" + std::to_string(h.cycles())); });
  host->add_cycle_hook([&](tools::EngineHost& h) { calls.push_back("b" + std::to_string(h.cycles())); });
  host->start(*probe, 0);
  for (int i = 0; i < 3; ++i) host->cycle(i * 10 * kMs);
  EXPECT_EQ(calls, (std::vector<std::string>{"a1", "b1", "a2", "b2", "a3", "b3"}));
  EXPECT_EQ(probe->steps, 3);
}

TEST_F(Host, WhatAHookChangesIsSeenByTheNextCycle) {
  std::vector<double> seen;
  probe->body = [&](Probe& p, const Context&) { seen.push_back(p.in); };
  host->add_cycle_hook([&](tools::EngineHost& h) {
    if (h.cycles() == 1) probe->set_input(probe->input_index("in"), 0.5);
  });
  host->start(*probe, 0);
  for (int i = 0; i < 3; ++i) host->cycle(i * 10 * kMs);
  EXPECT_EQ(seen, (std::vector<double>{0, 0.5, 0.5}));
}

TEST_F(Host, SnapshotIsTheCycleJustRun) {
  std::vector<std::pair<std::uint64_t, Nanos>> snaps;
  bool probe_active = false;
  host->add_cycle_hook([&](tools::EngineHost& h) {
    const Snapshot& s = h.snapshot();
    snaps.emplace_back(s.cycle, s.time);
    for (const auto& c : s.components)
      if (c.name == "Probe") probe_active = c.active && c.stats.runs == s.cycle;
  });
  host->start(*probe, 0);
  host->cycle(0);
  host->cycle(10 * kMs);
  ASSERT_EQ(snaps.size(), 2u);
  EXPECT_EQ(snaps[1].first, 2u);
  EXPECT_EQ(snaps[1].second, 10 * kMs);
  EXPECT_TRUE(probe_active);
}

TEST_F(Host, StopsWhatItStarted) {
  bool robot_seen = false;
  probe->start_hook = [&](Probe&, const Context& ctx) { robot_seen = ctx.find<platform::Robot>() == &robot; };
  host->start(*probe, 0);
  EXPECT_TRUE(host->started());
  EXPECT_TRUE(probe->active());
  host->cycle(0);
  host->stop();
  EXPECT_FALSE(host->started());
  EXPECT_FALSE(probe->active());
  EXPECT_EQ(probe->stops, 1);
  host->start(*probe, 10 * kMs);
  host.reset();  // a started host stops its tree on the way out
  EXPECT_EQ(journal.lines, (std::vector<std::string>{"Probe:start", "Probe:step", "Probe:stop", "Probe:start", "Probe:stop"}));
  EXPECT_TRUE(robot_seen) << "attach() provides the robot";
}

const char* kIdle = R"Y(component: Idle
rate_hz: 10
params:
  level: {type: number, default: 1, min: 0, max: 10}
initial: Wait
states:
  Wait: {}
)Y";

TEST_F(Host, ReloadedBehaviourFilesAreSwappedInAtTheStartOfTheNextCycle) {
  TempDir dir;
  dir.write("idle.yaml", kIdle);
  EXPECT_EQ(host->library(), nullptr);
  const Diagnostics d = host->load_behaviors({dir.path()});
  ASSERT_FALSE(has_errors(d)) << to_text(d);
  ASSERT_NE(host->library(), nullptr);
  Component* idle = host->engine().find("Idle");
  ASSERT_NE(idle, nullptr);
  std::vector<std::uint64_t> generations;
  std::vector<double> levels;
  host->add_cycle_hook([&](tools::EngineHost& h) {
    generations.push_back(h.library()->generation());
    levels.push_back(idle->input(idle->input_index("level")));
    if (h.cycles() == 1) {
      dir.write("idle.yaml", std::string(kIdle).replace(std::string(kIdle).find("default: 1"), 10, "default: 2"));
      const Diagnostics r = h.library()->reload();
      EXPECT_FALSE(has_errors(r)) << to_text(r);
    }
  });
  host->start(*idle, 0);
  for (int i = 0; i < 3; ++i) host->cycle(i * 100 * kMs);
  EXPECT_EQ(generations, (std::vector<std::uint64_t>{1, 2, 2}));
  EXPECT_EQ(levels, (std::vector<double>{1, 2, 2}));
}

// The file watcher runs in a thread of its own (and under ThreadSanitizer in tools/test.sh): a
// saved edit is checked there and swapped in by the loop at a cycle boundary, never mid-cycle.
TEST_F(Host, TheFileWatchersThreadStagesASavedEditAndTheLoopSwapsItIn) {
  TempDir dir;
  dir.write("idle.yaml", kIdle);
  ASSERT_FALSE(has_errors(host->load_behaviors({dir.path()})));
  Component* idle = host->engine().find("Idle");
  ASSERT_NE(idle, nullptr);
  std::atomic<int> reports{0}, applied{0};
  host->watch_behaviors([&](const Diagnostics& d, bool applied_later) {
    EXPECT_FALSE(has_errors(d)) << to_text(d);
    reports++;
    if (applied_later) applied++;
  });
  host->start(*idle, 0);
  Nanos now = 0;
  host->cycle(now);
  dir.write("idle.yaml", std::string(kIdle).replace(std::string(kIdle).find("default: 1"), 10, "default: 2"));
  // The watcher waits for the save to settle (wall time), so the loop cycles until the swap,
  // within a bound; each cycle sees either the old value or the new one.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::vector<double> seen;
  // The watcher reports after it has staged, so the loop may swap the edit in before the report
  // arrives: wait for both.
  while ((host->library()->generation() == 1 || reports.load() == 0) && std::chrono::steady_clock::now() < give_up) {
    host->cycle(now += 10 * kMs);
    const double level = idle->input(idle->input_index("level"));
    if (seen.empty() || seen.back() != level) seen.push_back(level);
    std::this_thread::yield();
  }
  host->cycle(now += 10 * kMs);
  EXPECT_EQ(host->library()->generation(), 2u);
  EXPECT_EQ(idle->input(idle->input_index("level")), 2);
  EXPECT_EQ(reports.load(), 1);
  EXPECT_EQ(applied.load(), 1);
  EXPECT_EQ(seen.front(), 1);
  host.reset();  // the watcher stops before its folder goes
}

}  // namespace
}  // namespace activa::test
