#include <gtest/gtest.h>

#include "primitives/vision/segmentation.hpp"
#include "synthetic_image.hpp"

namespace activa::perception {
namespace {

using testing::SyntheticImage;

struct Fixture : ::testing::Test {
  ColourTable table;
  Segmenter seg;
  void SetUp() override {
    auto cal = load_calibration_file(testing::sim_calibration());
    ASSERT_TRUE(cal);
    table.build(*cal);
  }
};

using Segmentation = Fixture;

TEST_F(Segmentation, ClassImageHonoursSubsampling) {
  SyntheticImage img(64, 48, testing::green());
  img.rect(10, 10, 19, 19, testing::orange());
  seg.classify(img.view(), table, 2, 2);
  EXPECT_EQ(seg.image().width, 32);
  EXPECT_EQ(seg.image().height, 24);
  EXPECT_EQ(seg.image().at(7, 7), ColourClass::Orange);
  EXPECT_EQ(seg.image().at(0, 0), ColourClass::Green);
  seg.classify(img.view(), table, 1, 1);
  EXPECT_EQ(seg.image().width, 64);
  EXPECT_EQ(seg.image().at(19, 19), ColourClass::Orange);
  EXPECT_EQ(seg.image().at(20, 19), ColourClass::Green);
}

TEST_F(Segmentation, BlobStatisticsOfARectangle) {
  SyntheticImage img(64, 48, testing::green());
  img.rect(10, 6, 29, 15, testing::orange());  // 20 x 10 pixels
  seg.classify(img.view(), table, 1, 1);
  seg.find_blobs(mask_of(ColourClass::Orange), 1);
  ASSERT_EQ(seg.blobs().size(), 1u);
  const Blob& b = seg.blobs()[0];
  EXPECT_EQ(b.pixels, 200);
  EXPECT_EQ(b.x0, 10);
  EXPECT_EQ(b.x1, 29);
  EXPECT_EQ(b.y0, 6);
  EXPECT_EQ(b.y1, 15);
  EXPECT_DOUBLE_EQ(b.cx, 19.5);
  EXPECT_DOUBLE_EQ(b.cy, 10.5);
  EXPECT_DOUBLE_EQ(b.density, 1.0);
}

TEST_F(Segmentation, SubsampledBlobMapsBackToPixels) {
  SyntheticImage img(64, 48, testing::green());
  img.rect(10, 6, 29, 15, testing::orange());
  seg.classify(img.view(), table, 2, 2);
  seg.find_blobs(mask_of(ColourClass::Orange), 1);
  ASSERT_EQ(seg.blobs().size(), 1u);
  const Blob& b = seg.blobs()[0];
  EXPECT_EQ(b.pixels, 200);
  EXPECT_EQ(b.x0, 10);
  EXPECT_EQ(b.x1, 29);
  EXPECT_NEAR(b.cx, 19.5, 1e-9);
  EXPECT_NEAR(b.cy, 10.5, 1e-9);
}

TEST_F(Segmentation, ConnectedShapesBecomeOneBlobSeparateOnesTwo) {
  SyntheticImage img(64, 48, testing::green());
  // A U shape: joined only through its bottom row.
  img.rect(4, 4, 7, 20, testing::orange());
  img.rect(16, 4, 19, 20, testing::orange());
  img.rect(4, 21, 19, 23, testing::orange());
  // A diagonal neighbour (8-connected) and a separate square of another class.
  img.set(20, 24, testing::orange());
  img.rect(40, 4, 49, 13, testing::blue());
  seg.classify(img.view(), table, 1, 1);
  seg.find_blobs(mask_of(ColourClass::Orange) | mask_of(ColourClass::Blue), 1);
  ASSERT_EQ(seg.blobs().size(), 2u);
  int orange = 0;
  for (const Blob& b : seg.blobs()) {
    if (b.cls != ColourClass::Orange) continue;
    ++orange;
    EXPECT_EQ(b.pixels, 4 * 17 * 2 + 16 * 3 + 1);
    EXPECT_EQ(b.x1, 20);
    EXPECT_EQ(b.y1, 24);
    EXPECT_LT(b.density, 0.6);
  }
  EXPECT_EQ(orange, 1);
}

TEST_F(Segmentation, MaskAndMinimumSizeFilter) {
  SyntheticImage img(64, 48, testing::green());
  img.rect(10, 10, 11, 11, testing::orange());  // 4 pixels
  img.rect(30, 10, 39, 19, testing::orange());
  seg.classify(img.view(), table, 1, 1);
  seg.find_blobs(mask_of(ColourClass::Orange), 5);
  ASSERT_EQ(seg.blobs().size(), 1u);
  EXPECT_EQ(seg.blobs()[0].pixels, 100);
  seg.find_blobs(mask_of(ColourClass::Blue), 1);
  EXPECT_TRUE(seg.blobs().empty());
}

}  // namespace
}  // namespace activa::perception
