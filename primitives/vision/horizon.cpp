#include "primitives/vision/horizon.hpp"

#include <algorithm>
#include <array>

namespace activa::perception {

void HorizonFinder::find(const ClassImage& img, const DetectorParams& p, Horizon& out) {
  const int w = img.width, h = img.height;
  out.valid = false;
  out.hull.clear();
  out.column_y.assign(w, static_cast<float>(img.image_height));
  out.step_x = img.step_x;
  out.image_height = img.image_height;
  if (w == 0 || h == 0) return;
  // Window in cells and the green cells it needs.
  const int win = std::clamp((p.horizon_window + img.step_y - 1) / img.step_y, 1, h);
  const int need = std::max(1, static_cast<int>(p.horizon_fill * win + 0.999));
  top_.assign(w, -1);
  run_.assign(w, 0);  // green cells in the window [y - win + 1, y] per column
  // Row-major scan (cache friendly) with a sliding window per column: the first window that is
  // full enough starts at its first green cell.
  int missing = w;
  const auto green = static_cast<std::uint8_t>(ColourClass::Green);
  for (int y = 0; y < h && missing > 0; ++y) {
    const std::uint8_t* row = img.cells.data() + static_cast<std::size_t>(y) * w;
    const std::uint8_t* gone = y >= win ? img.cells.data() + static_cast<std::size_t>(y - win) * w : nullptr;
    for (int x = 0; x < w; ++x) {
      if (top_[x] >= 0) continue;
      run_[x] += (row[x] == green) - (gone && gone[x] == green);
      if (run_[x] >= need || (y == h - 1 && run_[x] * win >= need * std::min(win, y + 1) && run_[x] > 0)) {
        int t = std::max(0, y - win + 1);
        while (img.cells[static_cast<std::size_t>(t) * w + x] != green) ++t;
        top_[x] = t;
        --missing;
      }
    }
  }
  const int found = w - missing;
  if (found < std::max(2, static_cast<int>(p.horizon_min_columns * w))) return;
  // A 5-wide median over the found tops removes single-column spikes (green noise above the
  // border) that would otherwise lift the whole hull around them.
  filtered_.assign(top_.begin(), top_.end());
  for (int x = 0; x < w; ++x) {
    if (top_[x] < 0) continue;
    std::array<int, 5> win{};
    int n = 0;
    for (int k = std::max(0, x - 2); k <= std::min(w - 1, x + 2); ++k)
      if (top_[k] >= 0) win[n++] = top_[k];
    std::nth_element(win.begin(), win.begin() + n / 2, win.begin() + n);
    filtered_[x] = std::max(top_[x], win[n / 2]);  // only ever lowers a spike
  }
  // Lower convex hull (smallest y) of the column tops, Andrew's monotone chain.
  pts_.clear();
  for (int x = 0; x < w; ++x) {
    if (filtered_[x] < 0) continue;
    const HorizonPoint q{img.px(x), static_cast<double>(filtered_[x]) * img.step_y};
    while (pts_.size() >= 2) {
      const HorizonPoint& o = pts_[pts_.size() - 2];
      const HorizonPoint& a = pts_.back();
      const double cross = (a.x - o.x) * (q.y - o.y) - (a.y - o.y) * (q.x - o.x);
      if (cross > 0) break;  // keeps the chain convex towards the top of the image
      pts_.pop_back();
    }
    pts_.push_back(q);
  }
  out.hull.assign(pts_.begin(), pts_.end());
  // Sample the chain per column; flat beyond its ends.
  std::size_t seg = 0;
  for (int x = 0; x < w; ++x) {
    const double px = img.px(x);
    double y;
    if (px <= pts_.front().x) {
      y = pts_.front().y;
    } else if (px >= pts_.back().x) {
      y = pts_.back().y;
    } else {
      while (seg + 1 < pts_.size() && pts_[seg + 1].x < px) ++seg;
      const HorizonPoint& a = pts_[seg];
      const HorizonPoint& b = pts_[seg + 1];
      y = a.y + (b.y - a.y) * (px - a.x) / (b.x - a.x);
    }
    out.column_y[x] = static_cast<float>(y);
  }
  out.valid = true;
}

}  // namespace activa::perception
