#include "engine/language/behavior_test.hpp"

#include <filesystem>

#include "engine/files/yaml_reader.hpp"
#include "engine/language/limits.hpp"

namespace activa {

namespace {

// Times a case may name: a simulated hour is more than any behaviour test needs, and bounds
// how long a hostile file can keep `activa test` busy.
constexpr double kMaxTestSeconds = 3600;

class TestParser {
 public:
  TestParser(const std::string& file, Diagnostics& d) : file_(file), d_(d) {}

  BehaviorTestFile run(const std::string& text) {
    BehaviorTestFile f;
    f.file = file_;
    Result<YAML::Node> doc = parse_yaml(text, file_);
    d_.insert(d_.end(), doc.diagnostics.begin(), doc.diagnostics.end());
    if (!doc.value) return f;
    const YAML::Node& root = *doc.value;
    if (!root.IsMap()) {
      d_.push_back(error_at({file_, 1, 1}, "a behaviour test file is a mapping with cases: (and behavior:, rate_hz:)"));
      return f;
    }
    bool has_cases = false;
    each_entry(root, [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "behavior") {
        if (v.IsScalar() && !v.Scalar().empty()) f.behavior = v.Scalar();
        else error(v, "behavior must be the name of a behaviour file");
        f.behavior_mark = mark(v);
      } else if (k == "rate_hz") {
        if (number(v, "rate_hz", f.rate_hz) && (f.rate_hz < 1 || f.rate_hz > 1000)) {
          error(v, "rate_hz must be between 1 and 1000 Hz");
          f.rate_hz = 100;
        }
      } else if (k == "cases") {
        has_cases = true;
        if (!v.IsSequence() || v.size() == 0)
          error(v, "cases must be a non-empty list");
        else
          for (const auto& c : v) f.cases.push_back(test_case(c));
      } else if (k == "doc") {
      } else {
        error(kn, "unknown key '" + k + "' (expected behavior, rate_hz, cases, doc)");
      }
    });
    if (!has_cases) error(SourceMark{file_, 1, 1}, "missing cases:");
    if (f.behavior.empty()) {
      // NAME.test.yaml tests NAME.yaml
      std::string name = std::filesystem::path(file_).filename().string();
      const std::string suffix = ".test.yaml";
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        f.behavior = name.substr(0, name.size() - suffix.size()) + ".yaml";
      else if (!root["behavior"])
        error(SourceMark{file_, 1, 1}, "missing behavior: (the file is not named NAME.test.yaml)");
      f.behavior_mark = {file_, 1, 1};
    }
    if (!f.behavior.empty() && std::filesystem::path(f.behavior).is_relative())
      f.behavior = (std::filesystem::path(file_).parent_path() / f.behavior).string();
    return f;
  }

 private:
  SourceMark mark(const YAML::Node& n) const { return source_mark(n.Mark(), file_); }
  void error(const YAML::Node& n, std::string m) { d_.push_back(error_at(mark(n), std::move(m))); }
  void error(const SourceMark& at, std::string m) { d_.push_back(error_at(at, std::move(m))); }

  bool number(const YAML::Node& n, const char* what, double& out) {
    const NumberProblem p = n.IsScalar() && is_plain(n) ? read_number(n.Scalar(), out) : NumberProblem::NotANumber;
    if (p == NumberProblem::None) return true;
    error(n, std::string(what) + " must be a number" + number_hint(p));
    return false;
  }

  bool time(const YAML::Node& n, double& out) {
    if (!number(n, "at", out)) return false;
    if (out >= 0 && out <= kMaxTestSeconds) return true;
    error(n, "at: must be between 0 and " + std::to_string(static_cast<int>(kMaxTestSeconds)) + " seconds");
    return false;
  }

  TestValue value(const YAML::Node& n) {
    TestValue v;
    v.mark = mark(n);
    if (!n.IsScalar()) {
      error(n, "a value must be a number, true/false, an enum's choice or a comparison such as \"> 0\"");
      return v;
    }
    v.text = n.Scalar();
    v.plain = is_plain(n);
    return v;
  }

