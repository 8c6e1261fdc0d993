// The Manager's colour calibration: strokes -> samples -> table (growing, negatives, undo and
// redo), Save regenerated exactly by `activa calibrate`, located refusals that keep what runs,
// and Apply on a running replay: the table swapped into Perception between two frames, none
// dropped.
#include <gtest/gtest.h>

#include <fstream>
#include <future>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "primitives/calibration_swap.hpp"
#include "primitives/vision/calibrate.hpp"
#include "tests/perception/synthetic_image.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/manager/calibration_session.hpp"
#include "tools/manager/manager_client.hpp"
#include "tools/manager/manager_session.hpp"
#include "tests/manager/replay_fixture.hpp"
#include "tools/runner/replay_run.hpp"

namespace activa::test {
namespace {

using manager::CalibrationSession;
using nlohmann::json;
using perception::ColourClass;
using perception::Yuv;
namespace synth = perception::testing;

// A red robot arm: near the ball's colour, two table cells away in U and V.
Yuv arm() {
  const Yuv o = synth::orange();
  return {o.y, static_cast<std::uint8_t>(o.u + 8), static_cast<std::uint8_t>(o.v - 8)};
}

platform::Frame frame(std::uint64_t seq) {
  synth::SyntheticImage img(80, 60, synth::green());
  img.disc(20, 30, 8, synth::orange());
  img.rect(50, 10, 75, 25, arm());
  platform::Frame f;
  f.width = img.width;
  f.height = img.height;
  f.yuyv = img.yuyv;
  f.camera = platform::CameraId::Top;
  f.seq = seq;
  return f;
}

ColourClass at(const CalibrationSession& s, Yuv c) {
  perception::ColourTable t;
  t.build(s.calibration());
  return t.classify(c.y, c.u, c.v);
}

TEST(CalibrationSession, StrokesGrowNegativesUndoAndRedo) {
  CalibrationSession s("", nullptr);
  ASSERT_FALSE(has_errors(s.set_settings("classes:\n  none: {radius: 0}\n", "settings.yaml")));
  const std::string name = *s.add_frame(frame(3)).value;
  EXPECT_EQ(name, "top-000003");
  EXPECT_EQ(at(s, synth::orange()), ColourClass::None);  // an empty calibration classifies nothing

  // One click on the ball, grown: all of it, none of the carpet.
  const auto n = s.stroke(name, ColourClass::Orange, {20, 30, 1, 16});
  ASSERT_TRUE(n) << n.message();
  EXPECT_GT(*n.value, 150);
  EXPECT_LT(*n.value, 220);
  EXPECT_EQ(at(s, synth::orange()), ColourClass::Orange);
  EXPECT_EQ(at(s, synth::green()), ColourClass::None);
  EXPECT_EQ(at(s, arm()), ColourClass::Orange);  // within the ball's radius: it looks orange

  // The arm, as a negative: its colour stays unclassified, the ball's stays orange.
  ASSERT_TRUE(s.stroke(name, ColourClass::None, {62, 17, 1, 10}));  // grown over the whole arm
  EXPECT_EQ(at(s, arm()), ColourClass::None);
  EXPECT_EQ(at(s, synth::orange()), ColourClass::Orange);
  ASSERT_TRUE(s.stroke(name, ColourClass::Green, {5, 5, 3, 0}));
  EXPECT_EQ(at(s, synth::green()), ColourClass::Green);
  EXPECT_EQ(s.status().strokes, 3);

  ASSERT_TRUE(s.undo());  // the carpet goes
  EXPECT_EQ(at(s, synth::green()), ColourClass::None);
  ASSERT_TRUE(s.undo());  // the negative goes: the arm looks orange again
  EXPECT_EQ(at(s, arm()), ColourClass::Orange);
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(at(s, arm()), ColourClass::None);
  EXPECT_EQ(s.status().redoable, 1);
  ASSERT_TRUE(s.stroke(name, ColourClass::White, {5, 5, 0, 0}));  // a new stroke: no redo left
  EXPECT_FALSE(s.redo());
  EXPECT_EQ(s.status().frames.at(0).strokes, 3);
  ASSERT_TRUE(s.undo() && s.undo() && s.undo());
  EXPECT_FALSE(s.undo());
  EXPECT_EQ(at(s, synth::orange()), ColourClass::None);
}

TEST(CalibrationSession, ADragIsOneStrokeUndoneAsOne) {
  CalibrationSession s("", nullptr);
  const std::string name = *s.add_frame(frame(1)).value;
  const auto click = s.stroke(name, ColourClass::Orange, {12, 30, 1, 0});
  ASSERT_TRUE(s.undo());
  const auto drag = s.stroke(name, ColourClass::Orange, {12, 30, 1, 0}, {{28, 30}});
  ASSERT_TRUE(click && drag);
  EXPECT_EQ(*click.value, 5);
  EXPECT_EQ(*drag.value, 3 * 17 + 2);  // the swept band of 17 columns, with the discs' ends
  EXPECT_EQ(s.status().strokes, 1);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.status().strokes, 0);
  EXPECT_FALSE(s.stroke(name, ColourClass::Orange, {12, 30, 1, 0}, {{28, 30}, {80, 30}}));  // off the frame
  EXPECT_FALSE(s.stroke(name, ColourClass::Orange, {12, 30, 1, 0},
                        std::vector<perception::Pixel>(perception::kMaxDragPoints + 1, {12, 30})));
  EXPECT_EQ(s.status().strokes, 0);
}

TEST(CalibrationSession, RefusesBadStrokesAndSettingsAndKeepsWhatItHad) {
  CalibrationSession s("", nullptr);
  const std::string name = *s.add_frame(frame(1)).value;
  EXPECT_FALSE(s.stroke("top-000009", ColourClass::Orange, {1, 1, 1, 0}));
  EXPECT_FALSE(s.stroke(name, ColourClass::Orange, {80, 1, 1, 0}));
  EXPECT_FALSE(s.stroke(name, ColourClass::Orange, {1, 1, perception::kMaxBrushRadius + 1, 0}));
  EXPECT_FALSE(s.stroke(name, ColourClass::Orange, {1, 1, 1, -1}));
  EXPECT_EQ(s.status().strokes, 0);
  ASSERT_FALSE(has_errors(s.set_settings("classes:\n  orange: {radius: 4}\n", "settings.yaml")));
  const Diagnostics d = s.set_settings("classes:\n  orange: {radius: 4}\n  purple: {radius: 2}\n", "settings.yaml");
  ASSERT_TRUE(has_errors(d));
  EXPECT_NE(to_text(d).find("settings.yaml:3:3: error: unknown colour class 'purple'"), std::string::npos) << to_text(d);
  EXPECT_EQ(s.calibration().classes[perception::index(ColourClass::Orange)].radius, 4);
  platform::Frame odd = frame(2);
  odd.yuyv.pop_back();
  EXPECT_FALSE(s.add_frame(odd));
  EXPECT_FALSE(s.save("x"));  // no folder to save in
}

TEST(CalibrationSession, SaveIsRegeneratedExactlyByActivaCalibrate) {
  TempDir dir;
  CalibrationSession s(dir.path(), nullptr);
  ASSERT_FALSE(has_errors(s.set_settings(
      "classes:\n  none: {radius: 0, min_count: 2}\n  green: {radius: 4, min_count: 3}\n"
      "  blue: {boxes: [{y: [10, 20], u: [200, 255]}]}\ndetector:\n  subsample: [2, 1]\n",
      "settings.yaml")));
  const std::string a = *s.add_frame(frame(1)).value, b = *s.add_frame(frame(2)).value;
  s.add_frame(frame(3));  // never stroked: not saved
  ASSERT_TRUE(s.stroke(a, ColourClass::Orange, {20, 30, 2, 16}));
  ASSERT_TRUE(s.stroke(b, ColourClass::None, {62, 17, 6, 0}));
  ASSERT_TRUE(s.stroke(b, ColourClass::Green, {5, 50, 4, 10}));
  ASSERT_TRUE(s.stroke(b, ColourClass::Orange, {12, 30, 1, 0}, {{28, 30}, {20, 22}}));  // a drag
  ASSERT_TRUE(s.stroke(a, ColourClass::White, {79, 59, 3, 0}));
  ASSERT_TRUE(s.undo());
  EXPECT_FALSE(s.save("../x"));
  const auto saved = s.save("lab");
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(saved->frames_dir), {}), 2);

  const auto rep = perception::calibrate_from_annotations(saved->annotations, "");
  ASSERT_TRUE(rep) << rep.message();
  std::ifstream in(saved->calibration);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(perception::format_calibration_file(*rep.value), text.str());
  // ... and the table the session showed is the one the file makes.
  perception::ColourTable from_file, shown;
  from_file.build(rep->calibration);
  shown.build(s.calibration());
  EXPECT_TRUE(std::equal(shown.data(), shown.data() + perception::ColourTable::kCells, from_file.data()));
  EXPECT_EQ(rep->calibration.detector.step_y, 1);
  EXPECT_EQ(rep->regions[perception::index(ColourClass::Orange)], 2);
  EXPECT_EQ(rep->regions[perception::index(ColourClass::White)], 0);
}

