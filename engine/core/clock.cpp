#include "engine/core/clock.hpp"

#include <chrono>
#if defined(__x86_64__)
#include <x86intrin.h>
#endif

namespace activa {

Nanos monotonic_nanos() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Nanos WallClock::now() const { return monotonic_nanos(); }

#if defined(__x86_64__)
namespace {
// Calibrated once at start-up against steady_clock over 2 ms, which bounds the scale error to
// well under a percent: enough for CPU statistics, which are all this clock is used for.
struct TscScale {
  double ns_per_tick;
  unsigned long long tick0;
  Nanos ns0;
  TscScale() {
    const Nanos start = monotonic_nanos();
    const unsigned long long t0 = __rdtsc();
    Nanos now = start;
    while (now - start < 2'000'000) now = monotonic_nanos();
    const unsigned long long t1 = __rdtsc();
    ns_per_tick = t1 > t0 ? static_cast<double>(now - start) / static_cast<double>(t1 - t0) : 1.0;
    tick0 = t1;
    ns0 = now;
  }
};
const TscScale tsc_scale;
}  // namespace

Nanos tsc_nanos() {
  return tsc_scale.ns0 + static_cast<Nanos>(static_cast<double>(__rdtsc() - tsc_scale.tick0) * tsc_scale.ns_per_tick);
}
#else
Nanos tsc_nanos() { return monotonic_nanos(); }
#endif

}  // namespace activa
