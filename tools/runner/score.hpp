// The acceptance run (`activa score`) in pieces that scale out: a seed range split into shards
// that separate processes (or a cluster's array job) run, one JSON line per start, and the
// merge of those lines into the same summary one process would have printed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/files/result.hpp"
#include "platform/robot.hpp"
#include "platform/sim/scenario.hpp"
#include "tools/runner/sim_run.hpp"

namespace activa::tools {

// One start: the forward player from a seeded random start until its first goal or the limit.
struct StartResult {
  std::uint64_t seed = 0;
  double limit_s = 0;
  double goal_s = -1;  // time of the first goal; -1: none within the limit
  int own_goals = 0;
  int falls = 0;
  int camera_switches = 0;
  // Engine CPU per 30 Hz camera cycle. Measured, so the one thing that differs between two runs
  // of the same seed.
  double cpu_median_us = 0, cpu_max_us = 0;
  std::uint64_t frames = 0;
  // A yardstick for goal_s: the walk to the ball alone (walk_to_ball_s below). -1: not known (a
  // record written before it was kept).
  double walk_to_ball_s = -1;
};

// Turning to face the ball at the walk's max_turn, then walking straight to its centre at
// max_forward, from the scenario's start. The time to goal adds the search, the approach, the
// kick and the ball's roll to it (and the walk's ramps and noise); it ignores that the omni walk
// can turn and step sideways while it walks.
double walk_to_ball_s(const platform::Scenario& start, const platform::WalkLimits& walk);

// Shard K of N (1-based, as Playwright's and Jest's --shard): the starts whose index in the
// range is K-1 modulo N. Every start is in exactly one shard, and shards stay balanced however
// the seeds are ordered.
struct Shard {
  int index = 1, count = 1;
  bool holds(std::uint64_t start_index) const {
    return start_index % static_cast<std::uint64_t>(count) == static_cast<std::uint64_t>(index - 1);
  }
};
// "K/N" with 1 <= K <= N <= 100000; an error naming what it expects otherwise.
Result<Shard> parse_shard(const std::string& text);

// The seeds of `shard` in [first, first + starts).
std::vector<std::uint64_t> shard_seeds(std::uint64_t first, std::uint64_t starts, Shard shard);

// Runs one start. Nothing (with the load diagnostics) if the behaviours do not load.
Result<StartResult> run_start(std::uint64_t seed, double limit_s, const SimRunOptions& options);

// The line `activa score` prints per start, and the JSON line it writes (--jsonl).
std::string start_line(const StartResult& r);
std::string to_json_line(const StartResult& r);

// Every start of JSON-lines files, as written by to_json_line. A line that is not such a record,
// a seed that two lines report, and starts run with different limits are located errors.
Result<std::vector<StartResult>> read_start_lines(const std::vector<std::string>& files);

// What `activa score` prints at the end, from the starts in any order (they are sorted by seed
// first): the goals within the limit, own goals, the median time to goal, and the CPU (the
// median of the starts' medians and the largest of their maxima).
std::string score_summary(std::vector<StartResult> starts);

}  // namespace activa::tools
