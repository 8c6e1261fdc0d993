// The "recognition values" of paper 6.2: the thresholds of the blob rules. They are per venue
// like the colours, so a calibration file may override them in its `detector:` section.
#pragma once

namespace activa::perception {

struct DetectorParams {
  // Classify every step_x-th column and step_y-th row. With step_x = 2 each YUYV pixel pair is
  // classified once (its two Y averaged), which is where the 4:2:2 chroma lives anyway.
  int step_x = 2;
  int step_y = 2;

  // A pixel's height over its width, for shape rules. 0 = from the image size, assuming a 4:3
  // sensor (640x480 -> 1; a 640x240 log of every second row -> 2).
  double pixel_aspect = 0.0;
  double pixel_aspect_for(int width, int height) const {
    if (pixel_aspect > 0) return pixel_aspect;
    return width > 0 && height > 0 ? (static_cast<double>(width) / height) / (4.0 / 3.0) : 1.0;
  }

  // Horizon: a column's carpet starts at the first cell from which the next `horizon_window`
  // pixels (rows) are at least `horizon_fill` green: specks of green in the wall above do not
  // count. The horizon exists only when this fraction of the columns shows carpet.
  int horizon_window = 8;
  double horizon_fill = 0.75;
  double horizon_min_columns = 0.15;

  // Ball (paper 5.1.1: size, density, centre of mass under the horizon).
  int ball_min_pixels = 12;           // image pixels (not cells)
  double ball_min_density = 0.45;     // pixels / bounding-box area; a disc is pi/4
  double ball_max_aspect = 1.8;       // long side / short side, for a ball not cut by a border
  double ball_horizon_margin = 4.0;   // pixels: the centre may be this far above the horizon
  double ball_max_fill = 0.5;         // a ball blob covering more of the image than this is a wall
  double ball_max_unknown_around = 0.5;  // unclassified share of the ring (ball_surroundings.hpp)
  // Issue 18 (ball_surroundings.hpp, ball_size.hpp): a ball with carpet or line under it (this
  // share of the band below) may stand amid more unclassified colour -- the net, the wall, a
  // robot's legs -- up to ball_max_unknown_on_ground.
  double ball_min_ground_below = 0.5;
  double ball_max_unknown_on_ground = 0.9;
  double ball_rim = 1.0;              // physical pixels of blurred rim between a ball and its ring
  double ball_camera_height = 0.5;    // m: a Nao's camera standing (both cameras ~0.46-0.52 m)
  double ball_min_size_ratio = 0.5;   // of the least diameter the geometry allows at the row

  // Goals: big enough, and the centre of mass at a bounded distance from the horizon, measured
  // in blob heights (positive = centre above the horizon).
  int goal_min_pixels = 60;
  int goal_min_height = 6;            // pixels
  double goal_min_density = 0.08;
  double goal_horizon_min = -0.6;
  double goal_horizon_max = 1.2;
  double goal_post_band = 0.2;        // fraction of the goal's width searched for each post
  double goal_posts_min_aspect = 0.9; // width / height (physical) of a goal showing both posts

  // Any ball (paper's Any Ball Challenge): round blobs of any class but green under the horizon.
  double any_ball_min_density = 0.6;
  double any_ball_max_density = 0.95;
  double any_ball_max_aspect = 1.4;
  int any_ball_min_pixels = 40;
};

}  // namespace activa::perception
