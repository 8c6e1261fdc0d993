// The figures a run reports: the engine's CPU per camera cycle, each component's statistics, and
// the spread (median, p99, max) the summaries print.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/clock.hpp"
#include "engine/core/component.hpp"
#include "engine/core/introspection.hpp"

namespace activa::platform {
struct Frame;
}

namespace activa::tools {

// Engine CPU per camera cycle: the cost of the engine cycles from one new camera frame to the
// next (perception runs once a frame, the rest of the tree at the engine's rate), which is what
// a 30 Hz budget is about.
class CameraCycleCost {
 public:
  // After each engine cycle: its CPU and the robot's latest frame (null before the first).
  void add(Nanos cycle_cpu, const platform::Frame* latest);
  // One entry per completed camera cycle, in microseconds.
  const std::vector<double>& per_frame_us() const { return costs_; }

 private:
  std::uint64_t seq_ = 0;
  double open_us_ = 0;  // the camera cycle in progress
  std::vector<double> costs_;
};

struct ComponentStats {
  std::string name;
  StepStats stats;
};
// Every component's statistics, in the snapshot's order, with the names copied out of it.
std::vector<ComponentStats> component_stats(const Snapshot& s);

struct Spread {
  double median = 0, p99 = 0, max = 0;
  std::size_t n = 0;
};
// Of an unsorted sample; all zero when it is empty.
Spread spread_of(std::vector<double> sample);

}  // namespace activa::tools
