// Rates outside what int64 nanoseconds can schedule are refused (issue 10): 1e-12 Hz would be a
// period of 1e21 ns (overflow, undefined behaviour), which ran the component every cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/core/engine.hpp"
#include "tests/support/probe.hpp"

namespace activa {
namespace {

TEST(RateLimits, SetRateRefusesRatesOutOfRangeAndChangesNothing) {
  SimClock clock;
  test::Journal journal;
  Engine engine(clock, EngineOptions{100.0});
  Component& c = engine.add(std::make_unique<test::Probe>("P", 10.0, &journal));
  for (const double hz : {1e-12, 1e-4, 1e5, 1e300, std::nan("")}) {
    SCOPED_TRACE(hz);
    EXPECT_THROW(engine.set_rate(c, hz), std::invalid_argument);
    EXPECT_DOUBLE_EQ(c.rate_hz(), 10.0);
    EXPECT_EQ(c.period(), 100000000);
  }
  engine.set_rate(c, kMinRateHz);
  EXPECT_EQ(c.period(), 1000000000000);
  engine.set_rate(c, kMaxRateHz);
  EXPECT_EQ(c.period(), 100000);
  engine.set_rate(c, 0);  // back to its own rate
  EXPECT_DOUBLE_EQ(c.rate_hz(), 10.0);
}

TEST(RateLimits, AComponentCannotBeBuiltWithAnUnschedulableRate) {
  test::Journal journal;
  EXPECT_THROW(test::Probe("P", 1e-12, &journal), std::invalid_argument);
  EXPECT_THROW(test::Probe("P", std::nan(""), &journal), std::invalid_argument);
  EXPECT_NO_THROW(test::Probe("P", 0, &journal)) << "0: every cycle";
}

}  // namespace
}  // namespace activa
