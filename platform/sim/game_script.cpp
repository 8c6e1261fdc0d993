#include "platform/sim/game_script.hpp"

#include <algorithm>

namespace activa::platform {
namespace {

// A duration: never negative; `positive` also rules out 0.
double seconds(YamlReader& r, const YAML::Node& map, const char* key, double fallback, bool positive = false) {
  const double v = r.number(map, key, fallback);
  if (map[key] && (v < 0 || (positive && v == 0)))
    r.error(map[key], std::string(key) + (positive ? " must be positive" : " must not be negative"));
  return v;
}

GameEvent read_event(YamlReader& r, const YAML::Node& e, double default_penalty_s) {
  GameEvent x;
  x.line = r.mark(e).line;
  r.check_keys(e, {"t", "penalise", "goal", "state"}, "a game event");
  x.t = r.number(e, "t");
  if (x.t < 0) r.error(e["t"], "event time must not be negative");
  const int kinds = (e["penalise"] ? 1 : 0) + (e["goal"] ? 1 : 0) + (e["state"] ? 1 : 0);
  if (kinds != 1) {
    r.error(e, "a game event needs exactly one of penalise, goal, state");
    return x;
  }
  if (e["penalise"]) {
    x.kind = GameEvent::Kind::Penalise;
    const YAML::Node p = r.map(e, "penalise");
    r.check_keys(p, {"penalty", "secs"}, "penalise");
    const std::string name = r.string(p, "penalty", "pushing");
    if (const auto pen = gamecontroller::penalty_from_name(name); pen && *pen != gamecontroller::Penalty::None)
      x.penalty = *pen;
    else
      r.error(p["penalty"], "unknown penalty '" + name + "' (e.g. pushing, leaving_the_field, illegal_position, request_for_pickup)");
    x.secs = seconds(r, p, "secs", default_penalty_s);
  } else if (e["goal"]) {
    x.kind = GameEvent::Kind::Goal;
    const std::string who = r.string(e, "goal");
    if (who != "ours" && who != "theirs") r.error(e["goal"], "goal must be ours or theirs, found '" + who + "'");
    x.ours = who == "ours";
  } else {
    x.kind = GameEvent::Kind::State;
    const std::string name = r.string(e, "state");
    if (const auto s = gamecontroller::state_from_name(name))
      x.state = *s;
    else
      r.error(e["state"], "unknown state '" + name + "' (initial, ready, set, playing, finished, standby)");
  }
  return x;
}

}  // namespace

GameScript read_game_script(YamlReader& r, const YAML::Node& node) {
  GameScript g;
  if (node.IsNull()) return g;  // `game:` alone: the league's defaults
  if (!node.IsMap()) {
    r.error(node, "game must be a map (ready_s, set_s, half_s, kickoff, opponent_team, events)");
    return g;
  }
  r.check_keys(node, {"initial_s", "ready_s", "set_s", "half_s", "kickoff_hold_s", "penalty_s", "kickoff", "opponent_team", "events"},
               "game");
  g.initial_s = seconds(r, node, "initial_s", g.initial_s);
  g.ready_s = seconds(r, node, "ready_s", g.ready_s);
  g.set_s = seconds(r, node, "set_s", g.set_s);
  g.half_s = seconds(r, node, "half_s", g.half_s, true);
  g.kickoff_hold_s = seconds(r, node, "kickoff_hold_s", g.kickoff_hold_s);
  g.penalty_s = seconds(r, node, "penalty_s", g.penalty_s);
  const std::string kickoff = r.string(node, "kickoff", "ours");
  if (kickoff != "ours" && kickoff != "theirs") r.error(node["kickoff"], "kickoff must be ours or theirs, found '" + kickoff + "'");
  g.we_kick_off = kickoff == "ours";
  g.opponent_team = r.integer(node, "opponent_team", 0);
  if (node["opponent_team"] && (g.opponent_team < 1 || g.opponent_team > 254))
    r.error(node["opponent_team"], "opponent_team must be 1..254");
  const YAML::Node ev = node["events"];
  if (ev && !ev.IsSequence() && !ev.IsNull()) r.error(ev, "events must be a list");
  if (ev && ev.IsSequence())
    for (const YAML::Node& e : ev) {
      if (!e.IsMap()) {
        r.error(e, "a game event must be a map like {t: 30, penalise: {penalty: pushing}}");
        continue;
      }
      g.events.push_back(read_event(r, e, g.penalty_s));
    }
  std::stable_sort(g.events.begin(), g.events.end(), [](const GameEvent& a, const GameEvent& b) { return a.t < b.t; });
  return g;
}

}  // namespace activa::platform