  std::vector<TestPort> ports(const YAML::Node& n, const char* what) {
    std::vector<TestPort> out;
    if (!n.IsMap()) {
      if (!n.IsNull()) error(n, std::string(what) + " must be a mapping of names to values");
      return out;
    }
    each_entry(n, [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) { out.push_back({k, mark(kn), value(v)}); });
    return out;
  }

  TestCase test_case(const YAML::Node& n) {
    TestCase c;
    c.mark = mark(n);
    if (!n.IsMap()) {
      error(n, "a case is a mapping with name:, stubs: and expect:");
      return c;
    }
    bool has_expect = false;
    each_entry(n, [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "name") {
        if (v.IsScalar()) c.name = v.Scalar();
        else error(v, "name must be a string");
      } else if (k == "params") {
        c.params = ports(v, "params");
      } else if (k == "stubs") {
        if (!v.IsSequence()) {
          if (!v.IsNull()) error(v, "stubs must be a list of {at: <s>, <Component>: {<output>: <value>}}");
        } else {
          for (const auto& s : v) stubs(s, c.stubs);
        }
      } else if (k == "expect") {
        has_expect = true;
        if (!v.IsSequence() || v.size() == 0)
          error(v, "expect must be a non-empty list of {at: <s>, state:, outputs:, vars:, active:}");
        else
          for (const auto& e : v) c.expect.push_back(expectation(e));
      } else if (k == "doc") {
      } else {
        error(kn, "unknown key '" + k + "' in a case (expected name, params, stubs, expect, doc)");
      }
    });
    if (c.name.empty()) error(n, "a case needs name:");
    if (!has_expect) error(n, "a case needs expect:");
    return c;
  }

  void stubs(const YAML::Node& n, std::vector<TestStub>& out) {
    if (!n.IsMap()) {
      error(n, "a stub is {at: <s>, <Component>: {<output>: <value>}}");
      return;
    }
    double at = 0;
    if (!n["at"]) error(n, "a stub needs at: <seconds>");
    else time(n["at"], at);
    each_entry(n, [&](const std::string& k, const YAML::Node&, const YAML::Node& v) {
      if (k == "at") return;
      if (!v.IsMap()) {
        error(v, "the outputs of " + k + " must be a mapping of output names to values");
        return;
      }
      each_entry(v, [&](const std::string& o, const YAML::Node& on, const YAML::Node& ov) {
        out.push_back({at, k, o, value(ov), mark(on)});
      });
    });
  }

  TestExpectation expectation(const YAML::Node& n) {
    TestExpectation e;
    e.mark = mark(n);
    if (!n.IsMap()) {
      error(n, "an expectation is {at: <s>, state:, outputs:, vars:, active:}");
      return e;
    }
    if (!n["at"]) error(n, "an expectation needs at: <seconds>");
    each_entry(n, [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "at") {
        time(v, e.at);
      } else if (k == "state") {
        if (v.IsScalar() && !v.Scalar().empty()) e.state = v.Scalar();
        else error(v, "state must be the name of a state");
        e.state_mark = mark(v);
      } else if (k == "outputs") {
        e.outputs = ports(v, "outputs");
      } else if (k == "vars") {
        e.vars = ports(v, "vars");
      } else if (k == "active") {
        e.has_active = true;
        e.active_mark = mark(kn);
        if (!v.IsMap()) {
          if (!v.IsNull()) error(v, "active must be a mapping of components to the modulations expected");
          return;
        }
        each_entry(v, [&](const std::string& c, const YAML::Node& cn, const YAML::Node& cv) {
          e.active.push_back({c, mark(cn), ports(cv, "the modulations of an active component")});
        });
      } else {
        error(kn, "unknown key '" + k + "' in an expectation (expected at, state, outputs, vars, active)");
      }
    });
    return e;
  }

  const std::string& file_;
  Diagnostics& d_;
};

}  // namespace

BehaviorTestFile parse_behavior_test(const std::string& text, const std::string& file, Diagnostics& diags) {
  return TestParser(file, diags).run(text);
}

}  // namespace activa
