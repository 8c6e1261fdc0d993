#include "engine/core/port.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace activa {

double PortSpec::coerce(double v) const {
  switch (type) {
    case PortType::Bool:
      return v != 0.0 ? 1.0 : 0.0;
    case PortType::Enum: {
      if (choices.empty() || std::isnan(v)) return 0.0;
      const double hi = static_cast<double>(choices.size() - 1);
      return std::clamp(std::round(v), 0.0, hi);
    }
    case PortType::Number:
      break;
  }
  if (std::isnan(v)) return def;
  return std::clamp(v, min, max);
}

int PortSpec::choice_index(std::string_view s) const {
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (choices[i] == s) return static_cast<int>(i);
  return -1;
}

std::string PortSpec::format(double v) const {
  switch (type) {
    case PortType::Bool:
      return v != 0.0 ? "true" : "false";
    case PortType::Enum: {
      const auto i = static_cast<std::size_t>(coerce(v));
      return i < choices.size() ? choices[i] : std::string("?");
    }
    case PortType::Number:
      break;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string_view PortSpec::type_name() const { return to_string(type); }

const char* to_string(PortType t) {
  switch (t) {
    case PortType::Number:
      return "number";
    case PortType::Bool:
      return "bool";
    case PortType::Enum:
      return "enum";
  }
  return "?";
}

int port_index(const std::vector<PortSpec>& ports, std::string_view name) {
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace activa
