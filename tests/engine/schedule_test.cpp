// One cycle steps each active component at most once, providers before their readers and
// modulators before the modulated; bodies are gated by each component's own rate.
#include <gtest/gtest.h>

#include "engine/core/engine.hpp"
#include "tests/support/probe.hpp"

namespace activa {
namespace {

using test::Journal;
using test::Probe;

struct Schedule : ::testing::Test {
  SimClock clock;
  Journal journal;
  Engine engine{clock, EngineOptions{100.0}};
  Probe& add(const char* name, double hz) {
    return static_cast<Probe&>(engine.add(std::make_unique<Probe>(name, hz, &journal)));
  }
  void run_seconds(double s) {
    const int n = static_cast<int>(s * 100 + 0.5);
    for (int i = 0; i < n; ++i) {
      engine.cycle();
      clock.advance(engine.base_period());
    }
  }
};

TEST_F(Schedule, TenHertzUnderHundredHertzRunsTenTimesASecond) {
  Probe& a = add("A", 10);
  engine.activate(a);
  run_seconds(1.0);
  EXPECT_EQ(a.steps, 10);
  EXPECT_EQ(engine.cycles(), 100u);
}

TEST_F(Schedule, ThreeHertzUnderHundredHertzRunsThreeTimesASecond) {
  Probe& a = add("A", 3);
  engine.activate(a);
  run_seconds(1.0);
  EXPECT_EQ(a.steps, 3);
  run_seconds(2.0);
  EXPECT_EQ(a.steps, 9);  // the phase is kept: no drift over several seconds
  EXPECT_EQ(a.stats().late, 0u);
}

TEST_F(Schedule, ChildrenRunWhileTheParentIsNotDue) {
  Probe& parent = add("Parent", 1);
  Probe& child = add("Child", 50);
  parent.start_hook = [&](Probe& self, const Context&) { self.activate(child); };
  engine.activate(parent);
  run_seconds(1.0);
  EXPECT_EQ(parent.steps, 1);
  EXPECT_EQ(child.steps, 50);
}

TEST_F(Schedule, ProvidersRunBeforeTheirReaderAndModulatedAfter) {
  Probe& reader = add("FaceBall", 100);
  Probe& provider = add("Perception", 100);
  Probe& modulated = add("Head", 100);
  reader.start_hook = [&](Probe& self, const Context&) {
    self.activate(modulated, Role::Modulated);  // activation order must not matter
    self.activate(provider, Role::Provider);
  };
  engine.activate(reader);
  journal.lines.clear();
  engine.cycle();
  EXPECT_EQ(journal.lines, (std::vector<std::string>{"Perception:step", "FaceBall:step", "Head:step"}));
}

TEST_F(Schedule, ReaderSeesTheProviderValueOfTheSameCycle) {
  Probe& reader = add("Reader", 100);
  Probe& provider = add("Provider", 100);
  reader.start_hook = [&](Probe& self, const Context&) { self.activate(provider, Role::Provider); };
  double seen = -1;
  provider.body = [&](Probe& self, const Context& ctx) { self.out.set(ctx.t()); };
  reader.body = [&](Probe&, const Context&) { seen = provider.out; };
  engine.activate(reader);
  clock.set(seconds_to_nanos(2.5));
  engine.cycle();
  EXPECT_DOUBLE_EQ(seen, 2.5);
}

TEST_F(Schedule, SharedChildStepsOnceAfterBothModulatorsAndTheLaterWriteWins) {
  // Documented rule: a child modulated by several holders steps once per cycle, after all of
  // them; each write replaces the previous one, so the holder later in the step order wins.
  Probe& root = add("Root", 100);
  Probe& b = add("B", 100);
  Probe& e = add("E", 100);
  Probe& d = add("D", 100);
  root.start_hook = [&](Probe& self, const Context&) {
    self.activate(b, Role::Provider);
    self.activate(e, Role::Provider);
  };
  b.start_hook = [&](Probe& self, const Context&) { self.activate(d); };
  e.start_hook = [&](Probe& self, const Context&) { self.activate(d); };
  b.body = [&](Probe&, const Context&) { d.in.set(0.25); };
  e.body = [&](Probe&, const Context&) { d.in.set(-0.5); };
  double d_saw = 0;
  d.body = [&](Probe& self, const Context&) { d_saw = self.in; };
  engine.activate(root);
  journal.lines.clear();
  engine.cycle();
  EXPECT_EQ(journal.lines, (std::vector<std::string>{"B:step", "E:step", "D:step", "Root:step"}));
  EXPECT_DOUBLE_EQ(d_saw, -0.5);
  EXPECT_EQ(d.steps, 1);
}

TEST_F(Schedule, ComponentStartedDuringACycleStepsInThatCycle) {
  Probe& a = add("A", 100);
  Probe& b = add("B", 100);
  a.body = [&](Probe& self, const Context&) { self.activate(b); };
  engine.activate(a);
  engine.cycle();
  EXPECT_EQ(b.steps, 1);
  clock.advance(engine.base_period());
  engine.cycle();
  EXPECT_EQ(a.steps, 2);
  EXPECT_EQ(b.steps, 2);
}

TEST_F(Schedule, ComponentStoppedDuringACycleDoesNotStep) {
  Probe& a = add("A", 100);
  Probe& b = add("B", 100);
  a.start_hook = [&](Probe& self, const Context&) { self.activate(b); };
  a.body = [&](Probe& self, const Context&) { self.release(b); };
  engine.activate(a);
  engine.cycle();
  EXPECT_EQ(b.steps, 0);
}

TEST_F(Schedule, RateOverrideAndRestore) {
  Probe& a = add("A", 10);
  engine.activate(a);
  engine.set_rate(a, 25);
  run_seconds(1.0);
  EXPECT_EQ(a.steps, 25);
  engine.set_rate(a, 0);
  EXPECT_DOUBLE_EQ(a.rate_hz(), 10);
}

TEST_F(Schedule, EffectiveRateIsMeasuredOnTheScheduleClock) {
  Probe& a = add("A", 20);
  engine.activate(a);
  run_seconds(2.0);
  EXPECT_NEAR(a.stats().effective_hz(), 20.0, 1e-9);
}

TEST_F(Schedule, AThrowingBodyIsCountedAndDoesNotStopTheCycle) {
  Probe& a = add("A", 100);
  Probe& b = add("B", 100);
  a.body = [](Probe&, const Context&) { throw std::runtime_error("boom"); };
  engine.activate(a);
  engine.activate(b);
  std::string what;
  engine.on_error([&](const Component& c, const char* w) { what = c.name() + ": " + w; });
  engine.cycle();
  EXPECT_EQ(what, "A: boom");
  EXPECT_EQ(a.stats().errors, 1u);
  EXPECT_EQ(b.steps, 1);
  EXPECT_TRUE(a.active());
}

// Overruns: the cost clock is injected so a test can make a body "take" as long as it likes.
Nanos fake_cost = 0;
Nanos fake_cost_clock() { return fake_cost; }

TEST(Overrun, SlowBodiesAreCountedNeverSkipped) {
  SimClock clock;
  Engine engine(clock, EngineOptions{100.0, true, &fake_cost_clock});
  auto& slow = static_cast<Probe&>(engine.add(std::make_unique<Probe>("Slow", 50)));  // 20 ms budget
  auto& next = static_cast<Probe&>(engine.add(std::make_unique<Probe>("Next", 100)));
  slow.body = [](Probe&, const Context&) { fake_cost += 30'000'000; };  // 30 ms
  next.body = [](Probe&, const Context&) { fake_cost += 1'000'000; };
  engine.activate(slow);
  engine.activate(next);
  for (int i = 0; i < 10; ++i) {
    engine.cycle();
    clock.advance(engine.base_period());
  }
  EXPECT_EQ(slow.steps, 5);
  EXPECT_EQ(slow.stats().overruns, 5u);
  EXPECT_EQ(next.steps, 10);  // graceful degradation: the next one still runs
  EXPECT_EQ(next.stats().overruns, 0u);
  EXPECT_EQ(slow.stats().max, 30'000'000);
  EXPECT_EQ(engine.cycle_overruns(), 5u);
}

TEST(Overrun, AComponentFallingAWholePeriodBehindRunsOnceNotInABurst) {
  SimClock clock;
  Engine engine(clock, EngineOptions{100.0});
  auto& a = static_cast<Probe&>(engine.add(std::make_unique<Probe>("A", 10)));
  engine.activate(a);
  engine.cycle();
  clock.advance(seconds_to_nanos(0.35));  // the loop stalled for 3.5 periods
  engine.cycle();
  engine.cycle();
  EXPECT_EQ(a.steps, 2);
  EXPECT_EQ(a.stats().late, 1u);
}

}  // namespace
}  // namespace activa
