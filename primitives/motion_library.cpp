#include "primitives/motion_library.hpp"

#include <fstream>
#include <sstream>

#include "platform/config.hpp"
#include "platform/movement_file.hpp"

namespace activa::primitives {

MotionLibrary::MotionLibrary(std::string dir) : dir_(std::move(dir)) {}
MotionLibrary::MotionLibrary() : MotionLibrary(platform::motions_dir()) {}

MotionLibrary::Loaded MotionLibrary::load(const std::string& name, const platform::Robot& robot) {
  const std::string file = path(name);
  Entry& good = good_[name];
  std::ifstream in(file, std::ios::binary);
  if (!in) return {good.sequence, {platform::format_error(file, 1, 1, "cannot open movement file")}};
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // Unchanged text needs no parse: activating FixMove costs a read, not a parse.
  if (good.sequence && text == good.text) return {good.sequence, {}};
  platform::MovementParse p = platform::parse_movement(text, file, robot);
  if (!p.ok()) return {good.sequence, std::move(p.errors)};
  good.text = std::move(text);
  good.sequence = std::make_shared<const platform::JointSequence>(std::move(*p.sequence));
  return {good.sequence, {}};
}

}  // namespace activa::primitives
