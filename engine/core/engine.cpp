#include "engine/core/engine.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>

#include "engine/core/introspection.hpp"
#include "engine/core/registry.hpp"

namespace activa {

namespace {
// The manager as a holder: never stepped, never in the engine's components, always active.
struct ManagerHolder final : Component {
  ManagerHolder() : Component("Manager", 0) {}
  void step(const Context&) override {}
};
}  // namespace

Engine::Engine(const Clock& clock, EngineOptions options)
    : clock_(clock),
      options_(options),
      base_period_(options.base_rate_hz > 0 ? seconds_to_nanos(1.0 / options.base_rate_hz) : 0),
      manager_(std::make_unique<ManagerHolder>()) {
  if (!options_.cost_clock) options_.cost_clock = &tsc_nanos;
  manager_->engine_ = this;
  manager_->holders_ = 1;
}

Engine::~Engine() {
  // Stop the tree from the top so every on_stop runs while its children still exist.
  while (!manager_->children_.empty()) unhold(manager_.get(), *manager_->children_.back().child);
  while (!root_children_.empty()) unhold(nullptr, *root_children_.back().child);
}

std::uint64_t Engine::shape_version() const {
  std::uint64_t v = components_.size();  // both only grow, so the sum changes with either
  for (const auto& c : components_) v += c->ports_version_;
  return v;
}

void Engine::override_input(Component& c, int input, double v) { c.override_input(input, v); }
void Engine::release_input(Component& c, int input) { c.release_input(input); }

void Engine::set_manager_rate(Component& c, double hz) {
  const double rate = hz > 0 || hz != hz ? hz : 0;
  rate_period(rate);  // throws before changing anything
  c.manager_rate_hz_ = rate;
  c.update_rate();
}

void Engine::reset_stats(Component& c) {
  // The counters start again; the current activation and its schedule go on.
  const std::uint64_t activations = c.active() ? 1 : 0;
  c.stats_ = StepStats{};
  c.stats_.activations = activations;
}

void Engine::reset_stats() {
  for (const auto& c : components_) reset_stats(*c);
  cycle_overruns_ = 0;
}

Component& Engine::add(std::unique_ptr<Component> c) {
  if (!c) throw std::invalid_argument("Engine::add: null component");
  if (c->name().empty()) throw std::invalid_argument("Engine::add: a component without a name (register it, or name it)");
  if (find(c->name())) throw std::invalid_argument("Engine::add: a component named '" + c->name() + "' exists");
  c->engine_ = this;
  c->writer_ = &writer_;
  c->id_ = static_cast<int>(components_.size());
  components_.push_back(std::move(c));
  unwired_ = true;
  return *components_.back();
}

void Engine::add_registered() {
  for (const auto& r : registered_components())
    if (!find(r.name)) add(r.make());
}

Component* Engine::find(std::string_view name) const {
  for (const auto& c : components_)
    if (c->name() == name) return c.get();
  return nullptr;
}

void Engine::activate(std::string_view name) {
  Component* c = find(name);
  if (!c) throw std::invalid_argument("Engine::activate: no component named '" + std::string(name) + "'");
  activate(*c);
}

void Engine::wire() {
  unwired_ = false;
  const std::size_t n = components_.size();
  for (const auto& c : components_) {
    for (auto& d : c->child_decls_) {
      d.resolved = find(d.name);
      if (!d.resolved)
        throw std::logic_error(c->name() + ": child component '" + d.name + "' is not in the engine");
    }
    // Capacity for every possible edge, so activation never allocates while playing.
    c->children_.reserve(n);
  }
  root_children_.reserve(n);
  manager_->children_.reserve(n);
  order_.reserve(n);
  pending_modulators_.resize(n);
  placed_.resize(n);
  visiting_.resize(n);
  order_dirty_ = true;
}

void Engine::set_rate(Component& c, double hz) {
  const double rate = hz > 0 || hz != hz ? hz : 0;  // NaN is rejected, not a reset
  rate_period(rate);  // throws before changing anything
  c.behavior_rate_hz_ = rate;
  c.update_rate();
}

Context Engine::context_for(const Component& c, Nanos now) const {
  const Nanos dt = c.stats_.last_run >= 0 ? now - c.stats_.last_run : 0;
  return Context(const_cast<Engine&>(*this), services_, now, dt);
}

void Engine::report_error(const Component& c, const char* what) {
  for (const auto& obs : error_observers_) obs(c, what);
}

void Engine::hold(Component* holder, Component& child, Role role) {
  if (unwired_) wire();
  if (holder && !holder->active()) return;  // an inactive component holds nothing
  auto& edges = holder ? holder->children_ : root_children_;
  for (auto& e : edges) {
    if (e.child == &child) {
      if (e.role != role) order_dirty_ = true;
      e.role = role;
      return;
    }
  }
  edges.push_back({&child, role});
  order_dirty_ = true;
  if (++child.holders_ == 1) start(child);
  for (const auto& obs : observers_) obs(holder, child, true);
}

void Engine::unhold(Component* holder, Component& child) {
  auto& edges = holder ? holder->children_ : root_children_;
  auto it = std::find_if(edges.begin(), edges.end(), [&](const auto& e) { return e.child == &child; });
  if (it == edges.end()) return;
  edges.erase(it);
  order_dirty_ = true;
  if (--child.holders_ == 0) stop(child);
  for (const auto& obs : observers_) obs(holder, child, false);
}

void Engine::start(Component& c) {
  const Nanos now = clock_.now();
  c.stats_.activations++;
  c.stats_.runs_this_activation = 0;
  c.stats_.first_run = c.stats_.last_run = -1;
  c.next_due_ = now;  // due at once: a started component acts in the cycle it was started in
  const int writer = writer_;
  writer_ = c.id_;
  try {
    c.on_start(context_for(c, now));
  } catch (const std::exception& e) {
    c.stats_.errors++;
    report_error(c, e.what());
  }
  writer_ = writer;
}

void Engine::stop(Component& c) {
  // on_stop sees its children still active (to command them a last time), then they go.
  ++c.holders_;  // keep it "active" while on_stop runs so it may still modulate children
  const int writer = writer_;
  writer_ = c.id_;
  try {
    c.on_stop(context_for(c, clock_.now()));
  } catch (const std::exception& e) {
    c.stats_.errors++;
    report_error(c, e.what());
  }
  writer_ = writer;
  --c.holders_;
  while (!c.children_.empty()) unhold(&c, *c.children_.back().child);
}

// `mark` is the cost-clock reading taken after the previous body: chaining the readings costs
// one clock read per body instead of two (the loop's few ns between bodies go to the next one).
void Engine::run_body(Component& c, Nanos now, Nanos& mark) {
  const Context ctx = context_for(c, now);
  writer_ = c.id_;
  try {
    c.step(ctx);
  } catch (const std::exception& e) {
    c.stats_.errors++;
    report_error(c, e.what());
  }
  writer_ = Component::kWrittenByNobody;
  StepStats& s = c.stats_;
  if (options_.profile) {
    const Nanos t = options_.cost_clock();
    const Nanos d = t - mark;
    mark = t;
    s.total += d;
    s.last = d;
    if (s.runs == 0 || d < s.min) s.min = d;
    if (d > s.max) s.max = d;
    if (c.period_ > 0 && d > c.period_) s.overruns++;  // graceful degradation: counted, not skipped
  }
  s.runs++;
  s.runs_this_activation++;
  if (s.first_run < 0) s.first_run = now;
  s.last_run = now;
  if (c.period_ <= 0) {
    c.next_due_ = now;
  } else if (now - c.next_due_ >= c.period_) {
    s.late++;  // a whole period behind: run once now rather than in a burst of catch-up runs
    c.next_due_ = now + c.period_;
  } else {
    c.next_due_ += c.period_;  // keeps the phase, so 3 Hz under 100 Hz is exactly 3 runs a second
  }
}

void Engine::prepare() {
  if (unwired_) wire();
  for (const auto& c : components_) {
    try {
      c->on_prepare(context_for(*c, clock_.now()));
    } catch (const std::exception& e) {
      c->stats_.errors++;
      report_error(*c, e.what());
    }
  }
}

void Engine::cycle() {
  if (unwired_) wire();
  ++cycle_;
  const Nanos now = clock_.now();
  const Nanos t0 = options_.profile ? options_.cost_clock() : 0;
  Nanos mark = t0;
  if (order_dirty_) rebuild_order();
  for (std::size_t i = 0; i < order_.size(); ++i) {
    Component& c = *order_[i];
    if (c.stamp_ == cycle_ || !c.active()) continue;
    c.stamp_ = cycle_;
    if (now >= c.next_due_) run_body(c, now, mark);
    if (order_dirty_) {
      if (options_.profile) mark = options_.cost_clock();  // rebuilding is the engine's cost
      // The tree changed under this step: components it started join this cycle, the rest
      // (already visited) are skipped by their stamp.
      rebuild_order();
      i = static_cast<std::size_t>(-1);
    }
  }
  if (options_.profile && base_period_ > 0 && mark - t0 > base_period_) cycle_overruns_++;
}

const std::vector<Component*>& Engine::step_order() {
  if (unwired_) wire();
  if (order_dirty_) rebuild_order();
  return order_;
}

void Engine::visit(Component& c) {
  const auto id = static_cast<std::size_t>(c.id_);
  if (placed_[id] || visiting_[id]) return;
  visiting_[id] = 1;
  for (const auto& e : c.children_)
    if (e.role == Role::Provider) visit(*e.child);
  placed_[id] = 1;
  order_.push_back(&c);
  for (const auto& e : c.children_)
    if (e.role == Role::Modulated && --pending_modulators_[static_cast<std::size_t>(e.child->id_)] == 0)
      visit(*e.child);
  visiting_[id] = 0;
}

void Engine::rebuild_order() {
  order_dirty_ = false;
  order_.clear();
  std::fill(placed_.begin(), placed_.end(), 0);
  std::fill(visiting_.begin(), visiting_.end(), 0);
  std::fill(pending_modulators_.begin(), pending_modulators_.end(), 0);
  for (const auto& c : components_)
    for (const auto& e : c->children_)
      if (e.role == Role::Modulated) pending_modulators_[static_cast<std::size_t>(e.child->id_)]++;
  for (const auto& e : root_children_) visit(*e.child);
  for (const auto& e : manager_->children_) visit(*e.child);
  // Whatever a cycle of activations kept from being placed runs last, rather than never.
  for (const auto& c : components_)
    if (c->active() && !placed_[static_cast<std::size_t>(c->id_)]) visit(*c);
}

void Engine::snapshot(Snapshot& out) const {
  out.time = clock_.now();
  out.cycle = cycle_;
  out.cycle_overruns = cycle_overruns_;
  out.root.clear();
  for (const auto& e : root_children_) out.root.push_back(e.child->id_);
  out.manager.clear();
  for (const auto& e : manager_->children_) out.manager.push_back(e.child->id_);
  out.components.resize(components_.size());
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = *components_[i];
    ComponentSnapshot& s = out.components[i];
    s.name = c.name();
    s.active = c.active();
    s.holders = c.holders_;
    s.rate_hz = c.rate_hz_;
    s.stats = c.stats_;
    s.children.clear();
    for (const auto& e : c.children_) s.children.push_back({e.child->id_, e.role});
    s.inputs.clear();
    for (std::size_t k = 0; k < c.input_specs_.size(); ++k) s.inputs.push_back({&c.input_specs_[k], c.inputs_[k]});
    s.outputs.clear();
    for (std::size_t k = 0; k < c.output_specs_.size(); ++k)
      s.outputs.push_back({&c.output_specs_[k], c.outputs_[k]});
  }
}

// A component's activation of its children and its declarations of them are edits of the
// activation tree, which the engine keeps; they live here so that a component needs no engine.
void Component::activate(Component& child, Role role) {
  if (!engine_) throw std::logic_error(name_ + ": activate() before the component was added to an engine");
  engine_->hold(this, child, role);
}

void Component::release(Component& child) {
  if (engine_) engine_->unhold(this, child);
}

int Component::declare_child(std::string name, Role role) {
  child_decls_.push_back({std::move(name), role, nullptr});
  if (engine_) engine_->mark_unwired();
  return static_cast<int>(child_decls_.size() - 1);
}

}  // namespace activa
