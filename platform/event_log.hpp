// JSON-lines event log: one object per line, {"t": sim time, "type": ..., fields...}.
// The simulator logs its own events (kicks, goals, falls, camera switches, pose samples);
// anyone else (engine, FSMs) logs state transitions and activations through log().
#pragma once

#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>

namespace activa::platform {

class EventLog {
 public:
  using Clock = std::function<double()>;

  // Writes to out (kept by reference; must outlive the log).
  explicit EventLog(std::ostream& out, Clock clock = {});
  // Opens path for writing; ok() tells whether that worked.
  explicit EventLog(const std::string& path, Clock clock = {});

  bool ok() const { return out_ != nullptr && out_->good(); }
  void set_clock(Clock clock) { clock_ = std::move(clock); }

  // At the clock's time (0 without a clock). fields must be an object (or null).
  void log(std::string_view type, const nlohmann::json& fields = nlohmann::json::object());
  void log_at(double t, std::string_view type, const nlohmann::json& fields = nlohmann::json::object());
  void flush();
  std::size_t lines() const { return lines_; }

 private:
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_ = nullptr;
  Clock clock_;
  std::size_t lines_ = 0;
};

}  // namespace activa::platform
