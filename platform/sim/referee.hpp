// The simulator's referee: what the person refereeing a match does to the ball, so that a long
// run goes on playing. After a goal the ball goes back on the centre spot (a kick-off, without
// placing the robots); a ball that went out is put back in once it has stopped, 0.3 m inside the
// line it crossed and 1 m towards the kicking team's own goal (a simplified SPL 2009 throw-in;
// among several robots the kicking team is the last playing robot's to touch it).
// Each rule is switched on by whoever runs the simulator; a bare Simulator has no referee, so the
// physics tests see the ball where it went.
#pragma once

#include <cstddef>

namespace activa::platform::sim {

class World;

struct RefereeRules {
  bool kickoff_after_goal = false;
  bool throw_in = false;
};

class Referee {
 public:
  void set_rules(const RefereeRules& rules) { rules_ = rules; }
  const RefereeRules& rules() const { return rules_; }

  // Between two steps: puts the ball back where a rule says so (a throw-in is logged as the
  // world's event "throw_in").
  void officiate(World& world);

  int kickoffs() const { return kickoffs_; }
  int throw_ins() const { return throw_ins_; }

 private:
  RefereeRules rules_;
  std::size_t goals_seen_ = 0;
  int kickoffs_ = 0, throw_ins_ = 0;
};

}  // namespace activa::platform::sim
