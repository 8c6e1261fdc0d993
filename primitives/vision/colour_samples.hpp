// Sample pixels of each colour class, counted per lookup-table cell: what a calibration is
// made of, whether the pixels come from annotated regions (`activa calibrate`) or from brush
// strokes in the Manager. Kept per cell, not per pixel, so a calibration file stays small and
// the same pixels always give the same file.
#pragma once

#include <array>
#include <cstdint>
#include <map>

#include "primitives/vision/calibration.hpp"
#include "primitives/vision/colour_class.hpp"
#include "primitives/vision/colour_table.hpp"

namespace activa::perception {

class ColourSamples {
 public:
  void add(ColourClass c, Yuv v, std::uint32_t count = 1) { cells_[index(c)][ColourTable::cell(v.y, v.u, v.v)] += count; }
  void add(const ColourSamples& other);
  bool empty() const;
  long pixels(ColourClass c) const;

  // Appends one sample per cell (the cell's centre value, weighted by its pixel count) to the
  // samples of each class of `cal`, in cell order.
  void write_to(ColourCalibration& cal) const;

 private:
  std::array<std::map<int, std::uint32_t>, kColourClassCount> cells_;
};

}  // namespace activa::perception
