// Hot reload: an edit is checked and swapped in at a cycle boundary; the current state and its
// time are kept, components in both versions keep running untouched, an invalid edit never
// replaces the running version; saves by rename and by truncate are both seen (real inotify).
#include <filesystem>

#include "tests/behavior/fixture.hpp"

namespace activa::test {
namespace {

const char* kDrive = R"Y(component: Drive
rate_hz: 100
params:
  threshold: {type: number, default: 0.5, min: 0, max: 1}
initial: Wait
states:
  Wait:
    activate: {Sensor: {}}
    transitions: [{to: Go, when: "Sensor.x > params.threshold"}]
  Go:
    activate:
      Sensor: {}
      Motor: {speed: 0.5}
    transitions: [{to: Wait, when: "Sensor.x <= params.threshold"}]
)Y";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}

using Reload = BehaviorFixture;

TEST_F(Reload, NewParameterValueIsUsedWithoutRestart) {
  dir.write("drive.yaml", kDrive);
  load();
  FsmComponent& drive = fsm("Drive");
  engine.activate(drive);
  sensor->x.set(0.6);
  cycles(1);
  ASSERT_EQ(drive.state_name(), "Go");
  cycles(50);
  const double time_in_go = drive.output(drive.output_index("state_time"));
  dir.write("drive.yaml", replace(kDrive, "default: 0.5", "default: 0.55"));
  const Diagnostics d = library->reload();
  ASSERT_FALSE(has_errors(d)) << to_text(d);
  EXPECT_EQ(library->generation(), 1u);
  cycles(1);  // swapped at this cycle boundary
  EXPECT_EQ(library->generation(), 2u);
  EXPECT_EQ(drive.state_name(), "Go") << "the state still exists: kept";
  EXPECT_GE(drive.output(drive.output_index("state_time")), time_in_go) << "time in state kept";
  EXPECT_EQ(sensor->starts, 1);
  EXPECT_EQ(motor->starts, 1) << "in both versions: not restarted";
  EXPECT_EQ(transitions.size(), 2u);
  // The edited default is in effect (nobody modulated it): 0.52 is now below the threshold.
  EXPECT_DOUBLE_EQ(drive.input(drive.input_index("threshold")), 0.55);
  sensor->x.set(0.52);
  cycles(1);
  EXPECT_EQ(drive.state_name(), "Wait");
}

TEST_F(Reload, AModulatedParamKeepsItsValue) {
  dir.write("drive.yaml", kDrive);
  load();
  FsmComponent& drive = fsm("Drive");
  engine.activate(drive);
  drive.set_input(drive.input_index("threshold"), 0.8);  // as a parent would
  cycles(1);
  dir.write("drive.yaml", replace(kDrive, "default: 0.5", "default: 0.55"));
  ASSERT_FALSE(has_errors(library->reload()));
  cycles(1);
  EXPECT_DOUBLE_EQ(drive.input(drive.input_index("threshold")), 0.8);
}

TEST_F(Reload, ChangedActivationSetStartsAndStopsOnlyTheDifference) {
  dir.write("drive.yaml", kDrive);
  load();
  engine.activate(fsm("Drive"));
  sensor->x.set(0.6);
  cycles(2);
  ASSERT_TRUE(motor->active());
  // Go no longer uses the Motor.
  dir.write("drive.yaml", replace(kDrive, "      Motor: {speed: 0.5}\n", ""));
  ASSERT_FALSE(has_errors(library->reload()));
  cycles(1);
  EXPECT_FALSE(motor->active());
  EXPECT_EQ(motor->stops, 1);
  EXPECT_TRUE(sensor->active());
  EXPECT_EQ(sensor->starts, 1);
}

TEST_F(Reload, RemovedStateEntersTheInitialState) {
  dir.write("drive.yaml", kDrive);
  load();
  engine.activate(fsm("Drive"));
  sensor->x.set(0.6);
  cycles(2);
  std::string v2 = replace(kDrive, "Go:", "Run:");
  v2 = replace(v2, "to: Go", "to: Run");
  dir.write("drive.yaml", v2);
  ASSERT_FALSE(has_errors(library->reload()));
  cycles(1);
  EXPECT_EQ(fsm("Drive").state_name(), "Run") << "entered Wait, then its guard fired";
  EXPECT_EQ(transitions, (std::vector<std::string>{"Drive:->Wait", "Drive:Wait->Go", "Drive:Go->Wait", "Drive:Wait->Run"}));
  EXPECT_EQ(sensor->starts, 1);
}

TEST_F(Reload, InvalidEditNeverReplacesTheRunningVersion) {
  dir.write("drive.yaml", kDrive);
  load();
  engine.activate(fsm("Drive"));
  sensor->x.set(0.6);
  cycles(2);
  const FsmProgram* running = &fsm("Drive").program();
  for (const std::string& broken : {
           replace(kDrive, "Sensor.x > params.threshold", "Sensor.x >"),  // Lua syntax
           replace(kDrive, "to: Go", "to: Nowhere"),                      // undefined state
           replace(kDrive, "speed: 0.5", "speed: 5"),                     // out of range
           std::string("component: Drive\nstates: [oops"),                // malformed YAML
       }) {
    dir.write("drive.yaml", broken);
    const Diagnostics d = library->reload();
    EXPECT_TRUE(has_errors(d)) << broken;
    for (const auto& x : d) EXPECT_NE(x.str().find("drive.yaml:"), std::string::npos) << x.str();
    cycles(3);
    EXPECT_EQ(&fsm("Drive").program(), running);
    EXPECT_EQ(fsm("Drive").state_name(), "Go");
    EXPECT_TRUE(motor->active());
  }
  EXPECT_EQ(library->generation(), 1u);
}

TEST_F(Reload, DeletingAFileThatIsStillActivatedIsAnInvalidEdit) {
  dir.write("drive.yaml", kDrive);
  dir.write("top.yaml", "component: Top\nrate_hz: 100\ninitial: S\nstates:\n  S:\n    activate: {Drive: {}}\n");
  load();
  engine.activate(fsm("Top"));
  cycles(2);
  std::filesystem::remove(dir.file("drive.yaml"));
  const Diagnostics d = library->reload();
  ASSERT_TRUE(has_errors(d));
  EXPECT_NE(to_text(d).find("top.yaml:6:16: error: unknown component 'Drive'"), std::string::npos) << to_text(d);
  cycles(2);
  EXPECT_TRUE(fsm("Drive").active());
}

TEST_F(Reload, EditsToSeveralFilesLandTogether) {
  dir.write("drive.yaml", kDrive);
  dir.write("top.yaml", "component: Top\nrate_hz: 100\ninitial: S\nstates:\n  S:\n    activate: {Drive: {}}\n");
  load();
  engine.activate(fsm("Top"));
  cycles(2);
  // Top now sets a param that only the new Drive has: valid only together.
  dir.write("drive.yaml", replace(kDrive, "params:\n", "params:\n  boost: {type: bool, default: false}\n"));
  dir.write("top.yaml", "component: Top\nrate_hz: 100\ninitial: S\nstates:\n  S:\n    activate: {Drive: {boost: true}}\n");
  const Diagnostics d = library->reload();
  ASSERT_FALSE(has_errors(d)) << to_text(d);
  cycles(1);
  EXPECT_EQ(library->generation(), 2u);
  FsmComponent& drive = fsm("Drive");
  ASSERT_GE(drive.input_index("boost"), 0);
  EXPECT_DOUBLE_EQ(drive.input(drive.input_index("boost")), 1.0);
}

TEST_F(Reload, UnchangedSaveIsSkippedAndOldProgramsAreFreed) {
  dir.write("drive.yaml", kDrive);
  load();
  engine.activate(fsm("Drive"));
  cycles(1);
  std::weak_ptr<FsmProgram> first = fsm("Drive").program_ptr();
  dir.write("drive.yaml", kDrive);
  library->reload();
  cycles(1);
  EXPECT_EQ(library->generation(), 1u) << "same content: nothing to do";
  dir.write("drive.yaml", replace(kDrive, "rate_hz: 100", "rate_hz: 50"));
  library->reload();
  cycles(1);
  EXPECT_EQ(library->generation(), 2u);
  EXPECT_DOUBLE_EQ(fsm("Drive").rate_hz(), 50);
  EXPECT_FALSE(first.expired()) << "retired, closed by the next reload off the loop";
  dir.write("drive.yaml", kDrive);
  library->reload();
  EXPECT_TRUE(first.expired());
}

TEST_F(Reload, TruncateAndWriteSaveIsSeen) {  // VS Code
  dir.write("drive.yaml", kDrive);
  load();
  dir.write("drive.yaml", replace(kDrive, "rate_hz: 100", "rate_hz: 25"));
  Diagnostics d;
  ASSERT_TRUE(library->wait_and_reload(5000, &d, 20));
  ASSERT_FALSE(has_errors(d)) << to_text(d);
  cycles(1);
  EXPECT_DOUBLE_EQ(fsm("Drive").rate_hz(), 25);
}

TEST_F(Reload, SaveByRenameIsSeen) {  // vim: write a new file, rename it over the old one
  dir.write("drive.yaml", kDrive);
  load();
  dir.write(".drive.yaml.swp", "swap file noise");
  const std::string tmp = dir.write("4913", "vim's probe");
  std::filesystem::remove(tmp);
  std::filesystem::rename(dir.file("drive.yaml"), dir.file("drive.yaml~"));
  dir.write("drive.yaml.new", replace(kDrive, "rate_hz: 100", "rate_hz: 40"));
  std::filesystem::rename(dir.file("drive.yaml.new"), dir.file("drive.yaml"));
  Diagnostics d;
  ASSERT_TRUE(library->wait_and_reload(5000, &d, 20));
  ASSERT_FALSE(has_errors(d)) << to_text(d);
  cycles(1);
  EXPECT_DOUBLE_EQ(fsm("Drive").rate_hz(), 40);
}

TEST_F(Reload, EditorTemporariesAloneAreIgnored) {
  dir.write("drive.yaml", kDrive);
  load();
  dir.write(".drive.yaml.swp", "x");
  dir.write("drive.yaml~", "x");
  EXPECT_FALSE(library->wait_and_reload(100, nullptr, 20));
}

}  // namespace
}  // namespace activa::test
