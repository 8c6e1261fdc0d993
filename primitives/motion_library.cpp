#include "primitives/motion_library.hpp"

#include <fstream>
#include <sstream>

#include "platform/config.hpp"
#include "platform/movement_read.hpp"

namespace activa::primitives {

MotionLibrary::MotionLibrary(std::string dir) : dir_(std::move(dir)) {}
MotionLibrary::MotionLibrary() : MotionLibrary(platform::motions_dir()) {}

MotionLibrary::Loaded MotionLibrary::load(const std::string& name, const platform::Robot& robot) {
  const std::string file = path(name);
  Entry& good = good_[name];
  std::ifstream in(file, std::ios::binary);
  if (!in) return {good.sequence, {error_at({file, 1, 1}, "cannot open movement file")}};
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // Unchanged text needs no parse: activating FixMove costs a read, not a parse.
  if (good.sequence && text == good.text) return {good.sequence, {}};
  platform::MovementRead r = platform::read_movement(text, file, robot);
  if (!r.ok()) return {good.sequence, std::move(r.diagnostics)};
  good.text = std::move(text);
  good.sequence = std::move(r.sequence);
  return {good.sequence, {}};
}

}  // namespace activa::primitives
