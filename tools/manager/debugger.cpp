#include "tools/manager/debugger.hpp"

#include <algorithm>
#include <chrono>

namespace activa::manager {

nlohmann::json debug_json(const DebugStatus& s) {
  nlohmann::json bps = nlohmann::json::array();
  for (const auto& b : s.breakpoints) bps.push_back({{"component", b.component}, {"state", b.state}});
  nlohmann::json j = {{"breakpoints", bps}, {"paused", s.paused}, {"steps_left", s.steps_left}};
  j["hit"] = s.hit ? nlohmann::json{{"component", s.at.component}, {"state", s.at.state}, {"cycle", s.hit_cycle}} : nlohmann::json(nullptr);
  return j;
}

std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

DebugStatus Debugger::status() const {
  DebugStatus out;
  published_.read([&](const DebugStatus& s) { out = s; });
  return out;
}

void Debugger::add(const Breakpoint& b) {
  ++changes_;
  auto& v = state_.breakpoints;
  if (std::find(v.begin(), v.end(), b) == v.end()) v.push_back(b);
}

void Debugger::remove(const Breakpoint& b) {
  ++changes_;
  auto& v = state_.breakpoints;
  v.erase(std::remove(v.begin(), v.end(), b), v.end());
}

void Debugger::clear() {
  state_.breakpoints.clear();
  resume();
}

void Debugger::pause() {
  ++changes_;
  state_.paused = true;
  state_.steps_left = 0;
}

void Debugger::resume() {
  ++changes_;
  state_.paused = false;
  state_.hit = false;
  state_.steps_left = 0;
}

void Debugger::step(int cycles) {
  ++changes_;
  if (!state_.paused) pause();  // a step is taken from a pause and leaves it paused
  state_.steps_left += std::max(cycles, 0);
}

bool Debugger::entered(const std::string& component, const std::string& state, std::uint64_t cycle) {
  for (const auto& b : state_.breakpoints)
    if (b.component == component && b.state == state) {
      ++changes_;
      state_.paused = true;
      state_.hit = true;
      state_.at = b;
      state_.hit_cycle = cycle;
      state_.steps_left = 0;
      return true;
    }
  return false;
}

Debugger::Gate Debugger::gate() {
  if (!state_.paused) return Gate::Run;
  if (state_.steps_left > 0) {
    --state_.steps_left;
    ++changes_;
    return Gate::Step;
  }
  return Gate::Hold;
}

bool Debugger::expire(std::int64_t now) {
  if (state_.breakpoints.empty() && !state_.paused) return false;
  if (now - last_heard_.load(std::memory_order_relaxed) <= timeout_ns_) return false;
  clear();
  return true;
}

void Debugger::publish() {
  if (changes_ == shown_) return;
  published_.back() = state_;  // the whole state: the back buffer holds an older one
  if (published_.publish()) shown_ = changes_;
}

}  // namespace activa::manager
