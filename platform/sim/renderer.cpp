#include "platform/sim/renderer.hpp"
#include "platform/sim/renderer_fill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <opencv2/imgproc.hpp>

#include "platform/angles.hpp"

namespace activa::platform::sim {
namespace {

using fill::kScale;
using fill::kShift;
using fill::yuv;
constexpr double kNear = 0.02;     // metres: nearer parts are clipped away
constexpr double kGuard = 64.0;    // pixels beyond the image edge kept by clipping (keeps ints small)
constexpr int kMaxPoly = 24;
constexpr std::size_t kNoiseSize = 1 << 20;  // > one frame's bytes, so noise does not repeat in a frame

}  // namespace

Renderer::Renderer(const FieldGeometry& geom, const SimParams& params, std::uint64_t seed)
    : geom_(geom),
      params_(params),
      gain_(params.gain),
      rng_(seed),
      drift_(seed, params.realism.exposure_drift, params.realism.white_balance_drift, params.realism.drift_period) {
  const Colours& c = params.colours;
  c_ball_ = yuv(c.ball);
  c_carpet_ = yuv(c.carpet);
  c_line_ = yuv(c.line);
  c_yellow_ = yuv(c.yellow);
  c_sky_ = yuv(c.sky_blue);
  c_wall_ = yuv(c.wall);
  c_body_ = yuv(c.robot_body);
  c_shade_ = yuv(c.robot_shade);
  c_red_ = yuv(c.team_red);
  c_blue_ = yuv(c.team_blue);
  c_net_ = yuv(params.realism.net);
  set_noise_sigma(params.noise_sigma);
  items_.reserve(64 + geom.nets.size() + 32);
  if (params_.realism[Realism::People]) make_people(seed);
}

void Renderer::set_previous_camera(CameraId camera, const Eigen::Isometry3d& world_T_camera, double stamp) {
  seen_[static_cast<int>(camera) & 1] = {world_T_camera.linear(), stamp, true};
}

void Renderer::set_noise_sigma(double sigma) {
  noise_sigma_ = sigma;
  noise_.assign(sigma > 0 ? kNoiseSize : 0, 0);
  for (auto& n : noise_) n = static_cast<std::int8_t>(std::clamp(std::lround(rng_.gaussian() * sigma), -127L, 127L));
}

void Renderer::setup_camera(const Eigen::Isometry3d& world_T_camera, const CameraIntrinsics& in) {
  rot_ = world_T_camera.linear().transpose();
  cam_pos_ = world_T_camera.translation();
  trans_ = -rot_ * cam_pos_;
  fx_ = (in.width / 2.0) / std::tan(in.hfov / 2.0);
  fy_ = (in.height / 2.0) / std::tan(in.vfov / 2.0);
  cx_ = in.width / 2.0;
  cy_ = in.height / 2.0;
  const double u0 = -kGuard, u1 = in.width + kGuard, v0 = -kGuard, v1 = in.height + kGuard;
  planes_[0] = Eigen::Vector4d(0, 0, 1, -kNear);
  planes_[1] = Eigen::Vector4d(fx_, 0, cx_ - u0, 0);   // u >= u0
  planes_[2] = Eigen::Vector4d(-fx_, 0, u1 - cx_, 0);  // u <= u1
  planes_[3] = Eigen::Vector4d(0, fy_, cy_ - v0, 0);   // v >= v0
  planes_[4] = Eigen::Vector4d(0, -fy_, v1 - cy_, 0);  // v <= v1
}

void Renderer::fill_world_polygon(const Eigen::Vector3d* pts, int n, const cv::Scalar& colour) {
  std::array<Eigen::Vector3d, kMaxPoly> a, b;
  int na = 0;
  for (int i = 0; i < n && i < kMaxPoly; ++i) a[na++] = rot_ * pts[i] + trans_;
  // Sutherland-Hodgman against each plane of the view volume.
  for (const Eigen::Vector4d& pl : planes_) {
    int nb = 0;
    for (int i = 0; i < na; ++i) {
      const Eigen::Vector3d& p = a[i];
      const Eigen::Vector3d& q = a[(i + 1) % na];
      const double dp = pl.head<3>().dot(p) + pl.w(), dq = pl.head<3>().dot(q) + pl.w();
      if (dp >= 0 && nb < kMaxPoly) b[nb++] = p;
      if ((dp >= 0) != (dq >= 0) && nb < kMaxPoly) b[nb++] = p + (q - p) * (dp / (dp - dq));
    }
    std::swap(a, b);
    na = nb;
    if (na < 3) return;
  }
  std::array<cv::Point, kMaxPoly> px;
  for (int i = 0; i < na; ++i) {
    // Continuous image coordinates put pixel centres at +0.5; OpenCV puts them at integers.
    const double u = cx_ + fx_ * a[i].x() / a[i].z() - 0.5;
    const double v = cy_ + fy_ * a[i].y() / a[i].z() - 0.5;
    px[i] = cv::Point(static_cast<int>(std::lround(u * kScale)), static_cast<int>(std::lround(v * kScale)));
  }
  cv::fillConvexPoly(img_, px.data(), na, colour, cv::LINE_8, kShift);
}

void Renderer::draw_post(const Post& p, const cv::Scalar& colour) {
  // A cylinder seen from the side: the quad of its silhouette, facing the camera.
  Eigen::Vector2d d = p.centre - cam_pos_.head<2>();
  if (d.norm() < 1e-6) return;
  d.normalize();
  const Eigen::Vector2d side = Eigen::Vector2d(-d.y(), d.x()) * p.radius;
  const Eigen::Vector2d l = p.centre + side, r = p.centre - side;
  const Eigen::Vector3d q[4] = {{l.x(), l.y(), 0.0}, {r.x(), r.y(), 0.0}, {r.x(), r.y(), p.height}, {l.x(), l.y(), p.height}};
  fill_world_polygon(q, 4, colour);
}

void Renderer::draw_crossbar(const GoalShape& g, const cv::Scalar& colour) {
  const Eigen::Vector2d a = g.posts[0].centre, b = g.posts[1].centre;
  const double top = g.crossbar_height, bottom = top - 2 * g.bar_radius;
  const Eigen::Vector3d q[4] = {{a.x(), a.y(), bottom}, {b.x(), b.y(), bottom}, {b.x(), b.y(), top}, {a.x(), a.y(), top}};
  fill_world_polygon(q, 4, colour);
}

void Renderer::draw_body(const Body& body) {
  // Robots are boxes (depth along the heading, width across), with a team-coloured band.
  const double c = std::cos(body.pose.z()), s = std::sin(body.pose.z());
  const Eigen::Vector2d fwd(c, s), left(-s, c), o = body.pose.head<2>();
  const double hd = body.depth / 2, hw = body.width / 2;
  const double h = body.fallen ? body.depth : body.height;  // lying: as high as the torso is deep
  const Eigen::Vector2d corner[4] = {o + fwd * hd + left * hw, o - fwd * hd + left * hw, o - fwd * hd - left * hw,
                                     o + fwd * hd - left * hw};
  const cv::Scalar team = body.team == Team::Red ? c_red_ : c_blue_;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& p = corner[i];
    const Eigen::Vector2d& q = corner[(i + 1) % 4];
    const Eigen::Vector2d mid = (p + q) / 2, outward = mid - o;
    if (outward.dot(cam_pos_.head<2>() - mid) <= 0) continue;  // back face
    const cv::Scalar& shade = (i % 2 == 0) ? c_body_ : c_shade_;
    const Eigen::Vector3d face[4] = {{p.x(), p.y(), 0}, {q.x(), q.y(), 0}, {q.x(), q.y(), h}, {p.x(), p.y(), h}};
    fill_world_polygon(face, 4, shade);
    const double b0 = 0.55 * h, b1 = 0.7 * h;
    const Eigen::Vector3d band[4] = {{p.x(), p.y(), b0}, {q.x(), q.y(), b0}, {q.x(), q.y(), b1}, {p.x(), p.y(), b1}};
    fill_world_polygon(band, 4, team);
  }
  if (cam_pos_.z() > h) {
    Eigen::Vector3d top[4];
    for (int i = 0; i < 4; ++i) top[i] = Eigen::Vector3d(corner[i].x(), corner[i].y(), h);
    fill_world_polygon(top, 4, c_body_);
  }
}

