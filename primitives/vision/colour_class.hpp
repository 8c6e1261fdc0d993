// The colour classes of the colour-coded field (paper 5.1): what the lookup table maps a YUV
// value to. The numeric values index arrays, so None must stay 0 and Count last.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace activa::perception {

enum class ColourClass : std::uint8_t {
  None = 0,
  Orange = 1,  // ball
  Green = 2,   // carpet
  White = 3,   // lines
  Yellow = 4,  // yellow goal
  Blue = 5,    // sky-blue goal
  Count = 6,
};

inline constexpr int kColourClassCount = static_cast<int>(ColourClass::Count);

inline constexpr std::array<std::string_view, kColourClassCount> kColourClassNames = {
    "none", "orange", "green", "white", "yellow", "blue"};

constexpr std::string_view name(ColourClass c) {
  const auto i = static_cast<int>(c);
  return i >= 0 && i < kColourClassCount ? kColourClassNames[i] : std::string_view("?");
}

constexpr int index(ColourClass c) { return static_cast<int>(c); }

// Accepts the names above (and "ball", "carpet", "line", "sky-blue"/"skyblue" as aliases).
std::optional<ColourClass> parse_colour_class(std::string_view s);

// A set of classes as a bit mask (bit i = class i): which classes to segment into blobs.
using ClassMask = std::uint32_t;
constexpr ClassMask mask_of(ColourClass c) { return ClassMask{1} << index(c); }
inline constexpr ClassMask kAllClasses = (ClassMask{1} << kColourClassCount) - 2;  // all but None

}  // namespace activa::perception
