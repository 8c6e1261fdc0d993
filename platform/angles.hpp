// Degrees and radians: files and outputs for people use degrees, everything inside radians.
#pragma once

#include <numbers>

namespace activa::platform {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

constexpr double radians(double degrees) { return degrees * kRadiansPerDegree; }
constexpr double degrees(double radians) { return radians * kDegreesPerRadian; }

}  // namespace activa::platform
