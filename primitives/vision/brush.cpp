#include "primitives/vision/brush.hpp"

#include <algorithm>
#include <cstdlib>

namespace activa::perception {

std::vector<Pixel> brush_pixels(const YuyvView& f, const Brush& b) { return stroke_pixels(f, b, {}); }

std::vector<Pixel> stroke_pixels(const YuyvView& f, const Brush& b, const std::vector<Pixel>& drag) {
  std::vector<Pixel> out;
  if (!f.data || f.width <= 0 || f.height <= 0 || b.x < 0 || b.y < 0 || b.x >= f.width || b.y >= f.height) return out;
  const int r = std::clamp(b.radius, 0, kMaxBrushRadius);
  // Visited marks double as "already taken", so a pixel is never counted twice.
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(f.width) * f.height, 0);
  const auto at = [&](int x, int y) -> std::uint8_t& { return seen[static_cast<std::size_t>(y) * f.width + x]; };
  long sum[3] = {0, 0, 0};
  const auto disc = [&](int cx, int cy) {
    for (int y = std::max(0, cy - r); y <= std::min(f.height - 1, cy + r); ++y) {
      for (int x = std::max(0, cx - r); x <= std::min(f.width - 1, cx + r); ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > r * r || at(x, y)) continue;
        at(x, y) = 1;
        out.push_back({x, y});
        const Yuv c = f.at(x, y);
        sum[0] += c.y, sum[1] += c.u, sum[2] += c.v;
      }
    }
  };
  disc(b.x, b.y);
  Pixel from{b.x, b.y};
  for (std::size_t k = 0; k < drag.size() && k < kMaxDragPoints; ++k) {
    const Pixel to = drag[k];
    if (to.x < 0 || to.y < 0 || to.x >= f.width || to.y >= f.height) break;
    // Discs at most half a radius (and at least a pixel) apart cover the segment.
    const int steps = std::max(std::abs(to.x - from.x), std::abs(to.y - from.y)) / std::max(1, r / 2);
    for (int i = 1; i <= steps; ++i)
      disc(from.x + (to.x - from.x) * i / steps, from.y + (to.y - from.y) * i / steps);
    disc(to.x, to.y);
    from = to;
  }
  const int grow = std::clamp(b.grow, 0, kMaxBrushGrow);
  if (grow == 0) return out;
  // Compared with the mean of what the brush swept, not with the neighbour reached from: a chain
  // of small steps would otherwise walk from the ball into the carpet across its blurred rim.
  const long n = static_cast<long>(out.size());
  const int mean[3] = {static_cast<int>(sum[0] / n), static_cast<int>(sum[1] / n), static_cast<int>(sum[2] / n)};
  const auto near = [&](int x, int y) {
    const Yuv c = f.at(x, y);
    return std::abs(c.y - mean[0]) <= grow && std::abs(c.u - mean[1]) <= grow && std::abs(c.v - mean[2]) <= grow;
  };
  for (std::size_t i = 0; i < out.size(); ++i) {  // breadth first; `out` is the queue
    const Pixel p = out[i];
    const Pixel next[4] = {{p.x + 1, p.y}, {p.x - 1, p.y}, {p.x, p.y + 1}, {p.x, p.y - 1}};
    for (const Pixel q : next) {
      if (q.x < 0 || q.y < 0 || q.x >= f.width || q.y >= f.height || at(q.x, q.y)) continue;
      at(q.x, q.y) = 1;
      if (near(q.x, q.y)) out.push_back(q);
    }
  }
  return out;
}

}  // namespace activa::perception
