#include "engine/core/manager_channel.hpp"

#include <chrono>
#include <exception>

#include "engine/core/engine.hpp"

namespace activa {

namespace {
double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string quoted(const std::string& s) {  // a JSON string (names and messages from the engine)
  std::string o = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if (u < 0x20) {
      static const char* hex = "0123456789abcdef";
      o += "\\u00";
      o += hex[u >> 4];
      o += hex[u & 15];
    } else {
      o += ch;
    }
  }
  return o + "\"";
}
}  // namespace

std::uint64_t ManagerChannel::post(ManagerCommand c) {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  c.id = next_command_++;
  queue_.push_back(std::move(c));
  return queue_.back().id;
}

void ManagerChannel::read(LiveState& out) const {
  state_.read([&](const LiveState& s) { out = s; });
}

std::size_t ManagerChannel::apply(Engine& engine) {
  {
    std::unique_lock<std::mutex> lock(queue_mutex_, std::try_to_lock);
    if (!lock.owns_lock() || queue_.empty()) return 0;
    applying_.swap(queue_);
  }
  for (const auto& c : applying_) {
    apply_one(engine, c);
    last_applied_ = c.id;
  }
  const std::size_t n = applying_.size();
  applying_.clear();
  return n;
}

void ManagerChannel::apply_one(Engine& engine, const ManagerCommand& c) {
  // The server checked the names against the published shape; a reload in between may have
  // removed one, so they are checked again here and a failure is told as an event.
  std::string why;
  try {
    why = apply_checked(engine, c);
  } catch (const std::exception& e) {  // an engine limit the server did not know: refused, play goes on
    why = e.what();
  }
  if (!why.empty())
    event("command_failed", "{\"id\":" + std::to_string(c.id) + ",\"message\":" + quoted(why) + "}",
          nanos_to_seconds(engine.clock().now()));
}

std::string ManagerChannel::apply_checked(Engine& engine, const ManagerCommand& c) {
  using K = ManagerCommand::Kind;
  if (c.kind == K::Host) {
    if (c.host) c.host();
    return {};
  }
  if (c.kind == K::ResetStats && c.component.empty()) {
    engine.reset_stats();
    return {};
  }
  Component* comp = engine.find(c.component);
  if (!comp) return "no component named '" + c.component + "'";
  int input = -1;
  if ((c.kind == K::Override || c.kind == K::Release) && !c.input.empty()) {
    input = comp->input_index(c.input);
    if (input < 0) return c.component + " has no input '" + c.input + "'";
  }
  switch (c.kind) {
    case K::Activate:
      engine.manager_hold(*comp);
      break;
    case K::Deactivate:
      engine.manager_release(*comp);
      break;
    case K::Override:
      if (input < 0) return "no input given";
      engine.override_input(*comp, input, c.value);
      break;
    case K::Release:
      if (input >= 0) {
        engine.release_input(*comp, input);
      } else {
        for (int i = 0; i < static_cast<int>(comp->inputs().size()); ++i) engine.release_input(*comp, i);
      }
      break;
    case K::SetRate:
      engine.set_manager_rate(*comp, c.value);
      break;
    case K::ResetStats:
      engine.reset_stats(*comp);
      break;
    case K::Force:
      if (!comp->force_state(c.input)) return c.component + " is not an active state machine with a state '" + c.input + "'";
      break;
    case K::Host:
      break;
  }
  return {};
}

void ManagerChannel::publish(const Engine& engine) {
  LiveState& s = state_.back();
  s.take(engine);
  s.last_command = last_applied_;
  last_sim_time_.store(nanos_to_seconds(s.time), std::memory_order_relaxed);
  state_.publish();
  if (pending_.empty()) return;
  std::unique_lock<std::mutex> lock(events_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;  // the next publication hands them over
  for (auto& e : pending_) store(std::move(e));
  pending_.clear();
}

void ManagerChannel::event(std::string type, std::string fields_json, double sim_time) {
  ManagerEvent e;
  e.type = std::move(type);
  e.fields = std::move(fields_json);
  e.sim_time = sim_time;
  e.wall_time = wall_now();
  pending_.push_back(std::move(e));
}

void ManagerChannel::post_event(std::string type, std::string fields_json) {
  ManagerEvent e;
  e.type = std::move(type);
  e.fields = std::move(fields_json);
  e.wall_time = wall_now();
  e.sim_time = last_sim_time_.load(std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(events_mutex_);
  store(std::move(e));
}

void ManagerChannel::store(ManagerEvent e) {
  e.seq = next_event_++;
  events_.push_back(std::move(e));
  if (events_.size() > kEventsKept) events_.pop_front();
}

std::uint64_t ManagerChannel::last_event() const {
  std::lock_guard<std::mutex> lock(events_mutex_);
  return next_event_ - 1;
}

std::uint64_t ManagerChannel::events_since(std::uint64_t after, std::vector<ManagerEvent>& out) const {
  out.clear();
  std::lock_guard<std::mutex> lock(events_mutex_);
  for (const auto& e : events_)
    if (e.seq > after) out.push_back(e);
  return next_event_ - 1;
}

}  // namespace activa
