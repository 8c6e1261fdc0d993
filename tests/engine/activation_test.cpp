// Activation is reference counted; releasing cascades; start/stop run once per activation.
#include <gtest/gtest.h>

#include "engine/core/engine.hpp"
#include "tests/support/probe.hpp"

namespace activa {
namespace {

using test::Probe;

struct Tree : ::testing::Test {
  SimClock clock;
  Engine engine{clock};
  Probe& add(const char* name, double hz = 100) {
    return static_cast<Probe&>(engine.add(std::make_unique<Probe>(name, hz)));
  }
};

TEST_F(Tree, RootActivationStartsOnceAndReleaseStops) {
  Probe& a = add("A");
  engine.activate(a);
  engine.activate(a);  // holding twice by the same holder is one hold
  EXPECT_TRUE(a.active());
  EXPECT_EQ(a.holder_count(), 1);
  EXPECT_EQ(a.starts, 1);
  engine.release(a);
  EXPECT_FALSE(a.active());
  EXPECT_EQ(a.stops, 1);
  engine.release(a);  // releasing what is not held does nothing
  EXPECT_EQ(a.stops, 1);
}

TEST_F(Tree, ReleasingAParentCascadesDown) {
  Probe& a = add("A");
  Probe& b = add("B");
  Probe& c = add("C");
  a.start_hook = [&](Probe& self, const Context&) { self.activate(b); };
  b.start_hook = [&](Probe& self, const Context&) { self.activate(c); };
  engine.activate(a);
  EXPECT_TRUE(b.active());
  EXPECT_TRUE(c.active());
  engine.release(a);
  EXPECT_FALSE(b.active());
  EXPECT_FALSE(c.active());
  EXPECT_EQ(c.starts, 1);
  EXPECT_EQ(c.stops, 1);
}

TEST_F(Tree, SharedChildStaysActiveUntilBothHoldersRelease) {  // paper Fig. 11
  Probe& a = add("A");
  Probe& b = add("B");
  Probe& e = add("E");
  Probe& d = add("D");
  a.start_hook = [&](Probe& self, const Context&) {
    self.activate(b);
    self.activate(e);
  };
  b.start_hook = [&](Probe& self, const Context&) { self.activate(d); };
  e.start_hook = [&](Probe& self, const Context&) { self.activate(d); };
  engine.activate(a);
  EXPECT_EQ(d.holder_count(), 2);
  EXPECT_EQ(d.starts, 1);
  a.release(b);
  EXPECT_FALSE(b.active());
  EXPECT_TRUE(d.active());
  EXPECT_EQ(d.stops, 0);
  a.release(e);
  EXPECT_FALSE(d.active());
  EXPECT_EQ(d.starts, 1);
  EXPECT_EQ(d.stops, 1);
}

TEST_F(Tree, ReactivationRunsStartAgain) {
  Probe& a = add("A");
  for (int i = 0; i < 3; ++i) {
    engine.activate(a);
    engine.release(a);
  }
  EXPECT_EQ(a.starts, 3);
  EXPECT_EQ(a.stops, 3);
  EXPECT_EQ(a.stats().activations, 3u);
}

TEST_F(Tree, AnInactiveComponentCannotHold) {
  Probe& a = add("A");
  Probe& b = add("B");
  a.activate(b);
  EXPECT_FALSE(b.active());
}

TEST_F(Tree, ChildrenReleasedAfterOnStopRan) {
  test::Journal j;
  auto& a = static_cast<Probe&>(engine.add(std::make_unique<Probe>("A", 100, &j)));
  auto& b = static_cast<Probe&>(engine.add(std::make_unique<Probe>("B", 100, &j)));
  a.start_hook = [&](Probe& self, const Context&) { self.activate(b); };
  engine.activate(a);
  j.lines.clear();
  engine.release(a);
  EXPECT_EQ(j.lines, (std::vector<std::string>{"A:stop", "B:stop"}));
}

TEST_F(Tree, ActivationObserversSeeHolderAndChild) {
  Probe& a = add("A");
  Probe& b = add("B");
  a.start_hook = [&](Probe& self, const Context&) { self.activate(b); };
  std::vector<std::string> seen;
  engine.on_activation([&](const Component* holder, const Component& c, bool on) {
    seen.push_back((holder ? holder->name() : std::string("root")) + (on ? "+" : "-") + c.name());
  });
  engine.activate(a);
  engine.release(a);
  EXPECT_EQ(seen, (std::vector<std::string>{"A+B", "root+A", "A-B", "root-A"}));
}

TEST_F(Tree, UnknownDeclaredChildIsReportedAtWiring) {
  struct Needy : Component {
    Needy() : Component("Needy", 10) {}
    Child<> missing = child("NoSuchThing");
    void step(const Context&) override {}
  };
  engine.add(std::make_unique<Needy>());
  EXPECT_THROW(engine.cycle(), std::logic_error);
}

}  // namespace
}  // namespace activa
