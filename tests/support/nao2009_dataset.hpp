// The real Nao frames of ../shared/datasets/nao-2009 (next to the repository): where they are,
// and readers for its INDEX.tsv and labels-dev.tsv. Tests that use them skip without the folder.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace activa::test {

inline const std::string kData = std::string(ACTIVA_SOURCE_DIR) + "/../shared/datasets/nao-2009";

#define ACTIVA_SKIP_WITHOUT_DATASET()                                                                           \
  do {                                                                                                          \
    if (!std::filesystem::exists(::activa::test::kData + "/INDEX.tsv"))                                  \
      GTEST_SKIP() << "shared dataset not found at " << ::activa::test::kData << ": skipping";          \
  } while (0)

inline std::vector<std::vector<std::string>> read_tsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) cols.push_back(c);
    rows.push_back(cols);
  }
  return rows;
}

struct IndexRow {
  std::string frame, split, ball, blue_goal, what;
};

// The bh2009 frames of INDEX.tsv (the yellow-goal image has no YUYV frame).
inline std::vector<IndexRow> read_index() {
  std::vector<IndexRow> out;
  for (const auto& r : read_tsv(kData + "/INDEX.tsv"))
    if (r.size() >= 10 && r[0].rfind("bh2009_", 0) == 0) out.push_back({r[0], r[1], r[6], r[8], r[9]});
  return out;
}

struct BallLabel {
  bool visible = false;
  double cx = 0, cy = 0;  // preview pixels (320x240): x in the 640-wide frame is 2 * cx
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool cut = false;
  // The ball is round: a box cut by the border keeps its full width across, so height / width
  // is the share of the ball in view.
  double in_view() const { return cut ? double(y1 - y0 + 1) / (x1 - x0 + 1) : 1.0; }
};

inline std::map<std::string, BallLabel> read_labels() {
  std::map<std::string, BallLabel> out;
  for (const auto& r : read_tsv(kData + "/labels-dev.tsv")) {
    if (r.size() < 9) continue;
    BallLabel l;
    l.visible = r[1] == "1";
    if (l.visible) {
      l.x0 = std::stoi(r[2]), l.y0 = std::stoi(r[3]), l.x1 = std::stoi(r[4]), l.y1 = std::stoi(r[5]);
      l.cx = std::stod(r[6]), l.cy = std::stod(r[7]);
    }
    l.cut = r[8] == "1";
    out[r[0]] = l;
  }
  return out;
}

inline std::string frame_path(const std::string& frame) { return kData + "/frames/" + frame + ".yuyv"; }

}  // namespace activa::test
