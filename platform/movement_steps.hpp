// A movement as the paper's tool shows it (6.3): a list of steps, each with a duration and the
// joints it sets. The file keeps one track per joint (angles and times); the steps are the
// distinct keyframe times of all tracks in order, and a step sets the joints that have a keyframe
// at its time. These cut a movement at a step, for trying part of it on the robot.
#pragma once

#include <cstddef>
#include <vector>

#include "platform/robot.hpp"

namespace activa::platform {

// The end time of each step, increasing (seconds from the start).
std::vector<double> step_times(const JointSequence& seq);

// Steps 0..k (k within step_times): every keyframe up to step k's time; joints with none are left out.
JointSequence until_step(const JointSequence& seq, std::size_t k);

// Step k alone, from wherever the robot is: the joints step k sets, reached in its duration.
JointSequence only_step(const JointSequence& seq, std::size_t k);

}  // namespace activa::platform
