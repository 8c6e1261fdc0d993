// Services a host provides to components by type (the robot, the event log, ...), so the
// engine core depends on none of them.
#pragma once

#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace activa {

namespace detail {
inline int next_service_id() {
  static int n = 0;
  return n++;
}
template <class T>
int service_id() {
  static const int id = next_service_id();
  return id;
}
}  // namespace detail

class Services {
 public:
  template <class T>
  void provide(T* service) {
    const auto id = static_cast<std::size_t>(detail::service_id<T>());
    if (slots_.size() <= id) slots_.resize(id + 1, nullptr);
    slots_[id] = service;
  }
  template <class T>
  T* find() const {
    const auto id = static_cast<std::size_t>(detail::service_id<T>());
    return id < slots_.size() ? static_cast<T*>(slots_[id]) : nullptr;
  }
  template <class T>
  T& get() const {
    if (T* s = find<T>()) return *s;
    throw std::logic_error(std::string("no service of type ") + typeid(T).name() + " was provided");
  }

 private:
  std::vector<void*> slots_;
};

}  // namespace activa
