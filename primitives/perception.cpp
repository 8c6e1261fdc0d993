// Perception (paper 5.1): takes the selected camera's frame, finds the stimulus of interest and
// makes it available to whoever reads it. Modulations: camera and stimulus. The ball's ground
// position and the robot pose from a goal reuse the image detection and cost under a
// microsecond, so they come with their image stimulus ("ball" and "goals") rather than as
// stimuli of their own.
#include <cmath>
#include <stdexcept>
#include <utility>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/angles.hpp"
#include "platform/field_config.hpp"
#include "platform/paths.hpp"
#include "platform/robot.hpp"
#include "primitives/vision/geometry.hpp"
#include "primitives/calibration_swap.hpp"
#include "primitives/perception_observer.hpp"
#include "primitives/perception_settings.hpp"
#include "primitives/vision/vision.hpp"

namespace activa::perception {

enum class CameraChoice { Bottom, Top };
enum class StimulusChoice { Ball, Goals, AnyBall, Everything };

namespace {
}

std::string default_calibration_path() { return ACTIVA_PERCEPTION_CALIBRATION_DIR "/sim.yaml"; }

class Perception : public Component {
 public:
  Perception() : Component(30.0) {}

  EnumIn<CameraChoice> camera = enum_in<CameraChoice>("camera", {"bottom", "top"}, CameraChoice::Bottom);
  EnumIn<StimulusChoice> stimulus =
      enum_in<StimulusChoice>("stimulus", {"ball", "goals", "any_ball", "everything"}, StimulusChoice::Ball,
                              "only this is computed; any_ball: non-green ball-like blobs under the horizon; "
                              "everything: ball and goals (tools such as activa perceive; costs both)");

  BoolOut ball_visible = bool_out("ball_visible");
  NumberOut ball_x = number_out("ball_x", "normalised image x, -1 left edge .. +1 right edge");
  NumberOut ball_y = number_out("ball_y", "normalised image y, -1 top .. +1 bottom");
  NumberOut ball_width = number_out("ball_width", "pixels");
  BoolOut ball_on_ground_valid = bool_out("ball_ground_valid");
  NumberOut ball_ground_x = number_out("ball_ground_x", "m, robot frame, forward");
  NumberOut ball_ground_y = number_out("ball_ground_y", "m, robot frame, left");
  NumberOut ball_distance = number_out("ball_distance", "m on the ground");
  NumberOut ball_bearing = number_out("ball_bearing_deg", "left positive");
  NumberOut ball_age = number_out("ball_age", "s since the ball was last seen");
  BoolOut blue_visible = bool_out("blue_goal_visible");
  NumberOut blue_x = number_out("blue_goal_x");
  NumberOut blue_y = number_out("blue_goal_y");
  // Bearings (robot frame, deg, left positive) through the camera pose of the frame itself, so a
  // sweeping head adds no lag: of the goal's centre and of its sides, each when it is inside the
  // image (not cut by its border). A close goal is wider than the image, and its posts may be
  // seen apart: over a sweep, the outermost sides seen are the gap between the posts as seen
  // from where the robot stands, without a pose.
  NumberOut blue_bearing = number_out("blue_goal_bearing_deg");
  BoolOut blue_posts = bool_out("blue_goal_posts", "both posts in the image: the sides are the goal's");
  BoolOut blue_left_in = bool_out("blue_goal_left_in", "the goal's left side is inside the image");
  NumberOut blue_left = number_out("blue_goal_left_deg", "bearing of the goal's left side");
  BoolOut blue_right_in = bool_out("blue_goal_right_in");
  NumberOut blue_right = number_out("blue_goal_right_deg", "bearing of its right side");
  BoolOut yellow_visible = bool_out("yellow_goal_visible");
  NumberOut yellow_x = number_out("yellow_goal_x");
  NumberOut yellow_y = number_out("yellow_goal_y");
  NumberOut yellow_bearing = number_out("yellow_goal_bearing_deg");
  BoolOut yellow_posts = bool_out("yellow_goal_posts");
  BoolOut yellow_left_in = bool_out("yellow_goal_left_in");
  NumberOut yellow_left = number_out("yellow_goal_left_deg");
  BoolOut yellow_right_in = bool_out("yellow_goal_right_in");
  NumberOut yellow_right = number_out("yellow_goal_right_deg");
  BoolOut pose_valid = bool_out("pose_valid", "robot pose from a goal with both posts");
  NumberOut pose_x = number_out("pose_x", "m, field frame");
  NumberOut pose_y = number_out("pose_y");
  NumberOut pose_theta = number_out("pose_theta_deg");
  EnumOut<CameraChoice> active_camera = enum_out<CameraChoice>("active_camera", {"bottom", "top"});
  BoolOut frame_fresh = bool_out("frame_fresh", "a new frame was processed in the last step");

