// The Manager's Apply (paper 6.2: colour definitions checked on the live image): a colour
// calibration and its lookup table, built off the control loop, handed to the running
// Perception component, which takes it between two frames -- one frame is segmented with the
// old table, the next with the new one, none is skipped. Provided as an engine service.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>

#include "primitives/vision/calibration.hpp"
#include "primitives/vision/colour_table.hpp"

namespace activa::perception {

class Vision;

class CalibrationSwap {
 public:
  // ---- Any thread ----
  // Puts `cal` and its built `table` up for the next frame; an offer not taken yet is replaced
  // (and freed here, not on the loop). Returns the offer's number (1, 2, ...).
  std::uint64_t offer(ColourCalibration cal, ColourTable table);
  std::uint64_t offered() const { return offered_.load(); }
  std::uint64_t applied() const { return applied_.load(); }  // the last offer Perception took

  // ---- Control loop (Perception, before a frame) ----
  // Swaps a waiting offer into `vision` (no build, no allocation); the previous calibration
  // waits in the slot until the next offer frees it. False if there was none, or if an offer is
  // being made at this instant (the next frame takes it).
  bool take(Vision& vision);

 private:
  std::mutex mutex_;
  ColourCalibration cal_;
  ColourTable table_;
  bool waiting_ = false;  // under mutex_
  std::atomic<bool> pending_{false};
  std::atomic<std::uint64_t> offered_{0}, applied_{0};
};

}  // namespace activa::perception
