// Colour segmentation (paper 5.1.1, first two steps): classify the image through the lookup
// table into a class image, then group connected cells of one class into blobs with run-length
// encoding and union-find. Buffers are kept between frames: no allocation once warmed up.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "primitives/vision/colour_class.hpp"
#include "primitives/vision/colour_table.hpp"
#include "primitives/vision/image.hpp"

namespace activa::perception {

// One class per cell; cell (i, j) covers image pixels [i*step_x, (i+1)*step_x) x [j*step_y, ...).
struct ClassImage {
  int width = 0, height = 0;   // cells
  int step_x = 1, step_y = 1;  // pixels per cell
  int image_width = 0, image_height = 0;
  std::vector<std::uint8_t> cells;

  ColourClass at(int x, int y) const { return static_cast<ColourClass>(cells[static_cast<std::size_t>(y) * width + x]); }
  // Pixel coordinate of a cell's centre.
  double px(double cell_x) const { return cell_x * step_x + (step_x - 1) * 0.5; }
  double py(double cell_y) const { return cell_y * step_y + (step_y - 1) * 0.5; }
};

// A blob in image pixels (bounding box inclusive; centre of mass at pixel-centre coordinates).
struct Blob {
  ColourClass cls = ColourClass::None;
  int cells = 0;
  int pixels = 0;                  // cells * step_x * step_y
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;          // pixels
  int cx0 = 0, cy0 = 0, cx1 = 0, cy1 = 0;      // cells, for rescanning the class image
  double cx = 0, cy = 0;           // centre of mass, pixels
  double density = 0;              // cells / bounding-box cells
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
  // Long side over short side (>= 1) in physical proportions: `pixel_aspect` is a pixel's
  // height over its width (2 for a log that kept every second row).
  double aspect(double pixel_aspect = 1.0) const {
    const double w = width(), h = height() * pixel_aspect;
    return w > h ? w / h : h / w;
  }
  bool touches_border(const ClassImage& img) const {
    return cx0 == 0 || cy0 == 0 || cx1 == img.width - 1 || cy1 == img.height - 1;
  }
};

class Segmenter {
 public:
  // Fills the class image. step_x is 1 or even (even: one sample per YUYV pixel pair, Y averaged).
  void classify(const YuyvView& img, const ColourTable& table, int step_x, int step_y);

  // Blobs of the classes in `mask` with at least `min_cells` cells (8-connected).
  void find_blobs(ClassMask mask, int min_cells);

  const ClassImage& image() const { return image_; }
  std::span<const Blob> blobs() const { return blobs_; }

 private:
  struct Run {
    std::int16_t x0, x1, row;
    std::uint8_t cls;
    std::int32_t parent;
  };
  std::int32_t find(std::int32_t i);

  ClassImage image_;
  std::vector<Run> runs_;
  std::vector<std::int32_t> row_start_;
  std::vector<std::int32_t> blob_of_root_;
  std::vector<Blob> blobs_;
  std::vector<double> sum_x_, sum_y_;
};

}  // namespace activa::perception
