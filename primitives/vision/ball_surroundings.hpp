// What lies around a ball candidate (issue 18). A ball stands on the carpet, but what is beside
// and behind it depends on where it is: carpet and lines in the open, the net and the white wall
// in the goal mouth, a robot's white legs next to it. So the rule is not "green all around" but
// "carpet or line under it, and not engulfed by unclassified colour" (the orange-looking specks
// on a red robot arm sit amid the arm's own colour, under them too).
#pragma once

#include "primitives/vision/detector_params.hpp"
#include "primitives/vision/segmentation.hpp"

namespace activa::perception {

struct BallSurroundings {
  double unknown = 0;       // share of the ring around the blob that no class claims
  double ground_below = 0;  // share of the band under the blob that is carpet or line
  bool below_in_view = true;  // false: the blob reaches the bottom border (nothing under it to see)
  bool near_border = false;   // the blob (or its blurred rim) reaches the image border: cut
};

// The ring and the band start `ball_rim` past the blob's box: a camera blurs a ball's rim over
// about a pixel into a mix of orange and carpet that no class claims, which for a ball a few
// pixels across would otherwise be most of its ring.
BallSurroundings surroundings_of(const Blob& b, const ClassImage& img, const DetectorParams& p);

// Gap in cells between the box and the ring, per axis, for `ball_rim`.
int rim_cells_x(const ClassImage& img, const DetectorParams& p);
int rim_cells_y(const ClassImage& img, const DetectorParams& p);

}  // namespace activa::perception
