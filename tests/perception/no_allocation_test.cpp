// Vision::process allocates nothing once it has seen a frame of the size (buffers are reused):
// counted by replacing the global operator new in this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "primitives/vision/vision.hpp"
#include "synthetic_image.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

// The replacement pair is malloc/free on both sides; GCC 12 with sanitizers still reports the
// inlined delete as mismatched.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace activa::perception {
namespace {

TEST(NoAllocation, ProcessDoesNotAllocateOnceWarm) {
  Vision v;
  ASSERT_TRUE(v.load_calibration(testing::sim_calibration()).empty());
  testing::SyntheticImage img(640, 480, testing::sky());
  img.rect(0, 150, 639, 479, testing::green());
  img.disc(300, 300, 20, testing::orange());
  img.disc(100, 350, 10, testing::orange());
  img.rect(100, 60, 300, 68, testing::yellow());
  img.rect(100, 60, 110, 160, testing::yellow());
  img.rect(290, 60, 300, 158, testing::yellow());
  for (Stimulus s : {Stimulus::Ball, Stimulus::Goals, Stimulus::AnyBall, Stimulus::Everything})
    v.process(img.yuyv.data(), img.yuyv.size(), 640, 480, s);  // warm up
  allocations = 0;
  counting = true;
  for (int i = 0; i < 5; ++i)
    for (Stimulus s : {Stimulus::Ball, Stimulus::Goals, Stimulus::AnyBall, Stimulus::Everything})
      v.process(img.yuyv.data(), img.yuyv.size(), 640, 480, s);
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(v.detections().ball.visible);
  EXPECT_EQ(v.detections().ball_count, 2);
  EXPECT_TRUE(v.detections().yellow_goal.posts_visible);
}

}  // namespace
}  // namespace activa::perception
