// The flat camera (every camera_realism effect off) for closed-loop tests about something other
// than perception: the league's rules, the GameController link, the Manager. Perception under
// every effect is SimAccuracy's and the acceptance run's matter; in these tests the effects only
// slow the run (two to three times under ASan) and move outcomes that are not what they test.
#pragma once

#include "platform/sim/scenario.hpp"

namespace activa::test {

inline platform::Scenario flat_camera(platform::Scenario sc) {
  for (auto& effect : sc.camera_realism.on) effect = false;
  return sc;
}

}  // namespace activa::test
