// Hard ball cases made from the nao-2009 *dev* frames (issue 18): the dev split only has big balls
// on open carpet, so the failure modes the eval split shows (small and far, in the goal, next to a
// robot's legs, cut by the border, partly hidden) are built here from dev pixels: a real dev ball,
// shrunk to the size a ball has at the target row, pasted into another dev frame with a blurred
// rim. Sizes follow the dev frames' own geometry (see kFrameHorizon): nothing comes from eval.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "platform/replay/frame_file.hpp"
#include "tests/support/nao2009_dataset.hpp"

namespace activa::test {

// Ball size against row in the dev frames with a whole goal, in preview pixels (rows): a ball's
// diameter is kBallPerRow * (row - horizon). kBallPerRow fits the dev balls (img008: 24 px at row
// 209.5, img010: 25 px at 224.9, img015: 24.5 px at 219.3) together with the 65 mm ball at the
// goal line, whose scale the 1.4 m between the posts gives (~5.6 px at ~4 m).
inline constexpr double kBallPerRow = 0.23;
struct FrameHorizon {
  const char* frame;
  double horizon;  // preview row where a ball would shrink to nothing
};
inline constexpr FrameHorizon kFrameHorizon[] = {{"bh2009_img008", 105}, {"bh2009_img010", 116}, {"bh2009_img015", 113}};

inline double ball_diameter_at(const std::string& frame, double row) {
  for (const auto& f : kFrameHorizon)
    if (frame == f.frame) return kBallPerRow * (row - f.horizon);
  return 0;
}

struct PreviewRect {
  double x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // preview pixels, inclusive
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct HardCase {
  std::string name;
  std::string kind;        // small, goal, legs, border
  std::string background;  // dev frame the ball is pasted into
  std::string source;      // dev frame whose ball is pasted
  double cx = 0, cy = 0;   // preview pixels (the label grid of labels-dev.tsv)
  double diameter = 0;     // preview pixels
  PreviewRect occluder;    // a white leg in front: its bright pixels stay in front of the ball
  // The share of the ball's height in view (cut by the border), as the eval script counts it.
  double in_view = 1.0;
};

// gtest names a case by its name, not its bytes.
inline void PrintTo(const HardCase& c, std::ostream* os) { *os << c.name; }

// The frame with the ball pasted in; x of the label in the 640-wide frame is 2 * cx + 0.5.
inline std::optional<platform::Frame> make_case(const HardCase& c) {
  auto bg = platform::read_frame_file(frame_path(c.background), 640, 240);
  auto src = platform::read_frame_file(frame_path(c.source), 640, 240);
  const auto labels = read_labels();
  const auto it = labels.find(c.source);
  if (!bg || !src || it == labels.end() || !it->second.visible) return std::nullopt;
  const BallLabel& sl = it->second;
  platform::Frame f = std::move(*bg.value);
  const auto& s = src.value->yuyv;
  const double sr = 0.5 * (sl.x1 - sl.x0 + 1), sx = 2 * sl.cx + 0.5, sy = sl.cy;  // source, 640 grid
  const double r = 0.5 * c.diameter, tx = 2 * c.cx + 0.5, ty = c.cy;
  const int W = f.width, H = f.height;
  auto src_at = [&](double x, double y, int ch) {  // ch 0: Y, 1: U, 2: V
    const int xi = std::clamp(static_cast<int>(std::lround(x)), 0, W - 1), yi = std::clamp(static_cast<int>(std::lround(y)), 0, H - 1);
    const std::size_t base = (static_cast<std::size_t>(yi) * W + (xi & ~1)) * 2;
    return ch == 0 ? s[base + ((xi & 1) ? 2 : 0)] : s[base + (ch == 1 ? 1 : 3)];
  };
  // Per 640-grid pixel: coverage and mean ball colour from 5x5 subsamples (the source ball is up
  // to 4x bigger: this is its area average). The colour inside 0.8 radius is used out to the rim,
  // because the source's own rim is already blended with its green background.
  const int bx0 = std::max(0, static_cast<int>(tx - 2 * r) - 4), bx1 = std::min(W - 1, static_cast<int>(tx + 2 * r) + 4);
  const int by0 = std::max(0, static_cast<int>(ty - r) - 2), by1 = std::min(H - 1, static_cast<int>(ty + r) + 2);
  const int bw = bx1 - bx0 + 1, bh = by1 - by0 + 1;
  std::vector<double> alpha(bw * bh, 0.0), col(3 * bw * bh, 0.0);
  constexpr int n = 5;
  for (int y = by0; y <= by1; ++y)
    for (int x = bx0; x <= bx1; ++x) {
      int in = 0;
      double acc[3] = {0, 0, 0};
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double xs = x - 0.5 + (i + 0.5) / n, ys = y - 0.5 + (j + 0.5) / n;
          const double dx = (xs - tx) / (2 * r), dy = (ys - ty) / r, rho = std::hypot(dx, dy);
          if (rho >= 1) continue;
          if (c.occluder.contains((xs - 0.5) / 2, ys) && f.yuyv[(static_cast<std::size_t>(y) * W + (x & ~1)) * 2 + ((x & 1) ? 2 : 0)] > 150)
            continue;  // the leg's white pixels stay in front
          const double k = rho > 0.8 ? 0.8 / rho : 1.0;
          for (int ch = 0; ch < 3; ++ch) acc[ch] += src_at(sx + dx * k * 2 * sr, sy + dy * k * sr, ch);
          ++in;
        }
      const int idx = (y - by0) * bw + (x - bx0);
      alpha[idx] = static_cast<double>(in) / (n * n);
      for (int ch = 0; ch < 3; ++ch) col[3 * idx + ch] = in ? acc[ch] / in : 0;
    }
  // Composite, then blur the patch [1 2 1] both ways: a camera's optics and JPEG smear a small
  // ball's rim over a pixel or two, the way the dev balls' rims are.
  std::vector<double> out(3 * bw * bh);
  for (int y = by0; y <= by1; ++y)
    for (int x = bx0; x <= bx1; ++x) {
      const int idx = (y - by0) * bw + (x - bx0);
      const std::size_t base = (static_cast<std::size_t>(y) * W + (x & ~1)) * 2;
      const double bgc[3] = {double(f.yuyv[base + ((x & 1) ? 2 : 0)]), double(f.yuyv[base + 1]), double(f.yuyv[base + 3])};
      for (int ch = 0; ch < 3; ++ch) out[3 * idx + ch] = (1 - alpha[idx]) * bgc[ch] + alpha[idx] * col[3 * idx + ch];
    }
  auto blurred = [&](int x, int y, int ch) {
    double sum = 0, wsum = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -2; dx <= 2; dx += 1) {
        const int xx = std::clamp(x + dx, bx0, bx1), yy = std::clamp(y + dy, by0, by1);
        const double w = (dy == 0 ? 2 : 1) * (dx == 0 ? 2 : (std::abs(dx) == 1 ? 1.5 : 0.5));
        sum += w * out[3 * ((yy - by0) * bw + (xx - bx0)) + ch], wsum += w;
      }
    return sum / wsum;
  };
  for (int y = by0 + 1; y < by1; ++y)
    for (int x = (bx0 + 2) & ~1; x + 1 < bx1 - 1; x += 2) {
      const std::size_t base = (static_cast<std::size_t>(y) * W + x) * 2;
      f.yuyv[base] = static_cast<std::uint8_t>(std::lround(std::clamp(blurred(x, y, 0), 0.0, 255.0)));
      f.yuyv[base + 2] = static_cast<std::uint8_t>(std::lround(std::clamp(blurred(x + 1, y, 0), 0.0, 255.0)));
      f.yuyv[base + 1] = static_cast<std::uint8_t>(std::lround(std::clamp(0.5 * (blurred(x, y, 1) + blurred(x + 1, y, 1)), 0.0, 255.0)));
      f.yuyv[base + 3] = static_cast<std::uint8_t>(std::lround(std::clamp(0.5 * (blurred(x, y, 2) + blurred(x + 1, y, 2)), 0.0, 255.0)));
    }
  return f;
}

