#include "engine/core/component.hpp"

#include <cmath>
#include <stdexcept>


namespace activa {

Nanos rate_period(double hz) {
  if (hz <= 0.0) return 0;
  if (!(hz >= kMinRateHz && hz <= kMaxRateHz))  // NaN too: 1/hz in nanoseconds would overflow
    throw std::invalid_argument("rate " + std::to_string(hz) + " Hz is outside [" + std::to_string(kMinRateHz) + ", " +
                                std::to_string(kMaxRateHz) + "]");
  return seconds_to_nanos(1.0 / hz);
}

double StepStats::effective_hz() const {
  if (runs_this_activation < 2 || last_run <= first_run) return 0.0;
  return static_cast<double>(runs_this_activation - 1) / nanos_to_seconds(last_run - first_run);
}

void NumberIn::set(double v) { c_->set_input(i_, v); }

Component& ChildRef::component() const {
  Component* c = owner_->child_decls_[static_cast<std::size_t>(i_)].resolved;
  if (!c)
    throw std::logic_error(owner_->name() + ": child '" + owner_->child_decls_[static_cast<std::size_t>(i_)].name +
                           "' used before the engine wired it");
  return *c;
}

Component::Component(std::string name, double rate_hz)
    : name_(std::move(name)), default_rate_hz_(rate_hz), rate_hz_(rate_hz), period_(rate_period(rate_hz)) {}

Component::~Component() = default;

int Component::input_index(std::string_view name) const { return port_index(input_specs_, name); }
int Component::output_index(std::string_view name) const { return port_index(output_specs_, name); }

void Component::set_input(int i, double v) {
  const auto k = static_cast<std::size_t>(i);
  InputState& s = input_state_[k];
  const int writer = writer_ ? *writer_ : kWrittenByNobody;
  if (s.overridden) {  // the manager's value wins while it is set; the holders' is kept underneath
    s.under = input_specs_[k].coerce(v);
    s.under_writer = writer;
    return;
  }
  inputs_[k] = input_specs_[k].coerce(v);
  s.writer = writer;
}

void Component::override_input(int i, double v) {
  const auto k = static_cast<std::size_t>(i);
  InputState& s = input_state_[k];
  if (!s.overridden) {
    s.under = inputs_[k];
    s.under_writer = s.writer;
    s.overridden = true;
  }
  inputs_[k] = input_specs_[k].coerce(v);
  s.writer = kWrittenByManager;
}

void Component::release_input(int i) {
  const auto k = static_cast<std::size_t>(i);
  InputState& s = input_state_[k];
  if (!s.overridden) return;
  s.overridden = false;
  inputs_[k] = s.under;  // what the holders wrote meanwhile, or the value from before
  s.writer = s.under_writer;
}

int Component::declare_input(PortSpec spec) {
  if (input_index(spec.name) >= 0) throw std::logic_error(name_ + ": input '" + spec.name + "' declared twice");
  inputs_.push_back(spec.coerce(spec.def));
  input_state_.push_back({});
  input_specs_.push_back(std::move(spec));
  ++ports_version_;
  return static_cast<int>(input_specs_.size() - 1);
}

int Component::declare_output(PortSpec spec) {
  if (output_index(spec.name) >= 0) throw std::logic_error(name_ + ": output '" + spec.name + "' declared twice");
  outputs_.push_back(spec.type == PortType::Number ? 0.0 : spec.coerce(spec.def));
  output_specs_.push_back(std::move(spec));
  ++ports_version_;
  return static_cast<int>(output_specs_.size() - 1);
}

void Component::clear_ports() {
  input_specs_.clear();
  output_specs_.clear();
  inputs_.clear();
  outputs_.clear();
  input_state_.clear();
  ++ports_version_;
}

void Component::set_default_rate(double hz) {
  default_rate_hz_ = hz;
  update_rate();
}

void Component::update_rate() {
  rate_hz_ = manager_rate_hz_ > 0 ? manager_rate_hz_ : behavior_rate_hz_ > 0 ? behavior_rate_hz_ : default_rate_hz_;
  period_ = rate_period(rate_hz_);
}


NumberIn Component::number_in(std::string name, double def, double min, double max, std::string doc) {
  PortSpec p;
  p.name = std::move(name);
  p.type = PortType::Number;
  p.def = def;
  p.min = min;
  p.max = max;
  p.doc = std::move(doc);
  return NumberIn(this, declare_input(std::move(p)));
}

BoolIn Component::bool_in(std::string name, bool def, std::string doc) {
  PortSpec p;
  p.name = std::move(name);
  p.type = PortType::Bool;
  p.def = def ? 1.0 : 0.0;
  p.min = 0;
  p.max = 1;
  p.doc = std::move(doc);
  return BoolIn(this, declare_input(std::move(p)));
}

int Component::declare_enum_input(std::string name, std::initializer_list<const char*> choices, int def,
                                  std::string doc) {
  PortSpec p;
  p.name = std::move(name);
  p.type = PortType::Enum;
  for (const char* c : choices) p.choices.emplace_back(c);
  p.def = def;
  p.min = 0;
  p.max = static_cast<double>(p.choices.size()) - 1;
  p.doc = std::move(doc);
  return declare_input(std::move(p));
}

NumberOut Component::number_out(std::string name, std::string doc) {
  PortSpec p;
  p.name = std::move(name);
  p.doc = std::move(doc);
  return NumberOut(this, declare_output(std::move(p)));
}

BoolOut Component::bool_out(std::string name, std::string doc) {
  PortSpec p;
  p.name = std::move(name);
  p.type = PortType::Bool;
  p.doc = std::move(doc);
  return BoolOut(this, declare_output(std::move(p)));
}

int Component::declare_enum_output(std::string name, std::initializer_list<const char*> choices, std::string doc) {
  PortSpec p;
  p.name = std::move(name);
  p.type = PortType::Enum;
  for (const char* c : choices) p.choices.emplace_back(c);
  p.min = 0;
  p.max = static_cast<double>(p.choices.size()) - 1;
  p.doc = std::move(doc);
  return declare_output(std::move(p));
}

bool Component::holds(const Component& child) const {
  for (const Edge& e : children_)
    if (e.child == &child) return true;
  return false;
}

}  // namespace activa
