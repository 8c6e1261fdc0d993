#include "platform/sim/getup.hpp"

#include <algorithm>
#include <cmath>

namespace activa::platform::sim {

GetUpSides getup_sides(const JointSequence& seq, const RobotConfig& cfg) {
  auto find = [&](const char* name) -> const std::vector<double>* {
    for (std::size_t j = 0; j < seq.joints.size(); ++j)
      if (seq.joints[j] == name && j < seq.angles.size() && !seq.angles[j].empty()) return &seq.angles[j];
    return nullptr;
  };
  for (const char* leg : {"LHipPitch", "LKneePitch", "LAnklePitch", "RHipPitch", "RKneePitch", "RAnklePitch"}) {
    const auto* a = find(leg);
    const auto it = cfg.standing.find(leg);
    const double stand = it == cfg.standing.end() ? 0.0 : it->second;
    if (!a || std::abs(a->back() - stand) > cfg.fall.posture_tolerance) return {};
  }
  const auto* l = find("LShoulderPitch");
  const auto* r = find("RShoulderPitch");
  if (!l || !r) return {};
  GetUpSides s;
  s.front = *std::min_element(l->begin(), l->end()) <= cfg.fall.front_push_max &&
            *std::min_element(r->begin(), r->end()) <= cfg.fall.front_push_max;
  s.back = *std::max_element(l->begin(), l->end()) >= cfg.fall.back_push_min &&
           *std::max_element(r->begin(), r->end()) >= cfg.fall.back_push_min;
  return s;
}

}  // namespace activa::platform::sim
