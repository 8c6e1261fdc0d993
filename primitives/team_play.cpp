#include "primitives/team_play.hpp"

#include <algorithm>
#include <cmath>

namespace activa::primitives {

double ball_cost(bool seen, double age_s, double distance_m, double bearing_rad, bool fallen,
                 const platform::WalkLimits& walk) {
  if (!seen || age_s > kBallFresh_s || walk.max_forward <= 0 || walk.max_turn <= 0) return kNoBallCost;
  const double t = std::abs(bearing_rad) / walk.max_turn + std::max(distance_m, 0.0) / walk.max_forward +
                   (fallen ? kFallenCost_s : 0.0);
  return std::min(t, kNoBallCost);
}

bool leave_ball_to_mate(const gamecontroller::TeamView& view, std::uint8_t our_player, double our_cost, double now,
                        double forget_after_s) {
  for (const auto& mate : view.mates) {
    if (!mate || now - mate->heard_at > forget_after_s) continue;
    const auto& m = mate->message;
    if (m.fallen || !m.chasing || m.player_number == our_player) continue;
    const double d = m.ball_cost - our_cost;
    if (d < -kCostHysteresis_s || (std::abs(d) <= kCostHysteresis_s && m.player_number < our_player)) return true;
  }
  return false;
}

}  // namespace activa::primitives
