// The calibration brush: the disc it takes, clipped to the frame, and the region it grows into
// by a YUV threshold (stroke -> pixels; the Manager's session and `activa calibrate` share it).
#include <gtest/gtest.h>

#include <set>

#include "primitives/vision/brush.hpp"
#include "primitives/vision/colour_samples.hpp"
#include "tests/perception/synthetic_image.hpp"

namespace activa::perception {
namespace {

using testing::SyntheticImage;

std::set<std::pair<int, int>> as_set(const std::vector<Pixel>& v) {
  std::set<std::pair<int, int>> s;
  for (const auto& p : v) s.insert({p.x, p.y});
  return s;
}

TEST(Brush, TakesTheDiscOnceClippedToTheFrame) {
  const SyntheticImage img(40, 30, testing::green());
  const auto inside = brush_pixels(img.view(), {20, 15, 3, 0});
  EXPECT_EQ(inside.size(), 29u);  // lattice points with x^2 + y^2 <= 9
  EXPECT_EQ(as_set(inside).size(), inside.size());
  const auto corner = brush_pixels(img.view(), {0, 0, 3, 0});
  EXPECT_EQ(corner.size(), 11u);  // the quarter disc with its two edges
  for (const auto& p : corner) EXPECT_TRUE(p.x >= 0 && p.y >= 0);
  EXPECT_EQ(brush_pixels(img.view(), {0, 0, 0, 0}).size(), 1u);
  EXPECT_TRUE(brush_pixels(img.view(), {40, 3, 3, 0}).empty());
  EXPECT_TRUE(brush_pixels(img.view(), {-1, 3, 3, 0}).empty());
}

TEST(Brush, ADragSweepsTheDiscAlongItsPathWithoutGaps) {
  const SyntheticImage img(80, 40, testing::green());
  // Points far apart, as a fast pointer leaves them: every pixel of the path is still taken.
  const auto swept = as_set(stroke_pixels(img.view(), {10, 10, 2, 0}, {{60, 10}, {60, 30}}));
  for (int x = 10; x <= 60; ++x) EXPECT_TRUE(swept.count({x, 10}) && swept.count({x, 12}) && swept.count({x, 8})) << x;
  for (int y = 10; y <= 30; ++y) EXPECT_TRUE(swept.count({60, y}) && swept.count({62, y})) << y;
  EXPECT_FALSE(swept.count({35, 14}));  // no wider than the brush
  EXPECT_FALSE(swept.count({30, 20}));  // and not the corner between the segments
  EXPECT_EQ(stroke_pixels(img.view(), {10, 10, 2, 0}, {{60, 10}, {60, 30}}).size(), swept.size()) << "each pixel once";
  // No drag: the click; a point outside the frame ends the path there.
  EXPECT_EQ(as_set(stroke_pixels(img.view(), {20, 15, 3, 0}, {})), as_set(brush_pixels(img.view(), {20, 15, 3, 0})));
  EXPECT_EQ(as_set(stroke_pixels(img.view(), {10, 10, 2, 0}, {{60, 10}, {90, 10}, {60, 30}})),
            as_set(stroke_pixels(img.view(), {10, 10, 2, 0}, {{60, 10}})));
}

TEST(Brush, ADragGrowsAsOneRegionFromTheColourItSwept) {
  SyntheticImage img(80, 40, testing::green());
  img.disc(20, 20, 8, testing::orange());
  img.disc(60, 20, 8, testing::orange());
  // Along the ball: grown from its colour, all of it and nothing else, as a click on it.
  const auto along = as_set(stroke_pixels(img.view(), {14, 20, 1, 20}, {{26, 20}, {20, 25}}));
  EXPECT_EQ(along, as_set(brush_pixels(img.view(), {20, 20, 1, 20})));
  // Across ball and carpet: grown from the mean of both, which is neither; the path itself stays.
  const auto across = as_set(stroke_pixels(img.view(), {20, 20, 1, 20}, {{40, 20}}));
  for (int x = 20; x <= 40; ++x) EXPECT_TRUE(across.count({x, 20})) << x;
  for (const auto& [x, y] : across) EXPECT_LT(x, 50);
}

TEST(Brush, GrowsIntoTheConnectedPixelsOfItsColourOnly) {
  SyntheticImage img(80, 40, testing::green());
  img.disc(20, 20, 8, testing::orange());
  img.disc(60, 20, 8, testing::orange());  // same colour, not connected: not taken
  SyntheticImage ball_only(80, 40, testing::green());
  ball_only.disc(20, 20, 8, testing::orange());
  // Orange as the image holds it: YUYV shares U and V between two pixels, so a carpet pixel
  // beside the rim has the ball's chroma but not its Y, and stays out.
  const Yuv o = testing::orange();
  const auto is_orange = [&](Yuv c) { return c.y == o.y && c.u == o.u && c.v == o.v; };
  long disc_pixels = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) disc_pixels += is_orange(ball_only.view().at(x, y));

  const auto grown = brush_pixels(img.view(), {20, 20, 2, 20});
  EXPECT_EQ(static_cast<long>(grown.size()), disc_pixels);
  for (const auto& p : grown) {
    EXPECT_LT(p.x, 40);
    EXPECT_TRUE(is_orange(img.view().at(p.x, p.y))) << p.x << "," << p.y;
  }
  // Without growing, only the disc.
  EXPECT_EQ(brush_pixels(img.view(), {20, 20, 2, 0}).size(), 13u);
}

TEST(Brush, GrowingComparesWithTheStrokesColourNotTheNeighbours) {
  // A ramp in Y, one unit a column: a neighbour-to-neighbour rule would walk all the way.
  SyntheticImage img(100, 4, {0, 128, 128});
  for (int x = 0; x < 100; ++x) img.rect(x, 0, x, 3, {static_cast<std::uint8_t>(50 + x), 128, 128});
  const auto grown = brush_pixels(img.view(), {10, 1, 0, 5});
  int max_x = 0;
  for (const auto& p : grown) max_x = std::max(max_x, p.x);
  EXPECT_EQ(max_x, 15);
}

TEST(ColourSamples, CountsPixelsPerTableCellAndWritesCellCentres) {
  ColourSamples s;
  s.add(ColourClass::Orange, {101, 50, 200});
  s.add(ColourClass::Orange, {102, 51, 201});  // the same 6-bit cell
  s.add(ColourClass::None, {10, 10, 10}, 3);
  EXPECT_EQ(s.pixels(ColourClass::Orange), 2);
  EXPECT_EQ(s.pixels(ColourClass::None), 3);
  ColourCalibration cal;
  s.write_to(cal);
  ASSERT_EQ(cal.classes[index(ColourClass::Orange)].samples.size(), 1u);
  const ColourSample o = cal.classes[index(ColourClass::Orange)].samples[0];
  EXPECT_EQ(o.count, 2u);
  EXPECT_EQ(o.yuv.y, 102);
  EXPECT_EQ(o.yuv.u, 50);
  EXPECT_EQ(o.yuv.v, 202);
}

}  // namespace
}  // namespace activa::perception
