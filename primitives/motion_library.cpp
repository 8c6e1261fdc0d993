#include "primitives/motion_library.hpp"

#include "engine/files/user_file.hpp"
#include "platform/paths.hpp"
#include "platform/movement_file.hpp"

namespace activa::primitives {

MotionLibrary::MotionLibrary(std::string dir) : dir_(std::move(dir)) {}
MotionLibrary::MotionLibrary() : MotionLibrary(platform::motions_dir()) {}

Result<MotionLibrary::Sequence> MotionLibrary::load(const std::string& name, const platform::Robot& robot) {
  const std::string file = path(name);
  auto read = read_user_file(file, "cannot open movement file");
  if (!read) return Result<Sequence>::failure(std::move(read.diagnostics));
  std::string text = std::move(*read.value);
  Entry& good = good_[name];
  // Unchanged text needs no parse: activating FixMove costs a read, not a parse.
  if (good.sequence && text == good.text) return {good.sequence, {}};
  auto p = platform::parse_movement(text, file, robot);
  if (!p.ok()) return Result<Sequence>::failure(std::move(p.diagnostics));
  good.text = std::move(text);
  good.sequence = std::make_shared<const platform::JointSequence>(std::move(*p.value));
  return {good.sequence, std::move(p.diagnostics)};  // warnings, if any
}

MotionLibrary::Sequence MotionLibrary::last_good(const std::string& name) const {
  const auto it = good_.find(name);
  return it == good_.end() ? nullptr : it->second.sequence;
}

}  // namespace activa::primitives
