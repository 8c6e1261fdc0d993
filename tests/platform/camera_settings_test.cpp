// The camera settings file (platform/camera_settings_file.hpp): a valid file, each class of
// invalid one with its file:line:col, the written file reading back the same; and the backends'
// answers to the settings calls of the robot interface.
#include <gtest/gtest.h>

#include <fstream>

#include "platform/camera_settings_file.hpp"
#include "platform/replay/replay_robot.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

TEST(CameraSettingsFile, AValidFileSetsWhatItSaysAndDefaultsTheRest) {
  const auto f = parse_camera_settings(
      "top: {exposure: 60, gain: 40, hue: -20, auto_white_balance: true}\nbottom:\n  brightness: 70\n", "cam.yaml");
  ASSERT_TRUE(f.ok()) << f.message();
  const CameraSettings& top = (*f.value)[CameraId::Top];
  EXPECT_EQ(top.exposure, 60);
  EXPECT_EQ(top.gain, 40);
  EXPECT_EQ(top.hue, -20);
  EXPECT_TRUE(top.auto_white_balance);
  EXPECT_FALSE(top.auto_exposure);
  EXPECT_EQ(top.brightness, 55);
  EXPECT_EQ((*f.value)[CameraId::Bottom].brightness, 70);
  EXPECT_EQ((*f.value)[CameraId::Bottom].exposure, 100);
}

TEST(CameraSettingsFile, TheShippedExampleIsTheDefaults) {
  const auto f = load_camera_settings(platform_dir() + "/config/camera_settings.yaml");
  ASSERT_TRUE(f.ok()) << f.message();
  EXPECT_EQ((*f.value)[CameraId::Top], CameraSettings{});
  EXPECT_EQ((*f.value)[CameraId::Bottom], CameraSettings{});
}

TEST(CameraSettingsFile, EachInvalidClassIsReportedWhereItIs) {
  struct Case {
    const char* text;
    const char* first;
  };
  const Case cases[] = {
      {"- 1\n", "c.yaml:1:1: error: camera settings must be a map with 'top' and/or 'bottom'"},
      {"left: {}\n", "c.yaml:1:1: error: unknown key 'left' (expected one of: top, bottom)"},
      {"top: 5\n", "c.yaml:1:6: error: 'top' must be a map"},
      {"top:\n  exposure: 0\n", "c.yaml:2:13: error: 'exposure' is 0, out of the camera's range [1, 2500] (tenths of a millisecond)"},
      {"top:\n  hue: 181\n", "c.yaml:2:8: error: 'hue' is 181, out of the camera's range [-180, 180] (degrees the chroma is turned by)"},
      {"bottom: {contrast: 0x20}\n",
       "c.yaml:1:20: error: 'contrast' must be an integer (write numbers in decimal: 0x, 0o and 0b are not read)"},
      {"bottom: {gain: 40.5}\n", "c.yaml:1:16: error: 'gain' must be an integer"},
      {"bottom: {auto_exposure: 1}\n", "c.yaml:1:25: error: 'auto_exposure' must be true or false"},
      {"top: {}\ntop: {}\n", "c.yaml:2:1: error: duplicate key 'top'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const auto f = parse_camera_settings(c.text, "c.yaml");
    ASSERT_FALSE(f.ok());
    ASSERT_FALSE(f.diagnostics.empty());
    EXPECT_EQ(f.diagnostics.front().str().substr(0, std::string(c.first).size()), c.first) << f.message();
  }
}

TEST(CameraSettingsFile, WhatIsWrittenReadsBackTheSame) {
  CameraSettingsFile f;
  f[CameraId::Top].exposure = 2500;
  f[CameraId::Top].auto_exposure = true;
  f[CameraId::Bottom].hue = -180;
  f[CameraId::Bottom].white_balance = 2700;
  const auto back = parse_camera_settings(camera_settings_yaml(f), "saved.yaml");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ((*back.value)[CameraId::Top], f[CameraId::Top]);
  EXPECT_EQ((*back.value)[CameraId::Bottom], f[CameraId::Bottom]);
}

TEST(CameraSettings, RangesAreChecked) {
  CameraSettings s;
  EXPECT_EQ(check_camera_settings(s), "");
  s.exposure = 3000;
  EXPECT_EQ(check_camera_settings(s), "exposure 3000 is out of range [1, 2500]");
  s = CameraSettings{};
  s.gain = 31;
  EXPECT_EQ(check_camera_settings(s), "gain 31 is out of range [32, 255]");
}

TEST(CameraSettings, TheSimulatorTakesValidSettingsAndKeepsItsOwnOnABadOne) {
  auto sim = make_sim();
  sim::SimRobot& r = sim->robot();
  EXPECT_EQ(r.camera_settings_support(), "");
  CameraSettings s;
  s.exposure = 50;
  EXPECT_EQ(r.set_camera_settings(CameraId::Top, s), "");
  EXPECT_EQ(r.camera_settings(CameraId::Top)->exposure, 50);
  EXPECT_EQ(r.camera_settings(CameraId::Bottom)->exposure, 100);  // per camera
  CameraSettings bad = s;
  bad.saturation = 256;
  EXPECT_EQ(r.set_camera_settings(CameraId::Top, bad), "saturation 256 is out of range [0, 255]");
  EXPECT_EQ(*r.camera_settings(CameraId::Top), s);
}

TEST(CameraSettings, TheReplaySaysItsFramesAreFixed) {
  ReplayRobot r(ReplayOptions{});
  EXPECT_EQ(r.camera_settings_support(), "not supported: replay frames are fixed");
  EXPECT_EQ(r.set_camera_settings(CameraId::Top, CameraSettings{}), "not supported: replay frames are fixed");
  EXPECT_FALSE(r.camera_settings(CameraId::Top).has_value());
}

TEST(CameraSettings, AScenarioNamesItsFileAndABadOneStopsTheRun) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/cam_good.yaml", bad = dir + "/cam_bad.yaml";
  { std::ofstream(good) << "bottom: {exposure: 40}\n"; }
  { std::ofstream(bad) << "bottom: {exposure: 4000}\n"; }
  Scenario sc = random_start(3, 1.0);
  sc.camera_settings = good;
  auto ok = sim::Simulator::from_scenario(sc);
  ASSERT_TRUE(ok.ok()) << ok.message();
  EXPECT_EQ((*ok.value)->robot().camera_settings(CameraId::Bottom)->exposure, 40);
  sc.camera_settings = bad;
  auto refused = sim::Simulator::from_scenario(sc);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.message().rfind(bad + ":1:20: error: 'exposure' is 4000", 0), 0u) << refused.message();
}

}  // namespace
}  // namespace activa::platform
