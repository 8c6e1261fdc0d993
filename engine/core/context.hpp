// What a component sees while it runs: the time, and the services the platform provides.
#pragma once

#include "engine/core/clock.hpp"
#include "engine/core/services.hpp"

namespace activa {

class Engine;

class Context {
 public:
  Context(Engine& engine, const Services& services, Nanos now, Nanos dt)
      : engine_(&engine), services_(&services), now_(now), dt_(dt) {}
  Nanos now() const { return now_; }
  double t() const { return nanos_to_seconds(now_); }
  // Seconds since this component's previous run in the current activation (0 on the first).
  double dt() const { return nanos_to_seconds(dt_); }
  Engine& engine() const { return *engine_; }
  // A service such as the platform::Robot; throws std::logic_error if none was provided.
  template <class T>
  T& get() const { return services_->get<T>(); }
  template <class T>
  T* find() const { return services_->find<T>(); }

 private:
  Engine* engine_;
  const Services* services_;
  Nanos now_, dt_;
};

}  // namespace activa
