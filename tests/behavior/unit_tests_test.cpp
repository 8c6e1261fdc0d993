// `activa test` (issue 17): a behaviour's *.test.yaml runs the machine alone among stubs on a
// simulated clock; a failing expectation is located with expected and actual; a test file
// naming what does not exist is a located error; nothing is left running.
#include "engine/language/behavior_test.hpp"
#include "engine/language/catalogue.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_components.hpp"
#include "tests/support/text.hpp"

namespace activa::test {
namespace {

const char* kDrive = R"Y(component: Drive
rate_hz: 10
params:
  threshold: {type: number, default: 0.5, min: 0, max: 1}
vars:
  goes: {type: number, default: 0}
initial: Wait
states:
  Wait:
    activate: {Sensor: {}}
    transitions: [{to: Go, when: "Sensor.x > params.threshold", for: 0.2}]
  Go:
    activate:
      Sensor: {}
      Motor: {speed: "Sensor.x", mode: fast}
    on_enter: [{set: goes, to: "goes + 1"}]
    transitions: [{to: Wait, when: "not Sensor.seen"}]
)Y";

Catalogue components() {
  Catalogue c;
  c.add(Catalogue::describe(Sensor()));
  c.add(Catalogue::describe(Motor()));
  return c;
}

BehaviorTestReport run(const TempDir& dir, const std::string& test, bool go = true) {
  dir.write("drive.yaml", kDrive);
  const std::string path = dir.write("drive.test.yaml", test);
  return check_behavior_test(test, path, components(), go);
}

TEST(BehaviorUnitTests, PassingCasesPass) {
  TempDir dir;
  const BehaviorTestReport r = run(dir, R"Y(cases:
  - name: goes after 0.2 s above the threshold
    stubs:
      - {at: 0, Sensor: {x: 0.7, seen: true}}
      - {at: 1, Sensor: {seen: false}}
    expect:
      - {at: 0.15, state: Wait, vars: {goes: 0}, active: {Sensor: {}}}
      - at: 0.25
        state: Go
        vars: {goes: 1}
        outputs: {state_time: 0}
        active: {Sensor: {}, Motor: {speed: 0.7, mode: fast, on: false}}
      - {at: 1.05, state: Wait, vars: {goes: 1}}
  - name: a param raises the threshold
    params: {threshold: 0.8}
    stubs: [{at: 0, Sensor: {x: 0.7, seen: true}}]
    expect: [{at: 2, state: Wait}]
)Y");
  EXPECT_EQ(r.cases, 2);
  EXPECT_EQ(r.failed, 0) << to_text(r.diagnostics);
  EXPECT_TRUE(r.diagnostics.empty()) << to_text(r.diagnostics);
}

TEST(BehaviorUnitTests, AFailureSaysWhereWhatAndWhen) {
  TempDir dir;
  const BehaviorTestReport r = run(dir, R"Y(cases:
  - name: wrong on purpose
    stubs: [{at: 0, Sensor: {x: 0.7, seen: true}}]
    expect:
      - at: 0.15
        state: Go
      - at: 0.5
        vars: {goes: "> 1"}
        active: {Sensor: {}, Motor: {speed: "< 0.5", mode: slow}}
      - at: 0.6
        active: {Motor: {}}
)Y");
  EXPECT_EQ(r.cases, 1);
  EXPECT_EQ(r.failed, 1);
  const std::string t = to_text(r.diagnostics);
  EXPECT_TRUE(contains(t, "drive.test.yaml:6:16: error: expected state Go, actual Wait at 0.15 s in case 'wrong on purpose'")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:8:22: error: expected var goes > 1, actual 1 at 0.5 s")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:9:45: error: expected Motor.speed < 0.5, actual 0.7 at 0.5 s")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:9:60: error: expected Motor.mode = slow, actual fast at 0.5 s")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:11:9: error: expected the activation set to be exactly what active: lists; "
                          "missing none, not listed Sensor (it holds Motor, Sensor)")) << t;
}

TEST(BehaviorUnitTests, NamesThatDoNotExistAreLocatedErrors) {
  TempDir dir;
  const BehaviorTestReport r = run(dir, R"Y(cases:
  - name: typos
    params: {treshold: 1}
    stubs: [{at: 0, Sensor: {z: 1, side: up}, Camera: {x: 1}, Drive: {goes: 1}}]
    expect:
      - at: 1
        state: Going
        outputs: {speed: 1}
        vars: {gone: 1}
        active: {Motor: {sped: 1, on: maybe}}
)Y", false);
  const std::string t = to_text(r.diagnostics);
  EXPECT_TRUE(contains(t, "drive.test.yaml:3:14: error: Drive has no param 'treshold'")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:4:30: error: Sensor has no output 'z' (outputs: x, seen, side)")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:4:42: error: 'up' is not one of Sensor.side's values (none, left, right)")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:4:56: error: no component 'Camera' to stub")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:4:71: error: the machine under test cannot be stubbed")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:7:16: error: no state 'Going' in Drive")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:8:19: error: Drive has no output 'speed'")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:9:16: error: Drive has no var 'gone'")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:10:26: error: Motor has no input 'sped'")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:10:39: error: Motor.on is bool: expected true or false, found 'maybe'")) << t;
}

TEST(BehaviorUnitTests, ABrokenFileOrBehaviourIsAnErrorNotACrash) {
  TempDir dir;
  std::string t = to_text(run(dir, "cases:\n  - name: a\n    expect: [{at: -1, stat: A}]\n").diagnostics);
  EXPECT_TRUE(contains(t, "drive.test.yaml:3:19: error: at: must be between 0 and 3600 seconds")) << t;
  EXPECT_TRUE(contains(t, "drive.test.yaml:3:23: error: unknown key 'stat' in an expectation")) << t;
  const std::string path = dir.write("other.test.yaml", "behavior: missing.yaml\ncases: [{name: a, expect: [{at: 1}]}]\n");
  t = to_text(check_behavior_test("behavior: missing.yaml\ncases: [{name: a, expect: [{at: 1}]}]\n", path, components(), true).diagnostics);
  EXPECT_TRUE(contains(t, "missing.yaml")) << t;
  EXPECT_TRUE(contains(t, "error:")) << t;
  dir.write("drive.yaml", "component: Drive\ninitial: A\nstates:\n  A: {transitions: [{to: B, when: \"x >\"}]}\n");
  const std::string p2 = dir.file("drive.test.yaml");
  const BehaviorTestReport r = check_behavior_test("cases: [{name: a, expect: [{at: 1}]}, {name: b, expect: [{at: 1}]}]\n", p2, components(), true);
  EXPECT_EQ(r.failed, 2);
  t = to_text(r.diagnostics);
  EXPECT_TRUE(contains(t, "drive.yaml:4:")) << t;
}

}  // namespace
}  // namespace activa::test
