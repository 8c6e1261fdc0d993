// Who of a team goes for the ball. Every robot estimates how long it would take to reach the ball
// and says so in its team message; a robot leaves the ball to a teammate who claims it and would
// be there sooner. The rule is the same on every robot and antisymmetric, so of two robots that
// both claim the ball exactly one yields, whatever their estimates (equal ones, within the
// hysteresis, go to the lower player number): two forwards never both go for it on the same
// information.
#pragma once

#include <cstdint>

#include "platform/gamecontroller/team_link.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

inline constexpr double kNoBallCost = 1000;   // s: a robot that has not seen the ball lately
inline constexpr double kBallFresh_s = 3;     // older sightings do not count
inline constexpr double kFallenCost_s = 8;    // about a get-up
inline constexpr double kCostHysteresis_s = 1;  // estimates closer than this are a tie

// Seconds to reach a ball `distance` m away at `bearing` rad: turning to it, then walking, at
// the walk's top speeds (kNoBallCost if unseen or stale).
double ball_cost(bool seen, double age_s, double distance_m, double bearing_rad, bool fallen,
                 const platform::WalkLimits& walk);

// True if a teammate heard within the link's forget time, not fallen and claiming the ball,
// would reach it sooner (by the rule above) than we would at `our_cost`.
bool leave_ball_to_mate(const gamecontroller::TeamView& view, std::uint8_t our_player, double our_cost, double now,
                        double forget_after_s);

}  // namespace activa::primitives
