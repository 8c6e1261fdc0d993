// Fuzz target: a datagram as the robot's GameController link, the simulated GameController and
// the team link read it (any bytes from the network). What parses is written back and must parse
// to the same message; what a robot accepts must also parse.
#include <cstddef>
#include <cstdint>
#include <span>

#include "platform/gamecontroller/messages.hpp"
#include "platform/gamecontroller/team_message.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gc = activa::gamecontroller;
  const std::span<const std::uint8_t> bytes(data, size);
  gc::Rejection why = gc::Rejection::None;
  if (const auto m = gc::parse_control(bytes, &why)) {
    const gc::ControlBytes again = gc::write_control(*m);
    if (gc::parse_control(again) != m) __builtin_trap();  // writing then parsing is identity
  }
  (void)gc::to_string(why);
  gc::ReceiveCounts counts;
  for (const std::uint8_t team : {std::uint8_t{0}, std::uint8_t{5}, size ? data[0] : std::uint8_t{1}})
    if (gc::accept_control(bytes, team, counts) && !gc::parse_control(bytes)) __builtin_trap();
  if (const auto r = gc::parse_return(bytes)) {
    const gc::ReturnBytes again = gc::write_return(*r);
    const auto back = gc::parse_return(again);
    // NaN poses do not compare equal to themselves; accept_return refuses them.
    if (!back || (gc::accept_return(bytes, counts) && back != r)) __builtin_trap();
  }
  if (const auto t = gc::parse_team_message(bytes)) {
    const auto back = gc::parse_team_message(gc::write_team_message(*t));
    // As above, NaN fields compare unequal; accept_team_message refuses them.
    if (!back || (gc::accept_team_message(bytes, t->team_number, counts) && back != t)) __builtin_trap();
  }
  gc::ReceiveCounts team_counts;
  if (gc::accept_team_message(bytes, 5, team_counts) && !gc::parse_team_message(bytes)) __builtin_trap();
  if (team_counts.accepted + team_counts.ignored() != 1) __builtin_trap();
  if (counts.accepted + counts.ignored() == 0) __builtin_trap();  // every datagram is counted
  return 0;
}