// The cases, one list per failure mode; sizes from ball_diameter_at() at their row.
inline std::vector<HardCase> hard_cases() {
  std::vector<HardCase> v;
  auto add = [&v](std::string name, std::string kind, std::string bg, std::string src, double cx, double cy,
                  PreviewRect occ = {}) {
    HardCase c{std::move(name), std::move(kind), bg, std::move(src), cx, cy, ball_diameter_at(bg, cy), occ, 1.0};
    const double r = c.diameter / 2;
    const double top = std::max(0.0, c.cy - r), bottom = std::min(239.0, c.cy + r);
    const double left = std::max(0.0, c.cx - r), right = std::min(319.0, c.cx + r);
    c.in_view = std::min((bottom - top) / c.diameter, (right - left) / c.diameter);
    v.push_back(std::move(c));
  };
  // Small and far, on open carpet and on lines.
  add("far_008_138", "small", "bh2009_img008", "bh2009_img000", 262, 138);
  add("far_008_150", "small", "bh2009_img008", "bh2009_img019", 40, 150);
  add("far_008_165", "small", "bh2009_img008", "bh2009_img000", 210, 165);
  add("far_010_150", "small", "bh2009_img010", "bh2009_img019", 280, 150);
  add("far_010_172", "small", "bh2009_img010", "bh2009_img000", 120, 172);
  add("far_015_146", "small", "bh2009_img015", "bh2009_img017", 250, 146);
  add("far_015_185", "small", "bh2009_img015", "bh2009_img000", 200, 185);
  // In the goal mouth: at the goal line (net and white wall behind) and just in front of it.
  add("goal_008_line", "goal", "bh2009_img008", "bh2009_img000", 133, 129.5);
  add("goal_008_front", "goal", "bh2009_img008", "bh2009_img019", 208, 134);
  add("goal_010_line", "goal", "bh2009_img010", "bh2009_img017", 125, 139.5);
  add("goal_015_line", "goal", "bh2009_img015", "bh2009_img000", 196, 137);
  // Next to the goalie's feet, and half behind its leg.
  add("legs_008_left", "legs", "bh2009_img008", "bh2009_img000", 153, 129.5);
  add("legs_008_right", "legs", "bh2009_img008", "bh2009_img019", 193, 130);
  add("legs_008_behind", "legs", "bh2009_img008", "bh2009_img000", 178, 129, PreviewRect{170, 110, 182, 132});
  // Cut by the image border: bottom, left, right.
  add("border_008_bottom", "border", "bh2009_img008", "bh2009_img000", 250, 232);
  add("border_010_left", "border", "bh2009_img010", "bh2009_img019", 3, 200);
  add("border_015_right", "border", "bh2009_img015", "bh2009_img017", 315, 190);
  return v;
}

}  // namespace activa::test
