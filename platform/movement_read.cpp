#include "platform/movement_read.hpp"

#include "platform/movement_file.hpp"

namespace activa::platform {
namespace {

MovementRead shared(Result<JointSequence> p) {
  MovementRead r;
  if (p.ok()) r.sequence = std::make_shared<const JointSequence>(std::move(*p.value));
  r.diagnostics = std::move(p.diagnostics);
  return r;
}

}  // namespace

MovementRead read_movement(const std::string& text, const std::string& file, const JointTable& joints) {
  return shared(parse_movement(text, file, joints));
}

MovementRead read_movement(const std::string& text, const std::string& file, const Robot& robot) {
  return shared(parse_movement(text, file, robot));
}

}  // namespace activa::platform
