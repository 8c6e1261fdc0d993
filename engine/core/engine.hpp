// The engine: owns the components, keeps the activation tree (who holds whom, reference
// counted), and runs cycles in which every active component steps at most once, in the order
// of the paper's three-part step, each body gated by its own rate.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "engine/core/clock.hpp"
#include "engine/core/component.hpp"
#include "engine/core/services.hpp"

namespace activa {

struct Snapshot;

struct EngineOptions {
  double base_rate_hz = 100.0;  // the root loop; components run at most this often
  bool profile = true;          // measure each body with the cost clock
  CostClock cost_clock = &tsc_nanos;
};

class Engine {
 public:
  explicit Engine(const Clock& clock, EngineOptions options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Components. Names are unique; children are found by name when the engine wires itself
  // (lazily, before the next activation or cycle).
  Component& add(std::unique_ptr<Component> c);
  void add_registered();  // every component registered with ACTIVA_REGISTER_COMPONENT
  Component* find(std::string_view name) const;
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }

  // The root holds the top of the tree (the Player, say).
  void activate(Component& c) { hold(nullptr, c, Role::Provider); }
  void activate(std::string_view name);
  void release(Component& c) { unhold(nullptr, c); }
  const std::vector<Component::Edge>& root_held() const { return root_children_; }

  // Lets every component load what it needs before the control loop starts (once the services
  // are provided), so the first cycles do not pay for it.
  void prepare();

  // One cycle at clock.now().
  void cycle();
  std::uint64_t cycles() const { return cycle_; }
  std::uint64_t cycle_overruns() const { return cycle_overruns_; }
  Nanos base_period() const { return base_period_; }
  const Clock& clock() const { return clock_; }
  const EngineOptions& options() const { return options_; }

  // A holder's rate override (a state's $rate_hz); hz <= 0 restores the default.
  void set_rate(Component& c, double hz);

  // The Manager (paper section 6, component debugging) is a holder of its own: what it
  // activates stays active while it holds it, and releasing it releases only the manager's
  // hold, never what the behaviour holds. Its overrides win while they are set: an input's
  // value over every holder's writes, a rate over the default and a holder's override.
  // Called by the control loop only (the manager's commands are applied at a cycle boundary).
  const Component& manager() const { return *manager_; }
  void manager_hold(Component& c) { hold(manager_.get(), c, Role::Provider); }
  void manager_release(Component& c) { unhold(manager_.get(), c); }
  bool manager_holds(const Component& c) const { return manager_->holds(c); }
  void override_input(Component& c, int input, double v);
  void release_input(Component& c, int input);
  void set_manager_rate(Component& c, double hz);  // hz <= 0 removes the override
  void reset_stats(Component& c);
  void reset_stats();  // every component's, and the count of overrun cycles

  // The component whose body or hook runs now (it is writing any modulation that happens),
  // or Component::kWrittenByNobody.
  int writer() const { return writer_; }
  // Changes when a component is added or declares its ports again (a reload), so a copy of
  // the components' ports taken for another thread knows it is stale.
  std::uint64_t shape_version() const;

  // Services visible to components through Context::get<T>().
  template <class T>
  void provide(T* service) { services_.provide(service); }
  const Services& services() const { return services_; }

  // Observers of activation changes: holder is nullptr for the root.
  using ActivationObserver = std::function<void(const Component* holder, const Component& c, bool started)>;
  void on_activation(ActivationObserver obs) { observers_.push_back(std::move(obs)); }
  // Observers of a component body that threw: the component stays active and is retried when
  // next due; the error is counted in its stats.
  using ErrorObserver = std::function<void(const Component& c, const char* what)>;
  void on_error(ErrorObserver obs) { error_observers_.push_back(std::move(obs)); }

  // The order in which this cycle steps the active components (for tests and tools).
  const std::vector<Component*>& step_order();

  // Introspection as plain data; reuses `out`'s storage.
  void snapshot(Snapshot& out) const;

  // Used by Component.
  void hold(Component* holder, Component& child, Role role);
  void unhold(Component* holder, Component& child);
  void mark_unwired() { unwired_ = true; }

 private:
  void wire();
  void start(Component& c);
  void stop(Component& c);
  void rebuild_order();
  void run_body(Component& c, Nanos now, Nanos& mark);
  void report_error(const Component& c, const char* what);
  void visit(Component& c);
  Context context_for(const Component& c, Nanos now) const;

  const Clock& clock_;
  EngineOptions options_;
  Nanos base_period_;
  Services services_;
  std::vector<std::unique_ptr<Component>> components_;
  std::vector<Component::Edge> root_children_;
  std::unique_ptr<Component> manager_;  // holds what the manager activated; always active
  std::vector<ActivationObserver> observers_;
  std::vector<ErrorObserver> error_observers_;

  std::vector<Component*> order_;
  std::vector<int> pending_modulators_;  // per component id, while rebuilding the order
  std::vector<unsigned char> placed_, visiting_;
  bool order_dirty_ = true;
  bool unwired_ = true;
  std::uint64_t cycle_ = 0;
  std::uint64_t cycle_overruns_ = 0;
  int writer_ = Component::kWrittenByNobody;
};

}  // namespace activa
