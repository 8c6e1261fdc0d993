#include "tools/runner/run_statistics.hpp"

#include <algorithm>

#include "platform/robot.hpp"

namespace activa::tools {

void CameraCycleCost::add(Nanos cycle_cpu, const platform::Frame* latest) {
  open_us_ += static_cast<double>(cycle_cpu) / 1e3;
  if (!latest || latest->seq == seq_) return;
  if (seq_ != 0) costs_.push_back(open_us_);  // the cycles before the first frame are no camera cycle
  open_us_ = 0;
  seq_ = latest->seq;
}

std::vector<ComponentStats> component_stats(const Snapshot& s) {
  std::vector<ComponentStats> out;
  out.reserve(s.components.size());
  for (const auto& c : s.components) out.push_back({std::string(c.name), c.stats});
  return out;
}

Spread spread_of(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[v.size() * 99 / 100], v.back(), v.size()};
}

}  // namespace activa::tools
