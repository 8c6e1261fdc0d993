// The colour calibration brush (paper 6.2; as Kouretes KCC and UPennalizers' tools do it): a
// click or a drag on a frame takes the pixels under a disc, and optionally grows that region
// into the connected pixels of a similar colour, so one click on a ball takes all of it.
// Used by the Manager's calibration session and by `activa calibrate` (annotation regions
// `brush: [x, y, radius]`, `grow: T`), so both take exactly the same pixels.
#pragma once

#include <cstdint>
#include <vector>

#include "primitives/vision/image.hpp"

namespace activa::perception {

struct Brush {
  int x = 0, y = 0;  // centre, pixels of the frame's own grid
  int radius = 0;    // pixels; 0 takes the centre pixel alone
  int grow = 0;      // YUV units: with grow > 0, 4-connected pixels within this distance (per
                     // channel) of the disc's mean colour join, as far as they connect
};

inline constexpr int kMaxBrushRadius = 64;
inline constexpr int kMaxBrushGrow = 64;

struct Pixel {
  std::int32_t x, y;
};

// The pixels the brush takes, each once, in no particular order; empty if the centre is outside
// the frame. The disc is clipped to the frame; growing never leaves it.
std::vector<Pixel> brush_pixels(const YuyvView& frame, const Brush& brush);

}  // namespace activa::perception
