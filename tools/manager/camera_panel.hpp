// The camera settings as the Camera page turns them (paper Fig. 27): per camera, what is in use,
// a change of some values (checked against the Nao's ranges before anything is posted), a whole
// settings file (refused with its file:line:col reasons; the settings in use stay), and Save,
// which writes the settings file the robot loads at start.
//
// Threads: made on the control loop (it asks the robot what it supports and has); every other
// call on any thread. A change reaches the robot as a host command the loop runs at its next
// boundary, in the order the changes were made.
#pragma once

#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "engine/files/result.hpp"
#include "platform/camera_settings_file.hpp"

namespace activa::platform {
class Robot;
}

namespace activa::manager {

class CameraPanel {
 public:
  // `post`: runs a function on the control loop at its next boundary. `file`: where Save writes
  // (empty: no saving).
  CameraPanel(platform::Robot& robot, std::function<void(std::function<void()>)> post, std::string file);

  // "" where the backend's camera settings can be set, else why not ("not supported: ...").
  const std::string& support() const { return support_; }
  const std::string& file() const { return file_; }
  platform::CameraSettingsFile settings() const;

  // Checks, keeps and posts; "" when taken, else why not (nothing changes then).
  std::string set(platform::CameraId id, const platform::CameraSettings& s);
  // A settings file's text: both cameras, or its diagnostics (nothing changes then).
  Diagnostics set_file(const std::string& text, const std::string& name);
  // Writes the settings in use to file(): its path, or why not.
  Result<std::string> save() const;

 private:
  platform::Robot& robot_;
  std::function<void(std::function<void()>)> post_;
  std::string file_;
  std::string support_;
  mutable std::mutex mutex_;  // guards current_, and keeps posts in the order of the changes
  platform::CameraSettingsFile current_;
};

}  // namespace activa::manager
