// Fuzz target: one text read both as a colour calibration and as an annotation file.
// A calibration that parses is applied (the lookup table built) and a small frame drawn from
// the input is processed for every stimulus; an annotation file is calibrated from, against a
// folder holding one 64x48 frame (frame.yuyv), so its regions can name a real frame.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "primitives/vision/calibrate.hpp"
#include "primitives/vision/calibration.hpp"
#include "primitives/vision/vision.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 64, kHeight = 48;

const fs::path& folder() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("activa-fuzz-calibration-" + std::to_string(getpid()));
    fs::create_directories(d);
    std::vector<char> frame(kWidth * kHeight * 2);
    for (std::size_t i = 0; i < frame.size(); ++i) frame[i] = static_cast<char>((i * 37) & 0xff);
    std::ofstream(d / "frame.yuyv", std::ios::binary).write(frame.data(), static_cast<std::streamsize>(frame.size()));
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace activa;
  const std::string text = fuzz::text_of(data, size);
  if (const auto cal = perception::parse_calibration(text, "fuzz.yaml")) {
    perception::Vision vision;
    vision.set_calibration(*cal);
    fuzz::Draws draws(data, size);
    std::vector<std::uint8_t> frame(kWidth * kHeight * 2);
    for (auto& b : frame) b = static_cast<std::uint8_t>(draws.next());
    for (const auto s : {perception::Stimulus::Ball, perception::Stimulus::Goals, perception::Stimulus::AnyBall,
                         perception::Stimulus::Everything})
      (void)vision.process(frame.data(), frame.size(), kWidth, kHeight, s);
  }
  const fs::path file = folder() / "fuzz.annotations.yaml";
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  if (const auto report = perception::calibrate_from_annotations(file.string(), folder().string()))
    (void)perception::format_calibration_file(*report);
  return 0;
}
