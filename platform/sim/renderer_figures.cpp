// The camera_realism shapes of the Renderer (renderer.hpp): the shaded ball and its shadow, goal
// nets, other robots as Naos and people outside the field. Boxes and strands are convex world
// polygons through fill_world_polygon, so they clip and project like the field.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "platform/sim/renderer.hpp"
#include "platform/sim/renderer_fill.hpp"

namespace activa::platform::sim {
namespace {

using fill::kScale;
using fill::kShift;
using fill::yuv;
constexpr double kStrand = 0.01;  // metres: a net strand's width

// A colour under k times the light: RGB scaled, so Y scales and U, V scale around 128.
cv::Scalar lit(const cv::Scalar& c, double k) { return {c[0] * k, 128 + (c[1] - 128) * k, 128 + (c[2] - 128) * k}; }
// Mixed a fraction s towards white (a specular highlight is the light's colour).
cv::Scalar whiter(const cv::Scalar& c, double s) { return {c[0] + (255 - c[0]) * s, c[1] + (128 - c[1]) * s, c[2] + (128 - c[2]) * s}; }

}  // namespace

void Renderer::draw_box(const Eigen::Vector2d& o, const Eigen::Vector2d& fwd, double hd, double hw, double z0, double z1,
                        const cv::Scalar& lit_side, const cv::Scalar& shade) {
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  const Eigen::Vector2d corner[4] = {o + fwd * hd + left * hw, o - fwd * hd + left * hw, o - fwd * hd - left * hw,
                                     o + fwd * hd - left * hw};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& p = corner[i];
    const Eigen::Vector2d& q = corner[(i + 1) % 4];
    const Eigen::Vector2d mid = (p + q) / 2;
    if ((mid - o).dot(cam_pos_.head<2>() - mid) <= 0) continue;  // back face
    const Eigen::Vector3d face[4] = {{p.x(), p.y(), z0}, {q.x(), q.y(), z0}, {q.x(), q.y(), z1}, {p.x(), p.y(), z1}};
    fill_world_polygon(face, 4, i % 2 == 0 ? lit_side : shade);
  }
  if (cam_pos_.z() > z1) {
    Eigen::Vector3d top[4];
    for (int i = 0; i < 4; ++i) top[i] = Eigen::Vector3d(corner[i].x(), corner[i].y(), z1);
    fill_world_polygon(top, 4, lit_side);
  }
}

void Renderer::draw_nao(const Body& b) {
  // Proportions of a Nao in its box: legs up to 0.3 of the height, torso to 0.78 with the team
  // band across the chest, the head above.
  const Eigen::Vector2d fwd(std::cos(b.pose.z()), std::sin(b.pose.z())), left(-fwd.y(), fwd.x()), o = b.pose.head<2>();
  const double h = b.height, w = b.width, d = b.depth;
  const cv::Scalar& team = b.team == Team::Red ? c_red_ : c_blue_;
  for (const double side : {-1.0, 1.0}) draw_box(o + left * (0.25 * w * side), fwd, 0.35 * d, 0.17 * w, 0.0, 0.3 * h, c_body_, c_shade_);
  draw_box(o, fwd, 0.45 * d, 0.5 * w, 0.3 * h, 0.78 * h, c_body_, c_shade_);
  draw_box(o, fwd, 0.45 * d + 0.005, 0.5 * w + 0.005, 0.55 * h, 0.66 * h, team, lit(team, 0.8));
  draw_box(o, fwd, 0.4 * d, 0.28 * w, 0.8 * h, h, c_body_, c_shade_);
}

void Renderer::make_people(std::uint64_t seed) {
  const CameraRealism& fx = params_.realism;
  Rng rng(seed ^ 0x9E0F1Eull);
  for (int i = 0; i < fx.people; ++i) {
    Person p;
    p.s0 = rng.uniform() * 100.0;
    // A third stand still, the others walk either way at up to the configured speed.
    p.speed = rng.uniform() < 1.0 / 3 ? 0.0 : (rng.uniform() * 2 - 1) * fx.people_speed;
    p.offset = 0.3 + 1.2 * rng.uniform();
    p.shirt = yuv(fx.clothes[static_cast<std::size_t>(i) % fx.clothes.size()]);
    p.trousers = yuv(fx.trousers[static_cast<std::size_t>(i) % fx.trousers.size()]);
    people_.push_back(p);
  }
}

Eigen::Vector2d Renderer::person_position(const Person& p, double t) const {
  // Along a rectangle `offset` beyond the carpet's edge, walking round it.
  const double x = geom_.cfg.half_length() + geom_.cfg.border + p.offset, y = geom_.cfg.half_width() + geom_.cfg.border + p.offset;
  const double perimeter = 4 * (x + y);
  double s = std::fmod(p.s0 + p.speed * t, perimeter);
  if (s < 0) s += perimeter;
  if (s < 2 * x) return {-x + s, -y};
  s -= 2 * x;
  if (s < 2 * y) return {x, -y + s};
  s -= 2 * y;
  if (s < 2 * x) return {x - s, y};
  return {-x, y - (s - 2 * x)};
}

