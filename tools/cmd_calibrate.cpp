// `activa calibrate --annotations FILE [--frames DIR] [--out FILE]`: builds the colour
// calibration (the lookup table's samples, paper 6.2) from annotated regions of sample frames.
// Prints per class the regions and pixels taken and the table cells two classes both claim, so a
// person can fix overlaps in the annotations; writes the file Perception loads (--out, or stdout
// when no --out is given: then the report goes to stderr). Errors are file:line:col, exit 1.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "primitives/vision/calibrate.hpp"
#include "tools/command.hpp"

namespace {

using namespace activa::perception;

void run_calibrate(const std::string& annotations, const std::string& frames, const std::string& out) {
  const auto result = calibrate_from_annotations(annotations, frames);
  std::cerr << result.message();
  if (!result) {
    if (result.diagnostics.empty()) std::cerr << annotations << ": error: calibration failed\n";  // never silent
    activa::tools::exit_code() = 1;
    return;
  }
  const CalibrationReport& report = *result.value;
  const std::string text = format_calibration_file(report);
  if (out.empty() || out == "-") {
    std::cout << text;
    std::cerr << format_report(report);
    return;
  }
  std::ofstream f(out, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) {
    std::cerr << out << ": error: cannot write the calibration file\n";
    activa::tools::exit_code() = 1;
    return;
  }
  std::cout << format_report(report) << "wrote " << out << "\n";
}

const activa::tools::CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("calibrate", "Build a colour calibration from annotated regions of sample frames");
  auto annotations = std::make_shared<std::string>();
  auto frames = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  sub->add_option("annotations,--annotations", *annotations,
                  "annotation YAML: frames, classes, regions (format: primitives/vision/calibrate.hpp)")
      ->required();
  sub->add_option("--frames", *frames, "folder of the frames (default: the file's `frames:` key, else its folder)");
  sub->add_option("--out,-o", *out, "calibration file to write (default: stdout, report on stderr)");
  sub->callback([annotations, frames, out] { run_calibrate(*annotations, *frames, *out); });
});

}  // namespace