  void on_prepare(const Context& ctx) override { load(ctx); }
  void on_start(const Context& ctx) override { load(ctx); }

  void load(const Context& ctx) {
    if (loaded_) return;
    const auto* settings = ctx.find<PerceptionSettings>();
    const std::string cal = settings && !settings->calibration.empty() ? settings->calibration : default_calibration_path();
    if (const Diagnostics d = vision_.load_calibration(cal); has_errors(d)) throw std::runtime_error(to_text(d));
    const std::string field_path =
        settings && !settings->field.empty() ? settings->field : platform::default_field_config_path();
    auto field = platform::load_field_config(field_path);
    if (!field) throw std::runtime_error(field.message());
    field_ = *field.value;
    if (settings && settings->attacks_minus_x) std::swap(field_.plus_x_goal, field_.minus_x_goal);
    loaded_ = true;
  }

  void step(const Context& ctx) override {
    if (!loaded_) load(ctx);  // a failed start retries, so the error is reported, not a silent blind robot
    auto& robot = ctx.get<platform::Robot>();
    const platform::CameraId want = camera == CameraChoice::Top ? platform::CameraId::Top : platform::CameraId::Bottom;
    if (robot.selected_camera() != want) robot.select_camera(want);
    active_camera.set(robot.selected_camera() == platform::CameraId::Top ? CameraChoice::Top : CameraChoice::Bottom);
    const platform::Frame* f = robot.latest_frame();
    frame_fresh.set(false);
    if (!f || f->camera != want) {  // switching cameras: no image, nothing seen
      ball_visible.set(false);
      blue_visible.set(false);
      yellow_visible.set(false);
      pose_valid.set(false);
      age(ctx);
      return;
    }
    if (f->seq == last_seq_ && seen_frame_) return;  // no new image: keep what was seen
    last_seq_ = f->seq;
    seen_frame_ = true;
    frame_fresh.set(true);
    const StimulusChoice s = stimulus;
    const Stimulus which = s == StimulusChoice::Goals        ? Stimulus::Goals
                           : s == StimulusChoice::AnyBall    ? Stimulus::AnyBall
                           : s == StimulusChoice::Everything ? Stimulus::Everything
                                                             : Stimulus::Ball;
    // A table applied from the Manager comes in here, between two frames.
    if (auto* swap = ctx.find<CalibrationSwap>()) swap->take(vision_);
    const Detections& d = vision_.process(*f, which);
    if (const auto* obs = ctx.find<PerceptionObserver>(); obs && obs->on_frame) obs->on_frame(*f, vision_);
    const PinholeCamera cam = PinholeCamera::from(robot.intrinsics(want), f->width, f->height);
    const Eigen::Isometry3d pose = robot.camera_pose(want);
    publish_ball(d, s != StimulusChoice::Goals, cam, pose, ctx);
    publish_goals(d, s == StimulusChoice::Goals || s == StimulusChoice::Everything, cam, pose);
  }

 private:
  void age(const Context& ctx) {
    if (last_ball_t_ >= 0) ball_age.set(ctx.t() - last_ball_t_);
  }

  void publish_ball(const Detections& d, bool asked, const PinholeCamera& cam, const Eigen::Isometry3d& pose,
                    const Context& ctx) {
    const Detection& b = d.ball;
    ball_visible.set(asked && b.visible);
    if (!asked || !b.visible) {
      ball_on_ground_valid.set(false);
      age(ctx);
      return;
    }
    last_ball_t_ = ctx.t();
    ball_age.set(0);
    ball_x.set(b.x);
    ball_y.set(b.y);
    ball_width.set(b.x1 - b.x0 + 1);
    const auto g = ball_on_ground(b, pose, cam, field_.ball_radius());
    ball_on_ground_valid.set(g.has_value());
    if (g) {
      ball_ground_x.set(g->x());
      ball_ground_y.set(g->y());
      ball_distance.set(g->norm());
      ball_bearing.set(platform::degrees(std::atan2(g->y(), g->x())));
    }
  }

