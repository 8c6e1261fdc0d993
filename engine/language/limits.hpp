// What one behaviour file may cost, stated once: every limit a hostile or careless file can
// reach, enforced by the checker (with its file:line:col) or by the sandbox at run time (the
// call counts as false, reported once). README "Limits of the behaviour language" lists them
// with the error a user gets.
#pragma once

#include <cstddef>

#include "engine/core/clock.hpp"
#include "engine/core/component.hpp"

namespace activa::limits {

// Lua's parser is quadratic in the `and`/`or` terms of one expression; these bound its cost.
// Counted in characters (UTF-8 code points), as the schema's maxLength counts them.
inline constexpr std::size_t kMaxExpressionChars = 4096;     // a guard, a modulation, an output
inline constexpr std::size_t kMaxLuaBlockChars = 32 * 1024;  // the lua: helper block

// Each state costs Lua memory (its name, its tables) and checker time.
inline constexpr std::size_t kMaxStatesPerMachine = 1000;

// The sandbox of one file.
inline constexpr std::size_t kLuaMemoryBytes = 4u << 20;
inline constexpr int kInstructionsPerCall = 100000;
// Wall time of one call (a guard, an expression, the lua: block at load), including the C
// library functions the instruction count cannot see; and of compiling one whole file.
inline constexpr Nanos kWallTimePerCall = 10'000'000;   // 10 ms: one cycle of a 100 Hz loop
inline constexpr Nanos kWallTimePerLoad = 1'000'000'000;  // 1 s
// The longest string a library function (string.rep, string.format...) may build.
inline constexpr std::size_t kMaxStringResultBytes = 1u << 20;

// Times and rates, so that nanosecond arithmetic never overflows.
inline constexpr double kMaxHoldSeconds = 86400;  // `for:`
inline constexpr double kMinRateHz = activa::kMinRateHz;  // rate_hz, $rate_hz (engine limits)
inline constexpr double kMaxRateHz = activa::kMaxRateHz;

}  // namespace activa::limits
