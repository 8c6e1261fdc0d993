#include "tools/manager/calibration_session.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/files/yaml_reader.hpp"
#include "primitives/calibration_swap.hpp"
#include "primitives/vision/annotate.hpp"
#include "primitives/vision/calibrate.hpp"

namespace activa::manager {

namespace fs = std::filesystem;
using perception::ColourClass;
using perception::kColourClassCount;

namespace {

Diagnostic session_error(const std::string& message) { return error_at({"calibration", 0, 0}, message); }

std::string frame_name(const platform::Frame& f) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s-%06llu", f.camera == platform::CameraId::Top ? "top" : "bottom",
                static_cast<unsigned long long>(f.seq));
  return buf;
}

bool good_name(const std::string& n) {
  if (n.empty() || n.size() > 64) return false;
  for (const char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

bool write_file(const fs::path& p, const char* data, std::size_t size) {
  std::ofstream o(p, std::ios::binary | std::ios::trunc);
  o.write(data, static_cast<std::streamsize>(size));
  return static_cast<bool>(o);
}

}  // namespace

CalibrationSession::CalibrationSession(std::string dir, perception::CalibrationSwap* swap)
    : dir_(std::move(dir)), swap_(swap) {
  settings_.source = "calibration session";
  rebuild();
}

Result<std::string> CalibrationSession::add_frame(platform::Frame frame) {
  if (!perception::view_of(frame).check(frame.yuyv.size()).empty())
    return Result<std::string>::failure(session_error("the frame is not a YUYV image: " + perception::view_of(frame).check(frame.yuyv.size())));
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string name = frame_name(frame);
  for (const auto& h : frames_)
    if (h.info.name == name) return Result<std::string>{name, {}};
  if (frames_.size() >= kMaxFrames)
    return Result<std::string>::failure(session_error("the session holds " + std::to_string(kMaxFrames) +
                                                      " frames already: save and start a new one"));
  Held h;
  h.info = {name, frame.camera, frame.width, frame.height, 0};
  h.frame = std::move(frame);
  frames_.push_back(std::move(h));
  return Result<std::string>{name, {}};
}

Result<long> CalibrationSession::stroke(const std::string& frame, ColourClass cls, const perception::Brush& b,
                                        const std::vector<perception::Pixel>& drag) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t i = 0;
  while (i < frames_.size() && frames_[i].info.name != frame) ++i;
  if (i == frames_.size()) return Result<long>::failure(session_error("no frame '" + frame + "' in the session"));
  const Held& h = frames_[i];
  if (b.x < 0 || b.y < 0 || b.x >= h.frame.width || b.y >= h.frame.height)
    return Result<long>::failure(session_error("brush centre (" + std::to_string(b.x) + ", " + std::to_string(b.y) +
                                               ") is outside the " + std::to_string(h.frame.width) + "x" +
                                               std::to_string(h.frame.height) + " frame"));
  if (b.radius < 0 || b.radius > perception::kMaxBrushRadius)
    return Result<long>::failure(session_error("brush radius must be in [0, " + std::to_string(perception::kMaxBrushRadius) + "] pixels"));
  if (b.grow < 0 || b.grow > perception::kMaxBrushGrow)
    return Result<long>::failure(session_error("grow must be in [0, " + std::to_string(perception::kMaxBrushGrow) + "] YUV units"));
  if (drag.size() > perception::kMaxDragPoints)
    return Result<long>::failure(session_error("a drag holds at most " + std::to_string(perception::kMaxDragPoints) + " points"));
  for (const auto& p : drag)
    if (p.x < 0 || p.y < 0 || p.x >= h.frame.width || p.y >= h.frame.height)
      return Result<long>::failure(session_error("drag point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                                 ") is outside the frame"));
  if (strokes_.size() >= kMaxStrokes)
    return Result<long>::failure(session_error("the session holds " + std::to_string(kMaxStrokes) + " strokes already"));
  Stroke s{i, cls, b, drag, {}, 0};
  const perception::YuyvView view = perception::view_of(h.frame);
  const auto pixels = perception::stroke_pixels(view, b, drag);
  for (const auto& p : pixels) s.samples.add(cls, view.at(p.x, p.y));
  s.pixels = static_cast<long>(pixels.size());
  const long n = s.pixels;
  strokes_.push_back(std::move(s));
  redo_.clear();
  ++frames_[i].info.strokes;
  rebuild();
  return Result<long>{n, {}};
}

bool CalibrationSession::undo() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (strokes_.empty()) return false;
  --frames_[strokes_.back().frame].info.strokes;
  redo_.push_back(std::move(strokes_.back()));
  strokes_.pop_back();
  rebuild();
  return true;
}

