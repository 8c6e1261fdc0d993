// Where FixMove finds its movement files (paper 5.2.3), and the last good version of each.
// A host may provide one as a service (engine.provide<MotionLibrary>) to use another folder;
// without it FixMove reads platform::motions_dir().
//
// Hot reload: every activation of FixMove reads the file again, so a saved edit plays at the
// next activation without a restart; an edit that does not parse is refused and the last good
// version plays. A play in progress is the robot's own copy, so no reload cuts it.
//
// A trial (the Manager's "try it on the robot", paper 6.3): a sequence that is in no file yet,
// offered for the next activation of FixMove only, whatever its `movement` input says.
#pragma once

#include <map>
#include <memory>
#include <string>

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

  // Control loop only (the Manager posts its trials to run there).
  void offer_trial(Sequence seq) { trial_ = std::move(seq); }
  Sequence take_trial() { return std::move(trial_); }
  bool has_trial() const { return trial_ != nullptr; }

 private:
  struct Entry {
    std::string text;
    Sequence sequence;
  };
  std::string dir_;
  std::map<std::string, Entry> good_;
  Sequence trial_;
};

}  // namespace activa::primitives
