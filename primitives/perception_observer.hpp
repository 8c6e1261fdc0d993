// A host's window on what the Perception component saw, for tools (`activa perceive`, its
// annotated PNGs) and tests: called after every new frame the component processed, with the
// frame and the vision pipeline holding its detections, class image and blobs. Provided as an
// engine service, looked up per processed frame (a vector index: negligible next to the frame).
#pragma once

#include <functional>

namespace activa::platform {
struct Frame;
}

namespace activa::perception {

class Vision;

struct PerceptionObserver {
  std::function<void(const platform::Frame& frame, const Vision& vision)> on_frame;
};

}  // namespace activa::perception
