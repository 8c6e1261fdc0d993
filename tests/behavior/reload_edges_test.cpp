// Hot reload at its edges (issue 10): a deletion is reported as what it is, a save by rename
// with a pause in the middle is waited for, and a reload recompiles only what an edit touched.
#include <atomic>
#include <filesystem>
#include <thread>

#include "tests/behavior/fixture.hpp"

namespace activa::test {
namespace {

const char* kDrive = R"Y(component: Drive
rate_hz: 100
initial: Wait
states:
  Wait:
    activate: {Sensor: {}}
    transitions: [{to: Go, when: "Sensor.x > 0.5"}]
  Go:
    activate:
      Sensor: {}
      Motor: {speed: 0.5}
    transitions: [{to: Wait, when: "Sensor.x <= 0.5"}]
)Y";

const char* kWatch = "component: Watch\nrate_hz: 100\ninitial: A\nstates:\n  A:\n    activate: {Sensor: {}}\n"
                     "    transitions: [{to: B, when: \"Sensor.seen\"}]\n  B: {}\n";

using ReloadEdges = BehaviorFixture;

TEST_F(ReloadEdges, DeletingTheRootBehaviourIsRefusedAndItKeepsRunning) {
  // Before: the reload succeeded ("reloaded") while the deleted machine went on running.
  dir.write("drive.yaml", kDrive);
  load();
  engine.activate(fsm("Drive"));
  sensor->x.set(0.6);
  cycles(2);
  std::filesystem::remove(dir.file("drive.yaml"));
  const Diagnostics d = library->reload();
  ASSERT_TRUE(has_errors(d)) << to_text(d);
  EXPECT_NE(to_text(d).find("drive.yaml: error: no file defines the component 'Drive' any more"), std::string::npos)
      << to_text(d);
  cycles(2);
  EXPECT_TRUE(fsm("Drive").active());
  EXPECT_EQ(fsm("Drive").state_name(), "Go");
  dir.write("drive.yaml", kDrive);  // restored: reloads apply again
  EXPECT_FALSE(has_errors(library->reload()));
}

TEST_F(ReloadEdges, RenamingTheComponentInItsFileIsRefusedToo) {
  dir.write("drive.yaml", kDrive);
  load();
  engine.activate(fsm("Drive"));
  cycles(1);
  std::string renamed = kDrive;
  renamed.replace(renamed.find("Drive"), 5, "Cruise");
  dir.write("drive.yaml", renamed);
  const Diagnostics d = library->reload();
  EXPECT_TRUE(has_errors(d));
  EXPECT_NE(to_text(d).find("'Drive'"), std::string::npos) << to_text(d);
}

TEST_F(ReloadEdges, MovingADefinitionToAnotherFileIsAnEdit) {
  dir.write("drive.yaml", kDrive);
  load();
  std::filesystem::rename(dir.file("drive.yaml"), dir.file("cruise.yaml"));
  const Diagnostics d = library->reload();
  EXPECT_FALSE(has_errors(d)) << to_text(d);
}

TEST_F(ReloadEdges, ASaveByRenameWithAPauseIsWaitedForNotReportedAsADeletion) {
  dir.write("drive.yaml", kDrive);
  load();
  // vim: the old file is renamed away, and only later is the new one written.
  std::filesystem::rename(dir.file("drive.yaml"), dir.file("drive.yaml~"));
  std::atomic<bool> done{false};
  Diagnostics d;
  bool changed = false;
  std::thread watcher([&] {
    changed = library->wait_and_reload(5000, &d, 20, 60000);
    done = true;
  });
  // The debounce is over and the watcher holds the reload back for the missing file: now write
  // it. (Before, the reload ran with the file missing.)
  while (!library->waiting_for_missing_file() && !done) std::this_thread::yield();
  std::string v2 = kDrive;
  v2.replace(v2.find("rate_hz: 100"), 12, "rate_hz: 40");
  dir.write("drive.yaml.new", v2);
  std::filesystem::rename(dir.file("drive.yaml.new"), dir.file("drive.yaml"));
  watcher.join();
  ASSERT_TRUE(changed);
  EXPECT_FALSE(has_errors(d)) << to_text(d);
  cycles(1);
  EXPECT_DOUBLE_EQ(fsm("Drive").rate_hz(), 40);
}

TEST_F(ReloadEdges, AFileThatStaysMissingIsReportedAfterTheGracePeriod) {
  dir.write("drive.yaml", kDrive);
  load();
  std::filesystem::remove(dir.file("drive.yaml"));
  Diagnostics d;
  ASSERT_TRUE(library->wait_and_reload(5000, &d, 20, 50));
  EXPECT_TRUE(has_errors(d));
}

TEST_F(ReloadEdges, OnlyTheEditedFileIsRecompiled) {
  // Before: every reload compiled every file, so one slow lua: block slowed every reload.
  dir.write("drive.yaml", kDrive);
  dir.write("watch.yaml", kWatch);
  load();
  const FsmProgram* drive = &fsm("Drive").program();
  const FsmProgram* watch = &fsm("Watch").program();
  std::string edited = kDrive;
  edited.replace(edited.find("Sensor.x > 0.5"), 14, "Sensor.x > 0.25");
  dir.write("drive.yaml", edited);
  ASSERT_FALSE(has_errors(library->reload()));
  cycles(1);
  EXPECT_NE(&fsm("Drive").program(), drive);
  EXPECT_EQ(&fsm("Watch").program(), watch) << "untouched: the same compiled program";
}

TEST_F(ReloadEdges, AFileIsRecompiledWhenWhatItReadsOfAnotherChanges) {
  // Top reads Drive's state: adding a state to Drive changes what Top compiled against.
  dir.write("drive.yaml", kDrive);
  dir.write("top.yaml", "component: Top\nrate_hz: 100\ninitial: S\nstates:\n  S:\n    activate: {Drive: {}}\n"
                        "    transitions: [{to: T, when: \"Drive.state == 'Go'\"}]\n  T:\n    activate: {Drive: {}}\n");
  dir.write("watch.yaml", kWatch);
  load();
  const FsmProgram* top = &fsm("Top").program();
  const FsmProgram* watch = &fsm("Watch").program();
  dir.write("drive.yaml", std::string(kDrive) + "  Idle: {}\n");
  const Diagnostics d = library->reload();
  ASSERT_FALSE(has_errors(d)) << to_text(d);
  cycles(1);
  EXPECT_NE(&fsm("Top").program(), top) << "depends on Drive's outputs";
  EXPECT_EQ(&fsm("Watch").program(), watch) << "does not";
  engine.activate(fsm("Top"));
  sensor->x.set(0.6);
  cycles(3);
  EXPECT_EQ(fsm("Top").state_name(), "T") << "the recompiled program reads the new Drive";
}

}  // namespace
}  // namespace activa::test
