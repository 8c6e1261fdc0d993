// Fuzz target: a movement file (the paper's format: name, joints, angles, times) parsed
// against the default robot's joint table; a parsed sequence is measured, classified as a
// get-up or not, formatted back and parsed again.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input.hpp"
#include "platform/movement_file.hpp"
#include "platform/paths.hpp"
#include "platform/robot_config.hpp"
#include "platform/sim/getup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace activa::platform;
  static const RobotConfig robot = [] {
    auto r = load_robot_config(default_robot_config_path());
    if (!r) __builtin_trap();
    return *r.value;
  }();
  const auto m = parse_movement(activa::fuzz::text_of(data, size), "fuzz.motion", robot.joints);
  (void)activa::to_text(m.diagnostics);
  if (!m.ok()) return 0;
  (void)m->duration();
  (void)sim::getup_sides(*m, robot);
  // What was read is written back in the same format, and reads again as the same movement.
  const auto again = parse_movement(format_movement(*m), "again.motion", robot.joints);
  if (!again.ok() || again->joints != m->joints || again->times != m->times) __builtin_trap();
  for (std::size_t j = 0; j < m->angles.size(); ++j) {
    if (again->angles[j].size() != m->angles[j].size()) __builtin_trap();
    for (std::size_t k = 0; k < m->angles[j].size(); ++k) {
      if (std::abs(again->angles[j][k] - m->angles[j][k]) > 1e-12) __builtin_trap();
    }
  }
  return 0;
}
