// Running a behaviour's unit tests: the machine alone in an engine of stubs, on a simulated clock.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/core/engine.hpp"
#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "engine/language/behavior_check.hpp"
#include "engine/language/behavior_events.hpp"
#include "engine/language/behavior_test.hpp"
#include "engine/language/catalogue.hpp"
#include "engine/language/fsm_component.hpp"
#include "engine/language/internal/fsm_program.hpp"

namespace activa {

namespace {

// A component with another's ports and no behaviour: what the test sets is what it outputs,
// what the machine modulates stays in its inputs for the test to read.
class Stub final : public Component {
 public:
  explicit Stub(const ComponentInfo& info) : Component(info.name, 100) {
    for (const auto& p : info.inputs) declare_input(p);
    for (const auto& p : info.outputs) declare_output(p);
  }
  void set(int i, double v) { set_output(i, v); }
  void step(const Context&) override {}
};

// An expected value against a port's spec: a constant of its type or, for numbers, a comparison.
struct Expected {
  enum class Op { Eq, Lt, Le, Gt, Ge, Near } op = Op::Eq;
  double value = 0;
  bool ok = false;
  std::string text;  // as written, for messages
};

constexpr double kEqualWithin = 1e-6, kNearWithin = 1e-3;

// Reads `v` as a value of `spec`; an error (located at the value) if it cannot be one.
Expected expected_of(const TestValue& v, const PortSpec& spec, const std::string& what, Diagnostics& d) {
  Expected e;
  e.text = v.text;
  auto fail = [&](const std::string& why) { d.push_back(error_at(v.mark, why)); };
  switch (spec.type) {
    case PortType::Bool: {
      const auto b = v.plain ? read_bool(v.text) : std::nullopt;
      if (!b) {
        fail(what + " is bool: expected true or false, found '" + v.text + "'");
        return e;
      }
      e.value = *b ? 1 : 0;
      break;
    }
    case PortType::Enum: {
      const int c = spec.choice_index(v.text);
      if (c < 0) {
        std::string choices;
        for (const auto& x : spec.choices) choices += (choices.empty() ? "" : ", ") + x;
        fail("'" + v.text + "' is not one of " + what + "'s values (" + choices + ")");
        return e;
      }
      e.value = c;
      break;
    }
    case PortType::Number: {
      std::string_view s = v.text;
      auto take = [&](std::string_view op, Expected::Op o) {
        if (s.substr(0, op.size()) != op) return false;
        e.op = o;
        s.remove_prefix(op.size());
        return true;
      };
      take(">=", Expected::Op::Ge) || take("<=", Expected::Op::Le) || take(">", Expected::Op::Gt) ||
          take("<", Expected::Op::Lt) || take("~", Expected::Op::Near);
      while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
      if ((e.op == Expected::Op::Eq && !v.plain) || read_number(s, e.value) != NumberProblem::None) {
        fail(what + " is a number: expected a number or a comparison (> 0, <= -0.5, ~ 0.3), found '" + v.text + "'");
        return e;
      }
      break;
    }
  }
  e.ok = true;
  return e;
}

bool holds(const Expected& e, const PortSpec& spec, double actual) {
  if (spec.type != PortType::Number) return std::lround(actual) == std::lround(e.value);
  switch (e.op) {
    case Expected::Op::Eq: return std::fabs(actual - e.value) <= kEqualWithin * std::max(1.0, std::fabs(e.value));
    case Expected::Op::Near: return std::fabs(actual - e.value) <= kNearWithin;
    case Expected::Op::Lt: return actual < e.value;
    case Expected::Op::Le: return actual <= e.value;
    case Expected::Op::Gt: return actual > e.value;
    case Expected::Op::Ge: return actual >= e.value;
  }
  return false;
}

// More digits than PortSpec::format: "expected ~ -52.54, actual -52.54" would say nothing.
std::string actual_text(const PortSpec& spec, double v) {
  if (spec.type != PortType::Number) return spec.format(v);
  char b[32];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}

std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", t);
  return b;
}

class CaseRun {
 public:
  CaseRun(const BehaviorTestFile& f, const TestCase& c, const BehaviorDef& def, const Catalogue& cat, Diagnostics& d)
      : f_(f), c_(c), def_(def), cat_(cat), d_(d) {}

