#include "primitives/perception/colour_table.hpp"

#include <algorithm>
#include <limits>

namespace activa::perception {
namespace {

constexpr std::uint32_t kBoxScore = std::numeric_limits<std::uint32_t>::max() / 2;

// In-place box sum of radius r along one axis of the 64^3 grid (stride 4096, 64 or 1).
void box_sum_axis(std::uint32_t* s, int stride, int r, std::vector<std::uint32_t>& prefix) {
  constexpr int n = ColourTable::kSide;
  prefix.resize(n + 1);
  // Every line along the axis: iterate the two other axes.
  for (int a = 0; a < n * n; ++a) {
    // Base offset of line a: decompose a over the two axes that are not `stride`.
    int base = 0;
    if (stride == n * n) base = a;                            // lines along y: a = (u, v)
    else if (stride == n) base = (a / n) * n * n + (a % n);   // along u: a = (y, v)
    else base = a * n;                                        // along v: a = (y, u)
    prefix[0] = 0;
    for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + s[base + i * stride];
    for (int i = 0; i < n; ++i) {
      const int lo = std::max(i - r, 0), hi = std::min(i + r, n - 1);
      s[base + i * stride] = prefix[hi + 1] - prefix[lo];
    }
  }
}

}  // namespace

ColourTable::ColourTable() : table_(kCells, 0) {}

ColourTableStats ColourTable::build(const ColourCalibration& cal) {
  score_.assign(static_cast<std::size_t>(kColourClassCount) * kCells, 0);
  for (int c = 1; c < kColourClassCount; ++c) {
    const ClassCalibration& cc = cal.classes[c];
    std::uint32_t* s = score_.data() + static_cast<std::size_t>(c) * kCells;
    if (!cc.samples.empty()) {
      for (const ColourSample& smp : cc.samples) {
        std::uint32_t& v = s[cell(smp.yuv.y, smp.yuv.u, smp.yuv.v)];
        v = std::min<std::uint64_t>(std::uint64_t{v} + smp.count, kBoxScore / 1024);
      }
      if (cc.min_count > 1) {
        for (int i = 0; i < kCells; ++i)
          if (s[i] < cc.min_count) s[i] = 0;
      }
      // Radius in YUV units to cells: a sample claims its neighbours within radius/4 cells.
      const int r = (cc.radius + (1 << kShift) / 2) >> kShift;
      if (r > 0) {
        box_sum_axis(s, kSide * kSide, r, line_);
        box_sum_axis(s, kSide, r, line_);
        box_sum_axis(s, 1, r, line_);
      }
    }
    for (const YuvBox& b : cc.boxes) {
      // A cell is claimed when any of its values lies in the box, so narrow boxes still count.
      for (int y = b.lo[0] >> kShift; y <= b.hi[0] >> kShift; ++y)
        for (int u = b.lo[1] >> kShift; u <= b.hi[1] >> kShift; ++u)
          for (int v = b.lo[2] >> kShift; v <= b.hi[2] >> kShift; ++v)
            s[(y << (2 * kBits)) | (u << kBits) | v] = kBoxScore;
    }
  }
  ColourTableStats st;
  for (int i = 0; i < kCells; ++i) {
    int best = 0, claims = 0;
    std::uint32_t best_score = 0;
    for (int c = 1; c < kColourClassCount; ++c) {
      const std::uint32_t v = score_[static_cast<std::size_t>(c) * kCells + i];
      if (v == 0) continue;
      ++claims;
      if (v > best_score) best_score = v, best = c;  // ties: the earlier class (ball first)
    }
    table_[i] = static_cast<std::uint8_t>(best);
    if (best) ++st.cells[best];
    if (claims > 1) {
      ++st.contested_total;
      for (int c = 1; c < kColourClassCount; ++c)
        if (score_[static_cast<std::size_t>(c) * kCells + i]) ++st.contested[c];
    }
  }
  return st;
}

}  // namespace activa::perception
