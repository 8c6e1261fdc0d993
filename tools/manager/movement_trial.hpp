// "Try it on the robot" (paper 6.3): a movement -- whole, one step, or up to a step -- played
// through FixMove on the running robot, and what came of it. The Manager offers the sequence to
// FixMove's MotionLibrary and holds FixMove (a fresh activation, so it plays the offer); when
// FixMove is done or failed the hold goes. In the simulator the ball may first be put in front of
// the chosen foot; the report says whether the robot fell and, once the ball has stopped (or
// kSettle seconds passed), where it went: distance and direction in the robot's frame at the
// start (0 deg straight ahead, + to the left). A get-up is tried from the floor: the report says
// whether the robot lay at the start and at the end.
//
// Threads: start() and boundary() run on the control loop (start() is posted as a command);
// report() on any thread, from a published copy.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/core/published.hpp"
#include "platform/robot.hpp"

namespace activa {
class Engine;
}
namespace activa::primitives {
class MotionLibrary;
}
namespace activa::platform::sim {
class Simulator;
}

namespace activa::manager {

enum class TrialBall { Leave, LeftFoot, RightFoot };

struct TrialRequest {
  std::shared_ptr<const platform::JointSequence> sequence;
  std::string what;  // "kick_front_right", "kick_front_right step 2", ...
  TrialBall ball = TrialBall::Leave;
  Eigen::Vector2d ball_at = {0.16, 0.05};  // in front of the foot: x ahead, |y| to its side (m)
};

struct TrialReport {
  std::uint64_t id = 0;          // 0: none yet
  std::string state = "none";    // playing, settling, done, failed
  std::string what;
  std::string error;             // failed: why
  double started = 0, ended = 0;  // robot time, s
  bool fell = false;              // it was upright at the start and fell
  bool lying_at_start = false;    // a get-up: tried from the floor
  bool lying_at_end = false;
  bool sim = false;               // the ball is known (simulator only)
  Eigen::Vector2d ball_from = Eigen::Vector2d::Zero(), ball_to = Eigen::Vector2d::Zero();  // start frame, m
  double distance = 0, direction_deg = 0;
  // The ball left the field or went into a goal, and the referee put it elsewhere: ball_to is
  // where it was last seen rolling, a lower bound of the distance.
  bool ball_replaced = false;
};

class MovementTrial {
 public:
  static constexpr double kSettle = 4.0;      // s after the play: the ball has stopped by then
  static constexpr double kOverrun = 10.0;    // s past the sequence's duration: FixMove never ended
  static constexpr double kFallenPitch = 1.0;  // rad of torso pitch: fallen, on any backend
  // m between two cycles: no kick moves the ball this fast (kick.max_ball_speed is 4 m/s), so it
  // was put there (a throw-in, a kick-off after a goal).
  static constexpr double kBallJump = 0.25;

  MovementTrial(Engine& engine, primitives::MotionLibrary& library, platform::Robot* robot,
                platform::sim::Simulator* sim);

  // ---- Any thread ----
  std::uint64_t next_id() { return ++ids_; }
  TrialReport report() const;

  // ---- Control loop ----
  void start(std::uint64_t id, const TrialRequest& request);
  void boundary();

 private:
  void finish(const std::string& state, const std::string& error = {});
  void push();
  Eigen::Vector3d pose() const;  // x, y, theta on the field (simulator), else zero
  bool fallen() const;

  Engine& engine_;
  primitives::MotionLibrary& library_;
  platform::Robot* robot_;
  platform::sim::Simulator* sim_;
  std::atomic<std::uint64_t> ids_{0};
  TrialReport now_;         // the loop's copy
  Eigen::Vector3d start_pose_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d ball_start_ = Eigen::Vector2d::Zero();  // field frame
  Eigen::Vector2d ball_last_ = Eigen::Vector2d::Zero();   // field frame, as last seen rolling
  void follow_ball();
  double duration_ = 0;
  Published<TrialReport> published_;
  bool unpublished_ = false;
};

}  // namespace activa::manager
