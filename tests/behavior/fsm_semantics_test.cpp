// Guard semantics: order, any-state first, hold time, one transition per step, state_time,
// helpers, modulation typing, outputs, nesting.
#include "tests/behavior/fixture.hpp"

namespace activa::test {
namespace {

using Fsm = BehaviorFixture;

TEST_F(Fsm, StateActivatesAndModulatesItsComponents) {
  dir.write("drive.yaml", R"Y(component: Drive
rate_hz: 100
params:
  gain: {type: number, default: 0.5, min: 0, max: 1}
outputs:
  fast: {type: bool, value: "state == 'Go'"}
  level: "Sensor.x * 2"
initial: Wait
states:
  Wait:
    activate:
      Sensor: {}
    transitions:
      - {to: Go, when: "Sensor.x > 0.5"}
  Go:
    activate:
      Sensor: {}
      Motor: {speed: "Sensor.x * params.gain", on: true, mode: fast}
    transitions:
      - {to: Wait, when: "Sensor.x <= 0.5"}
)Y");
  load();
  FsmComponent& drive = fsm("Drive");
  engine.activate(drive);
  cycles(2);
  EXPECT_EQ(drive.state_name(), "Wait");
  EXPECT_TRUE(sensor->active());
  EXPECT_FALSE(motor->active());
  sensor->x.set(0.8);
  cycles(1);
  EXPECT_EQ(drive.state_name(), "Go");
  EXPECT_TRUE(motor->active());
  EXPECT_DOUBLE_EQ(motor->speed, 0.4);
  EXPECT_TRUE(motor->on);
  EXPECT_EQ(motor->mode.get(), Mode::Fast);
  EXPECT_EQ(drive.output(drive.output_index("fast")), 1.0);
  EXPECT_DOUBLE_EQ(drive.output(drive.output_index("level")), 1.6);
  EXPECT_EQ(sensor->starts, 1) << "in both states: never restarted";
  sensor->x.set(0.1);
  cycles(1);
  EXPECT_EQ(drive.state_name(), "Wait");
  EXPECT_FALSE(motor->active());
  EXPECT_EQ(motor->stops, 1);
  EXPECT_EQ(transitions, (std::vector<std::string>{"Drive:->Wait", "Drive:Wait->Go", "Drive:Go->Wait"}));
  EXPECT_TRUE(reported.empty());
}

TEST_F(Fsm, FirstTrueTransitionInFileOrderFires) {
  dir.write("pick.yaml", R"Y(component: Pick
rate_hz: 100
initial: A
states:
  A:
    transitions:
      - {to: B, when: "true"}
      - {to: C, when: "true"}
  B: {}
  C: {}
)Y");
  load();
  engine.activate(fsm("Pick"));
  cycles(1);
  EXPECT_EQ(fsm("Pick").state_name(), "B");
}

TEST_F(Fsm, AnyStateTransitionsAreCheckedFirst) {
  dir.write("safe.yaml", R"Y(component: Safe
rate_hz: 100
initial: Play
any:
  - {to: Fallen, when: "Sensor.seen"}
states:
  Play:
    activate: {Sensor: {}}
    transitions:
      - {to: Other, when: "Sensor.seen"}
  Other:
    activate: {Sensor: {}}
  Fallen:
    activate: {Sensor: {}}
    transitions:
      - {to: Play, when: "not Sensor.seen"}
)Y");
  load();
  engine.activate(fsm("Safe"));
  sensor->seen.set(true);
  cycles(1);
  EXPECT_EQ(fsm("Safe").state_name(), "Fallen");
  cycles(3);
  EXPECT_EQ(fsm("Safe").state_name(), "Fallen") << "an any-transition does not re-enter its own target";
  EXPECT_EQ(transitions.size(), 2u);
}

TEST_F(Fsm, HoldRequiresTheGuardToStayTrue) {
  dir.write("hold.yaml", R"Y(component: Hold
rate_hz: 100
initial: A
states:
  A:
    activate: {Sensor: {}}
    transitions:
      - {to: B, when: "Sensor.seen", for: 0.5}
  B: {}
)Y");
  load();
  engine.activate(fsm("Hold"));
  sensor->seen.set(true);
  cycles(30);  // 0.3 s true
  sensor->seen.set(false);
  cycles(1);  // the hold restarts
  sensor->seen.set(true);
  cycles(50);  // 0.49 s true
  EXPECT_EQ(fsm("Hold").state_name(), "A");
  cycles(2);
  EXPECT_EQ(fsm("Hold").state_name(), "B");
}

TEST_F(Fsm, AtMostOneTransitionPerStep) {
  dir.write("spin.yaml", R"Y(component: Spin
rate_hz: 100
initial: A
states:
  A:
    transitions: [{to: B, when: "true"}]
  B:
    transitions: [{to: A, when: "true"}]
)Y");
  load();
  engine.activate(fsm("Spin"));
  transitions.clear();
  cycles(1);
  EXPECT_EQ(transitions, (std::vector<std::string>{"Spin:A->B"}));
  cycles(1);
  EXPECT_EQ(transitions, (std::vector<std::string>{"Spin:A->B", "Spin:B->A"}));
}

TEST_F(Fsm, StateTimeAndSharedHelpers) {
  dir.write("timer.yaml", R"Y(component: Timer
rate_hz: 10
params:
  wait_s: {type: number, default: 1.0, min: 0, max: 10}
lua: |
  function overdue(limit)
    return state_time >= limit
  end
initial: A
states:
  A:
    transitions:
      - {to: B, when: "overdue(params.wait_s)"}
  B: {}
)Y");
  load();
  FsmComponent& t = fsm("Timer");
  engine.activate(t);
  cycles(99);  // 0.98 s: the 10 Hz steps at 0.0 .. 0.9 s
  EXPECT_EQ(t.state_name(), "A");
  cycles(2);
  EXPECT_EQ(t.state_name(), "B");
}

TEST_F(Fsm, ParamsAreModulationInputsOfTheStateMachine) {
  dir.write("child.yaml", R"Y(component: Child
rate_hz: 100
params:
  go: {type: bool, default: false}
  mode: {type: enum, values: [slow, fast], default: slow}
initial: Idle
states:
  Idle:
    transitions: [{to: Run, when: "params.go and params.mode == 'fast'"}]
  Run:
    activate:
      Motor: {speed: 1}
)Y");
  dir.write("parent.yaml", R"Y(component: Parent
rate_hz: 100
initial: S
states:
  S:
    activate:
      Child: {go: true, mode: fast}
)Y");
  load();
  engine.activate(fsm("Parent"));
  cycles(3);
  EXPECT_EQ(fsm("Child").state_name(), "Run");
  EXPECT_TRUE(motor->active());
  EXPECT_DOUBLE_EQ(motor->speed, 1.0);
  engine.release(fsm("Parent"));
  EXPECT_FALSE(fsm("Child").active());
  EXPECT_FALSE(motor->active()) << "release cascades through state machines";
}

TEST_F(Fsm, ParentReadsAChildStateMachinesOutputs) {
  dir.write("inner.yaml", R"Y(component: Inner
rate_hz: 100
initial: One
states:
  One:
    transitions: [{to: Two, when: "state_time >= 0.05"}]
  Two: {}
)Y");
  dir.write("outer.yaml", R"Y(component: Outer
rate_hz: 100
initial: Watch
states:
  Watch:
    activate: {Inner: {}}
    transitions: [{to: Done, when: "Inner.state == 'Two'"}]
  Done: {}
)Y");
  load();
  engine.activate(fsm("Outer"));
  cycles(10);
  EXPECT_EQ(fsm("Outer").state_name(), "Done");
  EXPECT_FALSE(fsm("Inner").active());
}

TEST_F(Fsm, PerActivationRateOverride) {
  dir.write("rate.yaml", R"Y(component: Rate
rate_hz: 100
initial: A
states:
  A:
    activate:
      Motor: {speed: 0.5, $rate_hz: 20}
)Y");
  load();
  engine.activate(fsm("Rate"));
  cycles(100);
  EXPECT_DOUBLE_EQ(motor->rate_hz(), 20);
  EXPECT_EQ(motor->steps, 20);
  engine.release(fsm("Rate"));
  EXPECT_DOUBLE_EQ(motor->rate_hz(), 100) << "restored when released";
}

}  // namespace
}  // namespace activa::test