TEST(CalibrationSession, AnnotatedBrushOutsideTheFrameIsLocated) {
  TempDir dir;
  const platform::Frame f = frame(1);
  std::ofstream(dir.file("f.yuyv"), std::ios::binary).write(reinterpret_cast<const char*>(f.yuyv.data()), f.yuyv.size());
  const auto path = dir.write("a.yaml", "size: [80, 60]\nregions:\n  - {frame: f.yuyv, class: orange, brush: [90, 3, 2]}\n"
                                        "  - {frame: f.yuyv, class: orange, brush: [9, 3, 2], grow: 65}\n"
                                        "  - {frame: f.yuyv, class: orange, box: [9, 3, 9, 3], grow: 2}\n"
                                        "  - {frame: f.yuyv, class: orange, brush: [9, 3, 2], drag: [[9, 9], [9, 60]]}\n");
  const auto r = perception::calibrate_from_annotations(path, "");
  ASSERT_FALSE(r);
  const std::string t = r.message();
  EXPECT_NE(t.find("a.yaml:3:43: error: brush centre (90, 3) is outside the 80x60 frame"), std::string::npos) << t;
  EXPECT_NE(t.find("a.yaml:4:60: error: grow must be in [0, 64]"), std::string::npos) << t;
  EXPECT_NE(t.find("a.yaml:5:61: error: 'grow' belongs to a 'brush' region"), std::string::npos) << t;
  EXPECT_NE(t.find("a.yaml:6:69: error: drag point is outside the 80x60 frame"), std::string::npos) << t;
}

