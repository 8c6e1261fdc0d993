// `activa calibrate`: the shipped calibrations are exactly what it regenerates from their
// annotation files, and every bad annotation is a file:line:col error with exit code 1. The
// end-to-end cases run build/activa (next to this test binary) and skip if it is not built.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "primitives/vision/calibrate.hpp"
#include "tests/replay/replay_support.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::replay_test {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_regenerates(const std::string& name) {
  const auto rep = perception::calibrate_from_annotations(kCalibrationDir + "/" + name + ".annotations.yaml", "");
  ASSERT_TRUE(rep) << rep.message();
  const std::string shipped = read_file(kCalibrationDir + "/" + name + ".yaml");
  ASSERT_FALSE(shipped.empty());
  // Byte for byte: the shipped file is generated, never edited by hand.
  EXPECT_TRUE(perception::format_calibration_file(*rep) == shipped)
      << name << ".yaml differs from what `activa calibrate` makes of " << name
      << ".annotations.yaml: regenerate it with the command in that file's header";
}

TEST(CalibrateCommand, RegeneratesTheShippedLabCalibrationFromTheDevSplit) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  expect_regenerates("nao2009_lab");
  // Dev frames only: no eval frame (044 and above) is named in the annotations.
  std::ifstream in(kCalibrationDir + "/nao2009_lab.annotations.yaml");
  for (std::string line; std::getline(in, line);) {
    const auto p = line.find("frame: bh2009_img");
    if (p != std::string::npos) {
      EXPECT_LT(std::stoi(line.substr(p + 17, 3)), 44) << line;
    }
  }
}

TEST(CalibrateCommand, RegeneratesTheShippedYellowGoalCalibration) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  expect_regenerates("kouretes_yellow");
}

TEST(CalibrateCommand, CommandLineWritesTheSameFileAndReportsOverlaps) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  const std::string bin = activa_binary();
  if (bin.empty()) GTEST_SKIP() << "build/activa not built next to the tests";
  test::TempDir dir;
  const auto r = run_command(bin + " calibrate --annotations " + kCalibrationDir + "/nao2009_lab.annotations.yaml --out " +
                             dir.file("lab.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("orange"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cells claimed by two classes or more"), std::string::npos) << r.out;
  EXPECT_TRUE(read_file(dir.file("lab.yaml")) == read_file(kCalibrationDir + "/nao2009_lab.yaml"));
}

// Annotation errors, each with its position. Frames are small raw files made here.
class BadAnnotations : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir.file("f.yuyv"), std::ios::binary) << std::string(16 * 8 * 2, '\x80');
    std::ofstream(dir.file("short.yuyv"), std::ios::binary) << "abc";
  }
  // The first diagnostic, from the annotation file's name on.
  std::string error_of(const std::string& regions) {
    const std::string path = dir.write("a.yaml", "version: 1\nsize: [16, 8]\nregions:\n" + regions);
    const auto r = perception::calibrate_from_annotations(path, "");
    EXPECT_FALSE(r);
    const Diagnostics& d = r.diagnostics;
    if (d.empty()) return "(no diagnostic)";
    const std::string s = d[0].str();
    return s.substr(s.rfind("a.yaml"));
  }
  test::TempDir dir;
};

TEST_F(BadAnnotations, UnknownClass) {
  EXPECT_EQ(error_of("  - {frame: f.yuyv, class: purple, box: [0, 0, 3, 3]}\n"),
            "a.yaml:4:28: error: unknown colour class 'purple' (expected orange, green, white, yellow, blue or none)");
}

TEST_F(BadAnnotations, FrameThatIsNotThere) {
  const std::string e = error_of("  - {frame: nope.yuyv, class: green, box: [0, 0, 3, 3]}\n");
  EXPECT_EQ(e.rfind("a.yaml:4:13: error: cannot use frame 'nope.yuyv': ", 0), 0u) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
}

TEST_F(BadAnnotations, TruncatedFrame) {
  const std::string e = error_of("  - {frame: short.yuyv, class: green, box: [0, 0, 3, 3]}\n");
  EXPECT_NE(e.find("3 bytes, but a 16x8 YUYV frame has 256"), std::string::npos) << e;
}

TEST_F(BadAnnotations, EmptyRegion) {
  EXPECT_EQ(error_of("  - {frame: f.yuyv, class: green, box: [5, 5, 4, 4]}\n"),
            "a.yaml:4:40: error: region is empty (no pixel inside it)");
}

TEST_F(BadAnnotations, RegionOutsideTheFrame) {
  EXPECT_EQ(error_of("  - {frame: f.yuyv, class: green, box: [0, 0, 16, 3]}\n"),
            "a.yaml:4:40: error: region [0, 0, 16, 3] is outside the 16x8 frame");
}

TEST_F(BadAnnotations, CorruptYaml) {
  const std::string e = error_of("  - {frame: f.yuyv, class: green, box: [0, 0\n");
  EXPECT_EQ(e.rfind("a.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find(": error: "), std::string::npos) << e;
}

TEST_F(BadAnnotations, CommandLineSaysWhereAndExitsOne) {
  const std::string bin = activa_binary();
  if (bin.empty()) GTEST_SKIP() << "build/activa not built next to the tests";
  const std::string path = dir.write("a.yaml", "version: 1\nsize: [16, 8]\nregions:\n  - {frame: f.yuyv, class: purple, box: [0, 0, 3, 3]}\n");
  const auto r = run_command(bin + " calibrate " + path + " --out " + dir.file("out.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(path + ":4:28: error: unknown colour class 'purple'"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.yaml")));  // nothing half-written
  const auto missing = run_command(bin + " calibrate --annotations " + dir.file("none.yaml"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find(dir.file("none.yaml") + ": error: cannot open annotation file"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace activa::replay_test
