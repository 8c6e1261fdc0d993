// FixMove (paper 5.2.3): plays a fixed movement from motions/, after an optional alignment walk
// (straight and sideways) that brings the foot to the ball.
//
// Activating FixMove starts it; its first step (in the same cycle, after the holder modulated it)
// reads `movement`, `align_x`, `align_y`, so an FSM's modulations of the activating state count.
// Later changes of those inputs wait for the next activation; re-activating restarts.
// `progress` is the movement's own progress (0 while aligning). `done` is true only when the
// robot reports this very movement finished; if another movement superseded it, or the platform
// aborted it (a fall), or no good version of the file exists, `phase` becomes failed instead.
// The file is (re)read at each activation: an edit that does not parse is refused, reported
// through the engine's error path (file:line:col), and the last good version plays. A movement
// that is playing is the robot's copy, so no reload can cut it. A trial offered through the
// MotionLibrary (the Manager's "try") plays instead of the file at the next activation.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/robot.hpp"
#include "primitives/motion_library.hpp"

namespace activa::primitives {

enum class Phase { Idle, Aligning, Playing, Done, Failed };

struct FixMove : Component {
  // Fast enough that the alignment walk stops within a millimetre of its time.
  FixMove() : Component(50.0) {}

  // The paper's set: three kicks x two legs, two get-ups; and the keeper's blocks (a leg spread
  // sideways, short and long). Each is motions/<name>.mov.
  EnumIn<> movement = enum_in("movement",
                              {"kick_front_left", "kick_front_right", "kick_diagonal_left", "kick_diagonal_right",
                               "kick_lateral_left", "kick_lateral_right", "getup_front", "getup_back",
                               "keeper_step_left", "keeper_step_right", "keeper_block_left", "keeper_block_right"},
                              0, "the movement file to play");
  NumberIn align_x = number_in("align_x", 0, -0.5, 0.5, "walk this far forward (+) first, metres");
  NumberIn align_y = number_in("align_y", 0, -0.5, 0.5, "walk this far left (+) first, metres");
  NumberIn align_speed = number_in("align_speed", kAlignSpeed, 0.1, 1.0,
                                   "the alignment walk's speed, fraction of the walk's max speeds (the settle "
                                   "balances the walk's ramps from a few cm on)");

  NumberOut progress = number_out("progress", "of the movement, 0..1 (0 while aligning)");
  BoolOut done = bool_out("done", "this movement finished");
  EnumOut<Phase> phase = enum_out<Phase>("phase", {"idle", "aligning", "playing", "done", "failed"});

  // Alignment walks by default at this fraction of the walk's max speeds: slow enough to keep the
  // ramps of the walk engine short against the walk, so time x speed is the distance (no
  // odometry). `align_speed` may ask for more: the settle below balances the ramps as long as
  // the walk reaches its speed (at full speed, from about 2 cm forward and 1 cm sideways).
  static constexpr double kAlignSpeed = 0.5;
  static constexpr double kMinAlign = 0.01;  // m: below this, walking would only add error
  static constexpr double kSettleMax = 1.0;  // s: wait this long at most for the walk to stop

  void on_start(const Context&) override {
    phase.set(Phase::Idle);
    progress.set(0);
    done.set(false);
    begun_ = settling_ = false;
  }

  void step(const Context& ctx) override {
    platform::Robot& robot = ctx.get<platform::Robot>();
    if (!begun_) return begin(ctx, robot);
    switch (phase) {
      case Phase::Aligning:
        if (!settling_) {
          if (ctx.t() - t0_ < align_time_) return robot.walk(align_);
          robot.stop_walk();
          settling_ = true;
          t0_ = ctx.t();
        }
        // Playing stops the walk at once; waiting for the walk engine to decelerate keeps the
        // distance it covers while slowing down, which balances the one lost speeding up.
        if (robot.walking() && ctx.t() - t0_ < kSettleMax) return;
        return play(robot);
      case Phase::Playing: {
        const platform::MovementStatus s = robot.movement();
        if (s.id != id_ || (!s.playing && !s.done)) return phase.set(Phase::Failed);
        progress.set(s.done ? 1.0 : s.progress);
        if (s.done) {
          done.set(true);
          phase.set(Phase::Done);
        }
        return;
      }
      default:
        return;
    }
  }

  void on_stop(const Context& ctx) override {
    if (phase == Phase::Aligning) ctx.get<platform::Robot>().stop_walk();
    if (phase != Phase::Done && phase != Phase::Failed) phase.set(Phase::Idle);
  }

 private:
  void begin(const Context& ctx, platform::Robot& robot) {
    begun_ = true;
    const auto& choices = inputs()[static_cast<std::size_t>(input_index("movement"))].choices;
    const std::string& name = choices[static_cast<std::size_t>(movement.get())];
    MotionLibrary* lib = ctx.find<MotionLibrary>();
    MotionLibrary& library = lib ? *lib : own_;
    // A trial the Manager offered plays instead of the file, once.
    Diagnostics refused;
    if (auto trial = library.take_trial()) {
      sequence_ = std::move(trial);
    } else {
      auto m = library.load(name, robot);
      sequence_ = m.ok() ? *m.value : library.last_good(name);  // a refused edit: the last good version plays
      if (!m.ok()) refused = std::move(m.diagnostics);
    }
    if (!sequence_) {
      phase.set(Phase::Failed);
    } else {
      const platform::WalkLimits lim = robot.walk_limits();
      const double x = align_x, y = align_y;
      const double vx = align_speed * lim.max_forward, vy = align_speed * lim.max_sideways;
      // Both axes at once, scaled so that they arrive together.
      align_time_ = std::max(vx > 0 ? std::abs(x) / vx : 0.0, vy > 0 ? std::abs(y) / vy : 0.0);
      if (std::hypot(x, y) > kMinAlign && align_time_ > 0) {
        align_ = {lim.max_forward > 0 ? x / (align_time_ * lim.max_forward) : 0.0,
                  lim.max_sideways > 0 ? y / (align_time_ * lim.max_sideways) : 0.0, 0.0};
        t0_ = ctx.t();
        phase.set(Phase::Aligning);
        robot.walk(align_);
      } else {
        play(robot);
      }
    }
    // Reported once everything is set up: the engine counts and shows it, FixMove carries on.
    if (!refused.empty()) {
      std::string text = to_text(refused);
      text.pop_back();  // the engine's error line ends itself
      throw std::runtime_error(text);
    }
  }

  void play(platform::Robot& robot) {
    robot.play(*sequence_);
    id_ = robot.movement().id;
    progress.set(0);
    phase.set(Phase::Playing);
  }

  MotionLibrary own_;
  std::shared_ptr<const platform::JointSequence> sequence_;
  platform::WalkCommand align_;
  double align_time_ = 0, t0_ = 0;
  std::uint64_t id_ = 0;
  bool begun_ = false, settling_ = false;
};

ACTIVA_REGISTER_COMPONENT(FixMove);

}  // namespace activa::primitives
