#include "primitives/vision/annotate.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace activa::perception {
namespace {

cv::Scalar bgr_of(ColourClass c) {
  switch (c) {
    case ColourClass::Orange: return {0, 128, 255};
    case ColourClass::Green: return {40, 140, 40};
    case ColourClass::White: return {255, 255, 255};
    case ColourClass::Yellow: return {0, 230, 255};
    case ColourClass::Blue: return {230, 160, 40};
    default: return {60, 60, 60};
  }
}

void draw_detection(cv::Mat& m, const Detection& d, const cv::Scalar& colour, int y_offset) {
  if (!d.visible) return;
  cv::rectangle(m, {d.x0, d.y0 + y_offset}, {d.x1, d.y1 + y_offset}, colour, 2);
  cv::drawMarker(m, {static_cast<int>(d.cx), static_cast<int>(d.cy) + y_offset}, colour, cv::MARKER_CROSS, 10, 2);
  if (d.posts_visible) {
    for (const PixelPoint& p : {d.left_post, d.right_post})
      cv::circle(m, {static_cast<int>(p.x), static_cast<int>(p.y) + y_offset}, 5, {255, 0, 255}, 2);
  }
}

// The camera image on top and, with what perception made of it, the class image below, the
// horizon, blobs and detections drawn on both.
cv::Mat render(const YuyvView& frame, const ClassImage* classes, std::span<const Blob> blobs, const Detections* det,
               unsigned layers = kAllLayers) {
  const int w = frame.width, h = frame.height;
  cv::Mat out(det ? 2 * h : h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgb c = yuv_to_rgb(frame.at(x, y));
      out.at<cv::Vec3b>(y, x) = {c.b, c.g, c.r};
    }
  if (!det) return out;
  const ClassImage& ci = *classes;
  out(cv::Rect(0, h, w, h)).setTo(cv::Scalar(0, 0, 0));
  if (!(layers & kLayerClasses)) out(cv::Rect(0, 0, w, h)).copyTo(out(cv::Rect(0, h, w, h)));
  if ((layers & kLayerClasses) && ci.width > 0 && ci.image_width == w && ci.image_height == h) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int cx = std::min(x / ci.step_x, ci.width - 1), cy = std::min(y / ci.step_y, ci.height - 1);
        const cv::Scalar s = bgr_of(ci.at(cx, cy));
        out.at<cv::Vec3b>(h + y, x) = {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
      }
  }
  if ((layers & kLayerBlobs) && ci.width > 0 && ci.image_width == w && ci.image_height == h)
    for (const Blob& b : blobs) cv::rectangle(out, {b.x0, h + b.y0}, {b.x1, h + b.y1}, {128, 0, 128}, 1);
  const Detections& d = *det;
  for (int off : {0, h}) {
    if ((layers & kLayerHorizon) && d.horizon.valid) {
      for (std::size_t i = 0; i + 1 < d.horizon.hull.size(); ++i)
        cv::line(out, {static_cast<int>(d.horizon.hull[i].x), static_cast<int>(d.horizon.hull[i].y) + off},
                 {static_cast<int>(d.horizon.hull[i + 1].x), static_cast<int>(d.horizon.hull[i + 1].y) + off},
                 {0, 0, 255}, 1);
    }
    if (!(layers & kLayerDetections)) continue;
    for (int i = 0; i < d.ball_count; ++i) draw_detection(out, d.balls[i], {0, 0, 255}, off);  // every ball, not only the best
    if (d.ball_count == 0) draw_detection(out, d.ball, {0, 0, 255}, off);
    draw_detection(out, d.yellow_goal, {0, 255, 255}, off);
    draw_detection(out, d.blue_goal, {255, 0, 0}, off);
  }
  // A log that kept every second row (640x240 of a 640x480 camera) looks squashed: show its rows
  // twice so a person sees the scene's proportions (pixel coordinates stay those of the frame).
  if (w >= 5 * h / 2 && !(layers & kKeepRows)) cv::resize(cv::Mat(out), out, {w, 4 * h}, 0, 0, cv::INTER_NEAREST);
  return out;
}

}  // namespace

std::string write_annotation_png(const std::string& path, const YuyvView& frame, const Vision& vision) {
  if (!frame.check(frame.bytes()).empty()) return path + ": " + frame.check(frame.bytes());
  const cv::Mat out = render(frame, &vision.segmenter().image(), vision.segmenter().blobs(), &vision.detections());
  try {
    if (!cv::imwrite(path, out)) return path + ": cannot write PNG";
  } catch (const cv::Exception& e) {
    return path + ": cannot write PNG: " + e.what();
  }
  return {};
}

void Overlay::copy_from(const Vision& vision) {
  classes = vision.segmenter().image();
  blobs.assign(vision.segmenter().blobs().begin(), vision.segmenter().blobs().end());
  detections = vision.detections();
}

std::vector<std::uint8_t> annotation_png(const YuyvView& frame, const Overlay* overlay, unsigned layers) {
  std::vector<std::uint8_t> png;
  if (!frame.check(frame.bytes()).empty()) return png;
  const cv::Mat out = overlay ? render(frame, &overlay->classes, overlay->blobs, &overlay->detections, layers)
                              : render(frame, nullptr, {}, nullptr);
  try {
    cv::imencode(".png", out, png);
  } catch (const cv::Exception&) {
    png.clear();
  }
  return png;
}

}  // namespace activa::perception
