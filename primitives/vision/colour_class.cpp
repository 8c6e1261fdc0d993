#include "primitives/vision/colour_class.hpp"

namespace activa::perception {

std::optional<ColourClass> parse_colour_class(std::string_view s) {
  for (int i = 0; i < kColourClassCount; ++i) {
    if (s == kColourClassNames[i]) return static_cast<ColourClass>(i);
  }
  if (s == "ball") return ColourClass::Orange;
  if (s == "carpet" || s == "field") return ColourClass::Green;
  if (s == "line" || s == "lines") return ColourClass::White;
  if (s == "sky-blue" || s == "skyblue" || s == "sky_blue") return ColourClass::Blue;
  return std::nullopt;
}

}  // namespace activa::perception
