#include "engine/language/behavior_def.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <sstream>

#include "engine/files/yaml_reader.hpp"
#include "engine/language/limits.hpp"

namespace activa {

namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& file, Diagnostics& d) : text_(text), file_(file), d_(d) {
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i)
      if (i == text.size() || text[i] == '\n') {
        lines_.push_back(text.substr(start, i - start));
        start = i + 1;
      }
  }

  SourceMark mark(const YAML::Node& n) const { return source_mark(n.Mark(), file_); }

  // Where the text of a scalar starts: block scalars (| or >) begin on the next line.
  SourceMark text_mark(const YAML::Node& n) const {
    SourceMark m = mark(n);
    const auto li = static_cast<std::size_t>(m.line - 1);
    if (li < lines_.size() && static_cast<std::size_t>(m.col - 1) < lines_[li].size()) {
      const char c = lines_[li][static_cast<std::size_t>(m.col - 1)];
      if (c == '"' || c == '\'') m.col += 1;  // the text starts after the opening quote
      if ((c == '|' || c == '>') && li + 1 < lines_.size()) {
        const std::string& next = lines_[li + 1];
        m.line += 1;
        m.col = static_cast<int>(next.find_first_not_of(' ')) + 1;
      }
    }
    return m;
  }

  void error(const YAML::Node& n, std::string msg) { d_.push_back(error_at(mark(n), std::move(msg))); }
  void error(const SourceMark& m, std::string msg) { d_.push_back(error_at(m, std::move(msg))); }

  // Iterates a map; a duplicate key (reported by parse_yaml) is read once. A key that is not a
  // name is skipped (Scalar() of a list is "": it would become a state named ''), reported in
  // words naming the map: the finding replaces the YAML layer's general one (replace_key_findings).
  template <class F>
  void each(const YAML::Node& map, const char* what, F&& f) {
    if (!map.IsMap()) {
      if (!map.IsNull()) error(map, std::string(what) + " must be a mapping");
      return;
    }
    for (const auto& kv : map)
      if (!kv.first.IsScalar())
        d_.push_back(error_at(mark(kv.first), std::string("a key in ") + what + " must be a name, not a list or a mapping",
                              "yaml.complex-key"));
    each_entry(map, f);
  }

  bool string_of(const YAML::Node& n, const char* what, std::string& out) {
    if (!n.IsScalar()) {
      error(n, std::string(what) + " must be a string");
      return false;
    }
    out = n.Scalar();
    return true;
  }

  // A name (component, state): a non-empty string.
  bool name_of(const YAML::Node& n, const char* what, std::string& out) {
    if (!string_of(n, what, out)) return false;
    if (out.empty()) {
      error(n, std::string(what) + " must not be empty");
      return false;
    }
    return true;
  }

  static std::string number_text_of(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  // A rate the engine can schedule: its period in nanoseconds must not overflow.
  bool rate_ok(const YAML::Node& n, const char* what, double hz) {
    if (hz >= limits::kMinRateHz && hz <= limits::kMaxRateHz) return true;
    error(n, std::string(what) + " must be between " + number_text_of(limits::kMinRateHz) + " and " +
                 number_text_of(limits::kMaxRateHz) + " Hz");
    return false;
  }

  // Finite and decimal: "nan" would pass every range check.
  bool number_of(const YAML::Node& n, const char* what, double& out) {
    const NumberProblem p = is_plain(n) ? read_number(n.Scalar(), out) : NumberProblem::NotANumber;
    if (p != NumberProblem::None) {
      error(n, std::string(what) + " must be a number" + number_hint(p));
      return false;
    }
    return true;
  }

  bool bool_of(const YAML::Node& n, const char* what, bool& out) {
    if (const auto b = is_plain(n) ? read_bool(n.Scalar()) : std::nullopt) {
      out = *b;
      return true;
    }
    error(n, std::string(what) + " must be true or false");
    return false;
  }

  ValueDef value_of(const YAML::Node& n) {
    ValueDef v;
    v.mark = text_mark(n);
    if (!n.IsScalar()) {
      error(n, "a modulation value must be a number, true/false, or a string (an enum choice or a Lua expression)");
      v.kind = ValueDef::Kind::String;
      return v;
    }
    const std::string& s = n.Scalar();
    if (const auto b = is_plain(n) ? read_bool(s) : std::nullopt) {
      v.kind = ValueDef::Kind::Bool;
      v.boolean = *b;
    } else if (is_plain(n) && read_number(s, v.number) == NumberProblem::None) {  // else Lua (0x10 is Lua's 16)
      v.kind = ValueDef::Kind::Number;
    } else {
      v.kind = ValueDef::Kind::String;
      v.text = s;
    }
    return v;
  }

  // `kind`: what a param-like port is called in messages ("parameter", "var").
  PortSpec port(const std::string& name, const YAML::Node& n, bool is_param, std::string* expr, SourceMark* expr_mark,
                const std::string& kind = "parameter") {
    PortSpec p;
    p.name = name;
    if (!is_param && n.IsScalar()) {  // shorthand output: a Lua expression giving a number
      *expr = n.Scalar();
      *expr_mark = text_mark(n);
      if (expr->find_first_not_of(" \t\n") == std::string::npos) error(n, "output '" + name + "' needs a Lua expression");
      return p;
    }
    std::string type = "number";
    const std::string a_kind = "a " + kind;
    each(n, is_param ? a_kind.c_str() : "an output", [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "type") {
        string_of(v, "type", type);
        if (type != "number" && type != "bool" && type != "enum") error(v, "type must be number, bool or enum");
      } else if (k == "doc") {
        string_of(v, "doc", p.doc);
      } else if (k == "values") {
        if (!v.IsSequence() || v.size() == 0) {
          error(v, "values must be a non-empty list of strings");
        } else {
          for (const auto& c : v) {
            std::string s;
            if (!string_of(c, "an enum value", s)) continue;
            if (std::find(p.choices.begin(), p.choices.end(), s) != p.choices.end())
              error(c, "duplicate enum value '" + s + "'");
            else
              p.choices.push_back(s);
          }
        }
      } else if (is_param && (k == "min" || k == "max")) {
        number_of(v, k.c_str(), k == "min" ? p.min : p.max);
      } else if (is_param && k == "default") {
        // resolved below, once the type is known
      } else if (!is_param && k == "value") {
        string_of(v, "value", *expr);
        *expr_mark = text_mark(v);
      } else {
        error(kn, "unknown key '" + k + "' in " + (is_param ? kind : std::string("output")) + " '" + name + "'");
      }
    });
    p.type = type == "bool" ? PortType::Bool : type == "enum" ? PortType::Enum : PortType::Number;
    if (p.type == PortType::Enum) {
      if (p.choices.empty()) error(n, "enum '" + name + "' needs values: [...]");
      p.min = 0;
      p.max = p.choices.empty() ? 0 : static_cast<double>(p.choices.size() - 1);
    } else if (!p.choices.empty()) {
      error(n, "values: only applies to type enum");
    }
    if (p.type == PortType::Bool) {
      p.min = 0;
      p.max = 1;
    }
    if (is_param && n.IsMap() && n["default"]) {
      const YAML::Node d = n["default"];
      if (p.type == PortType::Number) {
        number_of(d, "default", p.def);
        if (p.def < p.min || p.def > p.max) error(d, "default " + d.Scalar() + " is outside [min, max]");
      } else if (p.type == PortType::Bool) {
        bool b = false;
        if (bool_of(d, "default", b)) p.def = b ? 1 : 0;
      } else if (d.IsScalar()) {
        const int i = p.choice_index(d.Scalar());
        if (i < 0 && !p.choices.empty()) error(d, "default '" + d.Scalar() + "' is not one of the values");
        p.def = i < 0 ? 0 : i;
      }
    }
    if (p.min > p.max) error(n, "min is greater than max");
    if (!is_param && expr->empty()) error(n, "output '" + name + "' needs value: <Lua expression>");
    return p;
  }

  // A list of {set: VAR, to: "lua expression"}, run in order.
  std::vector<ActionDef> actions(const YAML::Node& n, const char* what) {
    std::vector<ActionDef> out;
    if (!n.IsSequence()) {
      if (!n.IsNull()) error(n, std::string(what) + " must be a list of {set: <var>, to: <Lua expression>} (run in order)");
      return out;
    }
    for (const auto& an : n) {
      ActionDef a;
      a.mark = mark(an);
      bool has_set = false, has_to = false;
      if (!an.IsMap()) {
        error(an, std::string("an action in ") + what + " is {set: <var>, to: <Lua expression>}");
        continue;
      }
      each(an, "an action", [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
        if (k == "set") {
          has_set = name_of(v, "set", a.var);
          a.var_mark = mark(v);
        } else if (k == "to") {
          has_to = string_of(v, "to", a.to);
          a.to_mark = text_mark(v);
          a.to_plain = is_plain(v);
        } else {
          error(kn, "unknown key '" + k + "' in an action (expected set, to)");
        }
      });
      if (!has_set) error(an, "an action needs set: <var>");
      if (!has_to) error(an, "an action needs to: <Lua expression>");
      out.push_back(std::move(a));
    }
    return out;
  }

  TransitionDef transition(const YAML::Node& n) {
    TransitionDef t;
    t.mark = mark(n);
    bool has_to = false, has_when = false;
    if (n.IsNull()) error(t.mark, "empty transition: expected {to: <state>, when: <Lua guard>}");
    each(n, "a transition", [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "to") {
        has_to = name_of(v, "to", t.to);
        t.to_mark = mark(v);
      } else if (k == "when") {
        has_when = string_of(v, "when", t.when);
        t.when_mark = text_mark(v);
      } else if (k == "for") {
        if (number_of(v, "for", t.hold) && (t.hold < 0 || t.hold > limits::kMaxHoldSeconds))
          error(v, "for: must be between 0 and " + number_text_of(limits::kMaxHoldSeconds) + " seconds");
      } else if (k == "do") {
        t.actions = actions(v, "do");
      } else {
        error(kn, "unknown key '" + k + "' in a transition (expected to, when, for, do)");
      }
    });
    if (!n.IsMap()) return t;  // each() reported it
    t.internal = !has_to && n["do"];
    if (!has_to && !t.internal) error(n, "transition needs to: <state> (or only do: <actions>, an internal transition)");
    if (!has_when) error(n, "transition needs when: <Lua guard>");
    return t;
  }

  std::vector<TransitionDef> transitions(const YAML::Node& n) {
    std::vector<TransitionDef> out;
    if (!n.IsSequence()) {
      if (!n.IsNull()) error(n, "transitions must be a list (evaluated in order, the first true one fires)");
      return out;
    }
    for (const auto& t : n) out.push_back(transition(t));
    return out;
  }

  ActivationDef activation(const std::string& name, const YAML::Node& key, const YAML::Node& n) {
    ActivationDef a;
    a.component = name;
    a.mark = mark(key);
    each(n, "an activation entry", [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "$rate_hz") {
        double hz = 0;
        if (number_of(v, "$rate_hz", hz)) {
          if (rate_ok(v, "$rate_hz", hz)) a.rate_hz = hz;
        }
      } else if (k == "$restart") {
        bool_of(v, "$restart", a.restart);
      } else if (k == "$role") {
        std::string r;
        if (string_of(v, "$role", r)) {
          if (r != "provider" && r != "modulated") error(v, "$role must be provider or modulated");
          a.role = r;
        }
      } else if (!k.empty() && k[0] == '$') {
        error(kn, "unknown key '" + k + "' in an activation entry (expected $rate_hz, $restart, $role or an input)");
      } else {
        a.modulations.emplace_back(k, value_of(v));
        a.modulation_marks[k] = mark(kn);
      }
    });
    return a;
  }

  StateDef state(const std::string& name, const YAML::Node& key, const YAML::Node& n) {
    StateDef s;
    s.name = name;
    s.mark = mark(key);
    each(n, "a state", [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "activate") {
        each(v, "activate", [&](const std::string& c, const YAML::Node& ck, const YAML::Node& cv) {
          s.activate.push_back(activation(c, ck, cv));
        });
      } else if (k == "transitions") {
        s.transitions = transitions(v);
      } else if (k == "on_enter") {
        s.on_enter = actions(v, "on_enter");
      } else if (k == "on_exit") {
        s.on_exit = actions(v, "on_exit");
      } else if (k == "doc") {
      } else {
        error(kn, "unknown key '" + k + "' in state '" + name +
                      "' (expected activate, transitions, on_enter, on_exit, doc)");
      }
    });
    return s;
  }

  BehaviorDef run() {
    Result<YAML::Node> doc = parse_yaml(text_, file_);
    const std::size_t first = d_.size();
    d_.insert(d_.end(), doc.diagnostics.begin(), doc.diagnostics.end());
    if (!doc.value) {
      BehaviorDef b;
      b.file = file_;
      return b;
    }
    const std::size_t yaml_end = d_.size();
    BehaviorDef b = run(*doc.value);
    Diagnostics parsed(d_.begin() + static_cast<long>(yaml_end), d_.end());
    d_.resize(yaml_end);
    replace_key_findings(d_, first, parsed);
    d_.insert(d_.end(), parsed.begin(), parsed.end());
    return b;
  }

  BehaviorDef run(const YAML::Node& root) {
    BehaviorDef b;
    b.file = file_;
    if (!root.IsMap()) {
      d_.push_back(error_at({file_, 1, 1}, "a behaviour file is a mapping with component:, initial: and states:"));
      return b;
    }
    bool has_component = false, has_initial = false, has_states = false;
    each(root, "the file", [&](const std::string& k, const YAML::Node& kn, const YAML::Node& v) {
      if (k == "component") {
        has_component = name_of(v, "component", b.component);
        b.component_mark = mark(v);
      } else if (k == "rate_hz") {
        if (number_of(v, "rate_hz", b.rate_hz) && !rate_ok(v, "rate_hz", b.rate_hz)) b.rate_hz = 10;
      } else if (k == "params") {
        each(v, "params", [&](const std::string& name, const YAML::Node& pk, const YAML::Node& pv) {
          b.params.push_back({port(name, pv, true, nullptr, nullptr), mark(pk)});
        });
      } else if (k == "vars") {
        each(v, "vars", [&](const std::string& name, const YAML::Node& vk, const YAML::Node& vv) {
          b.vars.push_back({port(name, vv, true, nullptr, nullptr, "var"), mark(vk)});
        });
      } else if (k == "outputs") {
        each(v, "outputs", [&](const std::string& name, const YAML::Node& ok, const YAML::Node& ov) {
          OutputDef o;
          o.mark = mark(ok);
          o.spec = port(name, ov, false, &o.expr, &o.expr_mark);
          b.outputs.push_back(std::move(o));
        });
      } else if (k == "lua") {
        string_of(v, "lua", b.lua);
        b.lua_mark = text_mark(v);
      } else if (k == "initial") {
        has_initial = name_of(v, "initial", b.initial);
        b.initial_mark = mark(v);
      } else if (k == "any") {
        b.any = transitions(v);
      } else if (k == "states") {
        has_states = true;
        each(v, "states", [&](const std::string& name, const YAML::Node& sk, const YAML::Node& sv) {
          if (b.states.size() < limits::kMaxStatesPerMachine) b.states.push_back(state(name, sk, sv));
        });
        if (v.IsMap() && v.size() > limits::kMaxStatesPerMachine)  // the rest is not even read
          error(v, "more than " + std::to_string(limits::kMaxStatesPerMachine) +
                       " states in one state machine (the limit): split it into components");
        if (b.states.empty() && (v.IsMap() || v.IsNull())) error(kn, "a state machine needs at least one state");
      } else if (k == "doc") {
      } else {
        error(kn, "unknown key '" + k + "' (expected component, rate_hz, params, vars, outputs, lua, initial, any, states, doc)");
      }
    });
    const SourceMark top{file_, 1, 1};
    if (!has_component) error(top, "missing component: <Name>");
    if (!has_initial) error(top, "missing initial: <state>");
    if (!has_states) error(top, "missing states:");
    return b;
  }

 private:
  const std::string& text_;
  const std::string& file_;
  Diagnostics& d_;
  std::vector<std::string> lines_;
};

}  // namespace