bool CalibrationSession::redo() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (redo_.empty()) return false;
  ++frames_[redo_.back().frame].info.strokes;
  strokes_.push_back(std::move(redo_.back()));
  redo_.pop_back();
  rebuild();
  return true;
}

void CalibrationSession::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  frames_.clear();
  strokes_.clear();
  redo_.clear();
  rebuild();
}

Diagnostics CalibrationSession::set_settings(const std::string& yaml, const std::string& file_name) {
  YamlReader reader(file_name);
  perception::ColourCalibration cal;
  cal.source = file_name;
  const YAML::Node root = reader.parse(yaml);
  if (root) {
    if (root.IsNull()) {
      reader.error(root, "empty settings: expected the calibration format's 'classes' and 'detector'");
    } else {
      perception::parse_calibration_node(root, reader, {}, false, cal);
    }
  }
  if (reader.failed()) return std::move(reader.diagnostics());
  std::lock_guard<std::mutex> lock(mutex_);
  settings_ = std::move(cal);
  rebuild();
  return std::move(reader.diagnostics());
}

perception::ColourCalibration CalibrationSession::calibration_locked() const {
  perception::ColourCalibration cal = settings_;
  perception::ColourSamples all;
  for (const auto& s : strokes_) all.add(s.samples);
  all.write_to(cal);
  return cal;
}

perception::ColourCalibration CalibrationSession::calibration() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return calibration_locked();
}

void CalibrationSession::rebuild() {
  const auto t0 = std::chrono::steady_clock::now();
  stats_ = vision_.set_calibration(calibration_locked());
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

CalibrationSession::Status CalibrationSession::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Status st;
  for (const auto& h : frames_) st.frames.push_back(h.info);
  st.strokes = st.undoable = static_cast<int>(strokes_.size());
  st.redoable = static_cast<int>(redo_.size());
  for (const auto& s : strokes_) st.pixels[perception::index(s.cls)] += s.pixels;
  st.table = stats_;
  st.build_ms = build_ms_;
  if (swap_) st.applied = swap_->applied(), st.offered = swap_->offered();
  st.dir = dir_;
  return st;
}

std::optional<std::vector<std::uint8_t>> CalibrationSession::preview(const std::string& frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& h : frames_) {
    if (h.info.name != frame) continue;
    vision_.process(h.frame, perception::Stimulus::Everything);
    perception::Overlay overlay;
    overlay.copy_from(vision_);
    auto png = perception::annotation_png(perception::view_of(h.frame), &overlay, perception::kAllLayers | perception::kKeepRows);
    if (png.empty()) return std::nullopt;
    return png;
  }
  return std::nullopt;
}

Result<std::uint64_t> CalibrationSession::apply() {
  if (!swap_) return Result<std::uint64_t>::failure(session_error("this process has no Perception to apply a table to"));
  perception::ColourCalibration cal;
  perception::ColourTable table;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cal = vision_.calibration();
    table = vision_.table();
  }
  return Result<std::uint64_t>{swap_->offer(std::move(cal), std::move(table)), {}};
}

Result<std::uint64_t> CalibrationSession::apply_file(const std::string& yaml, const std::string& file_name) {
  if (!swap_) return Result<std::uint64_t>::failure(session_error("this process has no Perception to apply a table to"));
  auto cal = perception::parse_calibration(yaml, file_name);
  if (!cal) return Result<std::uint64_t>::failure(std::move(cal.diagnostics));
  perception::ColourTable table;
  table.build(*cal.value);  // here, on the request's thread
  return Result<std::uint64_t>{swap_->offer(std::move(*cal.value), std::move(table)), std::move(cal.diagnostics)};
}

