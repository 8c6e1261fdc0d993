// `activa check` on every kind of user file: one bad file per problem under tests/data/bad/<kind>/,
// each with its exact first finding (file:line:col and message) and how many findings in all;
// folders searched recursively; no file at all is an error; the shipped files are all clean.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/checker/check_helpers.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/check/user_files.hpp"

namespace activa::test {
namespace {

using tools::check_user_files;
using tools::FileKind;

struct BadCase {
  std::string file;     // under tests/data/bad/
  std::string first;    // the first finding, str() without the bad file's folder
  std::size_t count;    // findings in all
};

const std::string kDecimal = " (write numbers in decimal: 0x, 0o and 0b are not read)";

const std::vector<BadCase>& cases() {
  static const std::vector<BadCase> c = {
      {"movement/hex_angle.mov", "hex_angle.mov:3:1: error: expected an angle in degrees, found '0x10'" + kDecimal, 1},
      {"movement/infinite_time.mov",
       "infinite_time.mov:4:1: error: expected a time in seconds, found '.inf' (not a finite number)", 1},
      {"movement/nul_byte.mov", "nul_byte.mov:2:5: error: NUL byte: a file must be text", 1},
      {"scenario/device_config.yaml",
       "/dev/zero: error: not a regular file (a device, a pipe or a socket cannot be read as a file)", 1},
      {"scenario/hex_seed.yaml", "hex_seed.yaml:1:7: error: seed must be a non-negative integer" + kDecimal, 1},
      {"scenario/infinite_duration.yaml", "infinite_duration.yaml:2:11: error: expected a finite number, found '.inf'", 1},
      {"scenario/nan_pose.yaml", "nan_pose.yaml:2:12: error: expected a finite number, found '.nan'", 1},
      {"scenario/second_document.yaml",
       "second_document.yaml:3:1: error: a second YAML document: a file holds one (remove the '---' line and what "
       "follows)",
       1},
      {"calibration/hex_radius.yaml", "hex_radius.yaml:3:13: error: radius must be an integer, got '0x8'" + kDecimal, 1},
      {"calibration/infinite_threshold.yaml",
       "infinite_threshold.yaml:3:21: error: goal_min_density must be a finite number, got '-.inf'", 1},
      {"calibration/latin1.yaml", "latin1.yaml:1:12: error: invalid UTF-8 (byte 0xf3): a file must be UTF-8 text", 1},
      {"calibration/nan_threshold.yaml",
       "nan_threshold.yaml:3:21: error: ball_min_density must be a finite number, got 'nan'", 1},
      {"robot/hex_fps.yaml", "hex_fps.yaml:30:8: error: expected a number, found '0x1E'" + kDecimal, 1},
      {"robot/huge_camera.yaml", "huge_camera.yaml:28:3: error: image width and height must be at most 4096", 1},
      {"robot/typo_key.yaml",
       "typo_key.yaml:114:3: error: unknown key 'noise_perod' in walk (expected one of: max_forward, max_sideways, "
       "max_turn, max_accel_forward, max_accel_sideways, max_accel_turn, noise_relative, noise_turn_drift, "
       "noise_period)",
       1},
      {"field/typo_key.yaml",
       "typo_key.yaml:4:1: error: unknown key 'nmae' (expected one of: name, length, width, line_width, border, "
       "centre_circle_radius, penalty_area, goal, goals, ball)",
       1},
      {"field/yes_boolean.yaml", "yes_boolean.yaml:11:12: error: 'enabled' must be true or false", 1},
      {"sim/hex_colour.yaml", "hex_colour.yaml:23:10: error: expected a number, found '0xFF'" + kDecimal, 1},
      {"sim/typo_key.yaml", "typo_key.yaml:9:3: error: unknown key 'gamma' in image (expected one of: noise_sigma, gain)", 1},
      {"player/typo_key.yaml",
       "typo_key.yaml:4:3: error: unknown key 'adress' in gamecontroller (expected one of: address, port, return_port)", 1},
      {"player/hex_port.yaml", "hex_port.yaml:3:24: error: 'port' must be an integer" + kDecimal, 1},
      {"scenario/game_typo_key.yaml",
       "game_typo_key.yaml:5:43: error: unknown key 'sec' in penalise (expected one of: penalty, secs)", 1},
      {"scenario/game_hex_half.yaml", "game_hex_half.yaml:2:11: error: expected a number, found '0x258'" + kDecimal, 1},
      {"scenario/game_infinite_set.yaml", "game_infinite_set.yaml:3:10: error: expected a finite number, found '.inf'", 1},
      {"camera/typo_key.yaml",
       "typo_key.yaml:3:3: error: unknown key 'exposre' in top (expected one of: auto_exposure, auto_white_balance, "
       "brightness, contrast, exposure, gain, hue, saturation, white_balance)",
       1},
      {"camera/out_of_range.yaml",
       "out_of_range.yaml:3:9: error: 'gain' is 300, out of the camera's range [32, 255] (analogue gain in 32nds (32: 1x))",
       1},
      {"camera/not_whole.yaml", "not_whole.yaml:1:19: error: 'brightness' must be an integer", 2},
      {"door/billion_laughs.yaml",
       "billion_laughs.yaml:6:6: error: YAML anchors (&name) are not allowed: write the value out", 1},
      {"door/deep_nesting.yaml", "deep_nesting.yaml:5:37: error: lists and mappings nested deeper than 32 levels", 1},
      {"door/forged_lines.yaml",
       "forged_lines.yaml:7:14: error: transition to undefined state 'Nowhere\\nbehaviors/x.yaml:1:1: error: "
       "forged\\x1b[2K'",
       1},
      {"door/latin1.yaml", "latin1.yaml:2:15: error: invalid UTF-8 (byte 0xe9): a file must be UTF-8 text", 1},
      {"door/nul_byte.yaml", "nul_byte.yaml:2:13: error: NUL byte: a file must be text", 1},
      {"door/second_document.yaml",
       "second_document.yaml:5:1: error: a second YAML document: a file holds one (remove the '---' line and what "
       "follows)",
       1},
  };
  return c;
}

// str() without the folder of the bad file (it depends on the checkout); other files whole.
std::string from_name(const Diagnostic& d, const std::string& bad_file) {
  const std::string s = d.str();
  const std::string folder = std::filesystem::path(bad_file).parent_path().string() + "/";
  return s.rfind(folder, 0) == 0 ? s.substr(folder.size()) : s;
}

TEST(UserFiles, EachBadFileReportsItsFindingAtTheRightPlace) {
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.file);
    const std::string path = data_file("bad/" + c.file);
    const auto r = check_user_files({path});
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_EQ(from_name(r.diagnostics.front(), path), c.first) << to_text(r.diagnostics);
    EXPECT_EQ(r.diagnostics.size(), c.count) << to_text(r.diagnostics);
    EXPECT_EQ(r.files, 1u);
  }
}

