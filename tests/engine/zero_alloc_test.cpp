// Steady-state cycles allocate nothing: proven with a counting global allocator.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "engine/core/engine.hpp"
#include "tests/support/probe.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// The replacement pair is malloc/free on both sides; GCC 12 with sanitizers still reports the
// inlined delete as mismatched.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace activa {
namespace {

using test::Probe;

TEST(ZeroAlloc, SteadyStateCyclesDoNotAllocate) {
  SimClock clock;
  Engine engine(clock);
  // A 12-component, 3-level tree at mixed rates, with a branch switched on and off every
  // cycle as an FSM changing state would.
  std::vector<Probe*> p;
  for (int i = 0; i < 12; ++i) {
    const double hz = i == 0 ? 10 : (i < 4 ? 30 : 100);
    p.push_back(&static_cast<Probe&>(engine.add(std::make_unique<Probe>(std::string(1, 'C').append(std::to_string(i)), hz))));
  }
  p[0]->start_hook = [&](Probe& self, const Context&) {
    for (int i = 1; i < 4; ++i) self.activate(*p[static_cast<std::size_t>(i)], Role::Provider);
  };
  for (int i = 1; i < 4; ++i)
    p[static_cast<std::size_t>(i)]->start_hook = [&, i](Probe& self, const Context&) {
      for (int k = 0; k < 2; ++k) self.activate(*p[static_cast<std::size_t>(4 + (i - 1) * 2 + k)]);
    };
  long toggles = 0;
  p[1]->body = [&](Probe& self, const Context&) {
    if (self.holds(*p[10])) self.release(*p[10]); else self.activate(*p[10]);
    ++toggles;
  };
  engine.activate(*p[0]);
  for (int i = 0; i < 10; ++i) {  // warm up: first cycles may size internal storage
    engine.cycle();
    clock.advance(engine.base_period());
  }
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 1000; ++i) {
    engine.cycle();
    clock.advance(engine.base_period());
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(toggles, 100);
  EXPECT_EQ(p[4]->steps, 1010);
}

TEST(ZeroAlloc, TheCounterSeesAllocations) {  // the proof above could not fail without this
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<int>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
}

}  // namespace
}  // namespace activa
