// Every calibration error names the file, the 1-based line and column, and the offending text.
#include <gtest/gtest.h>

#include "primitives/vision/calibration.hpp"
#include "primitives/vision/vision.hpp"

namespace activa::perception {
namespace {

std::string first_error(const std::string& text) {
  auto cal = parse_calibration(text, "cal.yaml");
  EXPECT_FALSE(cal);
  return cal.diagnostics.empty() ? "" : cal.diagnostics.front().str();
}

TEST(CalibrationErrors, UnknownClassWithPosition) {
  EXPECT_EQ(first_error("classes:\n  purple:\n    yuv: [[1, 2, 3]]\n"),
            "cal.yaml:2:3: error: unknown colour class 'purple' (expected orange, green, white, yellow, blue or none)");
}

TEST(CalibrationErrors, ValueOutOfRange) {
  EXPECT_EQ(first_error("classes:\n  orange:\n    yuv: [[1, 300, 3]]\n"),
            "cal.yaml:3:15: error: yuv sample [y, u, v] or [y, u, v, count] 300 is outside [0, 255]");
}

TEST(CalibrationErrors, NotANumber) {
  EXPECT_EQ(first_error("classes:\n  green:\n    radius: big\n"),
            "cal.yaml:3:13: error: radius must be an integer, got 'big'");
}

TEST(CalibrationErrors, EmptyBoxRange) {
  EXPECT_EQ(first_error("classes:\n  blue:\n    boxes:\n      - {y: [200, 100]}\n"),
            "cal.yaml:4:13: error: box range y [200, 100] is empty (min > max)");
}

TEST(CalibrationErrors, UnknownKey) {
  EXPECT_EQ(first_error("classes:\n  white:\n    radios: 3\n"),
            "cal.yaml:3:5: error: unknown key 'radios' in class 'white' (expected one of: boxes, min_count, radius, rgb, shade, yuv)");
}

TEST(CalibrationErrors, DuplicateKeyIsNotSilentlyIgnored) {
  EXPECT_EQ(first_error("classes:\n  white:\n    radius: 3\n    radius: 4\n"),
            "cal.yaml:4:5: error: duplicate key 'radius' (first at line 3)");
}

TEST(CalibrationErrors, DuplicateClassThroughAlias) {
  EXPECT_EQ(first_error("classes:\n  orange: {radius: 1}\n  ball: {radius: 2}\n"),
            "cal.yaml:3:3: error: colour class 'ball' defined twice");
}

TEST(CalibrationErrors, WrongSampleArity) {
  EXPECT_EQ(first_error("classes:\n  yellow:\n    rgb: [[1, 2]]\n"),
            "cal.yaml:3:11: error: rgb sample [r, g, b] or [r, g, b, count] must be a list of 3 or 4 integers");
}

TEST(CalibrationErrors, YamlSyntaxError) {
  const std::string e = first_error("classes:\n  orange: [1, 2\n");
  EXPECT_EQ(e.rfind("cal.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("error:"), std::string::npos);
}

TEST(CalibrationErrors, MissingClasses) {
  EXPECT_EQ(first_error("version: 1\n"), "cal.yaml:1:1: error: missing key 'classes'");
}

TEST(CalibrationErrors, EmptyFile) { EXPECT_EQ(first_error(""), "cal.yaml: error: empty calibration file"); }

TEST(CalibrationErrors, DetectorParameter) {
  EXPECT_EQ(first_error("classes: {}\ndetector:\n  subsample: [3, 2]\n"),
            "cal.yaml:3:15: error: subsample step_x must be 1 or even (YUYV pixel pairs)");
}

TEST(CalibrationErrors, MissingFile) {
  const auto cal = load_calibration_file("/nonexistent/cal.yaml");
  EXPECT_FALSE(cal);
  const Diagnostics& d = cal.diagnostics;
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].str(), "/nonexistent/cal.yaml: error: cannot open calibration file");
}

TEST(CalibrationErrors, AllErrorsReportedNotJustTheFirst) {
  const auto cal = parse_calibration("classes:\n  orange:\n    radius: -1\n  green:\n    min_count: x\n", "c.yaml");
  EXPECT_FALSE(cal);
  const Diagnostics& d = cal.diagnostics;
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].where.line, 3);
  EXPECT_EQ(d[1].where.line, 5);
}

TEST(CalibrationErrors, VisionKeepsThePreviousCalibrationOnABadFile) {
  Vision v;
  ASSERT_TRUE(v.load_calibration(std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/sim.yaml").empty());
  const auto before = v.table().classify(146, 45, 205);
  EXPECT_FALSE(v.load_calibration("/nonexistent.yaml").empty());
  EXPECT_EQ(v.table().classify(146, 45, 205), before);
  EXPECT_EQ(before, ColourClass::Orange);
}

TEST(CalibrationErrors, GarbageNeverCrashes) {
  const char* texts[] = {"classes: [1, 2", "classes:\n  orange:\n    boxes: 3\n", "classes:\n  orange: [[1]]\n",
                         "classes:\n  orange:\n    yuv: [[1, 2, 3, 4, 5]]\n", "- a\n- b\n", "classes: {orange: {boxes: [{y: x}]}}",
                         "\t\tclasses:", "classes:\n  orange:\n    boxes: [{y: [1, 2, 3]}]\n", "detector: 5\nclasses: {}\n",
                         "classes: {}\ndetector: {subsample: [0, 99]}\n", "classes: {}\ndetector: {ball_min_density: 1e}\n"};
  for (const char* t : texts) {
    const auto cal = parse_calibration(t, "g.yaml");
    EXPECT_FALSE(cal) << t;
    const Diagnostics& d = cal.diagnostics;
    ASSERT_FALSE(d.empty()) << t;
    EXPECT_EQ(d[0].str().rfind("g.yaml", 0), 0u) << d[0].str();
  }
}

TEST(Calibration, FormatRoundTrips) {
  auto cal = parse_calibration(
      "classes:\n  orange:\n    radius: 5\n    boxes: [{y: [1, 2], u: [3, 4], v: [5, 6]}]\n    yuv: [[1, 2, 3, 4]]\n"
      "detector:\n  subsample: [2, 1]\n  ball_min_pixels: 7\n",
      "a.yaml");
  ASSERT_TRUE(cal);
  auto again = parse_calibration(format_calibration(*cal, "header"), "b.yaml");
  ASSERT_TRUE(again) << again.message();
  const auto& o = again->classes[index(ColourClass::Orange)];
  EXPECT_EQ(o.radius, 5);
  ASSERT_EQ(o.boxes.size(), 1u);
  EXPECT_EQ(o.boxes[0].hi[2], 6);
  ASSERT_EQ(o.samples.size(), 1u);
  EXPECT_EQ(o.samples[0].count, 4u);
  EXPECT_EQ(again->detector.step_y, 1);
  EXPECT_EQ(again->detector.ball_min_pixels, 7);
}

}  // namespace
}  // namespace activa::perception
