#include "primitives/vision/calibrate.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <unordered_map>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "platform/replay/frame_file.hpp"
#include "primitives/vision/brush.hpp"
#include "primitives/vision/colour_samples.hpp"

namespace activa::perception {
namespace {

// The shared reader's errors, remembering that one happened.
struct Err {
  YamlReader& r;
  bool ok = true;
  void operator()(const YAML::Node& n, const std::string& msg) {
    r.error(n, msg);
    ok = false;
  }
};

std::optional<int> integer(const YAML::Node& v, Err& err, const std::string& what) {
  std::int64_t x = 0;
  const NumberProblem p = is_plain(v) ? read_integer(v.Scalar(), x) : NumberProblem::NotANumber;
  if (p != NumberProblem::None || x < INT32_MIN || x > INT32_MAX) {
    err(v, what + ": '" + (v.IsScalar() ? v.Scalar() : std::string("?")) + "' is not an integer" + number_hint(p));
    return std::nullopt;
  }
  return static_cast<int>(x);
}

std::optional<std::vector<int>> ints(const YAML::Node& n, std::size_t count, Err& err, const std::string& what) {
  if (!n.IsSequence() || (count && n.size() != count)) {
    err(n, what + " must be a list of " + std::to_string(count) + " integers");
    return std::nullopt;
  }
  std::vector<int> out;
  for (const auto& v : n) {
    const auto x = integer(v, err, what);
    if (!x) return std::nullopt;
    out.push_back(*x);
  }
  return out;
}

// Inside test for a polygon (even-odd rule at pixel centres).
bool in_polygon(const std::vector<std::pair<double, double>>& poly, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto [xi, yi] = poly[i];
    const auto [xj, yj] = poly[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

}  // namespace

Result<CalibrationReport> calibrate_from_annotations(const std::string& annotation_path, const std::string& frames_dir) {
  namespace fs = std::filesystem;
  auto text = read_user_file(annotation_path, "cannot open annotation file");
  if (!text) return Result<CalibrationReport>::failure(std::move(text.diagnostics));
  YamlReader reader(annotation_path);
  Err err{reader};
  fs::path dir = frames_dir.empty() ? fs::path(annotation_path).parent_path() : fs::path(frames_dir);

  CalibrationReport rep;
  rep.calibration.source = annotation_path;
  ColourSamples samples;
  {
    const YAML::Node root = reader.parse(*text.value);
    if (!root) return Result<CalibrationReport>::failure(std::move(reader.diagnostics()));
    if (!root.IsMap()) {
      err(root, "annotation file must be a mapping with 'regions'");
      return Result<CalibrationReport>::failure(std::move(reader.diagnostics()));
    }
    int width = 0, height = 0;
    if (const auto& s = root["size"]) {
      if (auto v = ints(s, 2, err, "size [width, height]")) width = (*v)[0], height = (*v)[1];
    }
    // Table options and detector thresholds follow the calibration format, parsed by its parser.
    if (const auto& f = root["frames"]; f && frames_dir.empty()) {
      if (!f.IsScalar()) err(f, "frames must be a directory name");
      else dir = fs::path(annotation_path).parent_path() / f.Scalar();
    }
    if (const auto& d = root["description"]) {
      if (!d.IsScalar()) err(d, "description must be text");
      else rep.description = d.Scalar();
    }
    if (!parse_calibration_node(root, reader, {"size", "frames", "regions", "description"}, false, rep.calibration))
      err.ok = false;
    const auto& regions = root["regions"];
    if (!regions || !regions.IsSequence() || regions.size() == 0) {
      err(regions ? regions : root, "'regions' must be a non-empty list");
      return Result<CalibrationReport>::failure(std::move(reader.diagnostics()));
    }
    std::unordered_map<std::string, std::optional<platform::Frame>> cache;
    for (const auto& r : regions) {
      if (!r.IsMap()) {
        err(r, "a region must be a mapping {frame, class, box|ellipse|polygon|brush}");
        continue;
      }
      reader.check_keys(r, {"frame", "class", "box", "ellipse", "polygon", "brush", "grow", "drag"}, "a region");
      const auto& fn = r["frame"];
      const auto& cn = r["class"];
      if (!fn || !cn) {
        err(r, "a region needs 'frame' and 'class'");
        continue;
      }
      const auto cls = parse_colour_class(cn.Scalar());
      if (!cls) {
        err(cn, "unknown colour class '" + cn.Scalar() + "' (expected orange, green, white, yellow, blue or none)");
        continue;
      }
      auto it = cache.find(fn.Scalar());
      if (it == cache.end()) {
        auto img = platform::read_frame_file((dir / fn.Scalar()).string(), width, height);
        if (!img)
          for (const auto& d : img.diagnostics) err(fn, "cannot use frame '" + fn.Scalar() + "': " + d.where.file + ": " + d.message);
        it = cache.emplace(fn.Scalar(), std::move(img.value)).first;
        if (it->second) ++rep.frames;
      }
      if (!it->second) continue;
      const platform::Frame& img = *it->second;
      const YuyvView view = view_of(img);

      // The region's pixel test and bounding box.
      int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
      std::vector<std::pair<double, double>> poly;
      enum { Box, Ellipse, Polygon } shape = Box;
      const YAML::Node* shape_node = nullptr;
      int shapes = 0;
      for (const char* key : {"box", "ellipse", "polygon", "brush"}) {
        if (r[key]) ++shapes;
      }
      if (shapes != 1) {
        err(r, "a region needs exactly one of 'box', 'ellipse', 'polygon', 'brush'");
        continue;
      }
      if (r["grow"] && !r["brush"]) {
        err(r["grow"], "'grow' belongs to a 'brush' region");
        continue;
      }
      if (r["drag"] && !r["brush"]) {
        err(r["drag"], "'drag' belongs to a 'brush' region");
        continue;
      }
      YAML::Node sn;
      if (r["brush"]) {  // a stroke of the Manager's calibration brush: exactly the pixels it took
        auto v = ints(r["brush"], 3, err, "brush [x, y, radius]");
        if (!v) continue;
        Brush b{(*v)[0], (*v)[1], (*v)[2], 0};
        if (b.x < 0 || b.y < 0 || b.x >= img.width || b.y >= img.height) {
          err(r["brush"], "brush centre (" + std::to_string(b.x) + ", " + std::to_string(b.y) + ") is outside the " +
                              std::to_string(img.width) + "x" + std::to_string(img.height) + " frame");
          continue;
        }
        if (b.radius < 0 || b.radius > kMaxBrushRadius) {
          err(r["brush"], "brush radius must be in [0, " + std::to_string(kMaxBrushRadius) + "] pixels");
          continue;
        }
        if (const auto& g = r["grow"]) {
          const auto gv = integer(g, err, "grow");
          if (!gv) continue;
          if (*gv < 0 || *gv > kMaxBrushGrow) {
            err(g, "grow must be in [0, " + std::to_string(kMaxBrushGrow) + "] YUV units");
            continue;
          }
          b.grow = *gv;
        }
        // A drag: the points the brush went through after its centre, [[x, y], ...].
        std::vector<Pixel> drag;
        bool drag_ok = true;
        if (const auto& d = r["drag"]) {
          if (!d.IsSequence() || d.size() > kMaxDragPoints) {
            err(d, "drag must be a list of at most " + std::to_string(kMaxDragPoints) + " points [x, y]");
            continue;
          }
          for (const auto& pt : d) {
            auto xy = ints(pt, 2, err, "drag point [x, y]");
            if (!xy || (*xy)[0] < 0 || (*xy)[1] < 0 || (*xy)[0] >= img.width || (*xy)[1] >= img.height) {
              if (xy) err(pt, "drag point is outside the " + std::to_string(img.width) + "x" + std::to_string(img.height) + " frame");
              drag_ok = false;
              break;
            }
            drag.push_back({(*xy)[0], (*xy)[1]});
          }
        }
        if (!drag_ok) continue;
        const auto pixels = stroke_pixels(view, b, drag);
        for (const Pixel& p : pixels) samples.add(*cls, view.at(p.x, p.y));
        rep.pixels[index(*cls)] += static_cast<long>(pixels.size());
        ++rep.regions[index(*cls)];
        continue;
      }
      if (r["box"] || r["ellipse"]) {
        shape = r["box"] ? Box : Ellipse;
        sn = r["box"] ? r["box"] : r["ellipse"];
        shape_node = &sn;
        auto v = ints(sn, 4, err, "region [x0, y0, x1, y1]");
        if (!v) continue;
        x0 = (*v)[0], y0 = (*v)[1], x1 = (*v)[2], y1 = (*v)[3];
      } else {
        shape = Polygon;
        sn = r["polygon"];
        shape_node = &sn;
        if (!sn.IsSequence() || sn.size() < 3) {
          err(sn, "polygon must be a list of at least 3 points [x, y]");
          continue;
        }
        x0 = y0 = 1 << 30, x1 = y1 = -(1 << 30);
        bool bad = false;
        for (const auto& p : sn) {
          auto v = ints(p, 2, err, "polygon point [x, y]");
          if (!v) { bad = true; break; }
          poly.emplace_back((*v)[0], (*v)[1]);
          x0 = std::min(x0, (*v)[0]), x1 = std::max(x1, (*v)[0]), y0 = std::min(y0, (*v)[1]), y1 = std::max(y1, (*v)[1]);
        }
        if (bad) continue;
      }
      if (x0 < 0 || y0 < 0 || x1 >= img.width || y1 >= img.height) {
        err(*shape_node, "region [" + std::to_string(x0) + ", " + std::to_string(y0) + ", " + std::to_string(x1) +
                                    ", " + std::to_string(y1) + "] is outside the " + std::to_string(img.width) + "x" +
                                    std::to_string(img.height) + " frame");
        continue;
      }
      long taken = 0;
      const double ecx = (x0 + x1) / 2.0, ecy = (y0 + y1) / 2.0;
      const double erx = (x1 - x0 + 1) / 2.0, ery = (y1 - y0 + 1) / 2.0;
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          if (shape == Ellipse) {
            const double dx = (x - ecx) / erx, dy = (y - ecy) / ery;
            if (dx * dx + dy * dy > 1.0) continue;
          } else if (shape == Polygon && !in_polygon(poly, x + 0.0, y + 0.0)) {
            continue;
          }
          samples.add(*cls, view.at(x, y));
          ++taken;
        }
      }
      if (taken == 0) {
        err(*shape_node, "region is empty (no pixel inside it)");
        continue;
      }
      rep.pixels[index(*cls)] += taken;
      ++rep.regions[index(*cls)];
    }
  }
  if (!err.ok || reader.failed()) return Result<CalibrationReport>::failure(std::move(reader.diagnostics()));
  // One sample per cell at the cell's centre, weighted by its pixel count.
  samples.write_to(rep.calibration);
  ColourTable table;
  rep.table = table.build(rep.calibration);
  return reader.result(std::move(rep));
}

std::string format_calibration_file(const CalibrationReport& r) {
  std::string header = "Colour calibration GENERATED by `activa calibrate` from " +
                       std::filesystem::path(r.calibration.source).filename().string() + ": do not edit by hand.\n";
  header += r.description;
  if (!header.empty() && header.back() != '\n') header += '\n';
  header += "Format: see sim.yaml. Samples are table cells (centre value) weighted by their pixel count.\n";
  return format_calibration(r.calibration, header);
}

std::string format_report(const CalibrationReport& r) {
  std::ostringstream o;
  o << "frames read: " << r.frames << "\n";
  o << "class    regions   pixels   cells  contested\n";
  for (int c = 0; c < kColourClassCount; ++c) {
    if (c == 0 && r.pixels[0] == 0) continue;
    char line[128];
    std::snprintf(line, sizeof line, "%-8s %7d %8ld %7d %10d\n", std::string(kColourClassNames[c]).c_str(),
                  r.regions[c], r.pixels[c], r.table.cells[c], r.table.contested[c]);
    o << line;
  }
  o << "cells claimed by two classes or more: " << r.table.contested_total << "\n";
  return o.str();
}

}  // namespace activa::perception