void Renderer::draw_ball(const Eigen::Vector2d& ball) {
  const double r = geom_.cfg.ball_radius();
  const Eigen::Vector3d c = rot_ * Eigen::Vector3d(ball.x(), ball.y(), r) + trans_;
  if (c.z() < r + kNear) return;
  // The silhouette of a sphere is the conic where the tangent cone meets the image plane:
  // rays d with (d.c)^2 = |d|^2 (|c|^2 - r^2). In pixels d = K^-1 [u v 1]^T.
  const Eigen::Matrix3d m = c * c.transpose() - (c.squaredNorm() - r * r) * Eigen::Matrix3d::Identity();
  Eigen::Matrix3d kinv;
  kinv << 1 / fx_, 0, -cx_ / fx_, 0, 1 / fy_, -cy_ / fy_, 0, 0, 1;
  const Eigen::Matrix3d conic = kinv.transpose() * m * kinv;
  const Eigen::Matrix2d a = conic.topLeftCorner<2, 2>();
  const Eigen::Vector2d b = conic.topRightCorner<2, 1>();
  if (std::abs(a.determinant()) < 1e-18) return;
  const Eigen::Vector2d centre = -a.inverse() * b;
  const double f0 = conic(2, 2) + b.dot(centre);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(a);
  const Eigen::Vector2d lam = es.eigenvalues();
  const double s0 = -f0 / lam(0), s1 = -f0 / lam(1);
  if (s0 <= 0 || s1 <= 0) return;
  const double ax0 = std::sqrt(s0), ax1 = std::sqrt(s1);
  if (ax0 > 4000 || ax1 > 4000) return;
  const Eigen::Vector2d e0 = es.eigenvectors().col(0);
  const double angle = degrees(std::atan2(e0.y(), e0.x()));
  const cv::Point pc(static_cast<int>(std::lround((centre.x() - 0.5) * kScale)),
                     static_cast<int>(std::lround((centre.y() - 0.5) * kScale)));
  const cv::Size axes(static_cast<int>(std::lround(ax0 * kScale)), static_cast<int>(std::lround(ax1 * kScale)));
  if (params_.realism[Realism::Shading])
    draw_shaded_ball(centre, axes, angle, c);
  else
    cv::ellipse(img_, pc, axes, angle, 0, 360, c_ball_, cv::FILLED, cv::LINE_8, kShift);
}