TEST(UserFiles, EveryFileInTheKindFoldersHasAnExpectation) {
  std::set<std::string> covered;
  for (const auto& c : cases()) covered.insert(c.file);
  std::size_t n = 0;
  for (const auto& dir : std::filesystem::directory_iterator(data_file("bad"))) {
    if (!dir.is_directory()) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
      const std::string rel = dir.path().filename().string() + "/" + e.path().filename().string();
      EXPECT_TRUE(covered.count(rel)) << rel << " is not in the table";
      ++n;
    }
  }
  EXPECT_EQ(n, cases().size());
}

TEST(UserFiles, FoldersAreSearchedRecursively) {
  const auto all = check_user_files({data_file("bad")});
  std::size_t top = 0;
  for (const auto& e : std::filesystem::directory_iterator(data_file("bad"))) top += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(all.files, top + cases().size());
  std::set<std::string> with_findings;
  for (const auto& d : all.diagnostics) with_findings.insert(d.where.file);
  for (const auto& c : cases()) {
    if (c.file == "scenario/device_config.yaml") continue;  // its finding is about /dev/zero
    EXPECT_TRUE(with_findings.count(data_file("bad/" + c.file))) << c.file;
  }
}

TEST(UserFiles, NoFileAtAllIsAnError) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/sub/.hidden");
  std::ofstream(dir.path() + "/sub/.hidden/x.yaml") << "component: X\n";  // hidden: not looked at
  std::ofstream(dir.path() + "/notes.txt") << "not a file activa reads\n";
  const auto r = check_user_files({dir.path()});
  EXPECT_EQ(r.files, 0u);
  ASSERT_EQ(r.diagnostics.size(), 1u) << to_text(r.diagnostics);
  EXPECT_TRUE(r.diagnostics[0].is_error());
  EXPECT_EQ(r.diagnostics[0].str(),
            dir.path() + ": error: no .yaml, .yml or .mov files in this folder (or its subfolders)");
  const auto missing = check_user_files({dir.path() + "/nowhere"});
  ASSERT_EQ(missing.diagnostics.size(), 1u);
  EXPECT_EQ(missing.diagnostics[0].str(), dir.path() + "/nowhere: error: no such file or folder");
}