void Renderer::draw_person(const Person& p, double t) {
  const Eigen::Vector2d o = person_position(p, t);
  Eigen::Vector2d to_field = -o.normalized();  // people face the field
  const Eigen::Vector2d left(-to_field.y(), to_field.x());
  for (const double side : {-1.0, 1.0}) draw_box(o + left * (0.1 * side), to_field, 0.07, 0.06, 0.0, 0.85, p.trousers, lit(p.trousers, 0.8));
  draw_box(o, to_field, 0.12, 0.2, 0.85, 1.5, p.shirt, lit(p.shirt, 0.8));
}

void Renderer::draw_net(const Segment& seg) {
  // Strands of a mesh in the segment's vertical plane, up to its goal's crossbar.
  const GoalShape& g = geom_.goals[seg.a.x() + seg.b.x() > 0 ? 0 : 1];
  const double mesh = params_.realism.net_mesh, top = g.crossbar_height, len = (seg.b - seg.a).norm();
  if (len < 1e-6) return;
  const Eigen::Vector2d dir = (seg.b - seg.a) / len, half = dir * (kStrand / 2);
  for (double s = 0; s <= len + 1e-9; s += mesh) {
    const Eigen::Vector2d p = seg.a + dir * s;
    const Eigen::Vector3d q[4] = {{p.x() - half.x(), p.y() - half.y(), 0.0}, {p.x() + half.x(), p.y() + half.y(), 0.0},
                                  {p.x() + half.x(), p.y() + half.y(), top}, {p.x() - half.x(), p.y() - half.y(), top}};
    fill_world_polygon(q, 4, c_net_);
  }
  for (double z = mesh; z <= top + 1e-9; z += mesh) {
    const double z0 = z - kStrand / 2, z1 = z + kStrand / 2;
    const Eigen::Vector3d q[4] = {{seg.a.x(), seg.a.y(), z0}, {seg.b.x(), seg.b.y(), z0}, {seg.b.x(), seg.b.y(), z1}, {seg.a.x(), seg.a.y(), z1}};
    fill_world_polygon(q, 4, c_net_);
  }
}

void Renderer::draw_ball_shadow(const Eigen::Vector2d& ball) {
  // The light from above: a disc a little wider than the ball, darker carpet.
  constexpr int kSides = 12;
  const double r = 1.1 * geom_.cfg.ball_radius();
  Eigen::Vector3d pts[kSides];
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * std::numbers::pi * i / kSides;
    pts[i] = Eigen::Vector3d(ball.x() + r * std::cos(a), ball.y() + r * std::sin(a), 0.0);
  }
  fill_world_polygon(pts, kSides, lit(c_carpet_, params_.realism.shadow));
}

void Renderer::draw_shaded_ball(const Eigen::Vector2d& centre, const cv::Size& axes, double angle, const Eigen::Vector3d& c) {
  // Diffuse light from above in layers: the whole disc at the underside's brightness, then
  // smaller discs shifted towards the ball's top, brighter, and a specular spot near the top.
  const CameraRealism& fx = params_.realism;
  const double r = geom_.cfg.ball_radius();
  const Eigen::Vector3d top = c + rot_ * Eigen::Vector3d(0, 0, r);  // the ball's top, camera frame
  if (top.z() <= 0) return;
  const Eigen::Vector2d up = Eigen::Vector2d(cx_ + fx_ * top.x() / top.z(), cy_ + fy_ * top.y() / top.z()) - centre;
  struct Layer {
    double shift, size, light, white;
  };
  const double u = fx.ball_underside;
  const Layer layers[4] = {{0.0, 1.0, u, 0.0}, {0.2, 0.8, (1 + u) / 2, 0.0}, {0.35, 0.6, 1.0, 0.0}, {0.55, 0.18, 1.0, fx.specular}};
  for (const Layer& l : layers) {
    const Eigen::Vector2d p = centre + up * l.shift;
    const cv::Point pc(static_cast<int>(std::lround((p.x() - 0.5) * kScale)), static_cast<int>(std::lround((p.y() - 0.5) * kScale)));
    const cv::Size ax(static_cast<int>(axes.width * l.size), static_cast<int>(axes.height * l.size));
    if (l.white > 0 && (ax.width < kScale || ax.height < kScale)) continue;  // a highlight under a pixel: none
    cv::ellipse(img_, pc, ax, angle, 0, 360, whiter(lit(c_ball_, l.light), l.white), cv::FILLED, cv::LINE_8, kShift);
  }
}

}  // namespace activa::platform::sim
