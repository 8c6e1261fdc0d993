// A behaviour file as data: what one YAML state machine declares, with the source position
// of everything, before anything is resolved or compiled. Parsing never throws: problems
// come back as diagnostics.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/files/diagnostic.hpp"
#include "engine/core/port.hpp"

namespace YAML {
class Node;
}

namespace activa {

// A value written in YAML: a constant or a Lua expression (decided against the target port:
// a string naming one of an enum port's choices is that constant, any other string is Lua).
struct ValueDef {
  enum class Kind { Number, Bool, String } kind = Kind::Number;
  double number = 0;
  bool boolean = false;
  std::string text;  // String: the text (an enum choice or a Lua expression)
  SourceMark mark;
};

struct ParamDef {
  PortSpec spec;
  SourceMark mark;
};

struct OutputDef {
  PortSpec spec;
  std::string expr;
  SourceMark mark;       // of the output's name
  SourceMark expr_mark;  // of the expression
};

struct ActivationDef {
  std::string component;
  SourceMark mark;
  std::vector<std::pair<std::string, ValueDef>> modulations;  // input name -> value, in file order
  std::map<std::string, SourceMark> modulation_marks;         // input name -> mark of the key
  std::optional<double> rate_hz;                               // "$rate_hz": per-activation rate override
  std::optional<std::string> role;                             // "$role": provider | modulated
  bool restart = false;  // "$restart": restarted on entering the state even if already held
};

// One assignment of an action (`- {set: chosen, to: "kick()"}`): run once, in order, at the
// moment of a transition; the only place a var changes.
struct ActionDef {
  std::string var;
  SourceMark var_mark;
  std::string to;  // a Lua expression, or an enum var's choice
  SourceMark to_mark;
  bool to_plain = false;  // written unquoted (a number or true/false is that value)
  SourceMark mark;
};

struct TransitionDef {
  std::string to;
  SourceMark to_mark;
  std::string when;
  SourceMark when_mark;
  double hold = 0;  // "for": seconds the guard must stay true
  std::vector<ActionDef> actions;  // "do": between the old state's on_exit and the new one's on_enter
  // No to:, only do: -- an internal transition (UML's): its actions run and the state stays
  // (not exited, not re-entered, its time goes on). Memory that follows the world while in a
  // state (where the ball was last seen) is kept so.
  bool internal = false;
  SourceMark mark;
};

struct StateDef {
  std::string name;
  SourceMark mark;
  std::vector<ActivationDef> activate;
  std::vector<TransitionDef> transitions;
  std::vector<ActionDef> on_enter, on_exit;
};

struct BehaviorDef {
  std::string file;
  std::string component;
  SourceMark component_mark;
  double rate_hz = 10;
  std::vector<ParamDef> params;
  std::vector<ParamDef> vars;  // declared memory: typed like params, set only by actions
  std::vector<OutputDef> outputs;
  std::string lua;  // helper functions shared by the file's expressions
  SourceMark lua_mark;
  std::string initial;
  SourceMark initial_mark;
  std::vector<TransitionDef> any;  // checked before the current state's, from every state
  std::vector<StateDef> states;

  const StateDef* state(const std::string& name) const;
  int state_index(const std::string& name) const;
};

// Parses YAML text; `file` is the name diagnostics carry. Structural problems (wrong types,
// missing keys, duplicate keys) are reported here; meaning is checked by the checker.
BehaviorDef parse_behavior(const std::string& text, const std::string& file, Diagnostics& diags);
// The same for a document already loaded from `text` (the text is needed for positions).
BehaviorDef parse_behavior(const YAML::Node& root, const std::string& text, const std::string& file, Diagnostics& diags);
// The parser reports a key that is not a name in words naming its map ("a key in states must be
// a name"): each such finding in `parsed` takes the place of the YAML layer's general one at the
// same position in d[first..] and leaves `parsed`.
void replace_key_findings(Diagnostics& d, std::size_t first, Diagnostics& parsed);

}  // namespace activa
