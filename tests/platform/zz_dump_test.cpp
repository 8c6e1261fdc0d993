#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "sim_fixture.hpp"
namespace activa::platform {
using namespace testing;
TEST(Dump, Frames) {
  auto sim = make_sim(1, true);
  sim->robot().set_pose(Eigen::Vector3d(0.5, 0.3, 0.2));
  sim->add_robot(Eigen::Vector3d(1.6, 0.2, 3.0), sim::Team::Blue);
  sim->world().place_ball(Eigen::Vector2d(1.1, 0.35), Eigen::Vector2d::Zero());
  sim->robot().set_head_angles(0.0, 0.0);
  sim->robot().select_camera(CameraId::Top);
  run(*sim, 0.2);
  const Frame* f = sim->robot().latest_frame();
  cv::Mat yuyv(f->height, f->width, CV_8UC2, const_cast<std::uint8_t*>(f->yuyv.data()));
  cv::Mat bgr; cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  cv::imwrite("/tmp/frame_top.png", bgr);
  sim->robot().set_head_angles(0.3, 0.1);
  sim->robot().select_camera(CameraId::Bottom);
  run(*sim, 0.2);
  f = sim->robot().latest_frame();
  cv::Mat y2(f->height, f->width, CV_8UC2, const_cast<std::uint8_t*>(f->yuyv.data()));
  cv::cvtColor(y2, bgr, cv::COLOR_YUV2BGR_YUYV);
  cv::imwrite("/tmp/frame_bottom.png", bgr);
}
}
