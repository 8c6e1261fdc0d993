#include "primitives/vision/calibration.hpp"

#include <functional>
#include <set>
#include <sstream>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"

namespace activa::perception {
namespace {

using IntField = int DetectorParams::*;
using RealField = double DetectorParams::*;

// The detector thresholds a file may set, by name (shared by the parser and the writer).
const std::pair<std::vector<std::pair<std::string, IntField>>, std::vector<std::pair<std::string, RealField>>>&
detector_fields() {
  static const std::pair<std::vector<std::pair<std::string, IntField>>, std::vector<std::pair<std::string, RealField>>>
      fields = {
          {{"horizon_window", &DetectorParams::horizon_window},
           {"ball_min_pixels", &DetectorParams::ball_min_pixels},
           {"goal_min_pixels", &DetectorParams::goal_min_pixels},
           {"goal_min_height", &DetectorParams::goal_min_height},
           {"any_ball_min_pixels", &DetectorParams::any_ball_min_pixels}},
          {{"pixel_aspect", &DetectorParams::pixel_aspect},
           {"horizon_fill", &DetectorParams::horizon_fill},
           {"horizon_min_columns", &DetectorParams::horizon_min_columns},
           {"ball_min_density", &DetectorParams::ball_min_density},
           {"ball_max_aspect", &DetectorParams::ball_max_aspect},
           {"ball_horizon_margin", &DetectorParams::ball_horizon_margin},
           {"ball_max_fill", &DetectorParams::ball_max_fill},
           {"ball_max_unknown_around", &DetectorParams::ball_max_unknown_around},
           {"ball_min_ground_below", &DetectorParams::ball_min_ground_below},
           {"ball_max_unknown_on_ground", &DetectorParams::ball_max_unknown_on_ground},
           {"ball_rim", &DetectorParams::ball_rim},
           {"ball_camera_height", &DetectorParams::ball_camera_height},
           {"ball_min_size_ratio", &DetectorParams::ball_min_size_ratio},
           {"goal_min_density", &DetectorParams::goal_min_density},
           {"goal_horizon_min", &DetectorParams::goal_horizon_min},
           {"goal_horizon_max", &DetectorParams::goal_horizon_max},
           {"goal_post_band", &DetectorParams::goal_post_band},
           {"goal_posts_min_aspect", &DetectorParams::goal_posts_min_aspect},
           {"any_ball_min_density", &DetectorParams::any_ball_min_density},
           {"any_ball_max_density", &DetectorParams::any_ball_max_density},
           {"any_ball_max_aspect", &DetectorParams::any_ball_max_aspect}}};
  return fields;
}

// Walks the YAML tree with the shared reader (positions, keys, numbers); nodes are only ever
// read through const references (yaml-cpp's `n = n["x"]` assigns through the node).
struct Reader {
  YamlReader& r;
  bool ok = true;

  void error(const YAML::Node& n, const std::string& msg) {
    r.error(n, msg);
    ok = false;
  }

  // A mapping whose keys are all in `allowed` (duplicates: parse_yaml reports them).
  bool check_map(const YAML::Node& n, const std::string& what, const std::set<std::string>& allowed) {
    if (!n.IsMap()) {
      error(n, what + " must be a mapping");
      return false;
    }
    const std::size_t before = r.diagnostics().size();
    r.check_keys(n, allowed, what);
    ok = ok && r.diagnostics().size() == before;
    return true;
  }

  std::optional<long> integer(const YAML::Node& n, long lo, long hi, const std::string& what) {
    if (!n.IsScalar()) {
      error(n, what + " must be an integer");
      return std::nullopt;
    }
    const std::string& s = n.Scalar();
    std::int64_t v = 0;
    const NumberProblem p = is_plain(n) ? read_integer(s, v) : NumberProblem::NotANumber;
    if (p != NumberProblem::None) {
      error(n, what + " must be an integer, got '" + s + "'" + number_hint(p));
      return std::nullopt;
    }
    if (v < lo || v > hi) {
      error(n, what + " " + s + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return std::nullopt;
    }
    return static_cast<long>(v);
  }

  std::optional<double> real(const YAML::Node& n, const std::string& what) {
    if (!n.IsScalar()) {
      error(n, what + " must be a number");
      return std::nullopt;
    }
    const std::string& s = n.Scalar();
    double v = 0;
    const NumberProblem p = is_plain(n) ? read_number(s, v) : NumberProblem::NotANumber;
    if (p == NumberProblem::NotFinite) {
      error(n, what + " must be a finite number, got '" + s + "'");
      return std::nullopt;
    }
    if (p != NumberProblem::None) {
      error(n, what + " must be a number, got '" + s + "'" + number_hint(p));
      return std::nullopt;
    }
    return v;
  }

  std::optional<double> real(const YAML::Node& n, double lo, double hi, const std::string& what) {
    const auto v = real(n, what);
    if (v && (*v < lo || *v > hi)) {
      std::ostringstream o;
      o << what << " must be in [" << lo << ", " << hi << "], got '" << n.Scalar() << "'";
      error(n, o.str());
      return std::nullopt;
    }
    return v;
  }

  // A flow or block sequence of `min`..`max` integers in [0, 255].
  std::optional<std::vector<long>> bytes(const YAML::Node& n, std::size_t min, std::size_t max, const std::string& what) {
    if (!n.IsSequence() || n.size() < min || n.size() > max) {
      error(n, what + " must be a list of " + std::to_string(min) +
                          (min == max ? "" : " or " + std::to_string(max)) + " integers");
      return std::nullopt;
    }
    std::vector<long> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const auto v = integer(n[i], 0, i < 3 ? 255 : 1000000000L, what);
      if (!v) return std::nullopt;
      out.push_back(*v);
    }
    return out;
  }

