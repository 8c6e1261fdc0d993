#include "platform/movement_steps.hpp"

#include <algorithm>
#include <cmath>

namespace activa::platform {
namespace {
// Times come from text with at most a few decimals: within a microsecond they are one step.
constexpr double kSame = 1e-6;

bool same(double a, double b) { return std::abs(a - b) < kSame; }
}  // namespace

std::vector<double> step_times(const JointSequence& seq) {
  std::vector<double> t;
  for (const auto& track : seq.times) t.insert(t.end(), track.begin(), track.end());
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end(), same), t.end());
  return t;
}

namespace {
// The keyframes of each joint that `keep(time)` accepts, with times shifted by `shift`.
template <class Keep>
JointSequence filtered(const JointSequence& seq, Keep keep, double shift) {
  JointSequence out;
  out.name = seq.name;
  for (std::size_t j = 0; j < seq.joints.size() && j < seq.angles.size() && j < seq.times.size(); ++j) {
    std::vector<double> a, t;
    for (std::size_t k = 0; k < seq.times[j].size() && k < seq.angles[j].size(); ++k)
      if (keep(seq.times[j][k])) {
        a.push_back(seq.angles[j][k]);
        t.push_back(seq.times[j][k] - shift);
      }
    if (a.empty()) continue;
    out.joints.push_back(seq.joints[j]);
    out.angles.push_back(std::move(a));
    out.times.push_back(std::move(t));
  }
  return out;
}
}  // namespace

JointSequence until_step(const JointSequence& seq, std::size_t k) {
  const auto t = step_times(seq);
  if (t.empty()) return filtered(seq, [](double) { return false; }, 0);
  const double end = t[std::min(k, t.size() - 1)];
  return filtered(seq, [end](double x) { return x < end + kSame; }, 0);
}

JointSequence only_step(const JointSequence& seq, std::size_t k) {
  const auto t = step_times(seq);
  if (t.empty()) return filtered(seq, [](double) { return false; }, 0);
  k = std::min(k, t.size() - 1);
  const double at = t[k], start = k == 0 ? 0.0 : t[k - 1];
  return filtered(seq, [at](double x) { return same(x, at); }, start);
}

}  // namespace activa::platform
