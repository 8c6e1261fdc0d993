// The size a ball must have at an image row (issue 18), so that blobs a few pixels across can be
// balls where a ball is that small -- near the far end of the carpet -- and nowhere else.
//
// A ball of radius r whose centre is seen at depression angle d below the true horizon, from a
// camera at height h, is at distance (h - r) / sin d, so it spans 2 r f sin d / (h - r) pixels;
// with sin d ~ (row - horizon row) / f that is 2 r (row - horizon row) / (h - r) rows, whatever
// the focal length. The true horizon is not known without the camera pose (logged frames rarely
// carry it), but it lies above the carpet's far border, which the image shows: so a ball at a row
// is at least 2 r (row - carpet top) / (h - r) rows across. `ball_min_size_ratio` of that is the
// floor, leaving room for a blurred rim, a shadowed half and a leg in front.
#pragma once

#include "primitives/vision/detector_params.hpp"
#include "primitives/vision/segmentation.hpp"

namespace activa::perception {

// Smallest plausible ball diameter, in rows, for a ball centred at pixel row `row` under the
// carpet's top at `carpet_top` (both pixel rows of the image as delivered).
double min_ball_diameter(double row, double carpet_top, const DetectorParams& p);

// A blob's diameter in rows: its longer side, the width converted by the pixel aspect (the
// longer side survives a cut by the border or a leg in front).
double blob_diameter_rows(const Blob& b, double pixel_aspect);

}  // namespace activa::perception