void Renderer::render(const Eigen::Isometry3d& world_T_camera, const CameraIntrinsics& in, const Eigen::Vector2d& ball,
                      const std::vector<Body>& bodies, std::size_t skip, Frame& out) {
  if (img_.cols != in.width || img_.rows != in.height) img_.create(in.height, in.width, CV_8UC3);
  setup_camera(world_T_camera, in);
  img_.setTo(c_wall_);

  auto ground = [&](const GroundQuad& q, const cv::Scalar& col) {
    const Eigen::Vector3d p[4] = {{q.corners[0].x(), q.corners[0].y(), 0.0},
                                  {q.corners[1].x(), q.corners[1].y(), 0.0},
                                  {q.corners[2].x(), q.corners[2].y(), 0.0},
                                  {q.corners[3].x(), q.corners[3].y(), 0.0}};
    fill_world_polygon(p, 4, col);
  };
  ground(geom_.carpet, c_carpet_);
  for (const GroundQuad& q : geom_.lines) ground(q, c_line_);
  const CameraRealism& fx = params_.realism;
  if (fx[Realism::Shading]) draw_ball_shadow(ball);

  // Upright things, far to near.
  items_.clear();
  const Eigen::Vector2d cam = cam_pos_.head<2>();
  for (int g = 0; g < 2; ++g) {
    for (int p = 0; p < 2; ++p) items_.push_back({(geom_.goals[g].posts[p].centre - cam).norm(), 0, g * 2 + p});
    const Eigen::Vector2d mid = (geom_.goals[g].posts[0].centre + geom_.goals[g].posts[1].centre) / 2;
    items_.push_back({(mid - cam).norm() + 0.05, 1, g});  // the bar goes behind its posts
  }
  for (std::size_t i = 0; i < bodies.size() && items_.size() < items_.capacity(); ++i)
    if (i != skip) items_.push_back({(bodies[i].pose.head<2>() - cam).norm(), 2, static_cast<int>(i)});
  items_.push_back({(ball - cam).norm(), 3, 0});
  if (fx[Realism::Nets])
    for (std::size_t i = 0; i < geom_.nets.size(); ++i)
      items_.push_back({((geom_.nets[i].a + geom_.nets[i].b) / 2 - cam).norm() + 0.1, 5, static_cast<int>(i)});
  for (std::size_t i = 0; i < people_.size(); ++i)
    items_.push_back({(person_position(people_[i], out.stamp) - cam).norm(), 4, static_cast<int>(i)});
  std::sort(items_.begin(), items_.end(), [](const Item& x, const Item& y) { return x.dist > y.dist; });
  for (const Item& it : items_) {
    switch (it.kind) {
      case 0: {
        const GoalShape& g = geom_.goals[it.index / 2];
        draw_post(g.posts[it.index % 2], g.colour == GoalColour::Yellow ? c_yellow_ : c_sky_);
        break;
      }
      case 1: {
        const GoalShape& g = geom_.goals[it.index];
        draw_crossbar(g, g.colour == GoalColour::Yellow ? c_yellow_ : c_sky_);
        break;
      }
      case 2:
        if (fx[Realism::Robots] && !bodies[it.index].fallen)
          draw_nao(bodies[it.index]);
        else
          draw_body(bodies[it.index]);
        break;
      case 4:
        draw_person(people_[it.index], out.stamp);
        break;
      case 5:
        draw_net(geom_.nets[it.index]);
        break;
      default:
        draw_ball(ball);
    }
  }
  blur(out);
  if (fx[Realism::Vignetting] && vignette_.size() != static_cast<std::size_t>(in.width) * in.height) {
    vignetting_map(in.width, in.height, fx.corner_brightness, vignette_);
    const auto [lo, hi] = std::minmax_element(vignette_.begin(), vignette_.end());
    vig_lo_ = *lo;
    vig_step_ = (*hi - *lo) / 255.0f;
    vig_level_.resize(vignette_.size());
    for (std::size_t i = 0; i < vignette_.size(); ++i)
      vig_level_[i] = static_cast<std::uint8_t>(vig_step_ > 0 ? std::lround((vignette_[i] - vig_lo_) / vig_step_) : 0);
  }
  pack(out);
}

