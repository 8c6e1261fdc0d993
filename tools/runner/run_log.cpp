#include "tools/runner/run_log.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "platform/event_log.hpp"
#include "tools/runner/engine_host.hpp"

namespace activa::tools {

void RunLog::attach(EngineHost& host) {
  const Clock& clock = host.clock();
  events_.on_transition = [this, &clock](const Component& c, const std::string& from, const std::string& to) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %s -> %s @ %.2f", c.name().c_str(), from.c_str(), to.c_str(),
                  nanos_to_seconds(clock.now()));
    transitions_.push_back(buf);
    if (!log_) return;
    nlohmann::json outputs = nlohmann::json::object();  // what the machine shows at the moment it moves
    for (std::size_t i = 0; i < c.outputs().size(); ++i)
      if (c.outputs()[i].name != "state") outputs[c.outputs()[i].name] = c.outputs()[i].format(c.output(static_cast<int>(i)));
    log_->log("transition", {{"component", c.name()}, {"from", from}, {"to", to}, {"outputs", outputs}});
  };
  events_.on_var = [this](const Component& c, const std::string& var, const std::string& value) {
    if (log_) log_->log("var", {{"component", c.name()}, {"var", var}, {"value", value}});
  };
  events_.on_diagnostic = [this](const Diagnostic& d) {
    std::fprintf(stderr, "%s\n", d.str().c_str());
    diagnostics_.push_back(d);
    if (log_) log_->log("diagnostic", {{"message", d.str()}});
  };
  Engine& engine = host.engine();
  engine.provide(&events_);
  engine.on_activation([this](const Component* holder, const Component& c, bool on) {
    if (log_) log_->log("activation", {{"holder", holder ? holder->name() : "root"}, {"component", c.name()}, {"active", on}});
  });
  engine.on_error([this](const Component& c, const char* what) {
    std::fprintf(stderr, "%s: %s\n", c.name().c_str(), what);
    if (log_) log_->log("error", {{"component", c.name()}, {"message", what}});
  });
}

void print_reload(const Diagnostics& d, bool) {
  if (!d.empty()) std::fprintf(stderr, "%s", to_text(d).c_str());
  if (!has_errors(d)) std::fprintf(stderr, "reloaded behaviours\n");
}

}  // namespace activa::tools
