// The engine's published state as the Manager's JSON (docs/manager-api.md): values in their
// port's type (numbers, true/false, enum choices by name), holders and writers by name.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/core/live_state.hpp"
#include "engine/core/manager_channel.hpp"
#include "engine/files/diagnostic.hpp"

namespace activa::manager {

// JSON text that never throws: a string holding invalid UTF-8 (a name from a request's path, a
// parse error quoting the byte a client sent) is written with U+FFFD in its place.
std::string json_text(const nlohmann::json& j);

nlohmann::json value_json(const PortSpec& spec, double v);
// A value a client sent for `spec`: a number in [min, max], a bool, or an enum choice (by name
// or index). nullopt with `why` if it is none of these; never clamped.
std::optional<double> value_from_json(const PortSpec& spec, const nlohmann::json& j, std::string& why);

nlohmann::json port_json(const PortSpec& spec);
nlohmann::json stats_json(const StepStats& s);
// One component: with `shape` its ports' declarations (type, range, choices, doc) and machine
// structure too, else only what changes.
nlohmann::json component_json(const LiveState& s, int id, bool shape);
nlohmann::json components_json(const LiveState& s, bool shape);
nlohmann::json stats_table_json(const LiveState& s);
nlohmann::json event_json(const ManagerEvent& e);
// Diagnostics as `activa check --format json` gives them, each with its "text" line too.
nlohmann::json diagnostics_json(const Diagnostics& d);

// Who a holder or writer id is: a component's name, "root", "Manager" or null.
nlohmann::json holder_name(const LiveState& s, int id);

}  // namespace activa::manager
