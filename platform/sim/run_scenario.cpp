#include "platform/sim/run_scenario.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

namespace activa::platform::sim {
namespace {

std::string numbered(const std::string& dir, const char* stem, int n) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%04d.png", stem, n);
  return (std::filesystem::path(dir) / name).string();
}

bool make_dir(const std::string& dir, Diagnostics& errors) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) errors.push_back(error_at({dir, 0, 0}, "cannot create directory: " + ec.message()));
  return !ec;
}

}  // namespace

bool save_frame_png(const Frame& f, const std::string& path) {
  if (f.width <= 0 || f.height <= 0 || f.yuyv.size() != static_cast<std::size_t>(f.width) * f.height * 2) return false;
  const cv::Mat yuyv(f.height, f.width, CV_8UC2, const_cast<std::uint8_t*>(f.yuyv.data()));
  cv::Mat bgr;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  try {
    return cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    return false;
  }
}

Result<RunSummary> run_scenario(const Scenario& sc, const RunOptions& opt, const CycleHook& hook) {
  Result<RunSummary> out;
  if (opt.cycle <= 0) {
    out.diagnostics.push_back(error_at({sc.file, 0, 0}, "cycle must be positive"));
    return out;
  }
  auto made = Simulator::from_scenario(sc);
  out.diagnostics = made.diagnostics;
  if (!made.ok()) return out;
  Simulator& sim = **made.value;
  sim.referee().set_rules(opt.referee);
  RunSummary summary;

  std::unique_ptr<EventLog> log;
  if (!opt.log_path.empty()) {
    log = std::make_unique<EventLog>(opt.log_path);
    if (!log->ok()) {
      out.diagnostics.push_back(error_at({opt.log_path, 0, 0}, "cannot open log for writing"));
      return out;
    }
    sim.set_event_log(log.get());
    log->log("scenario", {{"file", sc.file}, {"seed", sc.seed}, {"duration", sc.duration}});
  }
  const bool want_replay = !opt.replay_dir.empty() || !opt.summary_png.empty();
  Replay replay(sim.setup().field, sim.setup().sim);
  if (want_replay) sim.set_replay(&replay);
  if (!opt.replay_dir.empty() && !make_dir(opt.replay_dir, out.diagnostics)) return out;
  if (!opt.frames_dir.empty() && !make_dir(opt.frames_dir, out.diagnostics)) return out;

  const long cycles = std::lround(sc.duration / opt.cycle);
  const long replay_every = opt.replay_every > 0 ? std::max(1L, std::lround(opt.replay_every / opt.cycle)) : 0;
  const long frames_every = opt.frames_every > 0 ? std::max(1L, std::lround(opt.frames_every / opt.cycle)) : 0;
  const long progress_every = std::max(1L, cycles / 10);
  const auto wall0 = std::chrono::steady_clock::now();
  int replay_n = 0, frame_n = 0;
  for (long i = 0; i < cycles; ++i) {
    if (hook) hook(sim, log.get());
    sim.step(opt.cycle);
    if (!opt.replay_dir.empty() && replay_every && (i + 1) % replay_every == 0) {
      const std::string p = numbered(opt.replay_dir, "replay", replay_n++);
      if (replay.write_frame(p)) summary.written.push_back(p);
    }
    if (!opt.frames_dir.empty() && frames_every && (i + 1) % frames_every == 0) {
      if (const Frame* f = sim.robot().latest_frame()) {
        const std::string p = numbered(opt.frames_dir, "camera", frame_n++);
        if (save_frame_png(*f, p)) summary.written.push_back(p);
      }
    }
    if (opt.progress && (i + 1) % progress_every == 0) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      *opt.progress << "sim " << sim.time() << "/" << sc.duration << " s, " << sim.world().goals().size()
                    << " goals, x" << (wall > 0 ? sim.time() / wall : 0.0) << " real time\n";
    }
    if (opt.realtime) std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(sim.time()));
    if (opt.stop && opt.stop(sim)) break;
  }
  if (opt.on_end) opt.on_end(sim, log.get());
  if (!opt.summary_png.empty()) {
    if (replay.write_summary(opt.summary_png))
      summary.written.push_back(opt.summary_png);
    else
      out.diagnostics.push_back(error_at({opt.summary_png, 0, 0}, "cannot write the summary picture"));
  }
  summary.sim_time = sim.time();
  summary.goals = sim.world().goals().size();
  if (log) {
    log->log("end", {{"goals", summary.goals}});
    log->flush();
    summary.log_lines = log->lines();
  }
  out.value = summary;
  return out;
}

}  // namespace activa::platform::sim