  // Resolves every name the case uses (errors into d_); with `run`, runs it. False on any error
  // or failed expectation.
  bool compiled() const { return program_ != nullptr; }

  bool go(bool run) {
    const std::size_t before = d_.size();
    LuaSandbox::Limits limits;
    limits.clock = [] { return Nanos{0}; };  // the instruction limit stops a runaway, never the load of the machine
    program_ = compile_behavior(def_, cat_, d_, limits);
    if (!program_) return false;
    engine_ = std::make_unique<Engine>(clock_, EngineOptions{f_.rate_hz});
    for (const auto& [name, info] : cat_.all())
      if (name != def_.component) engine_->add(std::make_unique<Stub>(info));
    fsm_ = static_cast<FsmComponent*>(&engine_->add(std::make_unique<FsmComponent>(program_)));
    if (!program_->link(*engine_, d_)) return false;
    events_.on_diagnostic = [this](const Diagnostic& x) {
      Diagnostic e = x;
      e.message += " (in case '" + c_.name + "')";
      d_.push_back(e);
    };
    engine_->provide(&events_);
    resolve();
    if (has_errors(Diagnostics(d_.begin() + static_cast<long>(before), d_.end()))) return false;
    if (!run) return true;
    return play() && !has_errors(Diagnostics(d_.begin() + static_cast<long>(before), d_.end()));
  }

 private:
  struct Stubbed {
    double at;
    Stub* stub;
    int index;
    double value;
  };
  struct Check {
    const TestExpectation* e;
    std::vector<std::pair<const TestPort*, std::pair<int, Expected>>> outputs, vars;
    std::vector<std::pair<const TestActivation*, Component*>> active;
    std::vector<std::pair<const TestPort*, std::pair<int, Expected>>> inputs;  // of active, in order
    std::vector<std::size_t> inputs_of;  // per active entry: its first index in inputs
  };

  void error(const SourceMark& at, const std::string& m) { d_.push_back(error_at(at, m)); }

  void resolve() {
    for (const auto& p : c_.params) {
      const int i = fsm_->input_index(p.name);
      if (i < 0) {
        error(p.mark, def_.component + " has no param '" + p.name + "'");
        continue;
      }
      const PortSpec& spec = fsm_->inputs()[static_cast<std::size_t>(i)];
      Expected e = expected_of(p.value, spec, "param '" + p.name + "'", d_);
      if (e.ok && e.op != Expected::Op::Eq) error(p.value.mark, "a param is set to a value, not a comparison");
      if (e.ok) fsm_->set_input(i, e.value);
    }
    for (const auto& s : c_.stubs) {
      auto* stub = dynamic_cast<Stub*>(engine_->find(s.component));
      if (!stub) {
        error(s.mark, s.component == def_.component ? "the machine under test cannot be stubbed"
                                                      : "no component '" + s.component + "' to stub");
        continue;
      }
      const int i = stub->output_index(s.output);
      if (i < 0) {
        std::string outs;
        for (const auto& o : stub->outputs()) outs += (outs.empty() ? "" : ", ") + o.name;
        error(s.mark, s.component + " has no output '" + s.output + "' (outputs: " + outs + ")");
        continue;
      }
      Expected e = expected_of(s.value, stub->outputs()[static_cast<std::size_t>(i)], s.component + "." + s.output, d_);
      if (e.ok && e.op != Expected::Op::Eq) error(s.value.mark, "a stub gives a value, not a comparison");
      if (e.ok) stubbed_.push_back({s.at, stub, i, e.value});
    }
    std::stable_sort(stubbed_.begin(), stubbed_.end(), [](const Stubbed& a, const Stubbed& b) { return a.at < b.at; });
    for (const auto& e : c_.expect) checks_.push_back(check(e));
    std::stable_sort(checks_.begin(), checks_.end(), [](const Check& a, const Check& b) { return a.e->at < b.e->at; });
  }