  void publish_goals(const Detections& d, bool asked, const PinholeCamera& cam, const Eigen::Isometry3d& pose) {
    blue_visible.set(asked && d.blue_goal.visible);
    yellow_visible.set(asked && d.yellow_goal.visible);
    pose_valid.set(false);
    for (BoolOut* in : {&blue_posts, &blue_left_in, &blue_right_in, &yellow_posts, &yellow_left_in, &yellow_right_in})
      in->set(false);
    if (!asked) return;
    if (d.blue_goal.visible) {
      blue_x.set(d.blue_goal.x);
      blue_y.set(d.blue_goal.y);
      publish_sides(d.blue_goal, cam, pose, blue_bearing, {&blue_posts, &blue_left_in, &blue_left, &blue_right_in, &blue_right});
    }
    if (d.yellow_goal.visible) {
      yellow_x.set(d.yellow_goal.x);
      yellow_y.set(d.yellow_goal.y);
      publish_sides(d.yellow_goal, cam, pose, yellow_bearing, {&yellow_posts, &yellow_left_in, &yellow_left, &yellow_right_in, &yellow_right});
    }
    for (const Detection* g : {&d.blue_goal, &d.yellow_goal}) {
      if (!g->visible || !g->posts_visible) continue;
      const auto p = pose_from_goal(*g, pose, cam, posts_of(*g));
      // A post's foot near the horizon puts it metres too far, and so the robot off the field
      // (seen in the simulator: 4.7 m off at the centre spot); a robot stands on the carpet.
      if (p && on_carpet(p->pose.x, p->pose.y)) {
        pose_valid.set(true);
        pose_x.set(p->pose.x);
        pose_y.set(p->pose.y);
        pose_theta.set(platform::degrees(p->pose.theta));
        break;
      }
    }
  }

  // The bearing of image point (u, v) (pixel index coordinates) in the robot frame.
  static double bearing_of(const PinholeCamera& cam, const Eigen::Isometry3d& pose, double u, double v) {
    const Eigen::Vector3d r = pose.linear() * cam.ray(u, v);
    return platform::degrees(std::atan2(r.y(), r.x()));
  }

  struct SideOutputs {
    BoolOut* posts;
    BoolOut* left_in;
    NumberOut* left;
    BoolOut* right_in;
    NumberOut* right;
  };
  // A side cut by the image border is not the goal's side: inside only with a pixel of margin.
  static void publish_sides(const Detection& g, const PinholeCamera& cam, const Eigen::Isometry3d& pose,
                            NumberOut& bearing, const SideOutputs& out) {
    bearing.set(bearing_of(cam, pose, g.cx, g.cy));
    out.posts->set(g.posts_visible);
    out.left_in->set(g.x0 > 0);
    out.left->set(bearing_of(cam, pose, g.x0 - 0.5, g.cy));
    out.right_in->set(g.x1 < cam.width - 1);
    out.right->set(bearing_of(cam, pose, g.x1 + 0.5, g.cy));
  }

  bool on_carpet(double x, double y) const {
    return std::abs(x) <= field_.half_length() + field_.border && std::abs(y) <= field_.half_width() + field_.border;
  }

  // The posts' bottoms in the field frame, left and right as seen facing the goal from the field.
  GoalPosts posts_of(const Detection& g) const {
    const bool blue = g.cls == ColourClass::Blue;
    const bool plus_x = blue == (field_.plus_x_goal == platform::GoalColour::SkyBlue);
    const double x = plus_x ? field_.half_length() : -field_.half_length();
    const double w = field_.goal_width / 2;
    return plus_x ? GoalPosts{{x, w}, {x, -w}} : GoalPosts{{x, -w}, {x, w}};
  }

  Vision vision_;
  platform::FieldConfig field_;
  bool loaded_ = false;
  bool seen_frame_ = false;
  std::uint64_t last_seq_ = 0;
  double last_ball_t_ = -1;
};

ACTIVA_REGISTER_COMPONENT(Perception);

}  // namespace activa::perception
