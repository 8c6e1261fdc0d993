// The movement files (motions/*.mov, paper 5.2.3) as the Manager's fixed-movement tool serves
// them (paper 6.3): list, read, check and save. A save is checked first (the parser's rules:
// known joints, limits, positive increasing times; file:line:col errors) and never overwrites
// what the client has not seen: it names the version it edited (`base`, the digest it read), and
// if the file on disk is another one the answer is the diff against disk, not a write. Files are
// written to a temporary name and renamed, so FixMove's next activation reads the old file or the
// new one, never half of it. Names are confined to the folder: NAME or NAME.mov, letters, digits,
// '_' and '-', no path, no link.
#pragma once

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/files/diagnostic.hpp"
#include "platform/robot_config.hpp"
#include "platform/movement_read.hpp"

namespace activa::manager {

struct MovementInfo {
  std::string name;  // without .mov
  std::uintmax_t bytes = 0;
};

struct MovementSave {
  enum class Status { Saved, Unchanged, Rejected, Conflict, BadName, Failed };
  Status status = Status::Failed;
  std::string message;      // BadName, Failed: why
  Diagnostics diagnostics;  // Rejected: the errors; otherwise warnings
  std::string diff;         // Saved, Conflict: the file on disk -> the text sent (text_diff.hpp)
  std::string digest;       // of the file on disk after the call ("" if there is none)
};

class MovementStore {
 public:
  MovementStore(std::string folder, platform::RobotConfig robot);

  const std::filesystem::path& folder() const { return folder_; }
  const platform::RobotConfig& robot() const { return robot_; }  // joints and their limits

  // The movement's plain name (".mov" taken off), or nullopt and why not.
  std::optional<std::string> name_of(const std::string& given, std::string& why) const;
  std::vector<MovementInfo> list() const;
  std::optional<std::string> read(const std::string& name, std::string& why) const;
  // The parser's verdict on `text` as NAME.mov; a warning if the movement's own name differs.
  platform::MovementRead check(const std::string& name, const std::string& text) const;
  // `base`: the digest of the version the text was made from; none for a new file.
  MovementSave save(const std::string& name, const std::string& text, const std::optional<std::string>& base);

  static std::string digest(const std::string& text);  // FNV-1a 64, hex: change detection only

 private:
  std::optional<std::filesystem::path> resolve(const std::string& name, std::string& why) const;
  std::filesystem::path folder_;
  platform::RobotConfig robot_;
  std::mutex mutex_;  // one save at a time
};

const char* to_string(MovementSave::Status s);

}  // namespace activa::manager
