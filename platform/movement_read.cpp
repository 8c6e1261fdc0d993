#include "platform/movement_read.hpp"

#include <cstdlib>

#include "platform/movement_file.hpp"

namespace activa::platform {
namespace {

// "FILE:LINE:COL: error: MESSAGE" back into a Diagnostic. The file is the one the parser was
// given, so a name with colons in it is no trouble; anything else is kept whole as the message.
Diagnostic diagnostic_of(const std::string& s, const std::string& file) {
  Diagnostic d{{file, 0, 0}, Diagnostic::Severity::Error, s};
  if (s.compare(0, file.size() + 1, file + ":") != 0) return d;
  const char* p = s.c_str() + file.size() + 1;
  char* end = nullptr;
  const long line = std::strtol(p, &end, 10);
  if (end == p || *end != ':') return d;
  p = end + 1;
  const long col = std::strtol(p, &end, 10);
  static const std::string tag = ": error: ";
  if (end == p || std::string(end).compare(0, tag.size(), tag) != 0) return d;
  d.where.line = static_cast<int>(line);
  d.where.col = static_cast<int>(col);
  d.message = std::string(end + tag.size());
  return d;
}

MovementRead adapt(MovementParse p, const std::string& file) {
  MovementRead r;
  for (const auto& e : p.errors) r.diagnostics.push_back(diagnostic_of(e, file));
  if (p.ok() && r.diagnostics.empty()) r.sequence = std::make_shared<const JointSequence>(std::move(*p.sequence));
  return r;
}

}  // namespace

MovementRead read_movement(const std::string& text, const std::string& file, const JointTable& joints) {
  return adapt(parse_movement(text, file, joints), file);
}

MovementRead read_movement(const std::string& text, const std::string& file, const Robot& robot) {
  return adapt(parse_movement(text, file, robot), file);
}

}  // namespace activa::platform
