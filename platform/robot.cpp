#include "platform/robot.hpp"

#include <algorithm>

namespace activa::platform {

double JointSequence::duration() const {
  double d = 0.0;
  for (const auto& t : times)
    if (!t.empty()) d = std::max(d, t.back());
  return d;
}

}  // namespace activa::platform