void Renderer::blur(const Frame& out) {
  SeenCamera& seen = seen_[static_cast<int>(out.camera) & 1];
  blur_px_.setZero();
  // A camera's previous frame more than a few frames ago says nothing about its turn now.
  if (params_.realism[Realism::MotionBlur] && seen.valid && out.stamp > seen.stamp && out.stamp - seen.stamp < 0.2) {
    const Eigen::Vector3d w = angular_velocity(seen.world_R_camera, rot_.transpose(), out.stamp - seen.stamp);
    const double t = params_.realism.exposure_time, cap = params_.realism.max_blur_px;
    // A turn about the camera's y axis (down) sweeps the image along x, one about x along y.
    blur_px_ = Eigen::Vector2d(std::min(std::abs(w.y()) * fx_ * t, cap), std::min(std::abs(w.x()) * fy_ * t, cap));
    blur_.apply(img_, blur_px_.x(), blur_px_.y());
  }
  seen = {rot_.transpose(), out.stamp, true};
}

void Renderer::pack(Frame& out) {
  out.width = img_.cols;
  out.height = img_.rows;
  out.yuyv.resize(static_cast<std::size_t>(img_.cols) * img_.rows * 2);
  const std::size_t pairs = out.yuyv.size() / 4;
  const std::uint8_t* s = img_.ptr<std::uint8_t>(0);  // continuous: created by us
  std::uint8_t* d = out.yuyv.data();
  const CameraRealism& fx = params_.realism;
  if (fx[Realism::Vignetting] || fx[Realism::Drift]) {
    // Light times the pixel's vignetting and the run's exposure (Y, and U, V around 128 alike, as
    // a scaled RGB), then the white balance's tint in proportion to the luminance.
    // In integers (a float loop here cost ~3x the rest of the frame): the factor of each of the
    // 256 vignetting levels times this frame's gain in Q14, so a pixel is a byte lookup, a
    // multiply and a shift; chroma and tint are summed in Q15 and rounded once. The levels are
    // at most 0.9 / 255 apart, so Y moves by under 0.7 of a level at worst (corner 0.1, +50 %
    // exposure) against the float formula, far inside the noise (sigma 3).
    const bool drift = fx[Realism::Drift], vig = fx[Realism::Vignetting] && vig_level_.size() == pairs * 2;
    const double g = gain_ * (drift ? drift_.exposure(out.stamp) : 1.0);
    constexpr int kQ = 14;
    for (int l = 0; l < 256; ++l)
      level_gain_[l] = static_cast<std::int32_t>(std::lround(g * (vig ? vig_lo_ + vig_step_ * l : 1.0f) * (1 << kQ)));
    // tu x mean Y in Q15 is tu x 2^14 x (y0 + y1).
    const std::int32_t tu = drift ? static_cast<std::int32_t>(std::lround(drift_.u(out.stamp) * (1 << kQ))) : 0;
    const std::int32_t tv = drift ? static_cast<std::int32_t>(std::lround(drift_.v(out.stamp) * (1 << kQ))) : 0;
    constexpr std::int32_t kHalf = 1 << (kQ - 1), kMid = (128 << (kQ + 1)) + (1 << kQ);  // 128.5 in Q15
    auto byte = [](std::int32_t x) { return static_cast<std::uint8_t>(std::clamp(x, 0, 255)); };
    // Locals, not the captured s and d: the byte stores may alias anything they point through.
    auto run = [pairs, tu, tv, byte, src = s, dst = d, lv = vig_level_.data(), lg = level_gain_.data()](auto with_levels) {
      const std::uint8_t* s = src;
      std::uint8_t* d = dst;
      const std::int32_t flat = lg[0];
      for (std::size_t i = 0; i < pairs; ++i, s += 6, d += 4) {
        std::int32_t f0 = flat, f1 = flat;
        if constexpr (decltype(with_levels)::value) {
          f0 = lg[lv[2 * i]];
          f1 = lg[lv[2 * i + 1]];
        }
        // The tint reads Y before the clip, as the float formula did.
        const std::int32_t y0 = (s[0] * f0 + kHalf) >> kQ, y1 = (s[3] * f1 + kHalf) >> kQ;
        // (s1 + s4 - 256) x (f0 + f1) / 2 in Q14 is (mean U - 128) x mean factor in Q15.
        const std::int32_t fm = (f0 + f1) >> 1, ysum = y0 + y1;
        d[0] = static_cast<std::uint8_t>(std::min(y0, 255));
        d[1] = byte((kMid + (s[1] + s[4] - 256) * fm + tu * ysum) >> (kQ + 1));
        d[2] = static_cast<std::uint8_t>(std::min(y1, 255));
        d[3] = byte((kMid + (s[2] + s[5] - 256) * fm + tv * ysum) >> (kQ + 1));
      }
    };
    if (vig)
      run(std::true_type{});
    else
      run(std::false_type{});
  } else if (gain_ == 1.0) {
    for (std::size_t i = 0; i < pairs; ++i, s += 6, d += 4) {
      d[0] = s[0];
      d[1] = static_cast<std::uint8_t>((s[1] + s[4] + 1) >> 1);
      d[2] = s[3];
      d[3] = static_cast<std::uint8_t>((s[2] + s[5] + 1) >> 1);
    }
  } else {
    std::array<std::uint8_t, 256> ylut, clut;
    for (int i = 0; i < 256; ++i) {
      ylut[i] = static_cast<std::uint8_t>(std::clamp(std::lround(i * gain_), 0L, 255L));
      clut[i] = static_cast<std::uint8_t>(std::clamp(std::lround(128 + (i - 128) * gain_), 0L, 255L));
    }
    for (std::size_t i = 0; i < pairs; ++i, s += 6, d += 4) {
      d[0] = ylut[s[0]];
      d[1] = clut[(s[1] + s[4] + 1) >> 1];
      d[2] = ylut[s[3]];
      d[3] = clut[(s[2] + s[5] + 1) >> 1];
    }
  }
  if (noise_.empty()) return;
  // A second, branch-free pass over contiguous bytes, which the compiler vectorises.
  const std::size_t bytes = out.yuyv.size();
  const std::size_t chunk = kNoiseSize - 1;
  std::uint8_t* p = out.yuyv.data();
  for (std::size_t done = 0; done < bytes;) {
    const std::size_t k = static_cast<std::size_t>(rng_.next() % (kNoiseSize - chunk / 2));
    const std::size_t n = std::min(bytes - done, kNoiseSize - k);
    const std::int8_t* z = noise_.data() + k;
    for (std::size_t i = 0; i < n; ++i) p[done + i] = static_cast<std::uint8_t>(std::clamp(p[done + i] + z[i], 0, 255));
    done += n;
  }
}

}  // namespace activa::platform::sim
