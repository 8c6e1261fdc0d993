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

inline constexpr std::size_t kMaxDragPoints = 256;  // a drag of seconds, thinned by the page

// The pixels the brush takes, each once, in no particular order; empty if the centre is outside
// the frame. The disc is clipped to the frame; growing never leaves it.
std::vector<Pixel> brush_pixels(const YuyvView& frame, const Brush& brush);

// A drag: the brush from its centre through each point of `drag` in turn, the disc swept along
// every segment (so a fast pointer leaves no gaps), then grown as one region from the mean
// colour of all it swept. With no drag points, exactly brush_pixels(). Points outside the frame
// end the path there; at most kMaxDragPoints are followed.
std::vector<Pixel> stroke_pixels(const YuyvView& frame, const Brush& brush, const std::vector<Pixel>& drag);

}  // namespace activa::perception
