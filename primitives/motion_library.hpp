// Where FixMove finds its movement files (paper 5.2.3), and the last good version of each.
// A host may provide one as a service (engine.provide<MotionLibrary>) to use another folder;
// without it FixMove reads platform::motions_dir().
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/files/result.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

class MotionLibrary {
 public:
  explicit MotionLibrary(std::string dir);
  MotionLibrary();  // platform::motions_dir()
  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name + ".mov"; }

  using Sequence = std::shared_ptr<const platform::JointSequence>;
  // Reads <dir>/<name>.mov and parses it against the robot's joints (text unchanged since the
  // last good read is not parsed again). A file that cannot be read or does not parse is refused
  // with its errors (file:line:col); the last good version stays (last_good).
  Result<Sequence> load(const std::string& name, const platform::Robot& robot);
  // The last version of `name` that loaded; null if none ever did.
  Sequence last_good(const std::string& name) const;

 private:
  struct Entry {
    std::string text;
    Sequence sequence;
  };
  std::string dir_;
  std::map<std::string, Entry> good_;
};

}  // namespace activa::primitives
