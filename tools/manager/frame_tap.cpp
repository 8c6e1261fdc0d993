#include "tools/manager/frame_tap.hpp"

#include <chrono>
#include <utility>

namespace activa::manager {

namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::size_t slot_of(platform::CameraId c) { return c == platform::CameraId::Top ? 0 : 1; }
}  // namespace

FrameTap::FrameTap() {
  observer_.on_frame = [this](const platform::Frame& f, const perception::Vision& vision) {
    // A frame capture() copied bare is copied again now that Perception has drawn on it
    // (Perception at its own rate may process a frame a cycle after it arrived).
    if (!watching() || (f.seq == last_seq_ && last_has_overlay_)) return;
    scratch_.frame = f;  // vector assignment: the storage is reused once it has the size
    scratch_.overlay.copy_from(vision);
    scratch_.has_overlay = true;
    scratch_.valid = true;
    scratch_.wall = steady_seconds();
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // the next frame will do
    std::swap(slots_[slot_of(f.camera)], scratch_);
    last_seq_ = f.seq;
    last_has_overlay_ = true;
    lock.unlock();
    copied_.notify_all();
  };
}

bool FrameTap::watching() const { return steady_seconds() < watch_until_.load(std::memory_order_relaxed); }

void FrameTap::want() { watch_until_.store(steady_seconds() + kWatchSeconds, std::memory_order_relaxed); }

void FrameTap::capture(const platform::Robot& robot) {
  // Frames Perception did not process (it is inactive, or asleep at its rate) still show.
  const platform::Frame* f = robot.latest_frame();
  if (!f || f->seq == last_seq_ || !watching()) return;
  scratch_.frame = *f;
  scratch_.has_overlay = false;
  scratch_.valid = true;
  scratch_.wall = steady_seconds();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  std::swap(slots_[slot_of(f->camera)], scratch_);
  last_seq_ = f->seq;
  last_has_overlay_ = false;
  lock.unlock();
  copied_.notify_all();
}

std::vector<FrameTap::Info> FrameTap::cameras() const {
  std::vector<Info> out;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto c : {platform::CameraId::Top, platform::CameraId::Bottom}) {
    const Slot& s = slots_[slot_of(c)];
    if (s.valid) out.push_back({c, s.frame.seq, s.frame.stamp, s.frame.width, s.frame.height, s.has_overlay});
  }
  return out;
}

std::optional<std::vector<std::uint8_t>> FrameTap::png(platform::CameraId camera, bool overlay, int wait_ms, Info* info,
                                                      unsigned layers) {
  want();
  const double asked = steady_seconds();
  Slot copy;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const Slot& s = slots_[slot_of(camera)];
    // A frame copied before anyone was looking may be old: wait a little for a fresh one.
    copied_.wait_for(lock, std::chrono::milliseconds(wait_ms), [&] { return s.valid && s.wall >= asked - kWatchSeconds; });
    if (!s.valid) return std::nullopt;
    copy.frame = s.frame;
    copy.has_overlay = s.has_overlay;
    if (overlay && s.has_overlay) copy.overlay = s.overlay;
  }
  if (info) *info = {camera, copy.frame.seq, copy.frame.stamp, copy.frame.width, copy.frame.height, copy.has_overlay};
  const perception::YuyvView view = perception::view_of(copy.frame);
  auto bytes = perception::annotation_png(view, overlay && copy.has_overlay ? &copy.overlay : nullptr, layers);
  if (bytes.empty()) return std::nullopt;
  return bytes;
}

std::optional<platform::Frame> FrameTap::frame(platform::CameraId camera, int wait_ms) {
  want();
  const double asked = steady_seconds();
  std::unique_lock<std::mutex> lock(mutex_);
  const Slot& s = slots_[slot_of(camera)];
  copied_.wait_for(lock, std::chrono::milliseconds(wait_ms), [&] { return s.valid && s.wall >= asked - kWatchSeconds; });
  if (!s.valid) return std::nullopt;
  return s.frame;
}

}  // namespace activa::manager
