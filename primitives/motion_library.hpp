// Where FixMove finds its movement files (paper 5.2.3), and the last good version of each.
// A host may provide one as a service (engine.provide<MotionLibrary>) to use another folder;
// without it FixMove reads platform::motions_dir().
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "platform/robot.hpp"

namespace activa::primitives {

class MotionLibrary {
 public:
  explicit MotionLibrary(std::string dir);
  MotionLibrary();  // platform::motions_dir()
  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name + ".mov"; }

  struct Loaded {
    std::shared_ptr<const platform::JointSequence> sequence;  // null if no good version was ever read
    std::vector<std::string> errors;                          // "file:line:col: error: ..." of a refused file
  };
  // Reads <dir>/<name>.mov and parses it against the robot's joints. An edit that does not
  // parse is refused: the errors come back with the last good version, which stays.
  Loaded load(const std::string& name, const platform::Robot& robot);

 private:
  struct Entry {
    std::string text;
    std::shared_ptr<const platform::JointSequence> sequence;
  };
  std::string dir_;
  std::map<std::string, Entry> good_;
};

}  // namespace activa::primitives
