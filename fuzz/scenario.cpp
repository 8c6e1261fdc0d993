// Fuzz target: a scenario file parsed and, when it keeps the default configs, played for up to
// two simulated seconds of physics (events, pushes, other robots, the ball) without rendering.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input.hpp"
#include "platform/paths.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/simulator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace activa::platform;
  const auto s = parse_scenario(activa::fuzz::text_of(data, size), "fuzz.yaml");
  (void)activa::to_text(s.diagnostics);
  if (!s) return 0;
  // Config files named by the input are not this target's subject (they are files of their own).
  if (s.value->robot_config != default_robot_config_path() || s.value->field_config != default_field_config_path() ||
      s.value->sim_config != default_sim_params_path() || !s.value->camera_settings.empty())
    return 0;
  auto sim = sim::Simulator::from_scenario(*s.value);
  if (!sim) return 0;
  const double until = std::min(s.value->duration, 2.0);
  for (int i = 0; i < 200 && (*sim.value)->time() < until; ++i) (*sim.value)->step(0.01);
  return 0;
}
