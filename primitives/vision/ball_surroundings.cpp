#include "primitives/vision/ball_surroundings.hpp"

#include <algorithm>
#include <cmath>

namespace activa::perception {

int rim_cells_x(const ClassImage& img, const DetectorParams& p) {
  // ball_rim is in physical pixels (rows of a 4:3 image): a 640x240 log's pixel is half as wide.
  const double pa = p.pixel_aspect_for(img.image_width, img.image_height);
  return std::max(0, static_cast<int>(std::lround(p.ball_rim * pa / img.step_x)));
}

int rim_cells_y(const ClassImage& img, const DetectorParams& p) {
  return std::max(0, static_cast<int>(std::lround(p.ball_rim / img.step_y)));
}

BallSurroundings surroundings_of(const Blob& b, const ClassImage& img, const DetectorParams& p) {
  BallSurroundings s;
  const int gx = rim_cells_x(img, p), gy = rim_cells_y(img, p);
  s.near_border = b.cx0 <= gx || b.cy0 <= gy || b.cx1 >= img.width - 1 - gx || b.cy1 >= img.height - 1 - gy;
  // Inner box: the blob's box grown by the rim; the ring is a quarter of the blob's size wide
  // (at least one cell) outside it.
  const int ix0 = b.cx0 - gx, ix1 = b.cx1 + gx, iy0 = b.cy0 - gy, iy1 = b.cy1 + gy;
  const int mx = std::max(1, (b.cx1 - b.cx0 + 1) / 4), my = std::max(1, (b.cy1 - b.cy0 + 1) / 4);
  const int x0 = std::max(0, ix0 - mx), x1 = std::min(img.width - 1, ix1 + mx);
  const int y0 = std::max(0, iy0 - my), y1 = std::min(img.height - 1, iy1 + my);
  int total = 0, unknown = 0;
  for (int y = y0; y <= y1; ++y) {
    const bool inside_rows = y >= iy0 && y <= iy1;
    for (int x = x0; x <= x1; ++x) {
      if (inside_rows && x >= ix0 && x <= ix1) {
        x = ix1;  // skip the box and its rim
        continue;
      }
      ++total;
      unknown += img.at(x, y) == ColourClass::None;
    }
  }
  s.unknown = total ? static_cast<double>(unknown) / total : 0.0;
  // The band under the blob, below the rim, across the blob's width and half its height deep
  // (at least two cells): a ball's own contact shadow right under it is dark and unclassified,
  // the carpet or the line it stands on lies beyond.
  const int bx0 = b.cx0, bx1 = b.cx1;
  const int by0 = iy1 + 1, by1 = std::min(img.height - 1, iy1 + std::max(2, (b.cy1 - b.cy0 + 1) / 2));
  int band = 0, ground = 0;
  for (int y = by0; y <= by1; ++y)
    for (int x = std::max(0, bx0); x <= std::min(img.width - 1, bx1); ++x) {
      const ColourClass c = img.at(x, y);
      ++band;
      ground += c == ColourClass::Green || c == ColourClass::White;
    }
  s.below_in_view = band > 0;
  s.ground_below = band ? static_cast<double>(ground) / band : 0.0;
  return s;
}

}  // namespace activa::perception
