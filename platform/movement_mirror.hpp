// Mirroring a fixed movement between the legs (paper 6.3: "each kick can be done symmetrically
// with both legs"): the right-leg kick becomes the left-leg kick and back, so six kicks are three
// files and their mirrors.
//
// The Nao's conventions (its joint table, platform/config/nao_v32.yaml): left and right joints are
// named L... and R...; the robot's y axis points left, so a mirror image about the x-z plane keeps
// every pitch angle (rotation about y) and negates every roll and yaw angle (rotations about x and
// z), as the mirrored limits show (LHipRoll [-21.7, 45.3] is RHipRoll [-45.3, 21.7] negated).
// HipYawPitch is the exception: one motor drives both hips on the Nao, its axis tilted 45 degrees
// in the y-z plane, so the mirrored joint takes the same value.
#pragma once

#include <string>

#include "platform/robot.hpp"

namespace activa::platform {

// "LHipRoll" <-> "RHipRoll"; names without a side (HeadYaw) stay.
std::string mirrored_joint(const std::string& joint);
// +1 or -1: what the angle is multiplied by when moved to the mirrored joint.
double mirror_sign(const std::string& joint);
// "kick_front_right" <-> "kick_front_left" (the last "left"/"right" in the name); other names get
// "_mirrored" added, or lose it.
std::string mirrored_name(const std::string& name);

// The same movement for the other side: joints renamed in place (the order kept), angles negated
// where the convention says so, times unchanged. Mirroring twice gives the original back exactly.
JointSequence mirrored(const JointSequence& seq);

}  // namespace activa::platform