const StateDef* BehaviorDef::state(const std::string& name) const {
  const int i = state_index(name);
  return i < 0 ? nullptr : &states[static_cast<std::size_t>(i)];
}

int BehaviorDef::state_index(const std::string& name) const {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].name == name) return static_cast<int>(i);
  return -1;
}

void replace_key_findings(Diagnostics& d, std::size_t first, Diagnostics& parsed) {
  auto same_place = [](const Diagnostic& a, const Diagnostic& b) {
    return a.where.line == b.where.line && a.where.col == b.where.col && a.where.file == b.where.file;
  };
  for (auto it = parsed.begin(); it != parsed.end();) {
    auto general = it->code == "yaml.complex-key"
                       ? std::find_if(d.begin() + static_cast<long>(first), d.end(),
                                      [&](const Diagnostic& x) { return x.code == it->code && same_place(x, *it); })
                       : d.end();
    if (general == d.end()) {
      ++it;
      continue;
    }
    *general = std::move(*it);
    it = parsed.erase(it);
  }
}

BehaviorDef parse_behavior(const std::string& text, const std::string& file, Diagnostics& diags) {
  return Parser(text, file, diags).run();
}

BehaviorDef parse_behavior(const YAML::Node& root, const std::string& text, const std::string& file, Diagnostics& diags) {
  return Parser(text, file, diags).run(root);
}

}  // namespace activa
