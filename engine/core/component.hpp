// A component: the basic unit of behaviour (paper section 4). It can be started and stopped,
// accepts modulations through typed inputs, exposes typed outputs, and while active its step()
// runs at its own rate. A component may activate other components to do its job.
//
// Writing one takes one short file:
//
//   struct ObstacleDetector : activa::Component {
//     ObstacleDetector() : Component(10.0) {}  // 10 Hz; the name comes from the registration
//     activa::NumberIn distance = number_in("distance_mm", 500, 0, 2500, "warn below this");
//     activa::EnumOut<Side> side = enum_out<Side>("obstacle", {"none", "front", "left", "right"});
//     void step(const activa::Context& ctx) override { ... side.set(Side::Front); }
//   };
//   ACTIVA_REGISTER_COMPONENT(ObstacleDetector);
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/clock.hpp"
#include "engine/core/context.hpp"
#include "engine/core/machine.hpp"
#include "engine/core/port.hpp"

namespace activa {

class Component;
class Engine;

// The rates a component may run at: a period between 100 us and 1000 s keeps every schedule
// sum far from int64 nanosecond overflow. 0 means "every cycle" (or, to set_rate, "own rate").
inline constexpr double kMinRateHz = 0.001;
inline constexpr double kMaxRateHz = 10000;
// The period of a rate; hz <= 0 gives 0. Throws std::invalid_argument for NaN and for positive
// rates outside [kMinRateHz, kMaxRateHz].
Nanos rate_period(double hz);

// How a holder relates to a child it activates, which fixes the order within a cycle (the
// paper's three-part step): a Provider steps before its holder, which reads its outputs; a
// Modulated child steps after every holder that modulates it, so it sees this cycle's values.
enum class Role : unsigned char { Provider, Modulated };

struct StepStats {
  std::uint64_t runs = 0;         // bodies executed
  std::uint64_t overruns = 0;     // bodies that took longer than the component's period
  std::uint64_t late = 0;         // runs started more than one period after they were due
  std::uint64_t activations = 0;  // times started
  std::uint64_t errors = 0;       // bodies or hooks that threw
  Nanos total = 0, min = 0, max = 0, last = 0;  // cost of the body (cost clock)
  Nanos first_run = -1, last_run = -1;          // schedule clock, current activation
  std::uint64_t runs_this_activation = 0;
  double mean() const { return runs ? static_cast<double>(total) / static_cast<double>(runs) : 0.0; }
  double effective_hz() const;
};

// ---- Port handles: declared as members, read and written like plain values. ----

class NumberIn {
 public:
  NumberIn() = default;
  NumberIn(Component* c, int i) : c_(c), i_(i) {}
  double get() const;
  operator double() const { return get(); }
  void set(double v);  // a modulation, written by whoever activated the component
  int index() const { return i_; }

 private:
  Component* c_ = nullptr;
  int i_ = -1;
};

class BoolIn {
 public:
  BoolIn() = default;
  BoolIn(Component* c, int i) : in_(c, i) {}
  bool get() const { return in_.get() != 0.0; }
  operator bool() const { return get(); }
  void set(bool v) { in_.set(v ? 1.0 : 0.0); }

 private:
  NumberIn in_;
};

template <class E = int>
class EnumIn {
 public:
  EnumIn() = default;
  EnumIn(Component* c, int i) : in_(c, i) {}
  E get() const { return static_cast<E>(static_cast<int>(in_.get())); }
  operator E() const { return get(); }
  void set(E v) { in_.set(static_cast<double>(static_cast<int>(v))); }

 private:
  NumberIn in_;
};

class NumberOut {
 public:
  NumberOut() = default;
  NumberOut(Component* c, int i) : c_(c), i_(i) {}
  double get() const;
  operator double() const { return get(); }
  void set(double v);

 private:
  Component* c_ = nullptr;
  int i_ = -1;
};

class BoolOut {
 public:
  BoolOut() = default;
  BoolOut(Component* c, int i) : out_(c, i) {}
  bool get() const { return out_.get() != 0.0; }
  operator bool() const { return get(); }
  void set(bool v) { out_.set(v ? 1.0 : 0.0); }