  Check check(const TestExpectation& e) {
    Check c;
    c.e = &e;
    if (!e.state.empty() && program_->state_index(e.state) < 0) error(e.state_mark, "no state '" + e.state + "' in " + def_.component);
    for (const auto& o : e.outputs) {
      const int i = fsm_->output_index(o.name);
      if (i < 0) {
        error(o.mark, def_.component + " has no output '" + o.name + "'");
        continue;
      }
      c.outputs.push_back({&o, {i, expected_of(o.value, fsm_->outputs()[static_cast<std::size_t>(i)], "output '" + o.name + "'", d_)}});
    }
    for (const auto& v : e.vars) {
      const int i = program_->var_index(v.name);
      if (i < 0) {
        error(v.mark, def_.component + " has no var '" + v.name + "'");
        continue;
      }
      c.vars.push_back({&v, {i, expected_of(v.value, program_->vars[static_cast<std::size_t>(i)], "var '" + v.name + "'", d_)}});
    }
    for (const auto& a : e.active) {
      Component* comp = engine_->find(a.component);
      if (!comp || comp == fsm_) {
        error(a.mark, "no component '" + a.component + "' the machine could activate");
        continue;
      }
      c.active.push_back({&a, comp});
      c.inputs_of.push_back(c.inputs.size());
      for (const auto& in : a.inputs) {
        const int i = comp->input_index(in.name);
        if (i < 0) {
          error(in.mark, a.component + " has no input '" + in.name + "'");
          continue;
        }
        c.inputs.push_back({&in, {i, expected_of(in.value, comp->inputs()[static_cast<std::size_t>(i)], a.component + "." + in.name, d_)}});
      }
    }
    c.inputs_of.push_back(c.inputs.size());
    return c;
  }

  // Cycles at the engine's rate; before each, the stubs due by then; after the last cycle at or
  // before an expectation's time, its checks.
  bool play() {
    const Nanos period = engine_->base_period();
    std::size_t next_stub = 0;
    // What holds from time 0 holds when the machine starts: its initial state's on_enter reads it.
    for (; next_stub < stubbed_.size() && stubbed_[next_stub].at <= 0; ++next_stub)
      stubbed_[next_stub].stub->set(stubbed_[next_stub].index, stubbed_[next_stub].value);
    engine_->activate(*fsm_);
    bool passed = true;
    for (const Check& c : checks_) {
      const Nanos until = seconds_to_nanos(c.e->at);
      while (true) {
        if (started_ && clock_.now() + period > until) break;
        if (started_) clock_.advance(period);
        started_ = true;
        for (; next_stub < stubbed_.size() && seconds_to_nanos(stubbed_[next_stub].at) <= clock_.now(); ++next_stub)
          stubbed_[next_stub].stub->set(stubbed_[next_stub].index, stubbed_[next_stub].value);
        engine_->cycle();
      }
      passed = verify(c) && passed;
    }
    return passed;
  }

  bool verify(const Check& c) {
    bool ok = true;
    const std::string when = " at " + seconds(c.e->at) + " in case '" + c_.name + "'";
    auto fail = [&](const SourceMark& at, const std::string& m) {
      error(at, m + when);
      ok = false;
    };
    if (!c.e->state.empty() && fsm_->state_name() != c.e->state)
      fail(c.e->state_mark, "expected state " + c.e->state + ", actual " + (fsm_->active() ? fsm_->state_name() : "(inactive)"));
    auto compare = [&](const TestPort& p, const Expected& e, const PortSpec& spec, double actual, const std::string& what) {
      if (e.ok && !holds(e, spec, actual))
        fail(p.value.mark, "expected " + what + " " + (spec.type == PortType::Number && e.op != Expected::Op::Eq ? "" : "= ") +
                               e.text + ", actual " + actual_text(spec, actual));
    };
    for (const auto& [p, x] : c.outputs)
      compare(*p, x.second, fsm_->outputs()[static_cast<std::size_t>(x.first)], fsm_->output(x.first), "output " + p->name);
    for (const auto& [p, x] : c.vars)
      compare(*p, x.second, program_->vars[static_cast<std::size_t>(x.first)], fsm_->vars()[static_cast<std::size_t>(x.first)], "var " + p->name);
    if (c.e->has_active) {
      std::vector<std::string> held, missing, extra;
      for (const auto& edge : fsm_->held()) held.push_back(edge.child->name());
      for (const auto& [a, comp] : c.active)
        if (!fsm_->holds(*comp)) missing.push_back(a->component);
      for (const auto& h : held) {
        bool listed = false;
        for (const auto& [a, comp] : c.active) listed = listed || a->component == h;
        if (!listed) extra.push_back(h);
      }
      auto list = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
        return s.empty() ? std::string("none") : s;
      };
      std::sort(held.begin(), held.end());
      if (!missing.empty() || !extra.empty())
        fail(c.e->active_mark, "expected the activation set to be exactly what active: lists; missing " + list(missing) +
                                   ", not listed " + list(extra) + " (it holds " + list(held) + ")");
      for (std::size_t k = 0; k < c.active.size(); ++k) {
        Component* comp = c.active[k].second;
        if (!fsm_->holds(*comp)) continue;
        for (std::size_t j = c.inputs_of[k]; j < c.inputs_of[k + 1]; ++j) {
          const auto& [p, x] = c.inputs[j];
          compare(*p, x.second, comp->inputs()[static_cast<std::size_t>(x.first)], comp->input(x.first),
                  comp->name() + "." + p->name);
        }
      }
    }
    return ok;
  }

