// calibrate_from_annotations on synthetic frames written to a temporary folder: samples per
// class, overlap report, and every annotation error with its position.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "primitives/vision/calibrate.hpp"
#include "primitives/vision/vision.hpp"
#include "synthetic_image.hpp"

namespace activa::perception {
namespace {

namespace fs = std::filesystem;

class Calibrate : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder per test: ctest runs the tests of this suite in parallel processes.
    dir = fs::path(::testing::TempDir()) /
          (std::string("activa_calibrate_test_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    testing::SyntheticImage img(64, 48, testing::green());
    img.rect(10, 10, 19, 19, testing::orange());
    img.rect(40, 0, 45, 30, testing::blue());
    std::ofstream(dir / "f.yuyv", std::ios::binary)
        .write(reinterpret_cast<const char*>(img.yuyv.data()), static_cast<std::streamsize>(img.yuyv.size()));
    std::ofstream(dir / "short.yuyv", std::ios::binary) << "abc";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& text) {
    const auto p = dir / "a.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string first_error(const std::string& text) {
    const auto path = write(text);
    const auto r = calibrate_from_annotations(path, "");
    EXPECT_FALSE(r);
    const Diagnostics& d = r.diagnostics;
    if (d.empty()) return "";
    std::string s = d[0].str();
    return s.substr(s.find("a.yaml"));
  }
  fs::path dir;
};

const char* kHead = "size: [64, 48]\nregions:\n";

TEST_F(Calibrate, SamplesEveryPixelOfTheRegions) {
  const auto rep = calibrate_from_annotations(write(std::string(kHead) +
                                                    "  - {frame: f.yuyv, class: orange, box: [10, 10, 19, 19]}\n"
                                                    "  - {frame: f.yuyv, class: green, box: [0, 30, 63, 47]}\n"
                                                    "  - {frame: f.yuyv, class: blue, polygon: [[40, 0], [45, 0], [45, 30], [40, 30]]}\n"
                                                    "  - {frame: f.yuyv, class: orange, ellipse: [10, 10, 19, 19]}\n"),
                                              "");
  ASSERT_TRUE(rep) << rep.message();
  EXPECT_EQ(rep->frames, 1);
  EXPECT_EQ(rep->regions[index(ColourClass::Orange)], 2);
  EXPECT_EQ(rep->pixels[index(ColourClass::Green)], 64 * 18);
  EXPECT_GT(rep->pixels[index(ColourClass::Orange)], 100);
  EXPECT_GT(rep->pixels[index(ColourClass::Blue)], 100);
  EXPECT_NE(format_report(*rep).find("orange"), std::string::npos);
  // The calibration it makes classifies the frame's colours back.
  ColourTable t;
  t.build(rep->calibration);
  const Yuv o = testing::orange(), g = testing::green();
  EXPECT_EQ(t.classify(o.y, o.u, o.v), ColourClass::Orange);
  EXPECT_EQ(t.classify(g.y, g.u, g.v), ColourClass::Green);
  // And it round-trips through the file format.
  auto again = parse_calibration(format_calibration(rep->calibration, "test"), "x.yaml");
  ASSERT_TRUE(again);
}

TEST_F(Calibrate, OverlappingClassesAreReported) {
  const auto rep = calibrate_from_annotations(write(std::string(kHead) +
                                                    "  - {frame: f.yuyv, class: orange, box: [10, 10, 19, 19]}\n"
                                                    "  - {frame: f.yuyv, class: yellow, box: [12, 12, 15, 15]}\n"),
                                              "");
  ASSERT_TRUE(rep);
  EXPECT_GT(rep->table.contested_total, 0);
  EXPECT_GT(rep->table.contested[index(ColourClass::Yellow)], 0);
}

TEST_F(Calibrate, UnknownClass) {
  EXPECT_EQ(first_error(std::string(kHead) + "  - {frame: f.yuyv, class: pink, box: [0, 0, 1, 1]}\n"),
            "a.yaml:3:28: error: unknown colour class 'pink' (expected orange, green, white, yellow, blue or none)");
}

TEST_F(Calibrate, MissingFrame) {
  const std::string e = first_error(std::string(kHead) + "  - {frame: nope.yuyv, class: green, box: [0, 0, 1, 1]}\n");
  EXPECT_EQ(e.rfind("a.yaml:3:13: error: cannot use frame 'nope.yuyv': ", 0), 0u) << e;
}

TEST_F(Calibrate, WronglySizedFrame) {
  const std::string e = first_error(std::string(kHead) + "  - {frame: short.yuyv, class: green, box: [0, 0, 1, 1]}\n");
  EXPECT_NE(e.find("3 bytes, but a 64x48 YUYV frame has 6144"), std::string::npos) << e;
}

TEST_F(Calibrate, RegionOutsideTheFrame) {
  EXPECT_EQ(first_error(std::string(kHead) + "  - {frame: f.yuyv, class: green, box: [0, 0, 64, 10]}\n"),
            "a.yaml:3:40: error: region [0, 0, 64, 10] is outside the 64x48 frame");
}

TEST_F(Calibrate, EmptyRegion) {
  EXPECT_EQ(first_error(std::string(kHead) + "  - {frame: f.yuyv, class: green, box: [5, 5, 4, 4]}\n"),
            "a.yaml:3:40: error: region is empty (no pixel inside it)");
}

TEST_F(Calibrate, RegionWithoutShape) {
  EXPECT_EQ(first_error(std::string(kHead) + "  - {frame: f.yuyv, class: green}\n"),
            "a.yaml:3:5: error: a region needs exactly one of 'box', 'ellipse', 'polygon', 'brush'");
}

TEST_F(Calibrate, BadTableOptionUsesTheCalibrationRules) {
  EXPECT_EQ(first_error("classes:\n  green: {radius: x}\n" + std::string(kHead) +
                        "  - {frame: f.yuyv, class: green, box: [0, 0, 1, 1]}\n"),
            "a.yaml:2:19: error: radius must be an integer, got 'x'");
}

TEST_F(Calibrate, NoRegions) {
  EXPECT_EQ(first_error("size: [64, 48]\nregions: []\n"), "a.yaml:2:10: error: 'regions' must be a non-empty list");
}

TEST_F(Calibrate, MissingAnnotationFile) {
  const auto r = calibrate_from_annotations((dir / "none.yaml").string(), "");
  EXPECT_FALSE(r);
  const Diagnostics& d = r.diagnostics;
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].str().find("cannot open annotation file"), std::string::npos);
}

}  // namespace
}  // namespace activa::perception
