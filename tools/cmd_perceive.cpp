// `activa perceive --calibration FILE [--size WxH] [--stimulus S] [--annotate DIR] FRAMES...`:
// runs the Perception component, through an Engine, on logged frames replayed by
// platform::ReplayRobot -- the same component and code path as on the robot. Prints one JSON
// object per line per frame (format: primitives/vision/detections_json.hpp); pixels are in
// the input image's own grid, x/y the paper's normalised [-1, 1] coordinates.
//
// The component exposes only some results as ports; the boxes, posts and horizon come from the
// vision pipeline it used for this very frame, handed over by the replay run's frame observer.
//
// A bad frame (missing, truncated, wrongly sized, undecodable) prints "file: message" on stderr
// and a JSON line with "error"; the other frames are still processed; the exit code is 1.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "platform/angles.hpp"
#include "primitives/vision/annotate.hpp"
#include "primitives/vision/calibration.hpp"
#include "primitives/vision/detections_json.hpp"
#include "primitives/vision/vision.hpp"
#include "tools/command.hpp"
#include "tools/manager/access.hpp"
#include "tools/manager/frame_tap.hpp"
#include "tools/manager/manager_session.hpp"
#include "tools/runner/replay_run.hpp"

namespace {

namespace fs = std::filesystem;
using namespace activa;

struct PerceiveArgs {
  std::string calibration;
  std::string size;
  std::string stimulus = "everything";
  std::string camera = "top";
  std::string annotate;
  double head_yaw_deg = 0, head_pitch_deg = 0;
  std::vector<std::string> frames;
  std::string manager;  // with it: the frames loop at --fps under the Manager, until killed
  std::string manager_token_file;
  std::string calibration_dir = "out/calibration";
  double fps = 5;
};

bool fail(const std::string& message) {
  std::cerr << message << "\n";
  tools::exit_code() = 1;
  return false;
}

// "640x240" -> 640, 240; empty -> 0, 0 (PNG/JPEG frames only).
bool parse_size(const std::string& s, int& w, int& h) {
  if (s.empty()) return true;
  const auto x = s.find_first_of("xX");
  try {
    std::size_t a = 0, b = 0;
    if (x == std::string::npos) throw std::invalid_argument(s);
    w = std::stoi(s.substr(0, x), &a);
    h = std::stoi(s.substr(x + 1), &b);
    if (a != x || b != s.size() - x - 1 || w <= 0 || h <= 0 || w % 2) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    return fail("--size: error: expected WxH with an even width, such as 640x240, got '" + s + "'");
  }
  return true;
}

// The replay under the Manager (the camera page and colour calibration on logged frames): the
// frames go round at `fps` (wall clock) until the process is stopped; the Manager's engine
// pause and step hold it on a frame and step frame by frame.
void run_managed(const PerceiveArgs& a, tools::ReplayRun& replay) {
  std::string error;
  const auto at = manager::parse_listen_address(a.manager, error);
  if (!at || at->off) {
    fail("--manager: error: " + (at ? std::string("expected ADDR:PORT") : error));
    return;
  }
  manager::ManagerOptions m;
  m.listen = *at;
  m.token_file = a.manager_token_file;
  m.calibration_dir = a.calibration_dir;
  std::string note;
  manager::ManagerSession* session = replay.host().serve_manager(m, nullptr, "replay", error, note);
  if (!session) {
    fail(error);
    return;
  }
  // The replay watches Perception's frames itself; the camera view hears them from it.
  manager::FrameTap* tap = session->frames();
  replay.on_frame([tap](const platform::Frame& f, const perception::Vision& v) {
    if (tap && tap->observer().on_frame) tap->observer().on_frame(f, v);
  });
  if (!note.empty()) std::cout << note << "\n";
  std::cout << "manager: " << session->url_with_token() << "\n" << std::flush;
  const auto period = std::chrono::duration<double>(1.0 / std::clamp(a.fps, 0.1, 100.0));
  auto next = std::chrono::steady_clock::now();
  for (;;) {
    if (!session->may_step()) {
      session->idle();
      next = std::chrono::steady_clock::now();
      continue;
    }
    if (replay.next() == tools::ReplayRun::Outcome::EngineError) {
      for (const auto& e : replay.errors()) fail(e);
      return;
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    while (std::chrono::steady_clock::now() < next) {  // paced, still answering the Manager
      session->boundary();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
}

void run_perceive(const PerceiveArgs& a) {
  int width = 0, height = 0;
  if (!parse_size(a.size, width, height)) return;
  // Check the calibration here for a file:line:col message before anything runs; the component
  // would also refuse it, through the engine's error report.
  if (const auto cal = perception::load_calibration_file(a.calibration); !cal) {
    std::cerr << cal.message();
    if (cal.diagnostics.empty()) std::cerr << a.calibration << ": error: cannot load the calibration\n";
    tools::exit_code() = 1;
    return;
  }
  if (!a.annotate.empty()) {
    std::error_code ec;
    fs::create_directories(a.annotate, ec);
    if (!fs::is_directory(a.annotate)) {
      fail(a.annotate + ": error: cannot create the annotation folder");
      return;
    }
  }

  tools::ReplayRunOptions opts;
  opts.frames.files = a.frames;
  opts.frames.width = width;
  opts.frames.height = height;
  opts.frames.camera = a.camera == "bottom" ? platform::CameraId::Bottom : platform::CameraId::Top;
  opts.frames.head_yaw = platform::radians(a.head_yaw_deg);
  opts.frames.head_pitch = platform::radians(a.head_pitch_deg);
  opts.calibration = a.calibration;
  opts.stimulus = a.stimulus;
  std::optional<tools::ReplayRun> replay;
  if (!a.manager.empty()) opts.frames.loop = opts.frames.cache = true;
  try {
    replay.emplace(opts);
  } catch (const std::exception& e) {
    fail(e.what());
    return;
  }
  if (!a.manager.empty()) {
    run_managed(a, *replay);
    return;
  }
  replay->on_frame([&](const platform::Frame& f, const perception::Vision& v) {
    const std::string name = fs::path(replay->robot().current_file()).filename().string();
    std::cout << perception::detections_json(v.detections(), name) << "\n";
    if (a.annotate.empty()) return;
    const std::string png = (fs::path(a.annotate) / (fs::path(name).stem().string() + ".png")).string();
    const std::string err = perception::write_annotation_png(png, {f.yuyv.data(), f.width, f.height}, v);
    if (!err.empty()) fail(err);
  });
  auto engine_failed = [&] {
    for (const auto& e : replay->errors()) fail(e);
    return !replay->errors().empty();
  };
  if (engine_failed()) return;

  for (;;) {
    const auto outcome = replay->next();
    if (outcome == tools::ReplayRun::Outcome::Done) return;
    if (outcome == tools::ReplayRun::Outcome::EngineError) {
      engine_failed();
      return;
    }
    const std::string& file = replay->robot().current_file();
    if (outcome == tools::ReplayRun::Outcome::BadFrame) {
      fail(replay->robot().error());
      perception::Detections nothing;  // the same line format, nothing visible, and why
      nothing.error = replay->robot().error();
      std::cout << perception::detections_json(nothing, fs::path(file).filename().string()) << "\n";
    } else if (outcome == tools::ReplayRun::Outcome::NotProcessed) {
      fail(file + ": error: Perception did not process this frame");
    }
  }
}

const tools::CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("perceive", "Run Perception on logged frames (raw YUYV, PNG, JPEG); one JSON line a frame");
  auto a = std::make_shared<PerceiveArgs>();
  sub->add_option("--calibration,-c", a->calibration, "colour calibration YAML (primitives/vision/calibration/)")
      ->required();
  sub->add_option("--size", a->size, "size of raw YUYV frames, WxH (e.g. 640x240); PNG/JPEG carry their own");
  sub->add_option("--stimulus", a->stimulus, "what Perception computes (default: everything = ball and goals)")
      ->check(CLI::IsMember({"ball", "goals", "any_ball", "everything"}));
  sub->add_option("--camera", a->camera, "camera that took the frames, for the ground projection (default: top)")
      ->check(CLI::IsMember({"top", "bottom"}));
  sub->add_option("--head-yaw", a->head_yaw_deg, "head yaw when the frames were taken, degrees (default 0)");
  sub->add_option("--head-pitch", a->head_pitch_deg, "head pitch, degrees, down positive (default 0)");
  sub->add_option("--annotate", a->annotate, "write a PNG a frame here: image, classes, horizon, blobs, detections");
  sub->add_option("--manager", a->manager,
                  "serve the Manager on ADDR:PORT (port 0: any free one) and loop the frames at --fps until stopped");
  sub->add_option("--manager-token-file", a->manager_token_file, "read the Manager's token from this file (default: a random one)");
  sub->add_option("--fps", a->fps, "frames a second under the Manager (default 5)");
  sub->add_option("--calibration-dir", a->calibration_dir, "where the Manager's colour calibration saves (default out/calibration)");
  sub->add_option("frames", a->frames, "frame files, delivered in this order")->required();
  sub->callback([a] { run_perceive(*a); });
});

}  // namespace
