// The Manager's camera view: the latest image of each camera as PNG, optionally with the
// perception overlay `activa perceive --annotate` draws. Frames are copied out of the control
// loop only while someone looks (a request in the last few seconds), and drawn and encoded on
// the requesting thread, never on the loop.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "platform/robot.hpp"
#include "primitives/perception_observer.hpp"
#include "primitives/vision/annotate.hpp"

namespace activa::manager {

class FrameTap {
 public:
  static constexpr double kWatchSeconds = 3.0;  // a request keeps the copying on this long

  FrameTap();

  // ---- Control loop ----
  // After a cycle: copies the selected camera's newest frame if someone is looking.
  void capture(const platform::Robot& robot);
  // Provided to the engine: copies what the overlay draws when Perception processed a frame.
  perception::PerceptionObserver& observer() { return observer_; }

  // ---- Any thread ----
  struct Info {
    platform::CameraId camera;
    std::uint64_t seq = 0;
    double stamp = 0;
    int width = 0, height = 0;
    bool overlay = false;  // perception's overlay is available for this frame
  };
  std::vector<Info> cameras() const;
  // PNG of the newest frame of `camera` (with the overlay if asked and available). Waits up to
  // `wait_ms` for a first frame (or for one newer than a stale one) while the loop copies.
  // `layers`: what of the overlay is drawn (perception::OverlayLayer bits).
  std::optional<std::vector<std::uint8_t>> png(platform::CameraId camera, bool overlay, int wait_ms, Info* info = nullptr,
                                               unsigned layers = perception::kAllLayers);
  // A copy of the newest frame of `camera` itself (the calibration session draws on it); waits
  // as png() does.
  std::optional<platform::Frame> frame(platform::CameraId camera, int wait_ms);
  void want();  // keeps the loop copying for kWatchSeconds

 private:
  struct Slot {
    platform::Frame frame;
    perception::Overlay overlay;
    bool has_overlay = false;
    bool valid = false;
    double wall = 0;  // when it was copied (steady clock, seconds)
  };
  bool watching() const;

  perception::PerceptionObserver observer_;
  std::atomic<double> watch_until_{0};  // steady clock seconds
  std::uint64_t last_seq_ = 0;          // loop only
  bool last_has_overlay_ = false;       // loop only: whether last_seq_ was copied with its overlay
  Slot scratch_;                        // loop only: filled, then swapped in under try_lock
  mutable std::mutex mutex_;
  std::condition_variable copied_;
  Slot slots_[2];  // by CameraId
};

}  // namespace activa::manager
