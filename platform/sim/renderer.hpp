// Renders what a camera sees of the simulated field, straight into YUV422 (YUYV).
// Shapes are drawn in YUV colours into a 3-channel image with OpenCV's convex-polygon and
// ellipse fills (painter's order, far to near), then packed to YUYV with gain and noise.
// All buffers are allocated once; a frame costs no heap allocation.
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "platform/sim/sim_params.hpp"
#include "platform/robot.hpp"
#include "platform/sim/field_geometry.hpp"
#include "platform/sim/rng.hpp"
#include "platform/sim/world.hpp"

namespace activa::platform::sim {

class Renderer {
 public:
  Renderer(const FieldGeometry& geom, const SimParams& params, std::uint64_t seed);

  // world_T_camera: the camera in the world frame (camera axes OpenCV-style).
  // Draws every body except skip (the robot carrying the camera; pass bodies.size() for none).
  void render(const Eigen::Isometry3d& world_T_camera, const CameraIntrinsics& in, const Eigen::Vector2d& ball,
              const std::vector<Body>& bodies, std::size_t skip, Frame& out);

  // The last image before noise and gain, channels (Y, U, V): for tests and debugging.

  void set_noise_sigma(double sigma);
  void set_gain(double gain) { gain_ = gain; }

 private:
  struct Item {
    double dist;
    int kind;  // 0 post, 1 crossbar, 2 body, 3 ball
    int index;
  };

  void setup_camera(const Eigen::Isometry3d& world_T_camera, const CameraIntrinsics& in);
  // Clips a convex polygon (world points) to the view volume and fills it.
  void fill_world_polygon(const Eigen::Vector3d* pts, int n, const cv::Scalar& colour);
  void draw_post(const Post& p, const cv::Scalar& colour);
  void draw_crossbar(const GoalShape& g, const cv::Scalar& colour);
  void draw_body(const Body& b);
  void draw_ball(const Eigen::Vector2d& ball);
  void pack(Frame& out);

  const FieldGeometry& geom_;
  SimParams params_;
  cv::Scalar c_ball_, c_carpet_, c_line_, c_yellow_, c_sky_, c_wall_, c_body_, c_shade_, c_red_, c_blue_;
  cv::Mat img_;
  std::vector<std::int8_t> noise_;  // precomputed N(0, sigma) samples, read from a random offset
  double noise_sigma_ = 0.0;
  double gain_ = 1.0;
  Rng rng_;
  std::vector<Item> items_;

  // Per-frame camera state.
  Eigen::Matrix3d rot_;  // camera_R_world
  Eigen::Vector3d trans_;
  Eigen::Vector3d cam_pos_;
  std::array<Eigen::Vector4d, 5> planes_;  // view volume (camera frame): n.p + d >= 0
  double fx_ = 1, fy_ = 1, cx_ = 0, cy_ = 0;
};

}  // namespace activa::platform::sim