TEST(UserFiles, AGoodFileInASubfolderIsFoundAndPasses) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/a/b");
  std::filesystem::copy_file(std::string(ACTIVA_SOURCE_DIR) + "/motions/kick_front_left.mov",
                             dir.path() + "/a/b/kick.mov");
  const auto r = check_user_files({dir.path()});
  EXPECT_EQ(r.files, 1u);
  EXPECT_TRUE(r.diagnostics.empty()) << to_text(r.diagnostics);
}

TEST(UserFiles, TheShippedFilesAreClean) {
  const std::string src = ACTIVA_SOURCE_DIR;
  const auto r = check_user_files({src + "/behaviors", src + "/examples", src + "/motions", src + "/platform",
                                   src + "/primitives/vision/calibration", data_file("good"), data_file("scenarios")});
  EXPECT_FALSE(has_errors(r.diagnostics)) << to_text(r.diagnostics);
  EXPECT_GE(r.files, 30u);
}

TEST(UserFiles, KindsAreToldByExtensionAndTopLevelKeys) {
  using tools::kind_of;
  EXPECT_EQ(kind_of("k.mov", "kick\n"), FileKind::Movement);
  EXPECT_EQ(kind_of("b.yaml", "component: X\n"), FileKind::Behavior);
  EXPECT_EQ(kind_of("s.yaml", "seed: 1\nduration: 3\n"), FileKind::Scenario);
  EXPECT_EQ(kind_of("c.yaml", "version: 1\nclasses: {}\n"), FileKind::Calibration);
  EXPECT_EQ(kind_of("a.yaml", "size: [1, 2]\nregions: []\n"), FileKind::Annotations);
  EXPECT_EQ(kind_of("r.yaml", "name: x\nbody: {}\n"), FileKind::RobotConfig);
  EXPECT_EQ(kind_of("f.yaml", "goals: {}\n"), FileKind::FieldConfig);
  EXPECT_EQ(kind_of("p.yaml", "physics_dt: 0.005\n"), FileKind::SimConfig);
  EXPECT_EQ(kind_of("player.yaml", "player_number: 2\nteam_number: 5\n"), FileKind::PlayerConfig);
  EXPECT_EQ(kind_of("g.yaml", "game: {half_s: 300}\n"), FileKind::Scenario);
  EXPECT_EQ(kind_of("cam.yaml", "top: {exposure: 50}\n"), FileKind::CameraSettings);
  EXPECT_EQ(kind_of("x.yaml", "whatever: 1\n"), FileKind::Auto);
}

