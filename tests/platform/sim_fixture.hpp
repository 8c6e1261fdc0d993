// Shared set-up for the platform tests: the default configs, a simulator, movement files.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "platform/angles.hpp"
#include "platform/paths.hpp"
#include "platform/sim/sim_params.hpp"
#include "platform/movement_file.hpp"
#include "platform/sim/simulator.hpp"

namespace activa::platform::testing {

inline constexpr double kDeg = kRadiansPerDegree;  // shorthand for the tests

inline SimSetup default_setup() {
  auto s = load_default_sim_setup();
  EXPECT_TRUE(s.ok()) << s.message();
  return *s.value;
}

// A simulator with the default configs, no image noise unless asked (exact pixel tests).
inline std::unique_ptr<sim::Simulator> make_sim(std::uint64_t seed = 1, bool noise = false) {
  SimSetup s = default_setup();
  if (!noise) s.sim.noise_sigma = 0.0;
  return std::make_unique<sim::Simulator>(s, seed);
}

inline JointSequence motion(const std::string& name, const RobotConfig& cfg) {
  auto m = load_movement(motions_dir() + "/" + name, cfg.joints);
  EXPECT_TRUE(m.ok()) << m.message();
  return m.value.value_or(JointSequence{});
}

inline void run(sim::Simulator& sim, double seconds, double dt = 0.01) {
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) sim.step(dt);
}

}  // namespace activa::platform::testing
