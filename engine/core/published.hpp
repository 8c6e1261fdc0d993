// A value handed from the control loop to readers on other threads without the loop ever
// waiting: the loop fills its own copy (back()), then swaps it in if no reader holds the lock
// (try_lock). If one does, the loop keeps its copy and swaps the next time, so readers see a
// value at most a cycle older and the loop never blocks. Readers copy the front under the lock.
#pragma once

#include <cstdint>
#include <mutex>
#include <utility>

namespace activa {

template <class T>
class Published {
 public:
  // Control loop only.
  T& back() { return back_; }
  bool publish() {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return false;
    using std::swap;
    swap(front_, back_);  // storage moves, nothing is copied
    ++version_;
    return true;
  }

  // Any thread: `f(const T&)` runs under the lock, so it should only copy what it needs.
  template <class F>
  void read(F&& f) const {
    std::lock_guard<std::mutex> lock(mutex_);
    f(static_cast<const T&>(front_));
  }
  std::uint64_t version() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return version_;
  }

 private:
  mutable std::mutex mutex_;
  T front_, back_;
  std::uint64_t version_ = 0;
};

}  // namespace activa