 private:
  NumberOut out_;
};

template <class E = int>
class EnumOut {
 public:
  EnumOut() = default;
  EnumOut(Component* c, int i) : out_(c, i) {}
  E get() const { return static_cast<E>(static_cast<int>(out_.get())); }
  operator E() const { return get(); }
  void set(E v) { out_.set(static_cast<double>(static_cast<int>(v))); }

 private:
  NumberOut out_;
};

// A child the component may activate, found by name when the engine wires its components.
class ChildRef {
 public:
  ChildRef() = default;
  ChildRef(Component* owner, int i) : owner_(owner), i_(i) {}
  Component& component() const;
  int index() const { return i_; }

 private:
  Component* owner_ = nullptr;
  int i_ = -1;
};

template <class T = Component>
class Child : public ChildRef {
 public:
  using ChildRef::ChildRef;
  T* operator->() const { return static_cast<T*>(&component()); }
  T& operator*() const { return static_cast<T&>(component()); }
};

class Component {
 public:
  // A registered component gets its name from its registration line (the name is written once);
  // a component made from data (a YAML state machine) or in a test names itself.
  explicit Component(double rate_hz) : Component(std::string(), rate_hz) {}
  Component(std::string name, double rate_hz);
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  double default_rate_hz() const { return default_rate_hz_; }
  double rate_hz() const { return rate_hz_; }  // in force: the manager's, else a holder's, else the default
  double behavior_rate_hz() const { return behavior_rate_hz_; }  // a holder's override ($rate_hz), 0 if none
  double manager_rate_hz() const { return manager_rate_hz_; }    // the manager's override, 0 if none
  Nanos period() const { return period_; }
  int id() const { return id_; }  // index in the engine's components, -1 before it is added

  // Port declarations and generic access by index: what FSMs, tools and tests use.
  const std::vector<PortSpec>& inputs() const { return input_specs_; }
  const std::vector<PortSpec>& outputs() const { return output_specs_; }
  int input_index(std::string_view name) const;
  int output_index(std::string_view name) const;
  double input(int i) const { return inputs_[static_cast<std::size_t>(i)]; }
  double output(int i) const { return outputs_[static_cast<std::size_t>(i)]; }
  const double* input_values() const { return inputs_.data(); }  // for readers of every input at once
  // A modulation, coerced to the port's domain. While the manager overrides the input, the
  // write is kept underneath (shown, and restored when the override is released).
  void set_input(int i, double v);

  // Who wrote an input last: a component's id(), or one of these.
  static constexpr int kWrittenByNobody = -1;  // its default, or the host outside any component
  static constexpr int kWrittenByManager = -2;
  int input_writer(int i) const { return input_state_[static_cast<std::size_t>(i)].writer; }
  bool input_overridden(int i) const { return input_state_[static_cast<std::size_t>(i)].overridden; }
  // While overridden: what the holders wrote last, and who.
  double input_underneath(int i) const { return input_state_[static_cast<std::size_t>(i)].under; }
  int input_underneath_writer(int i) const { return input_state_[static_cast<std::size_t>(i)].under_writer; }
  // Changes whenever the ports are declared again (a reloaded state machine), so tools know
  // their copy of the ports is stale.
  std::uint64_t ports_version() const { return ports_version_; }

  // A state machine shows its shape and where it is; other components return false.
  virtual bool machine_structure(MachineStructure&) const { return false; }
  virtual bool machine_status(MachineStatus&) const { return false; }
  // The Manager forces a transition (FlexBE's "force outcome"): an active state machine goes to
  // `state` at its next step, before any guard. False if this is none or has no such state.
  virtual bool force_state(const std::string& /*state*/) { return false; }

  // The children this component may activate, by name (for checkers and the engine's wiring).
  struct ChildDecl {
    std::string name;
    Role role;
    Component* resolved = nullptr;
  };
  const std::vector<ChildDecl>& declared_children() const { return child_decls_; }

  bool active() const { return holders_ > 0; }
  int holder_count() const { return holders_; }
  const StepStats& stats() const { return stats_; }
  Engine* engine() const { return engine_; }

