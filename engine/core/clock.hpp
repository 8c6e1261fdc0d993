// Clocks are injected: a robot runs on the wall clock, the simulator and the tests on a
// simulated clock, so schedules are exact and tests take no real time.
#pragma once

#include <cstdint>

namespace activa {

using Nanos = std::int64_t;

constexpr Nanos seconds_to_nanos(double s) { return static_cast<Nanos>(s * 1e9 + (s >= 0 ? 0.5 : -0.5)); }
constexpr double nanos_to_seconds(Nanos n) { return static_cast<double>(n) * 1e-9; }

// The schedule clock: when components are due.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual Nanos now() const = 0;
};

class SimClock final : public Clock {
 public:
  explicit SimClock(Nanos start = 0) : t_(start) {}
  Nanos now() const override { return t_; }
  void advance(Nanos dt) { t_ += dt; }
  void set(Nanos t) { t_ = t; }

 private:
  Nanos t_;
};

class WallClock final : public Clock {
 public:
  Nanos now() const override;
};

// The cost clock: how long a step body took (the CPU statistics). Separate from the schedule
// clock because simulated time does not move while a component computes. A plain function
// pointer keeps the per-step cost of timing to one indirect call.
using CostClock = Nanos (*)();
Nanos monotonic_nanos();
// The default cost clock: the CPU's invariant time-stamp counter scaled to nanoseconds,
// about 10 ns a reading here against 26 ns for steady_clock (falls back to it off x86-64).
Nanos tsc_nanos();

}  // namespace activa
