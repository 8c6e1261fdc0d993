// The table build (which sums only over the corner of YUV space each class occupies) against a
// brute-force reference: every sample votes for every cell within its radius; boxes claim
// outright; the most votes win, ties to the earlier class. Random calibrations, fixed seed.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "primitives/vision/colour_table.hpp"

namespace activa::perception {
namespace {

constexpr int S = ColourTable::kSide;

TEST(ColourTable, BuildMatchesTheBruteForceReference) {
  std::mt19937 rng(14);
  for (int round = 0; round < 6; ++round) {
    ColourCalibration cal;
    for (int c = 0; c < kColourClassCount; ++c) {
      ClassCalibration& cc = cal.classes[c];
      if ((rng() % 5) == 0) continue;  // some classes empty
      cc.radius = static_cast<int>(rng() % 14);
      cc.min_count = 1 + rng() % 3;
      const int cy = static_cast<int>(rng() % 256), cu = static_cast<int>(rng() % 256), cv = static_cast<int>(rng() % 256);
      std::normal_distribution<double> d(0, 10);
      for (int k = 0; k < 150; ++k)
        cc.samples.push_back({{clamp_byte(cy + d(rng)), clamp_byte(cu + d(rng)), clamp_byte(cv + d(rng))},
                              1 + static_cast<std::uint32_t>(rng() % 3)});
      if (rng() % 3 == 0) {
        YuvBox b;
        b.lo = {clamp_byte(cy), 0, clamp_byte(cv - 20)};
        b.hi = {clamp_byte(cy + 10), 255, clamp_byte(cv)};
        cc.boxes.push_back(b);
      }
    }
    // Reference.
    std::vector<std::uint32_t> score(static_cast<std::size_t>(kColourClassCount) * ColourTable::kCells, 0);
    for (int c = 0; c < kColourClassCount; ++c) {
      const ClassCalibration& cc = cal.classes[c];
      std::map<int, std::uint32_t> raw;
      for (const auto& s : cc.samples) raw[ColourTable::cell(s.yuv.y, s.yuv.u, s.yuv.v)] += s.count;
      const int r = (cc.radius + 2) >> 2;
      std::uint32_t* sc = score.data() + static_cast<std::size_t>(c) * ColourTable::kCells;
      for (const auto& [cell, n] : raw) {
        if (n < cc.min_count) continue;
        const int y = cell / (S * S), u = (cell / S) % S, v = cell % S;
        for (int a = std::max(0, y - r); a <= std::min(S - 1, y + r); ++a)
          for (int b = std::max(0, u - r); b <= std::min(S - 1, u + r); ++b)
            for (int e = std::max(0, v - r); e <= std::min(S - 1, v + r); ++e) sc[(a * S + b) * S + e] += n;
      }
      for (const auto& bx : cc.boxes)
        for (int a = bx.lo[0] >> 2; a <= bx.hi[0] >> 2; ++a)
          for (int b = bx.lo[1] >> 2; b <= bx.hi[1] >> 2; ++b)
            for (int e = bx.lo[2] >> 2; e <= bx.hi[2] >> 2; ++e) sc[(a * S + b) * S + e] = 0x7fffffffu;
    }
    ColourTable t;
    const ColourTableStats st = t.build(cal);
    int contested = 0;
    std::array<int, kColourClassCount> cells{};
    for (int i = 0; i < ColourTable::kCells; ++i) {
      std::uint32_t best = 0;
      int owner = 0, claims = 0;
      for (int c = 0; c < kColourClassCount; ++c) {
        const std::uint32_t s = score[static_cast<std::size_t>(c) * ColourTable::kCells + i];
        claims += s != 0;
        if (s > best) best = s, owner = c;
      }
      contested += claims > 1;
      if (owner) ++cells[owner];
      ASSERT_EQ(static_cast<int>(t.data()[i]), owner) << "round " << round << " cell " << i;
    }
    EXPECT_EQ(st.contested_total, contested);
    for (int c = 1; c < kColourClassCount; ++c) EXPECT_EQ(st.cells[c], cells[c]);
  }
}

}  // namespace
}  // namespace activa::perception
