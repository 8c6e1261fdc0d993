// Fuzz target: a camera settings file parsed; when it parses, written back and read again (the
// same settings), and each camera's settings applied by the simulator's camera effect to a
// small frame drawn from the input, ten frames so the automatics run too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz/fuzz_input.hpp"
#include "platform/camera_settings_file.hpp"
#include "platform/sim/camera_effect.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace activa::platform;
  const auto f = parse_camera_settings(activa::fuzz::text_of(data, size), "fuzz.yaml");
  (void)activa::to_text(f.diagnostics);
  if (!f) return 0;
  const auto back = parse_camera_settings(camera_settings_yaml(*f.value), "back.yaml");
  if (!back || (*back.value)[CameraId::Top] != (*f.value)[CameraId::Top] ||
      (*back.value)[CameraId::Bottom] != (*f.value)[CameraId::Bottom])
    std::abort();  // what Save writes must read back the same
  for (const CameraId id : {CameraId::Top, CameraId::Bottom}) {
    if (!check_camera_settings((*f.value)[id]).empty()) std::abort();  // the file's ranges are the robot's
    sim::CameraEffect e;
    e.set((*f.value)[id]);
    Frame frame;
    frame.width = 16;
    frame.height = 4;
    frame.yuyv.resize(128);
    for (std::size_t i = 0; i < frame.yuyv.size(); ++i) frame.yuyv[i] = size ? data[i % size] : 0;
    for (int k = 0; k < 10; ++k) e.apply(frame);
  }
  return 0;
}
