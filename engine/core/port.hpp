// Ports: the typed modulation inputs and outputs a component declares (paper Fig. 9).
// Every value travels as a double so that ports cost nothing to read or write; the port's
// type says how to interpret it (bool: 0/1, enum: index into `choices`).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace activa {

enum class PortType : unsigned char { Number, Bool, Enum };

struct PortSpec {
  std::string name;
  PortType type = PortType::Number;
  double def = 0.0;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // Enum only
  std::string doc;

  // Brings a written value into the port's domain: numbers are clamped to [min, max],
  // bools become 0/1, enum indices are clamped to the declared choices.
  double coerce(double v) const;
  // Index of an enum choice, or -1.
  int choice_index(std::string_view s) const;
  // Human-readable value: "0.5", "true", "front".
  std::string format(double v) const;
  std::string_view type_name() const;
};

const char* to_string(PortType t);

// Index of the port named `name` in `ports`, or -1.
int port_index(const std::vector<PortSpec>& ports, std::string_view name);

}  // namespace activa
