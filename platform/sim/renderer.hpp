// Renders what a camera sees of the simulated field, straight into YUV422 (YUYV).
// Shapes are drawn in YUV colours into a 3-channel image with OpenCV's convex-polygon and
// ellipse fills (painter's order, far to near), then packed to YUYV with gain and noise.
// The sim config's camera_realism effects (camera_realism.hpp) add the shaded ball, nets, Naos
// and people (renderer_figures.cpp) and blur, vignetting and drift (image_effects.hpp); they
// read the frame's stamp and camera (set before render) for the drift, the walkers and the
// camera's turn since its last frame. All buffers are allocated once; a frame costs no heap
// allocation.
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
#include "platform/sim/image_effects.hpp"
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

  void set_noise_sigma(double sigma);
  // As if `camera` had been at world_T_camera at `stamp`: the next frame of it is blurred by the
  // turn since (for single frames rendered out of a run, e.g. the accuracy tests).
  void set_previous_camera(CameraId camera, const Eigen::Isometry3d& world_T_camera, double stamp);
  // The last frame's motion blur, pixels along x and y.
  Eigen::Vector2d blur_px() const { return blur_px_; }
  const CameraRealism& realism() const { return params_.realism; }
  void set_gain(double gain) { gain_ = gain; }

 private:
  struct Item {
    double dist;
    int kind;  // 0 post, 1 crossbar, 2 body, 3 ball, 4 person, 5 net
    int index;
  };
  struct Person {
    double s0, speed, offset;  // place along the path around the carpet, m/s, metres beyond it
    cv::Scalar shirt, trousers;
  };
  struct SeenCamera {
    Eigen::Matrix3d world_R_camera = Eigen::Matrix3d::Identity();
    double stamp = 0.0;
    bool valid = false;
  };

  void setup_camera(const Eigen::Isometry3d& world_T_camera, const CameraIntrinsics& in);
  // Clips a convex polygon (world points) to the view volume and fills it.
  void fill_world_polygon(const Eigen::Vector3d* pts, int n, const cv::Scalar& colour);
  void draw_post(const Post& p, const cv::Scalar& colour);
  void draw_crossbar(const GoalShape& g, const cv::Scalar& colour);
  void draw_body(const Body& b);
  void draw_ball(const Eigen::Vector2d& ball);
  // renderer_figures.cpp: the camera_realism shapes.
  void draw_box(const Eigen::Vector2d& o, const Eigen::Vector2d& fwd, double hd, double hw, double z0, double z1,
                const cv::Scalar& lit, const cv::Scalar& shade);
  void draw_nao(const Body& b);
  Eigen::Vector2d person_position(const Person& p, double t) const;
  void draw_person(const Person& p, double t);
  void draw_net(const Segment& s);
  void draw_ball_shadow(const Eigen::Vector2d& ball);
  void draw_shaded_ball(const Eigen::Vector2d& centre, const cv::Size& axes, double angle, const Eigen::Vector3d& c);
  void make_people(std::uint64_t seed);
  void blur(const Frame& out);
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
  std::vector<Person> people_;
  cv::Scalar c_net_;
  MotionBlur blur_;
  Eigen::Vector2d blur_px_ = Eigen::Vector2d::Zero();
  std::array<SeenCamera, 2> seen_;
  std::vector<float> vignette_;  // per pixel; empty: off
  // pack's fast path: vignette_ quantised to 256 levels evenly over [vig_lo_, 1] (one byte a
  // pixel, built with the map), and per frame each level's gain x factor in Q14 fixed point.
  std::vector<std::uint8_t> vig_level_;
  float vig_lo_ = 1.0f, vig_step_ = 0.0f;
  std::array<std::int32_t, 256> level_gain_{};
  Drift drift_;

  // Per-frame camera state.
  Eigen::Matrix3d rot_;  // camera_R_world
  Eigen::Vector3d trans_;
  Eigen::Vector3d cam_pos_;
  std::array<Eigen::Vector4d, 5> planes_;  // view volume (camera frame): n.p + d >= 0
  double fx_ = 1, fy_ = 1, cx_ = 0, cy_ = 0;
};

}  // namespace activa::platform::sim