  // What the component does. on_prepare runs once, when the host calls Engine::prepare()
  // before the control loop starts (load files, build tables); on_start/on_stop run exactly
  // once per activation.
  virtual void on_prepare(const Context&) {}
  virtual void on_start(const Context&) {}
  virtual void on_stop(const Context&) {}
  virtual void step(const Context& ctx) = 0;

  // Activation of children, from on_start/step/on_stop. Activating a child that is already
  // held only updates the role; releasing one not held does nothing.
  void activate(Component& child, Role role = Role::Modulated);
  void activate(const ChildRef& child) { activate(child.component(), decl_role(child)); }
  void release(Component& child);
  void release(const ChildRef& child) { release(child.component()); }
  bool holds(const Component& child) const;

  struct Edge {
    Component* child;
    Role role;
  };
  const std::vector<Edge>& held() const { return children_; }

 protected:
  NumberIn number_in(std::string name, double def, double min, double max, std::string doc = {});
  BoolIn bool_in(std::string name, bool def, std::string doc = {});
  template <class E = int>
  EnumIn<E> enum_in(std::string name, std::initializer_list<const char*> choices, E def = E{},
                    std::string doc = {}) {
    return EnumIn<E>(this, declare_enum_input(std::move(name), choices, static_cast<int>(def), std::move(doc)));
  }
  NumberOut number_out(std::string name, std::string doc = {});
  BoolOut bool_out(std::string name, std::string doc = {});
  template <class E = int>
  EnumOut<E> enum_out(std::string name, std::initializer_list<const char*> choices, std::string doc = {}) {
    return EnumOut<E>(this, declare_enum_output(std::move(name), choices, std::move(doc)));
  }
  template <class T = Component>
  Child<T> child(std::string name, Role role = Role::Modulated) {
    return Child<T>(this, declare_child(std::move(name), role));
  }

  // For components whose ports come from data (YAML state machines).
  int declare_input(PortSpec spec);
  int declare_output(PortSpec spec);
  void clear_ports();
  int declare_child(std::string name, Role role);
  void set_output(int i, double v) { outputs_[static_cast<std::size_t>(i)] = v; }
  void set_default_rate(double hz);

 private:
  friend class Engine;
  friend struct Registrar;
  friend class NumberIn;
  friend class NumberOut;
  friend class ChildRef;
  int declare_enum_input(std::string name, std::initializer_list<const char*> choices, int def, std::string doc);
  int declare_enum_output(std::string name, std::initializer_list<const char*> choices, std::string doc);
  Role decl_role(const ChildRef& c) const { return child_decls_[static_cast<std::size_t>(c.index())].role; }

  std::string name_;
  double default_rate_hz_;
  double rate_hz_;
  Nanos period_;
  struct InputState {
    int writer = kWrittenByNobody;
    bool overridden = false;
    double under = 0;
    int under_writer = kWrittenByNobody;
  };
  void override_input(int i, double v);  // by the engine, for the manager
  void release_input(int i);
  void update_rate();

  double behavior_rate_hz_ = 0, manager_rate_hz_ = 0;
  std::vector<PortSpec> input_specs_, output_specs_;
  std::vector<double> inputs_, outputs_;
  std::vector<InputState> input_state_;
  std::uint64_t ports_version_ = 0;
  std::vector<ChildDecl> child_decls_;

  // Run-time state, owned by the engine.
  Engine* engine_ = nullptr;
  const int* writer_ = nullptr;  // the engine's Engine::writer(), read by set_input
  int id_ = -1;
  int holders_ = 0;
  std::vector<Edge> children_;
  Nanos next_due_ = 0;
  std::uint64_t stamp_ = 0;  // last cycle in which it was visited
  StepStats stats_;
};

inline double NumberIn::get() const { return c_->inputs_[static_cast<std::size_t>(i_)]; }
inline double NumberOut::get() const { return c_->outputs_[static_cast<std::size_t>(i_)]; }
inline void NumberOut::set(double v) { c_->outputs_[static_cast<std::size_t>(i_)] = v; }

}  // namespace activa
