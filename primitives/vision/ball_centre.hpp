// The centre of a ball the image border cuts (issue 18): the centre of mass of the visible part
// lies inside it, off the true centre by up to a radius, so the centre is fitted instead as the
// circle through the blob's visible outline -- its edge cells away from the border.
#pragma once

#include <optional>

#include "primitives/vision/detection.hpp"
#include "primitives/vision/segmentation.hpp"

namespace activa::perception {

struct CircleFit {
  PixelPoint centre;  // pixels
  double radius = 0;  // in rows (physical units of the image's rows)
};

// Least-squares circle (Kasa) through the outline of blob `b` in physical proportions
// (`pixel_aspect`: a pixel's height over its width), leaving out edge cells within
// `border_x`/`border_y` cells of the image border, where the outline is the border's, not the
// ball's. Nullopt when too few outline points remain or they do not make a circle.
std::optional<CircleFit> fit_visible_arc(const Blob& b, const ClassImage& img, double pixel_aspect, int border_x,
                                         int border_y);

}  // namespace activa::perception
