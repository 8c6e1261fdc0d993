#include "primitives/vision/segmentation.hpp"

#include <algorithm>

namespace activa::perception {

void Segmenter::classify(const YuyvView& img, const ColourTable& table, int step_x, int step_y) {
  step_x = std::max(step_x, 1);
  step_y = std::max(step_y, 1);
  if (step_x > 1 && step_x % 2) ++step_x;
  image_.step_x = step_x;
  image_.step_y = step_y;
  image_.image_width = img.width;
  image_.image_height = img.height;
  image_.width = img.width / step_x;
  image_.height = img.height / step_y;
  image_.cells.resize(static_cast<std::size_t>(image_.width) * image_.height);
  const std::uint8_t* lut = table.data();
  const std::size_t row_bytes = static_cast<std::size_t>(img.width) * 2;
  for (int j = 0; j < image_.height; ++j) {
    const std::uint8_t* row = img.data + static_cast<std::size_t>(j) * step_y * row_bytes;
    std::uint8_t* out = image_.cells.data() + static_cast<std::size_t>(j) * image_.width;
    if (step_x == 1) {
      for (int i = 0; i < image_.width; ++i) {
        const std::uint8_t* p = row + (i & ~1) * 2;
        out[i] = lut[ColourTable::cell(p[(i & 1) * 2], p[1], p[3])];
      }
    } else {
      const int pair_step = step_x * 2;  // bytes between sampled pixel pairs
      for (int i = 0; i < image_.width; ++i) {
        const std::uint8_t* p = row + i * pair_step;
        const auto y = static_cast<std::uint8_t>((p[0] + p[2] + 1) >> 1);
        out[i] = lut[ColourTable::cell(y, p[1], p[3])];
      }
    }
  }
}

std::int32_t Segmenter::find(std::int32_t i) {
  while (runs_[i].parent != i) {
    runs_[i].parent = runs_[runs_[i].parent].parent;  // path halving
    i = runs_[i].parent;
  }
  return i;
}

void Segmenter::find_blobs(ClassMask mask, int min_cells) {
  runs_.clear();
  row_start_.clear();
  blobs_.clear();
  const int w = image_.width, h = image_.height;
  // 1. Run-length encode the rows, keeping only the classes asked for.
  for (int y = 0; y < h; ++y) {
    row_start_.push_back(static_cast<std::int32_t>(runs_.size()));
    const std::uint8_t* row = image_.cells.data() + static_cast<std::size_t>(y) * w;
    int x = 0;
    while (x < w) {
      const std::uint8_t c = row[x];
      int e = x + 1;
      while (e < w && row[e] == c) ++e;
      if (mask & (ClassMask{1} << c)) {
        const auto id = static_cast<std::int32_t>(runs_.size());
        runs_.push_back({static_cast<std::int16_t>(x), static_cast<std::int16_t>(e - 1), static_cast<std::int16_t>(y), c, id});
      }
      x = e;
    }
  }
  row_start_.push_back(static_cast<std::int32_t>(runs_.size()));
  // 2. Union runs of the same class that touch a run of the previous row (8-connected).
  for (int y = 1; y < h; ++y) {
    std::int32_t p = row_start_[y - 1];
    const std::int32_t pe = row_start_[y];
    for (std::int32_t r = row_start_[y]; r < row_start_[y + 1]; ++r) {
      const Run& cur = runs_[r];
      while (p < pe && runs_[p].x1 < cur.x0 - 1) ++p;
      for (std::int32_t q = p; q < pe && runs_[q].x0 <= cur.x1 + 1; ++q) {
        if (runs_[q].cls != cur.cls) continue;
        const std::int32_t a = find(r), b = find(q);
        if (a != b) runs_[std::max(a, b)].parent = std::min(a, b);
      }
    }
  }
  // 3. Accumulate the statistics per root.
  blob_of_root_.assign(runs_.size(), -1);
  sum_x_.clear();
  sum_y_.clear();
  for (std::int32_t r = 0; r < static_cast<std::int32_t>(runs_.size()); ++r) {
    const std::int32_t root = find(r);
    const Run& run = runs_[r];
    std::int32_t b = blob_of_root_[root];
    if (b < 0) {
      b = blob_of_root_[root] = static_cast<std::int32_t>(blobs_.size());
      Blob nb;
      nb.cls = static_cast<ColourClass>(run.cls);
      nb.cx0 = run.x0, nb.cx1 = run.x1, nb.cy0 = nb.cy1 = run.row;
      blobs_.push_back(nb);
      sum_x_.push_back(0);
      sum_y_.push_back(0);
    }
    Blob& bl = blobs_[b];
    const int n = run.x1 - run.x0 + 1;
    bl.cells += n;
    sum_x_[b] += (run.x0 + run.x1) * 0.5 * n;
    sum_y_[b] += static_cast<double>(run.row) * n;
    bl.cx0 = std::min<int>(bl.cx0, run.x0);
    bl.cx1 = std::max<int>(bl.cx1, run.x1);
    bl.cy1 = std::max<int>(bl.cy1, run.row);
  }
  // 4. Convert to pixels and drop the specks.
  std::size_t out = 0;
  for (std::size_t b = 0; b < blobs_.size(); ++b) {
    Blob bl = blobs_[b];
    if (bl.cells < min_cells) continue;
    const int sx = image_.step_x, sy = image_.step_y;
    bl.pixels = bl.cells * sx * sy;
    bl.x0 = bl.cx0 * sx, bl.x1 = bl.cx1 * sx + sx - 1;
    bl.y0 = bl.cy0 * sy, bl.y1 = bl.cy1 * sy + sy - 1;
    bl.cx = image_.px(sum_x_[b] / bl.cells);
    bl.cy = image_.py(sum_y_[b] / bl.cells);
    bl.density = static_cast<double>(bl.cells) / ((bl.cx1 - bl.cx0 + 1) * (bl.cy1 - bl.cy0 + 1));
    blobs_[out++] = bl;
  }
  blobs_.resize(out);
}

}  // namespace activa::perception
