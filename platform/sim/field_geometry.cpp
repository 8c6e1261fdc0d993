#include "platform/sim/field_geometry.hpp"

#include <cmath>
#include <numbers>

namespace activa::platform::sim {
namespace {

GroundQuad rect(double x0, double y0, double x1, double y1) {
  return GroundQuad{{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x1, y1), Eigen::Vector2d(x0, y1)}};
}

// A painted line of width w centred on a -> b, extended by w/2 at both ends so corners close.
GroundQuad stripe(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d a2 = a - d * w / 2, b2 = b + d * w / 2;
  return GroundQuad{{a2 - n * w / 2, b2 - n * w / 2, b2 + n * w / 2, a2 + n * w / 2}};
}

}  // namespace

FieldGeometry::FieldGeometry(const FieldConfig& c) : cfg(c) {
  const double hl = c.half_length(), hw = c.half_width(), w = c.line_width;
  carpet = rect(-hl - c.border, -hw - c.border, hl + c.border, hw + c.border);
  using V = Eigen::Vector2d;
  lines.push_back(stripe(V(-hl, -hw), V(hl, -hw), w));
  lines.push_back(stripe(V(hl, -hw), V(hl, hw), w));
  lines.push_back(stripe(V(hl, hw), V(-hl, hw), w));
  lines.push_back(stripe(V(-hl, hw), V(-hl, -hw), w));
  lines.push_back(stripe(V(0, -hw), V(0, hw), w));
  // Centre circle: a ring of trapezoids; the configured radius is the outer edge.
  const int n = 48;
  const double ro = c.centre_circle_radius, ri = ro - w;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * std::numbers::pi * i / n, a1 = 2 * std::numbers::pi * (i + 1) / n;
    const V u0(std::cos(a0), std::sin(a0)), u1(std::cos(a1), std::sin(a1));
    lines.push_back(GroundQuad{{u0 * ri, u1 * ri, u1 * ro, u0 * ro}});
  }
  if (c.penalty_area) {
    for (int s : {1, -1}) {
      const double xl = s * hl, xi = s * (hl - c.penalty_depth), py = c.penalty_width / 2;
      lines.push_back(stripe(V(xi, -py), V(xi, py), w));
      lines.push_back(stripe(V(xl, -py), V(xi, -py), w));
      lines.push_back(stripe(V(xl, py), V(xi, py), w));
    }
  }
  const double pr = c.post_diameter / 2;
  for (int i = 0; i < 2; ++i) {
    GoalShape& g = goals[i];
    g.side = i == 0 ? 1 : -1;
    g.colour = i == 0 ? c.plus_x_goal : c.minus_x_goal;
    // goal width is the clear opening between the posts' inner edges.
    const double py = c.goal_width / 2 + pr;
    g.posts[0] = Post{V(g.side * hl, -py), pr, c.goal_height};
    g.posts[1] = Post{V(g.side * hl, py), pr, c.goal_height};
    g.crossbar_height = c.goal_height;
    g.bar_radius = pr;
    const double xb = g.side * (hl + c.goal_depth);
    nets.push_back(Segment{V(xb, -py), V(xb, py)});
    nets.push_back(Segment{V(g.side * hl, -py), V(xb, -py)});
    nets.push_back(Segment{V(g.side * hl, py), V(xb, py)});
  }
}

bool FieldGeometry::ball_in_goal(const GoalShape& g, const Eigen::Vector2d& b) const {
  const double r = cfg.ball_radius();
  return g.side * b.x() > cfg.half_length() + cfg.line_width / 2 + r && std::abs(b.y()) < cfg.goal_width / 2;
}

bool FieldGeometry::ball_out_of_field(const Eigen::Vector2d& b) const {
  const double m = cfg.line_width / 2 + cfg.ball_radius();
  return std::abs(b.x()) > cfg.half_length() + m || std::abs(b.y()) > cfg.half_width() + m;
}

bool FieldGeometry::on_carpet(const Eigen::Vector2d& p, double margin) const {
  return std::abs(p.x()) <= cfg.half_length() + cfg.border - margin &&
         std::abs(p.y()) <= cfg.half_width() + cfg.border - margin;
}

}  // namespace activa::platform::sim