TEST(CalibrationSwap, ApplyHandsTheSessionsTableOverAndABadFileChangesNothing) {
  perception::CalibrationSwap swap;
  CalibrationSession s("", &swap);
  perception::Vision vision;
  const std::string name = *s.add_frame(frame(1)).value;
  ASSERT_TRUE(s.stroke(name, ColourClass::Orange, {20, 30, 1, 16}));
  EXPECT_FALSE(swap.take(vision));
  ASSERT_TRUE(s.apply());
  EXPECT_TRUE(swap.take(vision));
  EXPECT_FALSE(swap.take(vision));  // taken once
  EXPECT_EQ(swap.applied(), 1u);
  const Yuv o = synth::orange();
  EXPECT_EQ(vision.table().classify(o.y, o.u, o.v), ColourClass::Orange);

  const auto bad = s.apply_file("version: 1\nclasses:\n  orange:\n    radius: -3\n", "mine.yaml");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("mine.yaml:4:13: error"), std::string::npos) << bad.message();
  EXPECT_FALSE(swap.take(vision));
  EXPECT_EQ(vision.table().classify(o.y, o.u, o.v), ColourClass::Orange);
  EXPECT_EQ(swap.offered(), 1u);
}

// Apply over HTTP on a running replay: the logged ball (a colour no shipped calibration knows)
// is seen from the frame after the swap on, every frame processed.
TEST(ManagerCalibration, ApplySwapsTheTableBetweenTwoFramesOverHttp) {
  ManagedReplay r(cv::Scalar(200, 30, 200));  // a magenta ball
  ASSERT_EQ(r.run.next(), tools::ReplayRun::Outcome::Processed);
  EXPECT_EQ(r.run.output("ball_visible"), 0.0);
  const manager::Answer grabbed = r.while_replaying([&] { return r.client().post("/api/v1/calibration/frames", R"({"camera": "top"})"); });
  ASSERT_EQ(grabbed.status, 200) << grabbed.body;
  const std::string name = grabbed.json()["name"];
  // The camera view's layers: a list of them, or a refusal naming the bad one.
  const manager::Answer layers = r.while_replaying([&] { return r.client().get("/api/v1/cameras/top.png?overlay=horizon,detections"); });
  EXPECT_EQ(layers.status, 200) << layers.body;
  const manager::Answer bogus = r.client().get("/api/v1/cameras/top.png?overlay=horizon,sky");
  EXPECT_EQ(bogus.status, 400);
  EXPECT_NE(bogus.body.find("'sky'"), std::string::npos) << bogus.body;

  // Hostile input: each refused with why, nothing changes.
  const auto c = r.client();
  EXPECT_EQ(c.post("/api/v1/calibration/strokes", R"({"frame": ")" + name + R"(", "class": "purple", "x": 1, "y": 1})").status, 400);
  EXPECT_EQ(c.post("/api/v1/calibration/strokes", R"({"frame": ")" + name + R"(", "class": "orange", "x": -1, "y": 1})").status, 400);
  EXPECT_EQ(c.post("/api/v1/calibration/strokes", R"({"frame": ")" + name + R"(", "class": "orange", "x": 1.5, "y": 1})").status, 400);
  EXPECT_EQ(c.post("/api/v1/calibration/strokes", R"({"frame": ")" + name + R"(", "class": "orange", "x": 999, "y": 1})").status, 400);
  EXPECT_EQ(c.post("/api/v1/calibration/strokes", R"({"frame": "nope", "class": "orange", "x": 1, "y": 1})").status, 400);
  EXPECT_EQ(c.post("/api/v1/calibration/strokes", "[1, 2").status, 400);
  for (const char* drag : {R"("drag": 3)", R"("drag": [[1]])", R"("drag": [[1, -2]])", R"("drag": [[1, 2.5]])",
                           R"("drag": [["1", 2]])", R"("drag": [[1, 99999999999]])", R"("drag": [[400, 2]])"}) {
    const manager::Answer a = c.post("/api/v1/calibration/strokes",
                                     R"({"frame": ")" + name + R"(", "class": "orange", "x": 1, "y": 1, )" + drag + "}");
    EXPECT_EQ(a.status, 400) << drag << ": " << a.body;
  }
  EXPECT_EQ(c.post("/api/v1/calibration/undo", "").status, 409);
  EXPECT_EQ(c.post("/api/v1/calibration/save", R"({"name": "../../etc"})").status, 400);
  EXPECT_EQ(manager::ManagerClient({"127.0.0.1", r.session->port(), "wrong"}).post("/api/v1/calibration/apply", "").status, 401);
  EXPECT_EQ(c.get("/api/v1/calibration").json()["strokes"], 0);

  const manager::Answer st = c.post("/api/v1/calibration/strokes", R"({"frame": ")" + name + R"(", "class": "orange", "x": 160, "y": 150, "radius": 3, "grow": 24})");
  ASSERT_EQ(st.status, 200) << st.body;
  EXPECT_GT(st.json()["pixels"].get<int>(), 500);
  // The carpet too: the ball is looked for under its horizon.
  ASSERT_EQ(c.post("/api/v1/calibration/strokes", R"({"frame": ")" + name + R"(", "class": "green", "x": 40, "y": 40, "radius": 5, "grow": 12})").status, 200);
  const manager::Answer preview = c.get("/api/v1/calibration/frames/" + name + ".png");
  ASSERT_EQ(preview.status, 200);
  EXPECT_FALSE(cv::imdecode(std::vector<unsigned char>(preview.body.begin(), preview.body.end()), cv::IMREAD_COLOR).empty());

  ASSERT_EQ(c.post("/api/v1/calibration/apply", "").status, 202);
  ASSERT_EQ(r.run.next(), tools::ReplayRun::Outcome::Processed);  // the very next frame uses it
  EXPECT_EQ(r.run.output("ball_visible"), 1.0);
  EXPECT_EQ(c.get("/api/v1/calibration").json()["applied"], 1);

  // A broken file: refused where it is wrong, the running table stays.
  const manager::Answer bad = c.put("/api/v1/calibration/table/mine.yaml", "version: 1\nclasses:\n  orange: [\n", "text/yaml");
  EXPECT_EQ(bad.status, 422) << bad.body;
  EXPECT_NE(bad.body.find("mine.yaml:4"), std::string::npos) << bad.body;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(r.run.next(), tools::ReplayRun::Outcome::Processed);
    EXPECT_EQ(r.run.output("ball_visible"), 1.0);
  }
  const manager::Answer saved = c.post("/api/v1/calibration/save", R"({"name": "magenta"})");
  ASSERT_EQ(saved.status, 200) << saved.body;
  EXPECT_TRUE(std::filesystem::exists(r.dir.file("calibration/magenta.yaml")));
  EXPECT_TRUE(std::filesystem::exists(r.dir.file("calibration/magenta.annotations.yaml")));
}

}  // namespace
}  // namespace activa::test
