#include "primitives/vision/detector.hpp"

#include <algorithm>

#include "primitives/vision/ball_centre.hpp"
#include "primitives/vision/ball_size.hpp"
#include "primitives/vision/ball_surroundings.hpp"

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

// The bottom of the post in columns [c0, c1] of the goal's cell box [r0, r1]. Per column the
// lowest goal cell gives the bottom profile; the post's columns are those reaching down to
// within a quarter of the goal's height of the lowest (crossbar columns end far higher). Their
// mean column and mean bottom are the post's foot: its bottom edge is slanted when seen from
// above, so the single lowest cell would sit at one side of the post.
PixelPoint post_bottom(const ClassImage& img, ColourClass cls, int c0, int c1, int r0, int r1) {
  int lowest = -1;
  for (int c = c0; c <= c1; ++c)
    for (int r = r1; r > lowest && r >= r0; --r)
      if (img.at(c, r) == cls) {
        lowest = r;
        break;
      }
  if (lowest < 0) return {img.px((c0 + c1) * 0.5), static_cast<double>(r1 * img.step_y + img.step_y - 1)};
  const int tol = std::max(1, (r1 - r0 + 1) / 4);
  double sum_c = 0, sum_r = 0;
  int n = 0;
  for (int c = c0; c <= c1; ++c) {
    for (int r = lowest; r >= lowest - tol && r >= r0; --r) {
      if (img.at(c, r) != cls) continue;
      sum_c += c, sum_r += r, ++n;
      break;
    }
  }
  return {img.px(sum_c / n), (sum_r / n) * img.step_y + img.step_y - 1};
}

// A ball cut by the border: the centre from its visible arc (ball_centre.hpp) instead of the
// centre of mass of the part in view, when the fit agrees with the blob (radius at most its
// longer side, centre within a radius of the box).
void fit_cut_centre(const Blob& b, const ClassImage& img, const DetectorParams& p, Detection& d) {
  if (!surroundings_of(b, img, p).near_border) return;
  const double pa = p.pixel_aspect_for(img.image_width, img.image_height);
  const auto fit = fit_visible_arc(b, img, pa, rim_cells_x(img, p), rim_cells_y(img, p));
  if (!fit) return;
  const double longest = blob_diameter_rows(b, pa);
  if (fit->radius < 0.35 * longest || fit->radius > 0.75 * longest) return;
  d.cx = fit->centre.x, d.cy = fit->centre.y;
  d.x = normalise(d.cx, img.image_width);
  d.y = normalise(d.cy, img.image_height);
}

}  // namespace

BallVerdict judge_ball(const Blob& b, const ClassImage& img, const Horizon& hz, const DetectorParams& p) {
  if (b.pixels < p.ball_min_pixels) return BallVerdict::TooSmall;
  const double area = static_cast<double>(img.image_width) * img.image_height;
  if (b.pixels > p.ball_max_fill * area) return BallVerdict::TooBig;
  if (b.density < p.ball_min_density) return BallVerdict::TooSparse;
  const BallSurroundings around = surroundings_of(b, img, p);
  // A ball cut by the image border shows a disc segment: up to about 2:1 when half is in view.
  // Its blurred rim may leave the last cells before the border unclassified: near counts.
  const double pa = p.pixel_aspect_for(img.image_width, img.image_height);
  const double max_aspect = around.near_border ? std::max(2.0 * p.ball_max_aspect, 2.5) : p.ball_max_aspect;
  if (b.aspect(pa) > max_aspect) return BallVerdict::NotRound;
  // A ball stands on the carpet: its bottom reaches the carpet's top (a ball at the far border
  // has its centre a radius above it).
  if (!hz.valid || b.y1 < hz.at(b.cx) - p.ball_horizon_margin) return BallVerdict::AboveHorizon;
  if (blob_diameter_rows(b, pa) < min_ball_diameter(b.cy, hz.at(b.cx), p)) return BallVerdict::TooSmallForRow;
  if (around.unknown <= p.ball_max_unknown_around) return BallVerdict::Ok;
  const bool on_ground = around.below_in_view && around.ground_below >= p.ball_min_ground_below;
  if (on_ground && around.unknown <= p.ball_max_unknown_on_ground) return BallVerdict::Ok;
  return BallVerdict::AmidUnknown;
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
  if (b.aspect(p.pixel_aspect_for(img.image_width, img.image_height)) > p.any_ball_max_aspect) return false;
  const double area = static_cast<double>(img.image_width) * img.image_height;
  if (b.pixels > p.ball_max_fill * area) return false;
  return hz.valid && b.cy >= hz.at(b.cx) - p.ball_horizon_margin;
}

