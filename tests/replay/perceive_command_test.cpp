// `activa perceive` end to end (build/activa next to this test binary; skips if not built): one
// JSON line a frame in the input's own pixel grid, annotated PNGs, and every bad input -- truncated
// or wrongly sized YUYV, an unreadable image, a corrupt calibration, a bad --size -- gives its
// "file: message" error and exit code 1, never a crash or a silent empty result.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sstream>

#include "tests/replay/replay_support.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::replay_test {
namespace {

const std::string kLab = kCalibrationDir + "/nao2009_lab.yaml";

class PerceiveCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    bin = activa_binary();
    if (bin.empty()) GTEST_SKIP() << "build/activa not built next to the tests";
  }
  RunResult perceive(const std::string& args) { return run_command(bin + " perceive " + args); }
  static std::vector<nlohmann::json> json_lines(const std::string& out) {
    std::vector<nlohmann::json> v;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] == '{') v.push_back(nlohmann::json::parse(line));
    return v;
  }
  std::string bin;
  test::TempDir dir;
};

TEST_F(PerceiveCommand, PrintsOneJsonLineAFrameInTheFramesOwnGrid) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  const auto r = perceive("--calibration " + kLab + " --size 640x240 --annotate " + dir.path() + " " +
                          frame_path("bh2009_img008") + " " + frame_path("bh2009_img029"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  const auto& a = lines[0];
  EXPECT_EQ(a["frame"], "bh2009_img008.yuyv");
  ASSERT_TRUE(a["ball"]["visible"]);
  for (const char* k : {"cx", "cy", "x0", "y0", "x1", "y1", "x", "y"}) EXPECT_TRUE(a["ball"].contains(k)) << k;
  const auto labels = read_labels();
  EXPECT_NEAR(a["ball"]["cx"].get<double>(), 2 * labels.at("bh2009_img008").cx + 0.5, 3.0);  // 640-wide grid
  EXPECT_NEAR(a["ball"]["cy"].get<double>(), labels.at("bh2009_img008").cy, 3.0);
  // Both are printed to 6 significant digits: cx ~170 to 1e-3 (2 / 640 of it in x), x to 1e-6.
  EXPECT_NEAR(a["ball"]["x"].get<double>(), 2 * (a["ball"]["cx"].get<double>() + 0.5) / 640 - 1, 3e-6);
  EXPECT_TRUE(a["blue_goal"]["visible"]);
  EXPECT_TRUE(a["blue_goal"]["posts"].is_object());
  EXPECT_FALSE(a["yellow_goal"]["visible"]);
  EXPECT_TRUE(a["horizon"]["valid"]);
  EXPECT_EQ(lines[1]["frame"], "bh2009_img029.yuyv");
  EXPECT_FALSE(lines[1]["ball"]["visible"]);  // a red arm, not a ball
  // The annotated pictures exist and show the image above its classes.
  const cv::Mat png = cv::imread(dir.file("bh2009_img008.png"));
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 640);
  EXPECT_EQ(png.rows, 4 * 240);  // image and classes, each row shown twice (half-row log)
  EXPECT_TRUE(std::filesystem::exists(dir.file("bh2009_img029.png")));
}

TEST_F(PerceiveCommand, StimulusBallComputesOnlyTheBall) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  const auto r = perceive("-c " + kLab + " --size 640x240 --stimulus ball " + frame_path("bh2009_img008"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0]["ball"]["visible"]);
  EXPECT_FALSE(lines[0]["blue_goal"]["visible"]);
}

TEST_F(PerceiveCommand, BadFramesAreNamedAndTheOthersStillProcessed) {
  const std::string truncated = dir.write("truncated.yuyv", std::string(1000, '\x80'));
  const std::string good = dir.write("good.yuyv", std::string(64 * 48 * 2, '\x80'));
  const std::string broken = dir.write("broken.jpg", "not a jpeg");
  const auto r = perceive("-c " + kCalibrationDir + "/sim.yaml --size 64x48 " + truncated + " " + good + " " + broken);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find(truncated + ": error: 1000 bytes, but a 64x48 YUYV frame has 6144 (truncated?)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(broken + ": error: cannot read image"), std::string::npos) << r.out;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_TRUE(lines[0].contains("error"));
  EXPECT_FALSE(lines[0]["ball"]["visible"]);
  EXPECT_FALSE(lines[1].contains("error"));
  EXPECT_EQ(lines[1]["frame"], "good.yuyv");
  EXPECT_TRUE(lines[2].contains("error"));
}

TEST_F(PerceiveCommand, WronglySizedFrame) {
  const std::string f = dir.write("f.yuyv", std::string(64 * 48 * 2, '\x80'));
  const auto r = perceive("-c " + kCalibrationDir + "/sim.yaml --size 64x40 " + f);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(f + ": error: 6144 bytes, but a 64x40 YUYV frame has 5120 (wrong --size?)"), std::string::npos) << r.out;
}

TEST_F(PerceiveCommand, RawFrameWithoutSize) {
  const std::string f = dir.write("f.yuyv", std::string(64 * 48 * 2, '\x80'));
  const auto r = perceive("-c " + kCalibrationDir + "/sim.yaml " + f);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(f + ": error: raw YUYV needs an even width and a height (--size WxH)"), std::string::npos) << r.out;
}

TEST_F(PerceiveCommand, BadSize) {
  const auto r = perceive("-c " + kCalibrationDir + "/sim.yaml --size 641x240 x.yuyv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("--size: error: expected WxH with an even width, such as 640x240, got '641x240'"), std::string::npos)
      << r.out;
}

TEST_F(PerceiveCommand, CorruptCalibrationSaysWhere) {
  const std::string cal = dir.write("cal.yaml", "version: 1\nclasses:\n  orange:\n    radius: lots\n");
  const std::string f = dir.write("f.yuyv", std::string(64 * 48 * 2, '\x80'));
  const auto r = perceive("-c " + cal + " --size 64x48 " + f);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(cal + ":4:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": error: "), std::string::npos) << r.out;
  EXPECT_TRUE(json_lines(r.out).empty());  // nothing perceived with a broken calibration
  const auto missing = perceive("-c " + dir.file("nope.yaml") + " --size 64x48 " + f);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find(dir.file("nope.yaml")), std::string::npos) << missing.out;
}

TEST_F(PerceiveCommand, YellowGoalPngKeepsItsOwnGrid) {
  ACTIVA_SKIP_WITHOUT_DATASET();
  const auto r = perceive("-c " + kCalibrationDir + "/kouretes_yellow.yaml " + kData + "/previews/kouretes_yellow_goal.png");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0]["yellow_goal"]["visible"]);
  EXPECT_EQ(lines[0]["balls"].size(), 2u);
  EXPECT_NEAR(lines[0]["ball"]["cx"].get<double>(), 481.9, 3.0);  // labels-dev.tsv, 640x480 grid
}

}  // namespace
}  // namespace activa::replay_test
