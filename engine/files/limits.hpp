// The limits every user file is held to (behaviours, movements, scenarios, calibrations,
// annotations, robot/field/sim configs), enforced where the file is read (user_file.hpp and
// yaml_reader.hpp) with a located error. Listed with their errors in README.md, "Limits".
#pragma once

#include <cstddef>

namespace activa::limits {

// Bytes in one file. The largest shipped file (a generated calibration) is 68 KB.
inline constexpr std::size_t kMaxFileBytes = 1024 * 1024;

// Nodes (scalars, lists, mappings) in one YAML document: bounds the memory a parsed file takes.
// The largest shipped file has about 13,000.
inline constexpr std::size_t kMaxYamlNodes = 100'000;

// Lists and mappings inside each other. The behaviour format needs 7.
inline constexpr int kMaxYamlDepth = 32;

// YAML anchors (&a) and aliases (*a) are refused outright: no format needs them, and a few
// hundred bytes of nested aliases expand to gigabytes ("billion laughs").

}  // namespace activa::limits
