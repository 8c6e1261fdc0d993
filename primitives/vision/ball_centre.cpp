#include "primitives/vision/ball_centre.hpp"

#include <algorithm>
#include <cmath>

namespace activa::perception {
namespace {

// Sums for the algebraic fit x^2 + y^2 + D x + E y + F = 0 (linear in D, E, F).
struct Sums {
  double n = 0, x = 0, y = 0, xx = 0, yy = 0, xy = 0, xz = 0, yz = 0, z = 0;
  void add(double px, double py) {
    const double pz = px * px + py * py;
    n += 1, x += px, y += py, xx += px * px, yy += py * py, xy += px * py, xz += px * pz, yz += py * pz, z += pz;
  }
};

}  // namespace

std::optional<CircleFit> fit_visible_arc(const Blob& b, const ClassImage& img, double pa, int border_x, int border_y) {
  // Outline points at cell edges, in pixel-centre coordinates with y scaled to x's unit (pa):
  // per row its leftmost and rightmost cell of the blob's class, per column its top and bottom.
  // Points are taken relative to the box centre, which keeps the sums well conditioned.
  const double ox = 0.5 * (b.x0 + b.x1), oy = 0.5 * (b.y0 + b.y1) * pa;
  const double sx = img.step_x, sy = img.step_y;
  Sums s;
  auto inside = [&img, &b](int x, int y) { return img.at(x, y) == b.cls; };
  for (int y = b.cy0; y <= b.cy1; ++y) {
    int l = b.cx0, r = b.cx1;
    while (l <= b.cx1 && !inside(l, y)) ++l;
    while (r >= l && !inside(r, y)) --r;
    if (l > r) continue;
    const double py = (y * sy + 0.5 * (sy - 1)) * pa - oy;
    if (l > border_x) s.add(l * sx - 0.5 - ox, py);
    if (r < img.width - 1 - border_x) s.add((r + 1) * sx - 0.5 - ox, py);
  }
  for (int x = b.cx0; x <= b.cx1; ++x) {
    int t = b.cy0, d = b.cy1;
    while (t <= b.cy1 && !inside(x, t)) ++t;
    while (d >= t && !inside(x, d)) --d;
    if (t > d) continue;
    const double px = x * sx + 0.5 * (sx - 1) - ox;
    if (t > border_y) s.add(px, (t * sy - 0.5) * pa - oy);
    if (d < img.height - 1 - border_y) s.add(px, ((d + 1) * sy - 0.5) * pa - oy);
  }
  if (s.n < 6) return std::nullopt;
  // Normal equations [xx xy x; xy yy y; x y n] [D E F]' = -[xz yz z]', by Cramer's rule.
  const double a[3][3] = {{s.xx, s.xy, s.x}, {s.xy, s.yy, s.y}, {s.x, s.y, s.n}};
  const double rhs[3] = {-s.xz, -s.yz, -s.z};
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(a);
  if (std::abs(det) < 1e-9) return std::nullopt;
  double sol[3];
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == k ? rhs[i] : a[i][j];
    sol[k] = det3(m) / det;
  }
  const double cx = -sol[0] / 2, cy = -sol[1] / 2, r2 = cx * cx + cy * cy - sol[2];
  if (!(r2 > 0)) return std::nullopt;
  CircleFit f;
  f.centre = {cx + ox, (cy + oy) / pa};
  f.radius = std::sqrt(r2) / pa;
  return f;
}

}  // namespace activa::perception