  template <typename F>
  void each(const YAML::Node& n, const std::string& what, F&& f) {
    if (!n.IsSequence()) {
      error(n, what + " must be a list");
      return;
    }
    for (const auto& item : n) f(item);
  }

  void parse_class(const YAML::Node& n, const std::string& cname, ClassCalibration& c) {
    if (n.IsNull()) return;  // "yellow:" with nothing: a class this venue does not use
    if (!check_map(n, "class '" + cname + "'", {"boxes", "yuv", "rgb", "radius", "min_count", "shade"})) return;
    if (const auto& r = n["radius"]) {
      if (auto v = integer(r, 0, 64, "radius")) c.radius = static_cast<int>(*v);
    }
    if (const auto& m = n["min_count"]) {
      if (auto v = integer(m, 1, 1000000, "min_count")) c.min_count = static_cast<std::uint32_t>(*v);
    }
    if (const auto& sh = n["shade"]) {
      const auto lo = sh.IsSequence() && sh.size() == 2 ? real(sh[0], 0.2, 1.0, "shade low gain") : std::nullopt;
      const auto hi = sh.IsSequence() && sh.size() == 2 ? real(sh[1], 1.0, 2.0, "shade high gain") : std::nullopt;
      if (!sh.IsSequence() || sh.size() != 2) error(sh, "shade must be [low gain, high gain], e.g. [0.6, 1.1]");
      if (lo && hi) c.shade_lo = *lo, c.shade_hi = *hi;
    }
    if (const auto& boxes = n["boxes"]) {
      each(boxes, "boxes", [&](const YAML::Node& b) {
        if (!check_map(b, "box", {"y", "u", "v"})) return;
        YuvBox box;
        const char* chan[3] = {"y", "u", "v"};
        for (int k = 0; k < 3; ++k) {
          const auto& r = b[chan[k]];
          if (!r) continue;  // channel unrestricted
          auto v = bytes(r, 2, 2, std::string("box range ") + chan[k]);
          if (!v) continue;
          if ((*v)[0] > (*v)[1]) {
            error(r, std::string("box range ") + chan[k] + " [" + std::to_string((*v)[0]) + ", " +
                                std::to_string((*v)[1]) + "] is empty (min > max)");
            continue;
          }
          box.lo[k] = static_cast<std::uint8_t>((*v)[0]);
          box.hi[k] = static_cast<std::uint8_t>((*v)[1]);
        }
        c.boxes.push_back(box);
      });
    }
    if (const auto& yuv = n["yuv"]) {
      each(yuv, "yuv", [&](const YAML::Node& s) {
        if (auto v = bytes(s, 3, 4, "yuv sample [y, u, v] or [y, u, v, count]")) {
          ColourSample cs{{static_cast<std::uint8_t>((*v)[0]), static_cast<std::uint8_t>((*v)[1]),
                           static_cast<std::uint8_t>((*v)[2])},
                          v->size() == 4 ? static_cast<std::uint32_t>((*v)[3]) : 1u};
          if (cs.count == 0) error(s, "yuv sample count must be positive");
          c.samples.push_back(cs);
        }
      });
    }
    if (const auto& rgb = n["rgb"]) {
      each(rgb, "rgb", [&](const YAML::Node& s) {
        if (auto v = bytes(s, 3, 4, "rgb sample [r, g, b] or [r, g, b, count]")) {
          const Rgb c3{static_cast<std::uint8_t>((*v)[0]), static_cast<std::uint8_t>((*v)[1]),
                       static_cast<std::uint8_t>((*v)[2])};
          c.samples.push_back({rgb_to_yuv(c3), v->size() == 4 ? static_cast<std::uint32_t>((*v)[3]) : 1u});
        }
      });
    }
  }

