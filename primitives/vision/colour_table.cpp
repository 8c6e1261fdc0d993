#include "primitives/vision/colour_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace activa::perception {
namespace {

constexpr std::uint32_t kBoxScore = std::numeric_limits<std::uint32_t>::max() / 2;

// The cells a class can touch: the bounding box (in cells, inclusive) of its samples' and
// boxes' cells. Everything outside it stays zero, so the box sums and the passes below run on it
// alone -- a class's colours fill a small corner of YUV space, which keeps a build within a few
// milliseconds however many classes there are.
struct Extent {
  int lo[3] = {ColourTable::kSide, ColourTable::kSide, ColourTable::kSide};
  int hi[3] = {-1, -1, -1};
  bool empty() const { return hi[0] < lo[0]; }
  void add(int y, int u, int v) {
    const int c[3] = {y, u, v};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
  }
};

constexpr int kStride[3] = {ColourTable::kSide * ColourTable::kSide, ColourTable::kSide, 1};

// In-place box sum of radius r along `axis` inside extent `e` (the values are zero outside it);
// afterwards the extent grows by r along that axis (clipped to the grid).
void box_sum_axis(std::uint32_t* s, int axis, int r, Extent& e) {
  constexpr int n = ColourTable::kSide;
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  const int lo = e.lo[axis], hi = e.hi[axis];
  const int out_lo = std::max(0, lo - r), out_hi = std::min(n - 1, hi + r);
  std::uint32_t prefix[n + 1];
  for (int i = e.lo[a1]; i <= e.hi[a1]; ++i) {
    for (int j = e.lo[a2]; j <= e.hi[a2]; ++j) {
      std::uint32_t* line = s + i * kStride[a1] + j * kStride[a2];
      const int st = kStride[axis];
      prefix[lo] = 0;
      for (int k = lo; k <= hi; ++k) prefix[k + 1] = prefix[k] + line[k * st];
      for (int k = out_lo; k <= out_hi; ++k) {
        const int a = std::max(k - r, lo), b = std::min(k + r, hi);
        line[k * st] = b < a ? 0u : prefix[b + 1] - prefix[a];
      }
    }
  }
  e.lo[axis] = out_lo;
  e.hi[axis] = out_hi;
}

// The shaded copies of a sample (ClassCalibration::shade_lo/hi): its Y times each gain, one
// per table step of Y, U and V unchanged. Each carries a quarter of the sample's weight (at least 1), so a cell that
// real samples of another class hold -- a dark red arm, the dim wall -- stays theirs: shading
// only fills colours nobody annotated. Samples below the noise gate have no copies.
template <class F>
void for_shades(const ColourSample& smp, const ClassCalibration& cc, F&& vote) {
  if ((cc.shade_lo >= 1.0 && cc.shade_hi <= 1.0) || smp.count < cc.min_count) return;
  const double y = smp.yuv.y, u = smp.yuv.u - 128.0, v = smp.yuv.v - 128.0;
  const double step = (1 << ColourTable::kShift) / std::max(y, 16.0);  // one table step of Y
  const std::uint32_t w = std::max<std::uint32_t>(1u, smp.count / 4);
  for (double g = cc.shade_lo; g <= cc.shade_hi + 1e-9; g += step) {
    if (std::abs(g - 1.0) < step / 2) continue;  // the sample itself
    vote(Yuv{clamp_byte(g * y), clamp_byte(128.0 + u), clamp_byte(128.0 + v)}, w);
  }
}

template <class F>
void each_cell(const Extent& e, F&& f) {
  for (int y = e.lo[0]; y <= e.hi[0]; ++y)
    for (int u = e.lo[1]; u <= e.hi[1]; ++u) {
      const int row = y * kStride[0] + u * kStride[1];
      for (int v = e.lo[2]; v <= e.hi[2]; ++v) f(row + v);
    }
}

}  // namespace

ColourTable::ColourTable() : table_(kCells, 0) {}

