#include "primitives/perception/detector.hpp"

#include <algorithm>

namespace activa::perception {
namespace {

Detection from_box(const ClassImage& img, ColourClass cls, int x0, int y0, int x1, int y1, double cx, double cy,
                   int pixels, double density) {
  Detection d;
  d.visible = true;
  d.cls = cls;
  d.x0 = x0, d.y0 = y0, d.x1 = x1, d.y1 = y1;
  d.cx = cx, d.cy = cy;
  d.x = normalise(cx, img.image_width);
  d.y = normalise(cy, img.image_height);
  d.pixels = pixels;
  d.density = density;
  return d;
}

Detection from_blob(const Blob& b, const ClassImage& img) {
  return from_box(img, b.cls, b.x0, b.y0, b.x1, b.y1, b.cx, b.cy, b.pixels, b.density);
}

// The bottom of the post in columns [c0, c1] of the goal's cell box: the lowest goal cell, and
// the mean x of the goal cells on that row.
PixelPoint post_bottom(const ClassImage& img, ColourClass cls, int c0, int c1, int r0, int r1) {
  for (int r = r1; r >= r0; --r) {
    int n = 0;
    double sx = 0;
    for (int c = c0; c <= c1; ++c)
      if (img.at(c, r) == cls) ++n, sx += c;
    if (n > 0) return {img.px(sx / n), static_cast<double>(r * img.step_y + img.step_y - 1)};
  }
  return {img.px((c0 + c1) * 0.5), static_cast<double>(r1 * img.step_y + img.step_y - 1)};
}

}  // namespace

BallVerdict judge_ball(const Blob& b, const ClassImage& img, const Horizon& hz, const DetectorParams& p) {
  if (b.pixels < p.ball_min_pixels) return BallVerdict::TooSmall;
  const double area = static_cast<double>(img.image_width) * img.image_height;
  if (b.pixels > p.ball_max_fill * area) return BallVerdict::TooBig;
  if (b.density < p.ball_min_density) return BallVerdict::TooSparse;
  // A ball cut by the image border shows a disc segment: up to about 2:1 when half is in view.
  const double max_aspect = b.touches_border(img) ? std::max(2.0 * p.ball_max_aspect, 2.5) : p.ball_max_aspect;
  if (b.aspect() > max_aspect) return BallVerdict::NotRound;
  if (!hz.valid || b.cy < hz.at(b.cx) - p.ball_horizon_margin) return BallVerdict::AboveHorizon;
  return BallVerdict::Ok;
}

bool judge_goal(const Blob& b, const Horizon& hz, const DetectorParams& p) {
  if (b.pixels < p.goal_min_pixels || b.height() < p.goal_min_height || b.density < p.goal_min_density) return false;
  if (!hz.valid) return true;  // no carpet in view (looking up at the goal): nothing to compare
  const double d = (hz.at(b.cx) - b.cy) / b.height();
  return d >= p.goal_horizon_min && d <= p.goal_horizon_max;
}

bool judge_any_ball(const Blob& b, const ClassImage& img, const Horizon& hz, const DetectorParams& p) {
  if (b.cls == ColourClass::Green || b.pixels < p.any_ball_min_pixels) return false;
  if (b.touches_border(img)) return false;  // a round shape can only be told when it is whole
  if (b.density < p.any_ball_min_density || b.density > p.any_ball_max_density) return false;
  if (b.aspect() > p.any_ball_max_aspect) return false;
  const double area = static_cast<double>(img.image_width) * img.image_height;
  if (b.pixels > p.ball_max_fill * area) return false;
  return hz.valid && b.cy >= hz.at(b.cx) - p.ball_horizon_margin;
}

Detection detect_ball(std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz, const DetectorParams& p) {
  const Blob* best = nullptr;
  for (const Blob& b : blobs) {
    if (b.cls != ColourClass::Orange || judge_ball(b, img, hz, p) != BallVerdict::Ok) continue;
    if (!best || b.pixels > best->pixels) best = &b;
  }
  return best ? from_blob(*best, img) : Detection{};
}

Detection detect_any_ball(std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz,
                          const DetectorParams& p) {
  const Blob* best = nullptr;
  for (const Blob& b : blobs) {
    if (!judge_any_ball(b, img, hz, p)) continue;
    // Prefer the roundest: density closest to a disc's pi/4, then the biggest.
    if (!best || b.pixels > best->pixels) best = &b;
  }
  return best ? from_blob(*best, img) : Detection{};
}

Detection detect_goal(ColourClass cls, std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz,
                      const DetectorParams& p) {
  const Blob* best = nullptr;
  for (const Blob& b : blobs) {
    if (b.cls != cls || !judge_goal(b, hz, p)) continue;
    if (!best || b.pixels > best->pixels) best = &b;
  }
  if (!best) return {};
  int cx0 = best->cx0, cx1 = best->cx1, cy0 = best->cy0, cy1 = best->cy1, cells = best->cells;
  double sx = best->cx * best->cells, sy = best->cy * best->cells;
  // Merge same-class blobs that overlap the goal's rows by half of the smaller height: the two
  // posts of a goal whose crossbar is out of view, or a post cut off by a robot.
  for (const Blob& b : blobs) {
    if (&b == best || b.cls != cls || b.pixels < p.goal_min_pixels / 4) continue;
    const int overlap = std::min(cy1, b.cy1) - std::max(cy0, b.cy0) + 1;
    const int smaller = std::min(cy1 - cy0, b.cy1 - b.cy0) + 1;
    if (overlap * 2 < smaller) continue;
    cx0 = std::min(cx0, b.cx0), cx1 = std::max(cx1, b.cx1), cy0 = std::min(cy0, b.cy0), cy1 = std::max(cy1, b.cy1);
    sx += b.cx * b.cells, sy += b.cy * b.cells, cells += b.cells;
  }
  const int sxp = img.step_x, syp = img.step_y;
  Detection d = from_box(img, cls, cx0 * sxp, cy0 * syp, cx1 * sxp + sxp - 1, cy1 * syp + syp - 1, sx / cells,
                         sy / cells, cells * sxp * syp,
                         static_cast<double>(cells) / ((cx1 - cx0 + 1) * (cy1 - cy0 + 1)));
  // Both posts are in view when the goal's box is clear of the side borders.
  const int wcells = cx1 - cx0 + 1;
  if (cx0 > 0 && cx1 < img.width - 1 && wcells >= 4) {
    const int band = std::max(1, static_cast<int>(p.goal_post_band * wcells + 0.5));
    d.left_post = post_bottom(img, cls, cx0, cx0 + band - 1, cy0, cy1);
    d.right_post = post_bottom(img, cls, cx1 - band + 1, cx1, cy0, cy1);
    d.posts_visible = true;
  }
  return d;
}

}  // namespace activa::perception
