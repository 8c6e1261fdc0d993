// What perception reports per object (paper 5.1.1, Fig. 16): visibility, where in the image,
// and the paper's normalised coordinates.
//
// Sign convention of x, y (normalised, in [-1, 1]):
//   x = -1 at the image's left edge, 0 at its centre, +1 at its right edge;
//   y = -1 at the top edge,          0 at its centre, +1 at its bottom edge.
// So a ball right of centre has x > 0 and one below centre y > 0. FaceBall feeds x to the head's
// pan velocity and y to its tilt velocity (paper 5.3); whether +x must turn the head right
// (yaw < 0 in platform/robot.hpp) is the Head/FaceBall mapping's job, not perception's.
#pragma once

#include <array>
#include <string>

#include "primitives/vision/horizon.hpp"

namespace activa::perception {

struct PixelPoint {
  double x = 0, y = 0;
};

struct Detection {
  bool visible = false;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box, pixels, inclusive
  double cx = 0, cy = 0;               // centre (of mass), pixels
  double x = 0, y = 0;                 // normalised, see above
  int pixels = 0;
  double density = 0;
  ColourClass cls = ColourClass::None;  // for an "any ball": the class it was seen in

  // Goals only: the bottom points of both posts, when the whole goal width is in view.
  bool posts_visible = false;
  PixelPoint left_post, right_post;
};

// Normalised coordinate of a pixel-centre coordinate: pixel i spans [i, i+1), so its centre
// is at i + 0.5 and the edges map to exactly -1 and +1.
inline double normalise(double pixel, int size) { return size > 0 ? 2.0 * (pixel + 0.5) / size - 1.0 : 0.0; }

enum class Stimulus : std::uint8_t {
  Ball,        // ball in image (and, asked for, on the ground)
  Goals,       // both goals in image (and, asked for, the robot pose from one)
  AnyBall,     // any round non-green blob under the horizon (Any Ball Challenge)
  Everything,  // ball and goals, for tools (perceive, annotate)
};

inline constexpr int kMaxBalls = 4;

struct Detections {
  Detection ball, yellow_goal, blue_goal;  // ball: the best (biggest) ball candidate
  std::array<Detection, kMaxBalls> balls;  // every ball found, biggest first; ball == balls[0]
  int ball_count = 0;
  Horizon horizon;
  int width = 0, height = 0;
  Stimulus stimulus = Stimulus::Ball;
  std::string error;  // non-empty when the frame could not be processed (nothing visible then)
};

}  // namespace activa::perception
