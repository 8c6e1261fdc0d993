#include "primitives/vision/colour_table.hpp"

#include <algorithm>
#include <limits>

namespace activa::perception {
namespace {

constexpr std::uint32_t kBoxScore = std::numeric_limits<std::uint32_t>::max() / 2;

// In-place box sum of radius r along one axis of the 64^3 grid. Viewing the grid as
// [outer][64][stride], the prefix sums run along the middle index for `stride` lines at once,
// so every pass reads memory contiguously (the y axis has stride 4096).
void box_sum_axis(std::uint32_t* s, int stride, int r, std::vector<std::uint32_t>& prefix) {
  constexpr int n = ColourTable::kSide;
  const int outer = ColourTable::kCells / (n * stride);
  prefix.resize(static_cast<std::size_t>(n + 1) * stride);
  std::uint32_t* P = prefix.data();
  for (int o = 0; o < outer; ++o) {
    std::uint32_t* base = s + static_cast<std::size_t>(o) * n * stride;
    std::fill(P, P + stride, 0u);
    for (int i = 0; i < n; ++i) {
      const std::uint32_t* src = base + i * stride;
      const std::uint32_t* prev = P + i * stride;
      std::uint32_t* next = P + (i + 1) * stride;
      for (int k = 0; k < stride; ++k) next[k] = prev[k] + src[k];
    }
    for (int i = 0; i < n; ++i) {
      const std::uint32_t* hi = P + (std::min(i + r, n - 1) + 1) * stride;
      const std::uint32_t* lo = P + std::max(i - r, 0) * stride;
      std::uint32_t* dst = base + i * stride;
      for (int k = 0; k < stride; ++k) dst[k] = hi[k] - lo[k];
    }
  }
}

}  // namespace

ColourTable::ColourTable() : table_(kCells, 0) {}

ColourTableStats ColourTable::build(const ColourCalibration& cal) {
  score_.assign(static_cast<std::size_t>(kColourClassCount) * kCells, 0);
  for (int c = 0; c < kColourClassCount; ++c) {  // None (0) too: samples that must stay unclassified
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
  // Class-major passes keep the reads contiguous: best score and owner per cell, then claims.
  best_.assign(kCells, 0);
  std::fill(table_.begin(), table_.end(), std::uint8_t{0});
  for (int c = 0; c < kColourClassCount; ++c) {
    const std::uint32_t* s = score_.data() + static_cast<std::size_t>(c) * kCells;
    for (int i = 0; i < kCells; ++i) {
      if (s[i] > best_[i]) best_[i] = s[i], table_[i] = static_cast<std::uint8_t>(c);  // ties: earlier class
    }
  }
  claims_.assign(kCells, 0);
  for (int c = 0; c < kColourClassCount; ++c) {
    const std::uint32_t* s = score_.data() + static_cast<std::size_t>(c) * kCells;
    for (int i = 0; i < kCells; ++i) claims_[i] = static_cast<std::uint8_t>(claims_[i] + (s[i] != 0));
  }
  for (int i = 0; i < kCells; ++i) {
    if (table_[i]) ++st.cells[table_[i]];
    if (claims_[i] > 1) ++st.contested_total;
  }
  for (int c = 0; c < kColourClassCount; ++c) {
    const std::uint32_t* s = score_.data() + static_cast<std::size_t>(c) * kCells;
    for (int i = 0; i < kCells; ++i) st.contested[c] += (claims_[i] > 1) & (s[i] != 0);
  }
  return st;
}

}  // namespace activa::perception
