#include "platform/event_log.hpp"

#include <cmath>

namespace activa::platform {

EventLog::EventLog(std::ostream& out, Clock clock) : out_(&out), clock_(std::move(clock)) {}

EventLog::EventLog(const std::string& path, Clock clock)
    : file_(std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc)),
      out_(file_.get()),
      clock_(std::move(clock)) {}

void EventLog::log(std::string_view type, const nlohmann::json& fields) {
  log_at(clock_ ? clock_() : 0.0, type, fields);
}

void EventLog::log_at(double t, std::string_view type, const nlohmann::json& fields) {
  if (!out_) return;
  // ordered_json keeps "t" and "type" first, so lines read well and diff well.
  nlohmann::ordered_json line;
  // Times rounded to the microsecond: sums of steps would print as 0.30000000000000004.
  line["t"] = std::round(t * 1e6) / 1e6;
  line["type"] = type;
  if (fields.is_object())
    for (auto it = fields.begin(); it != fields.end(); ++it) line[it.key()] = it.value();
  else if (!fields.is_null())
    line["value"] = fields;
  *out_ << line.dump() << '\n';
  ++lines_;
}

void EventLog::flush() {
  if (out_) out_->flush();
}

}  // namespace activa::platform