std::string CalibrationSession::annotations_text(const std::string& frames_dir, int width, int height) const {
  std::ostringstream o;
  o << "# Colour calibration strokes saved by the activa Manager's calibration session. Regenerate the\n"
       "# calibration with: activa calibrate <this file> --out <name>.yaml\n"
       "version: 1\n"
       "description: |\n  Calibrated in the activa Manager: "
    << strokes_.size() << " brush strokes.\n"
    << "size: [" << width << ", " << height << "]\n"
    << "frames: " << frames_dir << "\n";
  // The session's table options, boxes and samples, as the calibration format has them (all
  // classes, `none` too, so its options survive without samples).
  o << "classes:\n";
  for (int c = 0; c < kColourClassCount; ++c) {
    const auto& cc = settings_.classes[c];
    o << "  " << perception::kColourClassNames[c] << ":\n    radius: " << cc.radius << "\n    min_count: " << cc.min_count << "\n";
    if (!cc.boxes.empty()) {
      o << "    boxes:\n";
      for (const auto& b : cc.boxes)
        o << "      - {y: [" << int(b.lo[0]) << ", " << int(b.hi[0]) << "], u: [" << int(b.lo[1]) << ", " << int(b.hi[1])
          << "], v: [" << int(b.lo[2]) << ", " << int(b.hi[2]) << "]}\n";
    }
    if (!cc.samples.empty()) {
      o << "    yuv:\n";
      for (const auto& s : cc.samples)
        o << "      - [" << int(s.yuv.y) << ", " << int(s.yuv.u) << ", " << int(s.yuv.v) << ", " << s.count << "]\n";
    }
  }
  const std::string cal = perception::format_calibration(settings_, "");
  o << cal.substr(cal.find("detector:\n"));
  o << "regions:\n";
  for (const auto& s : strokes_) {
    o << "  - {frame: " << frames_[s.frame].info.name << ".yuyv, class: " << perception::name(s.cls) << ", brush: ["
      << s.brush.x << ", " << s.brush.y << ", " << s.brush.radius << "]";
    if (s.brush.grow > 0) o << ", grow: " << s.brush.grow;
    if (!s.drag.empty()) {
      o << ", drag: [";
      for (std::size_t k = 0; k < s.drag.size(); ++k) o << (k ? ", [" : "[") << s.drag[k].x << ", " << s.drag[k].y << "]";
      o << "]";
    }
    o << "}\n";
  }
  return o.str();
}

Result<CalibrationSession::Saved> CalibrationSession::save(const std::string& name) {
  using R = Result<Saved>;
  if (dir_.empty()) return R::failure(session_error("this process has no folder to save calibrations in"));
  if (!good_name(name)) return R::failure(session_error("a calibration name is 1 to 64 letters, digits, '_' or '-'"));
  std::lock_guard<std::mutex> lock(mutex_);
  if (strokes_.empty()) return R::failure(session_error("nothing to save: no strokes"));
  int width = 0, height = 0;
  for (const auto& s : strokes_) {
    const auto& f = frames_[s.frame].frame;
    if (width && (f.width != width || f.height != height))
      return R::failure(session_error("the stroked frames have different sizes (" + std::to_string(width) + "x" +
                                      std::to_string(height) + " and " + std::to_string(f.width) + "x" +
                                      std::to_string(f.height) + "): one calibration takes one size"));
    width = f.width, height = f.height;
  }
  Saved out;
  const fs::path dir(dir_);
  const std::string frames_dir = name + ".frames";
  std::error_code ec;
  fs::create_directories(dir / frames_dir, ec);
  if (ec) return R::failure(session_error((dir / frames_dir).string() + ": cannot create the folder: " + ec.message()));
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].info.strokes == 0) continue;
    const auto& f = frames_[i].frame;
    const fs::path p = dir / frames_dir / (frames_[i].info.name + ".yuyv");
    if (!write_file(p, reinterpret_cast<const char*>(f.yuyv.data()), f.yuyv.size()))
      return R::failure(session_error(p.string() + ": cannot write the frame"));
  }
  out.frames_dir = (dir / frames_dir).string();
  out.annotations = (dir / (name + ".annotations.yaml")).string();
  const std::string text = annotations_text(frames_dir, width, height);
  if (!write_file(out.annotations, text.data(), text.size()))
    return R::failure(session_error(out.annotations + ": cannot write the annotation file"));
  // The calibration is what `activa calibrate` makes of the annotations just written, so the
  // two files always agree.
  auto rep = perception::calibrate_from_annotations(out.annotations, "");
  if (!rep) return R::failure(std::move(rep.diagnostics));
  out.calibration = (dir / (name + ".yaml")).string();
  const std::string cal = perception::format_calibration_file(*rep.value);
  if (!write_file(out.calibration, cal.data(), cal.size()))
    return R::failure(session_error(out.calibration + ": cannot write the calibration"));
  out.report = perception::format_report(*rep.value);
  return R{std::move(out), {}};
}

}  // namespace activa::manager
