// The colour lookup table of paper 5.1.1: YUV quantised to 6 bits per channel (64^3 cells,
// 256 KiB, fits in L2) mapping straight to a colour class, so classifying a pixel is one load.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "primitives/vision/calibration.hpp"
#include "primitives/vision/colour_class.hpp"

namespace activa::perception {

// What a build claimed: per class the table cells it owns, and the cells it wanted but that
// another class also claimed (the calibration's overlaps, which `activa calibrate` reports).
struct ColourTableStats {
  std::array<int, kColourClassCount> cells{};
  std::array<int, kColourClassCount> contested{};
  int contested_total = 0;  // cells claimed by two classes or more
};

class ColourTable {
 public:
  static constexpr int kBits = 6;
  static constexpr int kShift = 8 - kBits;
  static constexpr int kSide = 1 << kBits;
  static constexpr int kCells = kSide * kSide * kSide;

  ColourTable();  // everything None

  // Rebuilds the table: boxes claim their cells outright; samples vote for their cell and every
  // cell within `radius` (a box neighbourhood, summed separably so a build stays in a few ms);
  // a cell goes to the class with the most votes. Reuses its buffers.
  ColourTableStats build(const ColourCalibration& cal);

  static constexpr int cell(std::uint8_t y, std::uint8_t u, std::uint8_t v) {
    return ((y >> kShift) << (2 * kBits)) | ((u >> kShift) << kBits) | (v >> kShift);
  }
  ColourClass classify(std::uint8_t y, std::uint8_t u, std::uint8_t v) const {
    return static_cast<ColourClass>(table_[cell(y, u, v)]);
  }
  const std::uint8_t* data() const { return table_.data(); }

 private:
  std::vector<std::uint8_t> table_;
  std::vector<std::uint32_t> score_;  // build scratch: [class][cell]
  std::vector<std::uint32_t> line_, best_;
  std::vector<std::uint8_t> claims_;
};

}  // namespace activa::perception
