#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/engine.hpp"
#include "engine/core/introspection.hpp"
#include "tests/support/probe.hpp"

namespace activa {
namespace {

using test::Probe;

TEST(Introspection, SnapshotHoldsTreeModulationsOutputsAndStats) {
  SimClock clock;
  Engine engine(clock);
  auto& a = static_cast<Probe&>(engine.add(std::make_unique<Probe>("A", 50)));
  auto& b = static_cast<Probe&>(engine.add(std::make_unique<Probe>("B", 100)));
  auto& idle = static_cast<Probe&>(engine.add(std::make_unique<Probe>("Idle", 100)));
  a.start_hook = [&](Probe& self, const Context&) { self.activate(b, Role::Provider); };
  a.body = [&](Probe& self, const Context&) { self.out.set(b.out + 1); };
  b.body = [&](Probe& self, const Context&) { self.out.set(0.5); };
  engine.activate(a);
  b.in.set(0.75);
  for (int i = 0; i < 4; ++i) {
    engine.cycle();
    clock.advance(engine.base_period());
  }
  Snapshot s;
  engine.snapshot(s);
  ASSERT_EQ(s.components.size(), 3u);
  EXPECT_EQ(s.cycle, 4u);
  ASSERT_EQ(s.root.size(), 1u);
  const auto& sa = s.components[static_cast<std::size_t>(s.root[0])];
  EXPECT_EQ(sa.name, "A");
  ASSERT_EQ(sa.children.size(), 1u);
  EXPECT_EQ(sa.children[0].role, Role::Provider);
  const auto& sb = s.components[static_cast<std::size_t>(sa.children[0].child)];
  EXPECT_EQ(sb.name, "B");
  EXPECT_EQ(sb.inputs[0].spec->name, "in");
  EXPECT_DOUBLE_EQ(sb.inputs[0].value, 0.75);
  EXPECT_DOUBLE_EQ(sb.outputs[0].value, 0.5);
  EXPECT_DOUBLE_EQ(sa.outputs[0].value, 1.5);
  EXPECT_EQ(sb.stats.runs, 4u);
  EXPECT_EQ(sa.stats.runs, 2u);  // 50 Hz under 100 Hz
  EXPECT_FALSE(s.components[2].active);
  (void)idle;

  const std::string text = to_text(s);
  EXPECT_NE(text.find("A @50Hz"), std::string::npos) << text;
  EXPECT_NE(text.find("  B @100Hz [in=0.75] -> {out=0.5}"), std::string::npos) << text;
  const std::string dot = to_dot(s);
  EXPECT_NE(dot.find("root -> c0"), std::string::npos) << dot;
  EXPECT_NE(dot.find("c0 -> c1 [style=dashed,label=reads]"), std::string::npos) << dot;
  EXPECT_EQ(dot.find("Idle"), std::string::npos) << dot;
}

TEST(Introspection, PortsAreCoercedToTheirDeclaredDomain) {
  SimClock clock;
  Engine engine(clock);
  auto& a = static_cast<Probe&>(engine.add(std::make_unique<Probe>("A", 50)));
  a.in.set(7.0);
  EXPECT_DOUBLE_EQ(a.in, 1.0);
  a.in.set(-3.0);
  EXPECT_DOUBLE_EQ(a.in, -1.0);
  a.set_input(a.input_index("in"), std::nan(""));
  EXPECT_DOUBLE_EQ(a.in, 0.0);  // NaN falls back to the default, never propagates
  EXPECT_EQ(a.input_index("nope"), -1);
}

}  // namespace
}  // namespace activa