  const BehaviorTestFile& f_;
  const TestCase& c_;
  const BehaviorDef& def_;
  const Catalogue& cat_;
  Diagnostics& d_;
  std::shared_ptr<FsmProgram> program_;
  SimClock clock_;
  std::unique_ptr<Engine> engine_;
  FsmComponent* fsm_ = nullptr;
  BehaviorEvents events_;
  std::vector<Stubbed> stubbed_;
  std::vector<Check> checks_;
  bool started_ = false;
};

}  // namespace

BehaviorTestReport check_behavior_test(const std::string& text, const std::string& file, const Catalogue& native, bool run) {
  BehaviorTestReport r;
  Diagnostics& d = r.diagnostics;
  const BehaviorTestFile f = parse_behavior_test(text, file, d);
  if (has_errors(d) || f.behavior.empty()) {
    r.cases = static_cast<int>(f.cases.size());
    r.failed = r.cases;
    return r;
  }
  // The behaviour and the others of its folder (the machine may activate them: they are stubs
  // here, with their ports), as the robot would read them.
  Diagnostics read;
  const std::string folder = std::filesystem::path(f.behavior).parent_path().string();
  std::vector<SourceFile> files = read_behavior_files({folder.empty() ? std::string(".") : folder}, read);
  const auto same = [&](const SourceFile& s) {
    std::error_code ec;
    return std::filesystem::equivalent(s.path, f.behavior, ec);
  };
  const auto target = std::find_if(files.begin(), files.end(), same);
  if (target == files.end()) {
    auto t = read_user_file(f.behavior, "cannot read the behaviour under test");
    if (!t) {
      for (auto x : t.diagnostics) {
        x.message += " (named by " + file + ")";
        d.push_back(x);
      }
      r.cases = r.failed = static_cast<int>(f.cases.size());
      return r;
    }
    files.push_back({f.behavior, *t.value});
  }
  std::vector<BehaviorDef> defs;
  defs.reserve(files.size());
  Diagnostics parsed;
  const BehaviorDef* def = nullptr;
  for (const auto& s : files) {
    Diagnostics& into = same(s) ? d : parsed;  // only the tested file's own findings matter here
    defs.push_back(parse_behavior(s.text, s.path, into));
    if (same(s)) def = &defs.back();
  }
  if (!def || has_errors(d)) {
    r.cases = r.failed = static_cast<int>(f.cases.size());
    return r;
  }
  Catalogue cat = native;
  for (const auto& x : defs)
    if (!x.component.empty()) cat.add_behavior(x);
  for (const auto& c : f.cases) {
    ++r.cases;
    CaseRun one(f, c, *def, cat, d);
    if (!one.go(run)) ++r.failed;
    if (!one.compiled()) {  // the behaviour's own errors, said once
      r.failed = r.cases = static_cast<int>(f.cases.size());
      break;
    }
  }
  return r;
}

}  // namespace activa
