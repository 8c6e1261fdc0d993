#include "platform/sim/run_pictures.hpp"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace activa::platform {
namespace {
cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }
}  // namespace

Replay::Replay(const FieldConfig& field, const SimParams& sim, double px_per_m)
    : geom_(field), sim_(sim), scale_(px_per_m) {
  size_ = cv::Size(static_cast<int>(std::ceil((field.length + 2 * field.border) * scale_)),
                   static_cast<int>(std::ceil((field.width + 2 * field.border) * scale_)) + 24);
}

cv::Point Replay::to_px(const Eigen::Vector2d& p) const {
  const FieldConfig& f = geom_.cfg;
  // Image y goes down, field y goes left (up in the picture).
  return cv::Point(static_cast<int>(std::lround((p.x() + f.half_length() + f.border) * scale_)),
                   static_cast<int>(std::lround((f.half_width() + f.border - p.y()) * scale_)));
}

void Replay::draw_field(cv::Mat& img) const {
  const Colours& c = sim_.colours;
  img.setTo(bgr(c.wall));
  auto poly = [&](const sim::GroundQuad& q, const cv::Scalar& col) {
    cv::Point pts[4];
    for (int i = 0; i < 4; ++i) pts[i] = to_px(q.corners[i]);
    cv::fillConvexPoly(img, pts, 4, col, cv::LINE_AA);
  };
  poly(geom_.carpet, bgr(c.carpet));
  for (const auto& q : geom_.lines) poly(q, bgr(c.line));
  for (const auto& g : geom_.goals) {
    const cv::Scalar col = bgr(g.colour == GoalColour::Yellow ? c.yellow : c.sky_blue);
    cv::line(img, to_px(g.posts[0].centre), to_px(g.posts[1].centre), col, 3, cv::LINE_AA);
    for (const auto& p : g.posts) cv::circle(img, to_px(p.centre), std::max(2, int(p.radius * scale_)), col, -1, cv::LINE_AA);
  }
}

cv::Mat Replay::draw(std::size_t upto) const {
  cv::Mat img(size_, CV_8UC3);
  draw_field(img);
  if (samples_.empty()) return img;
  upto = std::min(upto, samples_.size() - 1);
  const Colours& c = sim_.colours;
  for (std::size_t i = 1; i <= upto; ++i) {
    cv::line(img, to_px(samples_[i - 1].robot.head<2>()), to_px(samples_[i].robot.head<2>()), bgr(c.team_red), 1, cv::LINE_AA);
    cv::line(img, to_px(samples_[i - 1].ball), to_px(samples_[i].ball), bgr(c.ball), 1, cv::LINE_AA);
  }
  const ReplaySample& s = samples_[upto];
  auto robot = [&](const Eigen::Vector3d& p, const cv::Scalar& col, bool fallen) {
    const int r = std::max(3, static_cast<int>(0.1 * scale_));
    cv::circle(img, to_px(p.head<2>()), r, col, fallen ? 1 : -1, cv::LINE_AA);
    const Eigen::Vector2d tip = p.head<2>() + 0.25 * Eigen::Vector2d(std::cos(p.z()), std::sin(p.z()));
    cv::line(img, to_px(p.head<2>()), to_px(tip), cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  };
  for (const auto& o : s.others) robot(o, bgr(c.team_blue), false);
  robot(s.robot, bgr(c.team_red), s.fallen);
  cv::circle(img, to_px(s.ball), std::max(3, static_cast<int>(geom_.cfg.ball_radius() * scale_ * 1.5)), bgr(c.ball), -1,
             cv::LINE_AA);
  char text[96];
  std::snprintf(text, sizeof text, "t = %.1f s%s", s.t, s.fallen ? "  (fallen)" : "");
  cv::putText(img, text, cv::Point(8, size_.height - 6), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  return img;
}

bool Replay::write_frame(const std::string& path) const {
  try {
    return cv::imwrite(path, draw_last());
  } catch (const cv::Exception&) {
    return false;
  }
}

bool Replay::write_summary(const std::string& path) const { return write_frame(path); }

}  // namespace activa::platform
