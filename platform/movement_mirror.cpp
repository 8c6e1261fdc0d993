#include "platform/movement_mirror.hpp"

namespace activa::platform {

std::string mirrored_joint(const std::string& joint) {
  if (joint.size() < 2) return joint;
  // Side joints are "L"/"R" followed by the joint's capitalised name (LHipRoll, RElbowYaw).
  const bool side = (joint[0] == 'L' || joint[0] == 'R') && joint[1] >= 'A' && joint[1] <= 'Z';
  if (!side) return joint;
  return (joint[0] == 'L' ? "R" : "L") + joint.substr(1);
}

namespace {
bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}
}  // namespace

double mirror_sign(const std::string& joint) {
  if (ends_with(joint, "YawPitch")) return 1.0;  // one motor for both hips: same value
  if (ends_with(joint, "Roll") || ends_with(joint, "Yaw")) return -1.0;
  return 1.0;
}

std::string mirrored_name(const std::string& name) {
  const auto l = name.rfind("left"), r = name.rfind("right");
  if (l != std::string::npos && (r == std::string::npos || l > r)) return name.substr(0, l) + "right" + name.substr(l + 4);
  if (r != std::string::npos) return name.substr(0, r) + "left" + name.substr(r + 5);
  static const std::string tag = "_mirrored";
  if (ends_with(name, tag)) return name.substr(0, name.size() - tag.size());
  return name + tag;
}

JointSequence mirrored(const JointSequence& seq) {
  JointSequence out = seq;
  out.name = mirrored_name(seq.name);
  for (std::size_t j = 0; j < out.joints.size(); ++j) {
    const double sign = mirror_sign(seq.joints[j]);
    out.joints[j] = mirrored_joint(seq.joints[j]);
    if (j < out.angles.size())
      for (double& a : out.angles[j]) a = a == 0.0 ? 0.0 : sign * a;  // exact, and no "-0.0" in a file
  }
  return out;
}

}  // namespace activa::platform
