#include <gtest/gtest.h>


#include <yaml-cpp/yaml.h>


#include "primitives/vision/colour_table.hpp"
#include "synthetic_image.hpp"

namespace activa::perception {
namespace {

ColourCalibration parse_ok(const std::string& text) {
  auto cal = parse_calibration(text, "t.yaml");
  EXPECT_TRUE(cal) << cal.message();
  return cal ? *cal : ColourCalibration{};
}

TEST(ColourTable, EmptyTableClassifiesNothing) {
  ColourTable t;
  EXPECT_EQ(t.classify(128, 128, 128), ColourClass::None);
}

TEST(ColourTable, BoxesClaimTheirRangesOnly) {
  ColourTable t;
  t.build(parse_ok("classes:\n  orange:\n    boxes:\n      - {y: [40, 200], u: [20, 80], v: [170, 240]}\n"));
  EXPECT_EQ(t.classify(100, 50, 200), ColourClass::Orange);
  EXPECT_EQ(t.classify(40, 20, 170), ColourClass::Orange);
  EXPECT_EQ(t.classify(203, 83, 243), ColourClass::Orange);  // same 6-bit cell as the upper bound
  EXPECT_EQ(t.classify(100, 50, 160), ColourClass::None);
  EXPECT_EQ(t.classify(30, 50, 200), ColourClass::None);
}

TEST(ColourTable, SamplesClaimTheirNeighbourhood) {
  ColourTable t;
  t.build(parse_ok("classes:\n  green:\n    radius: 8\n    yuv: [[96, 100, 80]]\n"));
  EXPECT_EQ(t.classify(96, 100, 80), ColourClass::Green);
  EXPECT_EQ(t.classify(104, 92, 88), ColourClass::Green);  // within 8 per channel (2 cells)
  EXPECT_EQ(t.classify(120, 100, 80), ColourClass::None);
}

TEST(ColourTable, OverlapGoesToTheClassWithMoreSamplesAndIsCounted) {
  ColourTable t;
  const auto st = t.build(parse_ok(
      "classes:\n"
      "  orange:\n    radius: 8\n    yuv: [[120, 60, 200, 1]]\n"
      "  yellow:\n    radius: 8\n    yuv: [[128, 60, 200, 50]]\n"));
  EXPECT_EQ(t.classify(124, 60, 200), ColourClass::Yellow);
  EXPECT_GT(st.contested_total, 0);
  EXPECT_EQ(st.contested[index(ColourClass::Orange)], st.contested_total);
  EXPECT_GT(st.cells[index(ColourClass::Yellow)], st.cells[index(ColourClass::Orange)]);
}

TEST(ColourTable, MinCountDropsRareSamples) {
  ColourTable t;
  t.build(parse_ok("classes:\n  white:\n    radius: 0\n    min_count: 3\n    yuv: [[240, 128, 128, 5], [10, 10, 10, 1]]\n"));
  EXPECT_EQ(t.classify(240, 128, 128), ColourClass::White);
  EXPECT_EQ(t.classify(10, 10, 10), ColourClass::None);
}

TEST(ColourTable, SimCalibrationClassifiesTheNominalColours) {
  auto cal = load_calibration_file(testing::sim_calibration());
  ASSERT_TRUE(cal) << cal.message();
  ColourTable t;
  t.build(*cal);
  auto cls = [&](Yuv c) { return t.classify(c.y, c.u, c.v); };
  EXPECT_EQ(cls(testing::orange()), ColourClass::Orange);
  EXPECT_EQ(cls(testing::green()), ColourClass::Green);
  EXPECT_EQ(cls(testing::white()), ColourClass::White);
  EXPECT_EQ(cls(testing::yellow()), ColourClass::Yellow);
  EXPECT_EQ(cls(testing::blue()), ColourClass::Blue);
  EXPECT_EQ(cls(testing::sky()), ColourClass::None);
  // A shaded ball (70 % brightness) is still orange.
  EXPECT_EQ(cls(rgb_to_yuv({178, 77, 0})), ColourClass::Orange);
}

// calibration/sim.yaml must follow the simulator's colours: every rendered class colour, at
// the lighting gains the simulator may use and with its noise, maps to its class; the other
// rendered colours (wall, robots, red team band) map to no ball or goal class.
TEST(ColourTable, SimCalibrationMatchesThePlatformColours) {
  const std::string cfg = std::string(ACTIVA_SOURCE_DIR) + "/platform/config/sim_default.yaml";
  YAML::Node root;
  try {
    root = YAML::LoadFile(cfg);
  } catch (const YAML::Exception& e) {
    GTEST_SKIP() << cfg << " not readable: " << e.what();
  }
  const YAML::Node& colours = root["colours"];
  if (!colours) GTEST_SKIP() << cfg << " has no colours";
  auto cal = load_calibration_file(testing::sim_calibration());
  ASSERT_TRUE(cal);
  ColourTable t;
  t.build(*cal);
  auto rgb = [&](const char* key) {
    const YAML::Node& c = colours[key];
    return Rgb{c[0].as<std::uint8_t>(), c[1].as<std::uint8_t>(), c[2].as<std::uint8_t>()};
  };
  const std::pair<const char*, ColourClass> expected[] = {{"ball", ColourClass::Orange},
                                                          {"carpet", ColourClass::Green},
                                                          {"line", ColourClass::White},
                                                          {"yellow", ColourClass::Yellow},
                                                          {"sky_blue", ColourClass::Blue}};
  for (double gain : {0.7, 0.85, 1.0, 1.15, 1.3}) {  // sim.yaml covers lines from gain 0.7
    auto shade = [&](Rgb c, int dy, int du, int dv) {
      const Yuv y = rgb_to_yuv(c);
      return t.classify(clamp_byte(y.y * gain + dy), clamp_byte(128 + (y.u - 128) * gain + du),
                        clamp_byte(128 + (y.v - 128) * gain + dv));
    };
    for (const auto& [key, cls] : expected) {
      for (int n : {-6, 0, 6}) EXPECT_EQ(shade(rgb(key), n, -n, n), cls) << key << " gain " << gain << " noise " << n;
    }
    for (const char* key : {"wall", "robot_shade", "team_red", "team_blue"}) {
      const ColourClass c = shade(rgb(key), 0, 0, 0);
      EXPECT_TRUE(c == ColourClass::None || c == ColourClass::White) << key << " gain " << gain << " -> " << name(c);
    }
  }
}

}  // namespace
}  // namespace activa::perception
