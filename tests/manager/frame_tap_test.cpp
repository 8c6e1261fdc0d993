// The camera view's frame tap, against the simulator's camera without a server: what the loop
// copies, and when the perception overlay comes with it.
#include <gtest/gtest.h>

#include "platform/sim/sim_params.hpp"
#include "platform/sim/simulator.hpp"
#include "primitives/vision/vision.hpp"
#include "tools/manager/frame_tap.hpp"

namespace activa::manager {
namespace {

struct Tapped {
  std::unique_ptr<platform::sim::Simulator> sim;
  FrameTap tap;
  perception::Vision vision;  // an empty table: the overlay is drawn, it just finds nothing

  Tapped() {
    auto setup = platform::load_default_sim_setup();
    EXPECT_TRUE(setup.ok()) << setup.message();
    sim = std::make_unique<platform::sim::Simulator>(*setup.value, 1);
    tap.want();
  }
  const platform::Frame& next_frame() {
    const std::uint64_t seq = frame() ? frame()->seq : 0;
    while (!frame() || frame()->seq == seq) sim->step(0.001);
    return *frame();
  }
  const platform::Frame* frame() { return sim->robot().latest_frame(); }
  FrameTap::Info info() {
    const auto cams = tap.cameras();
    EXPECT_EQ(cams.size(), 1u);
    return cams.empty() ? FrameTap::Info{} : cams.front();
  }
};

TEST(FrameTap, AFrameCopiedBeforePerceptionSawItGetsItsOverlayWhenPerceptionDoes) {
  // Perception runs at its own rate, so it may process a frame a cycle after the loop's
  // capture() copied it bare; the overlay of that frame must still reach the camera view.
  Tapped t;
  const platform::Frame& f = t.next_frame();
  t.tap.capture(t.sim->robot());
  EXPECT_EQ(t.info().seq, f.seq);
  EXPECT_FALSE(t.info().overlay);
  t.tap.observer().on_frame(f, t.vision);
  EXPECT_EQ(t.info().seq, f.seq);
  EXPECT_TRUE(t.info().overlay);
  // And a later bare capture of the same frame does not take the overlay away again.
  t.tap.capture(t.sim->robot());
  EXPECT_TRUE(t.info().overlay);
}

TEST(FrameTap, ANewFrameReplacesTheOldOne) {
  Tapped t;
  const std::uint64_t first = t.next_frame().seq;
  t.tap.observer().on_frame(*t.frame(), t.vision);
  const platform::Frame& second = t.next_frame();
  ASSERT_GT(second.seq, first);
  t.tap.capture(t.sim->robot());
  EXPECT_EQ(t.info().seq, second.seq);
  EXPECT_FALSE(t.info().overlay);
}

}  // namespace
}  // namespace activa::manager