  void parse_detector(const YAML::Node& n, DetectorParams& p) {
    const auto& [ints, reals] = detector_fields();
    std::set<std::string> allowed = {"subsample"};
    for (const auto& [k, _] : ints) allowed.insert(k);
    for (const auto& [k, _] : reals) allowed.insert(k);
    if (!check_map(n, "detector", allowed)) return;
    if (const auto& s = n["subsample"]) {
      if (!s.IsSequence() || s.size() != 2) {
        error(s, "subsample must be [step_x, step_y]");
      } else {
        const auto sx = integer(s[0], 1, 8, "subsample step_x");
        const auto sy = integer(s[1], 1, 8, "subsample step_y");
        if (sx && *sx != 1 && *sx % 2 != 0) error(s[0], "subsample step_x must be 1 or even (YUYV pixel pairs)");
        if (sx) p.step_x = static_cast<int>(*sx);
        if (sy) p.step_y = static_cast<int>(*sy);
      }
    }
    for (const auto& [k, member] : ints) {
      if (const auto& v = n[k]) {
        if (auto x = integer(v, 0, 10000000, k)) p.*member = static_cast<int>(*x);
      }
    }
    for (const auto& [k, member] : reals) {
      if (const auto& v = n[k]) {
        if (auto x = real(v, k)) p.*member = *x;
      }
    }
  }
};

}  // namespace

bool parse_calibration_node(const YAML::Node& root, YamlReader& r, const std::set<std::string>& extra_keys,
                            bool classes_required, ColourCalibration& cal) {
  Reader rd{r};
  std::set<std::string> keys = {"version", "classes", "detector"};
  keys.insert(extra_keys.begin(), extra_keys.end());
  if (!rd.check_map(root, extra_keys.empty() ? "calibration" : "file", keys)) return false;
  if (const auto& v = root["version"]) rd.integer(v, 1, 1, "version");
  const auto& classes = root["classes"];
  if (!classes) {
    if (classes_required) rd.error(root, "missing key 'classes'");
  } else if (!classes.IsMap()) {
    rd.error(classes, "classes must be a mapping of class name to colours");
  } else {
    std::set<std::string> seen;
    each_entry(classes, [&](const std::string& cname, const YAML::Node& key, const YAML::Node& value) {
      const auto cls = parse_colour_class(cname);
      if (!cls) {
        rd.error(key, "unknown colour class '" + cname + "' (expected orange, green, white, yellow, blue or none)");
        return;
      }
      if (!seen.insert(std::string(name(*cls))).second) {
        rd.error(key, "colour class '" + cname + "' defined twice");
        return;
      }
      rd.parse_class(value, cname, cal.classes[index(*cls)]);
    });
  }
  if (const auto& d = root["detector"]) rd.parse_detector(d, cal.detector);
  return rd.ok && !r.failed();
}

Result<ColourCalibration> parse_calibration(const std::string& yaml_text, const std::string& file_name) {
  YamlReader r(file_name);
  const YAML::Node root = r.parse(yaml_text);
  if (!root) return Result<ColourCalibration>::failure(std::move(r.diagnostics()));
  if (root.IsNull()) return Result<ColourCalibration>::failure(error_at({file_name, 0, 0}, "empty calibration file"));
  ColourCalibration cal;
  cal.source = file_name;
  parse_calibration_node(root, r, {}, true, cal);
  return r.result(std::move(cal));
}

Result<ColourCalibration> load_calibration_file(const std::string& path) {
  return load_user_file(path, parse_calibration, "cannot open calibration file");
}

std::string format_calibration(const ColourCalibration& cal, const std::string& header_comment) {
  std::ostringstream o;
  std::istringstream hc(header_comment);
  for (std::string line; std::getline(hc, line);) o << "# " << line << "\n";
  o << "version: 1\nclasses:\n";
  for (int i = 0; i < kColourClassCount; ++i) {
    const auto& c = cal.classes[i];
    if (i == 0 && c.boxes.empty() && c.samples.empty()) continue;
    o << "  " << kColourClassNames[i] << ":\n";
    o << "    radius: " << c.radius << "\n";
    o << "    min_count: " << c.min_count << "\n";
    if (c.shade_lo != 1.0 || c.shade_hi != 1.0) o << "    shade: [" << c.shade_lo << ", " << c.shade_hi << "]\n";
    if (!c.boxes.empty()) {
      o << "    boxes:\n";
      for (const auto& b : c.boxes)
        o << "      - {y: [" << int(b.lo[0]) << ", " << int(b.hi[0]) << "], u: [" << int(b.lo[1]) << ", "
          << int(b.hi[1]) << "], v: [" << int(b.lo[2]) << ", " << int(b.hi[2]) << "]}\n";
    }
    if (!c.samples.empty()) {
      o << "    yuv:  # [y, u, v, pixels]\n";
      for (const auto& s : c.samples)
        o << "      - [" << int(s.yuv.y) << ", " << int(s.yuv.u) << ", " << int(s.yuv.v) << ", " << s.count << "]\n";
    }
  }
  const DetectorParams& p = cal.detector;
  o << "detector:\n  subsample: [" << p.step_x << ", " << p.step_y << "]\n";
  const auto& [ints, reals] = detector_fields();
  for (const auto& [k, m] : ints) o << "  " << k << ": " << p.*m << "\n";
  for (const auto& [k, m] : reals) o << "  " << k << ": " << p.*m << "\n";
  return o.str();
}

}  // namespace activa::perception
