#include "platform/sim/camera_effect.hpp"

#include <algorithm>
#include <cmath>

namespace activa::platform::sim {

namespace {
double manual_factor(const CameraSettings& s) { return s.exposure / 100.0 * (s.gain / 32.0); }
std::uint8_t byte(double x) { return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L)); }
}  // namespace

void CameraEffect::set(const CameraSettings& s) {
  // Switching an automatic on starts it from the manual value; switching it off takes the manual.
  s_ = s;
  k_ = manual_factor(s);
  wb_ = s.white_balance;
}

bool CameraEffect::neutral() const {
  return k_ == 1.0 && wb_ == kLightKelvin && s_.saturation == 128 && s_.hue == 0 && s_.contrast == 32 && s_.brightness == 55;
}

void CameraEffect::apply(Frame& f) {
  if (neutral() && !s_.auto_exposure && !s_.auto_white_balance) return;
  const double wr = std::sqrt(wb_ / kLightKelvin), wb = std::sqrt(kLightKelvin / wb_);
  const double kr = k_ * wr, kg = k_, kb = k_ * wb;
  const double h = s_.hue * M_PI / 180.0, sat = s_.saturation / 128.0;
  const double ch = std::cos(h) * sat, sh = std::sin(h) * sat;
  const double contrast = s_.contrast / 32.0, offset = s_.brightness - 55.0;
  double sum = 0;
  const std::size_t n = std::min(f.yuyv.size(), static_cast<std::size_t>(std::max(f.width, 0)) * std::max(f.height, 0) * 2);
  for (std::size_t i = 0; i + 3 < n; i += 4) {
    std::uint8_t* p = f.yuyv.data() + i;
    const double u = p[1] - 128.0, v = p[3] - 128.0;
    double uo = 0, vo = 0, y[2];
    for (int j = 0; j < 2; ++j) {
      const double y0 = p[2 * j];
      // Linear below a full pixel, so an exposure below 1 only scales: nothing is lost but light.
      const double r = std::min((y0 + 1.402 * v) * kr, 255.0);
      const double g = std::min((y0 - 0.344136 * u - 0.714136 * v) * kg, 255.0);
      const double b = std::min((y0 + 1.772 * u) * kb, 255.0);
      y[j] = 0.299 * r + 0.587 * g + 0.114 * b;
      uo += 0.5 * 0.564 * (b - y[j]);
      vo += 0.5 * 0.713 * (r - y[j]);
      sum += y[j];
    }
    for (int j = 0; j < 2; ++j) p[2 * j] = byte(128.0 + (y[j] - 128.0) * contrast + offset);
    p[1] = byte(128.0 + ch * uo - sh * vo);
    p[3] = byte(128.0 + sh * uo + ch * vo);
  }
  const std::size_t pixels = n / 2;
  if (s_.auto_exposure && pixels > 0) {
    const double mean = std::max(sum / static_cast<double>(pixels), 1.0);
    const double lo = 1 / 100.0 * (s_.gain / 32.0), hi = 2500 / 100.0 * (s_.gain / 32.0);
    k_ = std::clamp(k_ * std::sqrt(kAutoExposureTarget / mean), lo, hi);
  }
  if (s_.auto_white_balance) wb_ += 0.5 * (kLightKelvin - wb_);
}

}  // namespace activa::platform::sim
