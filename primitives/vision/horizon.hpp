// The horizon of paper 5.1.1: the upper border of the green carpet. The carpet is a convex
// polygon on the ground, so its image is convex too and its upper border is a convex chain; we
// take the topmost green run of every column and fit the chain that bounds them from above
// (the lower convex hull in image y). Robots and goals standing on the carpet only dent the
// column tops downwards, which the hull bridges over.
#pragma once

#include <vector>

#include "primitives/vision/detector_params.hpp"
#include "primitives/vision/segmentation.hpp"

namespace activa::perception {

struct HorizonPoint {
  double x = 0, y = 0;  // pixels
};

struct Horizon {
  bool valid = false;             // enough columns show carpet
  std::vector<HorizonPoint> hull; // vertices of the border, left to right, in pixels
  std::vector<float> column_y;    // per class-image column, the border's pixel y
  int step_x = 1;
  int image_height = 0;

  // Pixel y of the border above pixel column x. Without a horizon: the image's bottom edge,
  // so nothing counts as "under" it (no carpet in view, no ball on it).
  double at(double x) const {
    if (!valid || column_y.empty()) return image_height;
    int i = static_cast<int>(x / step_x);
    i = i < 0 ? 0 : (i >= static_cast<int>(column_y.size()) ? static_cast<int>(column_y.size()) - 1 : i);
    return column_y[i];
  }
};

class HorizonFinder {
 public:
  // Computes the horizon of the class image into `out` (buffers reused).
  void find(const ClassImage& img, const DetectorParams& p, Horizon& out);

 private:
  std::vector<int> top_, run_, filtered_;
  std::vector<HorizonPoint> pts_;
};

}  // namespace activa::perception
