// Runs a scenario from start to end: the body of `activa sim --scenario FILE --log run.jsonl`.
// The behaviour side plugs in through the per-cycle hook (the engine's tick); the runner owns
// the simulator, the log, the replay pictures and the progress line.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/files/result.hpp"
#include "platform/event_log.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/simulator.hpp"

namespace activa::platform::sim {

struct RunOptions {
  std::string log_path;          // JSON lines; empty: no log
  std::string replay_dir;        // top-down PNGs replay_NNNN.png every replay_every s; empty: none
  double replay_every = 5.0;
  std::string summary_png;       // one top-down picture of the whole run; empty: none
  std::string frames_dir;        // camera frames camera_NNNN.png every frames_every s; empty: none
  double frames_every = 1.0;
  double cycle = 0.01;           // controller period; the hook runs once per cycle
  bool realtime = false;         // pace the run at wall-clock speed (a person watching)
  std::ostream* progress = nullptr;  // "sim 12.0/120.0 s" lines every 10 % of the run
  RefereeRules referee;          // what the referee does to the ball (nothing by default)
  std::function<bool(const Simulator&)> stop;  // ends the run early when it returns true
  std::function<void(Simulator&, EventLog*)> on_end;  // last words, while the simulator still exists
};

struct RunSummary {
  double sim_time = 0.0;
  std::size_t goals = 0;
  std::size_t log_lines = 0;
  std::vector<std::string> written;  // files produced
};

// Called once per cycle before the simulator advances by options.cycle. log may be null.
using CycleHook = std::function<void(Simulator& sim, EventLog* log)>;

Result<RunSummary> run_scenario(const Scenario& scenario, const RunOptions& options, const CycleHook& hook = {});

// Saves a YUYV frame as a colour PNG (for people; perception reads the YUYV itself).
bool save_frame_png(const Frame& frame, const std::string& path);

}  // namespace activa::platform::sim
