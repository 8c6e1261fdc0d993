#include "platform/sim/camera_effect.hpp"

#include <algorithm>
#include <cmath>

namespace activa::platform::sim {

namespace {
double manual_factor(const CameraSettings& s) { return s.exposure / 100.0 * (s.gain / 32.0); }
}  // namespace

void CameraEffect::set(const CameraSettings& s) {
  // An automatic that stays on keeps where it has got to (a change of the hue must not restart
  // the exposure); one switched on starts from the manual value; one switched off takes it.
  const bool keep_k = s.auto_exposure && s_.auto_exposure && s.gain == s_.gain;
  const bool keep_wb = s.auto_white_balance && s_.auto_white_balance;
  s_ = s;
  if (!keep_k) k_ = manual_factor(s);
  if (!keep_wb) wb_ = s.white_balance;
}

bool CameraEffect::neutral() const {
  return k_ == 1.0 && wb_ == kLightKelvin && s_.saturation == 128 && s_.hue == 0 && s_.contrast == 32 && s_.brightness == 55;
}

void CameraEffect::apply(Frame& f) {
  if (neutral() && !s_.auto_exposure && !s_.auto_white_balance) return;
  // Floats and truncation rather than doubles and lround: the pass runs on every frame, and this
  // keeps it vectorisable (BM_CameraEffect).
  const float wr = static_cast<float>(std::sqrt(wb_ / kLightKelvin)), wb = static_cast<float>(std::sqrt(kLightKelvin / wb_));
  const float k = static_cast<float>(k_), kr = k * wr, kg = k, kb = k * wb;
  const double h = s_.hue * M_PI / 180.0, sat = s_.saturation / 128.0;
  const float ch = static_cast<float>(std::cos(h) * sat), sh = static_cast<float>(std::sin(h) * sat);
  const float contrast = s_.contrast / 32.0f, offset = static_cast<float>(s_.brightness - 55) + 0.5f;
  auto byte = [](float x) { return static_cast<std::uint8_t>(std::min(std::max(x, 0.0f), 255.0f)); };  // x holds the +0.5
  double sum = 0;
  const std::size_t n = std::min(f.yuyv.size(), static_cast<std::size_t>(std::max(f.width, 0)) * std::max(f.height, 0) * 2);
  for (std::size_t i = 0; i + 3 < n; i += 4) {
    std::uint8_t* p = f.yuyv.data() + i;
    const float u = p[1] - 128.0f, v = p[3] - 128.0f;
    float uo = 0, vo = 0, y[2];
    for (int j = 0; j < 2; ++j) {
      const float y0 = p[2 * j];
      // Linear below a full pixel, so an exposure below 1 only scales: nothing is lost but light.
      const float r = std::min((y0 + 1.402f * v) * kr, 255.0f);
      const float g = std::min((y0 - 0.344136f * u - 0.714136f * v) * kg, 255.0f);
      const float b = std::min((y0 + 1.772f * u) * kb, 255.0f);
      y[j] = 0.299f * r + 0.587f * g + 0.114f * b;
      uo += 0.282f * (b - y[j]);  // half of 0.564: the pair's mean
      vo += 0.3565f * (r - y[j]);
    }
    sum += y[0] + y[1];
    for (int j = 0; j < 2; ++j) p[2 * j] = byte(128.0f + (y[j] - 128.0f) * contrast + offset);
    p[1] = byte(128.5f + ch * uo - sh * vo);
    p[3] = byte(128.5f + sh * uo + ch * vo);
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
