#include "primitives/vision/colour_samples.hpp"

namespace activa::perception {

void ColourSamples::add(const ColourSamples& other) {
  for (int c = 0; c < kColourClassCount; ++c)
    for (const auto& [cell, n] : other.cells_[c]) cells_[c][cell] += n;
}

bool ColourSamples::empty() const {
  for (const auto& m : cells_)
    if (!m.empty()) return false;
  return true;
}

long ColourSamples::pixels(ColourClass c) const {
  long n = 0;
  for (const auto& [cell, k] : cells_[index(c)]) n += k;
  return n;
}

void ColourSamples::write_to(ColourCalibration& cal) const {
  constexpr int half = (1 << ColourTable::kShift) / 2;
  for (int c = 0; c < kColourClassCount; ++c) {
    auto& out = cal.classes[c].samples;
    for (const auto& [cell, count] : cells_[c]) {
      const int y = (cell >> (2 * ColourTable::kBits)) & (ColourTable::kSide - 1);
      const int u = (cell >> ColourTable::kBits) & (ColourTable::kSide - 1);
      const int v = cell & (ColourTable::kSide - 1);
      out.push_back({{static_cast<std::uint8_t>((y << ColourTable::kShift) + half),
                      static_cast<std::uint8_t>((u << ColourTable::kShift) + half),
                      static_cast<std::uint8_t>((v << ColourTable::kShift) + half)},
                     count});
    }
  }
}

}  // namespace activa::perception
