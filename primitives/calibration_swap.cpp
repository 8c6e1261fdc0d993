#include "primitives/calibration_swap.hpp"

#include <utility>

#include "primitives/vision/vision.hpp"

namespace activa::perception {

std::uint64_t CalibrationSwap::offer(ColourCalibration cal, ColourTable table) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Move-assigning frees whatever the slot held (an untaken offer, or the table Perception gave
  // back) here, on the offering thread.
  cal_ = std::move(cal);
  table_ = std::move(table);
  waiting_ = true;
  const std::uint64_t n = offered_.fetch_add(1) + 1;
  pending_.store(true, std::memory_order_release);
  return n;
}

bool CalibrationSwap::take(Vision& vision) {
  if (!pending_.load(std::memory_order_acquire)) return false;  // the common case: one load per frame
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !waiting_) return false;
  vision.adopt(cal_, table_);
  waiting_ = false;
  pending_.store(false, std::memory_order_relaxed);
  applied_.store(offered_.load());
  return true;
}

}  // namespace activa::perception