int detect_balls(std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz, const DetectorParams& p,
                 bool any_ball, std::span<Detection> out) {
  int n = 0;
  for (const Blob& b : blobs) {
    const bool ok = any_ball ? judge_any_ball(b, img, hz, p)
                             : b.cls == ColourClass::Orange && judge_ball(b, img, hz, p) == BallVerdict::Ok;
    if (!ok) continue;
    // Insertion into the fixed-size list, biggest first (a handful of entries: no allocation);
    // when full, the smallest drops out.
    const int cap = static_cast<int>(out.size());
    if (cap == 0 || (n == cap && out[n - 1].pixels >= b.pixels)) continue;
    int i = n < cap ? n++ : cap - 1;
    while (i > 0 && out[i - 1].pixels < b.pixels) {
      out[i] = out[i - 1];
      --i;
    }
    out[i] = from_blob(b, img);
    if (!any_ball) fit_cut_centre(b, img, p, out[i]);
  }
  return n;
}

void refine_post_feet(Detection& goal, const YuyvView& img, const ColourTable& table, int step_y) {
  if (!goal.visible || !goal.posts_visible || step_y <= 1) return;
  for (PixelPoint* foot : {&goal.left_post, &goal.right_post}) {
    const int x = static_cast<int>(foot->x + 0.5);
    const int y0 = std::max(0, static_cast<int>(foot->y) - step_y), y1 = std::min(img.height - 1, static_cast<int>(foot->y) + step_y);
    for (int y = y1; y >= y0; --y) {
      int hits = 0;
      for (int dx = -2; dx <= 2; ++dx) {
        const int xx = std::clamp(x + dx, 0, img.width - 1);
        const Yuv c = img.at(xx, y);
        hits += table.classify(c.y, c.u, c.v) == goal.cls;
      }
      if (hits >= 3) {
        foot->y = y;
        break;
      }
    }
  }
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
    // Only goal-like blobs of at least half the goal's height: a post, not a speck of the wall.
    if (&b == best || b.cls != cls || !judge_goal(b, hz, p) || 2 * (b.cy1 - b.cy0) < best->cy1 - best->cy0) continue;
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
  // Both posts are in view when the goal's box is clear of the side borders, the goal is wide
  // (1.4 m by 0.8 m: wider than high unless seen very obliquely) and open between its posts at
  // the bottom (one post alone, or a blob of wall, is not).
  const int wcells = cx1 - cx0 + 1, hcells = cy1 - cy0 + 1;
  const double pa = p.pixel_aspect_for(img.image_width, img.image_height);
  const double phys_aspect = static_cast<double>(wcells * sxp) / (hcells * syp * pa);
  if (cx0 > 0 && cx1 < img.width - 1 && wcells >= 4 && phys_aspect >= p.goal_posts_min_aspect) {
    int in_gap = 0, gap_cells = 0;
    for (int r = cy1 - hcells / 3; r <= cy1; ++r)
      for (int c = cx0 + wcells * 2 / 5; c <= cx0 + wcells * 3 / 5; ++c) ++gap_cells, in_gap += img.at(c, r) == cls;
    if (in_gap * 4 < gap_cells) {
      const int band = std::max(1, static_cast<int>(p.goal_post_band * wcells + 0.5));
      d.left_post = post_bottom(img, cls, cx0, cx0 + band - 1, cy0, cy1);
      d.right_post = post_bottom(img, cls, cx1 - band + 1, cx1, cy0, cy1);
      d.posts_visible = true;
    }
  }
  return d;
}

}  // namespace activa::perception
