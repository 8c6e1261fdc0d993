// A behaviour's unit tests (`NAME.test.yaml` beside `NAME.yaml`, run by `activa test`): each
// case stubs the outputs of the components the machine reads as a timeline (time -> values),
// steps the machine alone on a simulated clock (every other component is a stub with the real
// one's ports, so nothing else runs), and asserts its state, outputs, vars and activation set
// (with the modulations it writes) at given times.
//
//   behavior: face_ball.yaml          # default: this file's name without .test
//   rate_hz: 100                      # the engine's cycle rate (default 100)
//   cases:
//     - name: pans left to a ball on the left
//       params: {turn_threshold_deg: 35}
//       stubs:
//         - {at: 0, Perception: {ball_visible: true, ball_x: -0.5}}
//       expect:
//         - at: 0.1
//           state: Track
//           outputs: {turning: false}
//           vars: {orbits: 0}
//           active: {Perception: {stimulus: ball}, Head: {mode: velocity, pan: "< 0"}}
//
// An expected value is a number, true/false, an enum's choice, or a comparison ("> 0",
// "<= -0.5", "~ 0.3" within 0.001). `active:` is the exact set the machine holds.
#pragma once

#include <string>
#include <vector>

#include "engine/files/diagnostic.hpp"

namespace activa {

class Catalogue;

// One value as written: the text, and whether it was plain (a number or true/false unquoted).
struct TestValue {
  std::string text;
  bool plain = false;
  SourceMark mark;
};

struct TestStub {
  double at = 0;
  std::string component, output;
  TestValue value;
  SourceMark mark;  // of the output's key
};

struct TestPort {  // a name -> expected value (an output, a var, a param, an input)
  std::string name;
  SourceMark mark;
  TestValue value;
};

struct TestActivation {
  std::string component;
  SourceMark mark;
  std::vector<TestPort> inputs;
};

struct TestExpectation {
  double at = 0;
  SourceMark mark;
  std::string state;
  SourceMark state_mark;
  std::vector<TestPort> outputs, vars;
  bool has_active = false;
  SourceMark active_mark;
  std::vector<TestActivation> active;
};

struct TestCase {
  std::string name;
  SourceMark mark;
  std::vector<TestPort> params;
  std::vector<TestStub> stubs;  // in file order; applied by time
  std::vector<TestExpectation> expect;
};

struct BehaviorTestFile {
  std::string file;
  std::string behavior;  // the path of the behaviour file under test
  SourceMark behavior_mark;
  double rate_hz = 100;
  std::vector<TestCase> cases;
};

// Parses a test file's text; structural problems come back as diagnostics.
BehaviorTestFile parse_behavior_test(const std::string& text, const std::string& file, Diagnostics& diags);

struct BehaviorTestReport {
  int cases = 0, failed = 0;
  Diagnostics diagnostics;  // located failures (expected and actual), and every error found
};

// Checks a test file against the behaviour it names (compiled with the other behaviours of its
// folder and the registered components `native`): every stubbed output, param, state, output,
// var, component and input it names exists. With `run`, also runs every case.
BehaviorTestReport check_behavior_test(const std::string& text, const std::string& file, const Catalogue& native,
                                       bool run);

}  // namespace activa
