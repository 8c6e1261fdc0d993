// Fuzz target: a movement file (the paper's format: name, joints, angles, times) parsed
// against the default robot's joint table; a parsed sequence is measured, classified as a
// get-up or not, formatted back and parsed again.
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
  // What was read is written back in the same format, and reads again.
  if (!parse_movement(format_movement(*m), "again.motion", robot.joints).ok()) __builtin_trap();
  return 0;
}
