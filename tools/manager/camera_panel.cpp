#include "tools/manager/camera_panel.hpp"

#include <filesystem>
#include <fstream>

#include "platform/robot.hpp"

namespace activa::manager {

using platform::CameraId;

CameraPanel::CameraPanel(platform::Robot& robot, std::function<void(std::function<void()>)> post, std::string file)
    : robot_(robot), post_(std::move(post)), file_(std::move(file)), support_(robot.camera_settings_support()) {
  for (const CameraId id : {CameraId::Top, CameraId::Bottom})
    if (const auto s = robot.camera_settings(id)) current_[id] = *s;
}

platform::CameraSettingsFile CameraPanel::settings() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return current_;
}

std::string CameraPanel::set(CameraId id, const platform::CameraSettings& s) {
  if (!support_.empty()) return support_;
  if (std::string why = platform::check_camera_settings(s); !why.empty()) return why;
  std::lock_guard<std::mutex> lock(mutex_);
  current_[id] = s;
  platform::Robot* robot = &robot_;
  post_([robot, id, s] { robot->set_camera_settings(id, s); });
  return {};
}

Diagnostics CameraPanel::set_file(const std::string& text, const std::string& name) {
  auto f = platform::parse_camera_settings(text, name);
  if (!f) return std::move(f.diagnostics);
  if (!support_.empty()) return {error_at({name, 0, 0}, support_, "camera.unsupported")};
  for (const CameraId id : {CameraId::Top, CameraId::Bottom}) set(id, (*f.value)[id]);
  return std::move(f.diagnostics);
}

Result<std::string> CameraPanel::save() const {
  using R = Result<std::string>;
  if (!support_.empty()) return R::failure(error_at({file_, 0, 0}, support_, "camera.unsupported"));
  if (file_.empty()) return R::failure(error_at({"camera settings", 0, 0}, "this process has no camera settings file to save to"));
  const std::string text = platform::camera_settings_yaml(settings());
  // Written beside and renamed over: a robot starting meanwhile reads the old file or the new.
  const std::string tmp = file_ + ".saving";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o << text;
    if (!o.flush()) return R::failure(error_at({file_, 0, 0}, "cannot write the camera settings file", "file.write"));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file_, ec);
  if (ec) return R::failure(error_at({file_, 0, 0}, "cannot write the camera settings file: " + ec.message(), "file.write"));
  return R{file_, {}};
}

}  // namespace activa::manager
