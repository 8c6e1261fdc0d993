#include "primitives/vision/detections_json.hpp"

#include <cstdio>

namespace activa::perception {
namespace {

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string object(const Detection& d, bool goal) {
  std::string o = "{\"visible\": " + std::string(d.visible ? "true" : "false");
  if (d.visible) {
    o += ", \"cx\": " + num(d.cx) + ", \"cy\": " + num(d.cy) + ", \"x0\": " + num(d.x0) + ", \"y0\": " + num(d.y0) +
         ", \"x1\": " + num(d.x1) + ", \"y1\": " + num(d.y1) + ", \"x\": " + num(d.x) + ", \"y\": " + num(d.y) +
         ", \"pixels\": " + num(d.pixels) + ", \"class\": " + quoted(std::string(name(d.cls)));
    if (goal) {
      o += ", \"posts\": ";
      o += d.posts_visible ? "{\"left\": [" + num(d.left_post.x) + ", " + num(d.left_post.y) + "], \"right\": [" +
                                 num(d.right_post.x) + ", " + num(d.right_post.y) + "]}"
                           : std::string("null");
    }
  }
  return o + "}";
}

}  // namespace

std::string detections_json(const Detections& d, const std::string& frame_name) {
  std::string o = "{\"frame\": " + quoted(frame_name);
  if (!d.error.empty()) o += ", \"error\": " + quoted(d.error);
  o += ", \"ball\": " + object(d.ball, false);
  o += ", \"balls\": [";
  for (int i = 0; i < d.ball_count; ++i) o += (i ? ", " : "") + object(d.balls[i], false);
  o += "], \"blue_goal\": " + object(d.blue_goal, true);
  o += ", \"yellow_goal\": " + object(d.yellow_goal, true);
  o += ", \"horizon\": {\"valid\": " + std::string(d.horizon.valid ? "true" : "false") + ", \"points\": [";
  for (std::size_t i = 0; i < d.horizon.hull.size(); ++i)
    o += (i ? ", [" : "[") + num(d.horizon.hull[i].x) + ", " + num(d.horizon.hull[i].y) + "]";
  return o + "]}}";
}

}  // namespace activa::perception