TEST(UserFiles, AnUnknownKindIsAnErrorAndKindOverridesTheGuess) {
  TempDir dir;
  const std::string f = dir.write("x.yaml", "whatever: 1\n");
  const auto r = check_user_files({f});
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].str(),
            f + ":1:1: error: cannot tell what kind of file this is from its top-level keys (use --kind)");
  const auto as_scenario = check_user_files({f}, FileKind::Scenario);
  ASSERT_EQ(as_scenario.diagnostics.size(), 1u);
  EXPECT_EQ(as_scenario.diagnostics[0].str().rfind(f + ":1:1: error: unknown key 'whatever'", 0), 0u);
}

// A Latin-1 byte used to abort `check --format json` (nlohmann type_error 316).
TEST(UserFiles, JsonOutputIsValidWhateverTheBytes) {
  const auto r = check_user_files({data_file("bad/door/latin1.yaml"), data_file("bad/door/forged_lines.yaml")});
  const nlohmann::json j = nlohmann::json::parse(to_json(r.diagnostics));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["code"], "file.utf8");
  // And a name that is not UTF-8 (from the command line, say) is replaced, not an abort.
  const Diagnostics odd = {error_at({"caf\xe9.yaml", 1, 1}, "bad \xff byte")};
  const nlohmann::json k = nlohmann::json::parse(to_json(odd));
  EXPECT_EQ(k[0]["file"], "caf\xef\xbf\xbd.yaml");
}

}  // namespace
}  // namespace activa::test

namespace activa::test {
namespace {

// A behaviour's unit tests (issue 17): known by their name, checked against the behaviour they
// test without running it; a stub of an output that does not exist is an error at its key.
TEST(UserFiles, ABehaviourTestFileIsCheckedAgainstItsBehaviour) {
  TempDir dir;
  dir.write("look.yaml", "component: Look\ninitial: A\nstates:\n  A:\n    activate: {Perception: {}}\n");
  const std::string test = dir.write("look.test.yaml",
                                     "cases:\n  - name: a\n    stubs: [{at: 0, Perception: {ball_seen: true}}]\n"
                                     "    expect: [{at: 1, state: A}]\n");
  const auto r = check_user_files({dir.path()});
  EXPECT_EQ(r.files, 2u);
  ASSERT_EQ(r.diagnostics.size(), 1u) << to_text(r.diagnostics);
  EXPECT_EQ(from_name(r.diagnostics.front(), test).substr(0, 75),
            "look.test.yaml:3:34: error: Perception has no output 'ball_seen' (outputs: ");
  dir.write("look.test.yaml", "cases:\n  - name: a\n    expect: [{at: 1, state: A}]\n");
  EXPECT_TRUE(check_user_files({dir.path()}).diagnostics.empty());
  EXPECT_TRUE(check_user_files({test}, FileKind::BehaviorTest).diagnostics.empty());
}

}  // namespace
}  // namespace activa::test

namespace activa::test {
namespace {

// A scenario's camera_settings: is checked with it, where the settings file has its errors.
TEST(UserFiles, AScenarioChecksTheCameraSettingsItNames) {
  TempDir dir;
  const std::string cams = dir.write("cams.yaml", "bottom:\n  white_balance: 9000\n");
  const std::string sc = dir.write("s.yaml", "seed: 1\nduration: 3\ncamera_settings: cams.yaml\n");
  const auto r = check_user_files({sc});
  ASSERT_EQ(r.diagnostics.size(), 1u) << to_text(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].str(), cams + ":2:18: error: 'white_balance' is 9000, out of the camera's range [2700, 6500] "
                                           "(Kelvin the light is taken to be)");
  dir.write("cams.yaml", "bottom: {white_balance: 6500}\n");
  EXPECT_FALSE(has_errors(check_user_files({sc}).diagnostics));
}

}  // namespace
}  // namespace activa::test