ColourTableStats ColourTable::build(const ColourCalibration& cal) {
  score_.assign(static_cast<std::size_t>(kColourClassCount) * kCells, 0);
  Extent ext[kColourClassCount];
  for (int c = 0; c < kColourClassCount; ++c) {  // None (0) too: samples that must stay unclassified
    const ClassCalibration& cc = cal.classes[c];
    std::uint32_t* s = score_.data() + static_cast<std::size_t>(c) * kCells;
    Extent& e = ext[c];
    if (!cc.samples.empty()) {
      auto vote = [&](Yuv c, std::uint32_t count) {
        std::uint32_t& v = s[cell(c.y, c.u, c.v)];
        v = static_cast<std::uint32_t>(std::min<std::uint64_t>(std::uint64_t{v} + count, kBoxScore / 1024));
        e.add(c.y >> kShift, c.u >> kShift, c.v >> kShift);
      };
      for (const ColourSample& smp : cc.samples) vote(smp.yuv, smp.count);
      if (cc.min_count > 1) each_cell(e, [&](int i) { if (s[i] < cc.min_count) s[i] = 0; });
      // Radius in YUV units to cells: a sample claims its neighbours within radius/4 cells.
      const int r = (cc.radius + (1 << kShift) / 2) >> kShift;
      if (r > 0)
        for (int axis = 0; axis < 3; ++axis) box_sum_axis(s, axis, r, e);
      // Shaded copies after the neighbourhood sum, each claiming its own cell and the adjacent
      // ones only: spread by the full radius, a dark copy would cover a wide range of hues
      // (chroma shrinks with the light) and take a red arm's dark colours.
      for (const ColourSample& smp : cc.samples)
        for_shades(smp, cc, [&](Yuv c, std::uint32_t count) {
          const int y = c.y >> kShift, u = c.u >> kShift, v = c.v >> kShift;
          for (int dy = -1; dy <= 1; ++dy)
            for (int du = -1; du <= 1; ++du)
              for (int dv = -1; dv <= 1; ++dv) {
                const int yy = y + dy, uu = u + du, vv = v + dv;
                if (yy < 0 || uu < 0 || vv < 0 || yy >= kSide || uu >= kSide || vv >= kSide) continue;
                std::uint32_t& sc = s[(yy << (2 * kBits)) | (uu << kBits) | vv];
                sc = static_cast<std::uint32_t>(std::min<std::uint64_t>(std::uint64_t{sc} + count, kBoxScore / 1024));
                e.add(yy, uu, vv);
              }
        });
    }
    for (const YuvBox& b : cc.boxes) {
      // A cell is claimed when any of its values lies in the box, so narrow boxes still count.
      for (int y = b.lo[0] >> kShift; y <= b.hi[0] >> kShift; ++y)
        for (int u = b.lo[1] >> kShift; u <= b.hi[1] >> kShift; ++u)
          for (int v = b.lo[2] >> kShift; v <= b.hi[2] >> kShift; ++v) s[(y << (2 * kBits)) | (u << kBits) | v] = kBoxScore;
      if (b.lo[0] <= b.hi[0] && b.lo[1] <= b.hi[1] && b.lo[2] <= b.hi[2]) {
        e.add(b.lo[0] >> kShift, b.lo[1] >> kShift, b.lo[2] >> kShift);
        e.add(b.hi[0] >> kShift, b.hi[1] >> kShift, b.hi[2] >> kShift);
      }
    }
  }
  ColourTableStats st;
  // Best score and owner per cell, then claims; each class only over its extent (zero elsewhere).
  best_.assign(kCells, 0);
  std::fill(table_.begin(), table_.end(), std::uint8_t{0});
  claims_.assign(kCells, 0);
  for (int c = 0; c < kColourClassCount; ++c) {
    if (ext[c].empty()) continue;
    const std::uint32_t* s = score_.data() + static_cast<std::size_t>(c) * kCells;
    each_cell(ext[c], [&](int i) {
      if (s[i] > best_[i]) best_[i] = s[i], table_[i] = static_cast<std::uint8_t>(c);  // ties: earlier class
      claims_[i] = static_cast<std::uint8_t>(claims_[i] + (s[i] != 0));
    });
  }
  for (int i = 0; i < kCells; ++i) {
    if (table_[i]) ++st.cells[table_[i]];
    if (claims_[i] > 1) ++st.contested_total;
  }
  for (int c = 0; c < kColourClassCount; ++c) {
    if (ext[c].empty()) continue;
    const std::uint32_t* s = score_.data() + static_cast<std::size_t>(c) * kCells;
    each_cell(ext[c], [&](int i) { st.contested[c] += (claims_[i] > 1) & (s[i] != 0); });
  }
  return st;
}

}  // namespace activa::perception
