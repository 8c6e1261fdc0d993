// Schema validation of a behaviour file. valijson's yaml-cpp adapter does not compile for
// validation (Debian 1.0), so the YAML tree is converted to nlohmann::json, remembering where
// each node came from by JSON pointer; valijson's error context then maps back to file:line:col.
// valijson's own messages are generic ("Value type not permitted by 'type' constraint."), so the
// message is rebuilt from the schema at the failing path, naming the key.
#include "engine/language/internal/schema_check.hpp"

#include <yaml-cpp/yaml.h>

#include "engine/files/limits.hpp"
#include "engine/files/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

// Without this a malformed schema makes valijson print and abort().
#define VALIJSON_USE_EXCEPTIONS 1
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

namespace activa {

namespace {

using json = nlohmann::json;
using ordered = nlohmann::ordered_json;  // the schema as written: keys listed in file order

// ---- The schema: next to the sources, so a build works from any working directory. ----

struct LoadedSchema {
  json doc;      // what valijson validates with
  ordered text;  // the same, for messages
  valijson::Schema schema;
  std::string error;  // non-empty when the schema could not be read or parsed

  LoadedSchema() {
    const std::filesystem::path path = ACTIVA_SCHEMA_FILE;
    std::ifstream in(path);
    if (!in) {
      error = "cannot read the schema " + path.string();
      return;
    }
    try {
      text = ordered::parse(in);
      doc = json::parse(text.dump());
      valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
      valijson::adapters::NlohmannJsonAdapter adapter(doc);
      parser.populateSchema(adapter, schema);
    } catch (const std::exception& e) {
      error = "cannot use the schema " + path.string() + ": " + e.what();
    }
  }
};

const LoadedSchema& loaded_schema() {
  static const LoadedSchema s;  // thread-safe initialisation, once per process
  return s;
}

// ---- YAML -> JSON, with the mark of every value and every mapping key. ----

struct Marks {
  std::map<std::string, YAML::Mark> value, key;  // by JSON pointer
};

std::string pointer_token(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

// YAML 1.2 core, as the YAML layer reads numbers and booleans (decimal only: no 0x, no inf/nan).
// The character test first: std::regex or a failed parse costs more than a scan.
json plain_scalar(const std::string& s) {
  if (const auto b = read_bool(s)) return *b;
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return s;
  double v = 0;
  if (read_number(s, v) != NumberProblem::None) return s;
  const bool integral = s.find_first_of(".eE") == std::string::npos && std::abs(v) < 9e15;
  return integral ? json(static_cast<std::int64_t>(v)) : json(v);
}

// yaml-cpp gives an empty (null) value the mark of the token after it, often on a later line.
// An empty mapping value is reported at its key; an empty item of a block list at its "-".
class Converter {
 public:
  Converter(const std::string& text, Marks& marks) : marks_(marks) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }

  json run(const YAML::Node& n, const std::string& ptr, int depth) {
    if (n.Mark().line >= 0 && !marks_.value.count(ptr)) marks_.value[ptr] = n.Mark();
    if (depth > limits::kMaxYamlDepth) return nullptr;  // parse_yaml refused deeper files already
    switch (n.Type()) {
      case YAML::NodeType::Scalar:
        return n.Tag() == "?" ? plain_scalar(n.Scalar()) : json(n.Scalar());  // "!": quoted, a string
      case YAML::NodeType::Sequence: {
        json a = json::array();
        const bool block = n.Style() != YAML::EmitterStyle::Flow;
        int dash = n.Mark().line - 1;
        for (std::size_t i = 0; i < n.size(); ++i) {
          const std::string p = ptr + "/" + std::to_string(i);
          if (block) dash = next_dash(dash + 1, n.Mark());
          if (block && dash >= 0 && n[i].IsNull()) {
            YAML::Mark m = n.Mark();
            m.line = dash;
            marks_.value[p] = m;
          }
          a.push_back(run(n[i], p, depth + 1));
        }
        return a;
      }
      case YAML::NodeType::Map: {
        json o = json::object();
        for (const auto& kv : n) {
          const std::string key = kv.first.Scalar();
          if (o.contains(key)) continue;  // a duplicate: yaml-cpp keeps the first, the parser reports it
          const std::string p = ptr + "/" + pointer_token(key);
          marks_.key[p] = kv.first.Mark();
          if (kv.second.IsNull()) marks_.value[p] = kv.first.Mark();
          o[key] = run(kv.second, p, depth + 1);
        }
        return o;
      }
      default:
        return nullptr;
    }
  }

 private:
  // The first line from `from` (0-based) with a list item's "-" in the list's column; -1 if none.
  int next_dash(int from, const YAML::Mark& list) const {
    const auto col = static_cast<std::size_t>(list.column);
    for (auto l = static_cast<std::size_t>(std::max(from, 0)); l < lines_.size(); ++l) {
      const std::string& s = lines_[l];
      if (s.size() > col && s[col] == '-' && (s.size() == col + 1 || s[col + 1] == ' ' || s[col + 1] == '\t') &&
          (s.find_first_not_of(' ') >= col || l == static_cast<std::size_t>(list.line)))
        return static_cast<int>(l);
    }
    return -1;
  }

  Marks& marks_;
  std::vector<std::string> lines_;
};

// ---- Reading the schema and the instance along a valijson error context. ----

// A failing location: its JSON pointer, a readable name ("states.Go.transitions[0].for") and the
// schemas that apply there: the one reached by properties/items, and the branches of its
// allOf, if/then/else and dependencies that apply to the value (where the typed variants of a
// property live, strict JSON Schema having no union types).
struct Location {
  std::string ptr;
  std::string name;
  const json* value = nullptr;
  std::vector<const ordered*> schemas;

  // The first value of `key` in the schemas, or null.
  const ordered* find(const char* key) const {
    for (const ordered* s : schemas)
      if (s->contains(key)) return &(*s)[key];
    return nullptr;
  }
};

const ordered* resolve(const ordered& root, const ordered* s) {
  for (int i = 0; s && s->is_object() && s->contains("$ref") && i < 16; ++i) {
    const std::string ref = (*s)["$ref"].get<std::string>();
    if (ref.rfind("#", 0) != 0) return nullptr;
    const ordered::json_pointer p(ref.substr(1));
    s = root.contains(p) ? &root[p] : nullptr;
  }
  return s;
}

const char* json_type(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "object";
    case json::value_t::array:
      return "array";
    case json::value_t::string:
      return "string";
    case json::value_t::boolean:
      return "boolean";
    case json::value_t::null:
      return "null";
    default:
      return "number";
  }
}

// Whether `v` satisfies an `if` of the schema: the subset of JSON Schema its conditions use
// (type, required, properties with const).
bool satisfies(const ordered& root, const ordered* s, const json* v) {
  s = resolve(root, s);
  if (!s || !s->is_object() || !v) return false;
  if (s->contains("type") && (*s)["type"].is_string() && (*s)["type"].get<std::string>() != json_type(*v) &&
      !((*s)["type"] == "number" && v->is_number()))
    return false;
  if (!v->is_object()) return !s->contains("required") && !s->contains("type");
  for (const auto& k : s->contains("required") ? (*s)["required"] : ordered::array())
    if (!v->contains(k.get<std::string>())) return false;
  if (s->contains("properties"))
    for (const auto& [k, sub] : (*s)["properties"].items())
      if (v->contains(k) && sub.is_object() && sub.contains("const") && json(sub["const"]) != (*v)[k]) return false;
  return true;
}

// `s` and the branches of it that apply to `v`.
void applicable(const ordered& root, const ordered* s, const json* v, std::vector<const ordered*>& out, int depth = 0) {
  s = resolve(root, s);
  if (!s || !s->is_object() || depth > 8) return;
  out.push_back(s);
  if (s->contains("allOf"))  // by reference: the pointers collected must point into the schema
    for (const auto& sub : (*s)["allOf"]) applicable(root, &sub, v, out, depth + 1);
  if (s->contains("if")) {
    const char* branch = satisfies(root, &(*s)["if"], v) ? "then" : "else";
    if (s->contains(branch)) applicable(root, &(*s)[branch], v, out, depth + 1);
  }
  if (s->contains("anyOf") && v)  // the branch of the value's type: its pattern, its maxLength
    for (const auto& sub : (*s)["anyOf"])
      if (const ordered* r = resolve(root, &sub); r && r->is_object() && r->contains("type") && (*r)["type"].is_string() &&
                                                  (*r)["type"].get<std::string>() == json_type(*v))
        applicable(root, r, v, out, depth + 1);
  if (s->contains("dependencies") && v && v->is_object())
    for (const auto& [k, sub] : (*s)["dependencies"].items())
      if (v->contains(k) && sub.is_object()) applicable(root, &sub, v, out, depth + 1);
}

// The schemas of a member (or, with index, an item) of the value the schemas `at` apply to.
std::vector<const ordered*> children(const ordered& root, const std::vector<const ordered*>& at, const std::string& key,
                                     bool index) {
  std::vector<const ordered*> out;
  for (const ordered* s : at) {
    if (index) {
      if (s->contains("items")) out.push_back(&(*s)["items"]);
      continue;
    }
    bool matched = false;
    if (s->contains("patternProperties"))
      for (const auto& [pattern, sub] : (*s)["patternProperties"].items()) {
        try {
          if (sub.is_object() && std::regex_search(key, std::regex(pattern))) {
            out.push_back(&sub);
            matched = true;
          }
        } catch (const std::regex_error&) {
        }
      }
    if (s->contains("properties") && (*s)["properties"].contains(key))
      out.push_back(&(*s)["properties"][key]);
    else if (!matched && s->contains("additionalProperties") && (*s)["additionalProperties"].is_object())
      out.push_back(&(*s)["additionalProperties"]);
  }
  // Typed variants (in branches) first: they say more than the property's plain description.
  std::stable_partition(out.begin(), out.end(), [&](const ordered* c) {
    const ordered* r = resolve(root, c);
    return r && r->is_object() && (r->contains("type") || r->contains("anyOf") || r->contains("const"));
  });
  return out;
}

Location locate(const std::vector<std::string>& context, const json& instance, const ordered& schema_doc) {
  Location l;
  l.value = &instance;
  applicable(schema_doc, &schema_doc, l.value, l.schemas);
  for (std::size_t i = 1; i < context.size(); ++i) {  // context[0] is "<root>"
    const std::string& c = context[i];
    const std::string key = c.size() >= 2 && c.front() == '[' && c.back() == ']' ? c.substr(1, c.size() - 2) : c;
    std::vector<const ordered*> next;
    if (l.value && l.value->is_array()) {
      const std::size_t at = static_cast<std::size_t>(std::stoul(key));
      l.value = at < l.value->size() ? &(*l.value)[at] : nullptr;
      l.ptr += "/" + key;
      l.name += "[" + key + "]";
      next = children(schema_doc, l.schemas, key, true);
    } else {
      l.value = l.value && l.value->is_object() && l.value->contains(key) ? &(*l.value)[key] : nullptr;
      l.ptr += "/" + pointer_token(key);
      l.name += (l.name.empty() ? "" : ".") + key;
      next = children(schema_doc, l.schemas, key, false);
    }
    l.schemas.clear();
    for (const ordered* n : next) applicable(schema_doc, n, l.value, l.schemas);
  }
  return l;
}

// ---- Messages. ----

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string describe_value(const json& v) {
  switch (v.type()) {
    case json::value_t::string: {
      std::string s = v.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "a string ('" + s + "')";
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number (" + number_text(v.get<double>()) + ")";
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::null:
      return "empty";
    case json::value_t::object:
      return "a mapping";
    case json::value_t::array:
      return "a list";
    default:
      return "a value";
  }
}

std::string type_name(const std::string& t) {
  if (t == "object") return "a mapping";
  if (t == "array") return "a list";
  if (t == "string") return "a string";
  if (t == "number") return "a number";
  if (t == "boolean") return "true/false";
  if (t == "null") return "empty";
  return t;
}

// "a, b or c"
std::string one_of(const std::vector<std::string>& xs) {
  std::string s;
  for (std::size_t i = 0; i < xs.size(); ++i) s += (i == 0 ? "" : i + 1 == xs.size() ? " or " : ", ") + xs[i];
  return s;
}

std::string quoted_in(const std::string& text) {
  const auto b = text.find('\'');
  const auto e = text.rfind('\'');
  return b != std::string::npos && e > b ? text.substr(b + 1, e - b - 1) : std::string();
}

// The first sentence of a schema description, lower-cased, for "missing key 'x' (...)".
std::string purpose(const ordered* s) {
  if (!s || !s->contains("description")) return "";
  std::string d = (*s)["description"].get<std::string>();
  d = d.substr(0, d.find(". "));
  if (!d.empty() && d.back() == '.') d.pop_back();
  if (!d.empty() && d[0] >= 'A' && d[0] <= 'Z' && !(d.size() > 1 && d[1] >= 'A' && d[1] <= 'Z')) d[0] = static_cast<char>(d[0] - 'A' + 'a');
  return d;
}

class Reporter {
 public:
  Reporter(const std::string& file, const Marks& marks, const ordered& schema_doc, Diagnostics& d)
      : file_(file), marks_(marks), schema_doc_(schema_doc), d_(d) {}

  // False for valijson's wrappers ("Failed to validate against ...") that only repeat a
  // nested error in vaguer words.
  bool report(const valijson::ValidationResults::Error& e, const json& instance) {
    const std::string& what = e.description;
    const bool pattern_key = what.rfind("Failed to validate against schema associated with pattern", 0) == 0;
    if (what.rfind("Failed to validate", 0) == 0 && !pattern_key) return false;
    const Location l = locate(e.context, instance, schema_doc_);
    const std::string name = l.name.empty() ? "the file" : l.name;
    const std::string in = l.name.empty() ? "" : " in " + l.name;
    auto got = [&] { return l.value ? describe_value(*l.value) : std::string("?"); };
    auto num = [&](const char* k) {
      const ordered* v = l.find(k);
      return v && v->is_number() ? number_text(v->get<double>()) : std::string("?");
    };

    if (pattern_key) {  // a key no schema allows, e.g. an unknown "$..." in an activation
      if (!false_pattern(l, quoted_in(what))) return false;  // its own subschema's error says more
      pattern_keys(l, in, quoted_in(what));
    } else if (what.rfind("Target should not validate against schema specified in 'not'", 0) == 0) {
      // {"not": {}} under a pattern: a reserved name; the schema's description says why.
      const ordered* reserved = nullptr;
      for (const ordered* s : l.schemas)
        if (!reserved && s->contains("not") && s->contains("description")) reserved = s;
      add(key_mark(l.ptr), name + " is " + (reserved ? purpose(reserved) : std::string("not allowed here")));
    } else if (what.rfind("Object contains a property that could not be validated", 0) == 0) {
      unknown_keys(l, in, quoted_in(what));
    } else if (what.rfind("Missing required property", 0) == 0) {
      const std::string key = quoted_in(what);
      const std::vector<const ordered*> kids = children(schema_doc_, l.schemas, key, false);
      // The property's own description (next to its $ref) says more than the shared definition's.
      std::string why;
      for (const ordered* kid : kids) {
        const ordered* r = kid->is_object() && kid->contains("description") ? kid : resolve(schema_doc_, kid);
        if (why.empty() && r && r->is_object()) why = purpose(r);
      }
      add(value_mark(l.ptr), "missing key '" + key + "'" + in + (why.empty() ? "" : " (" + why + ")"));
    } else if (what.rfind("Value type not permitted", 0) == 0) {
      const std::vector<std::string> types = allowed_types(l);
      // A value of an allowed type failed another branch of an anyOf: the branch of its own
      // type reports what is wrong with it.
      if (l.value && std::find(types.begin(), types.end(), type_name(json_type(*l.value))) != types.end()) return false;
      add(value_mark(l.ptr), name + " must be " + (types.empty() ? "of another type" : one_of(types)) + ", not " + got());
    } else if (what.rfind("Failed to match against any enum values", 0) == 0) {
      std::vector<std::string> xs;
      const ordered* e_ = l.find("enum");
      for (const auto& x : e_ ? *e_ : ordered::array()) xs.push_back(x.dump());
      for (auto& x : xs)
        if (x.size() >= 2 && x.front() == '"') x = x.substr(1, x.size() - 2);
      add(value_mark(l.ptr), name + " must be " + one_of(xs) + ", not " + got());
    } else if (what.rfind("Failed to match expected value set by 'const'", 0) == 0) {
      // The only const that can fail: a port's type, where values: asks for an enum.
      add(value_mark(l.ptr), name + " must be enum where values: is given, not " + got());
    } else if (what.rfind("Expected number greater than or equal to", 0) == 0) {
      add(value_mark(l.ptr), name + " must be at least " + num("minimum") + ", not " + got());
    } else if (what.rfind("Expected number greater than", 0) == 0) {
      add(value_mark(l.ptr), name + " must be greater than " + num("exclusiveMinimum") + ", not " + got());
    } else if (what.rfind("Expected number less than or equal to", 0) == 0) {
      add(value_mark(l.ptr), name + " must be at most " + num("maximum") + ", not " + got());
    } else if (what.rfind("Expected number less than", 0) == 0) {
      add(value_mark(l.ptr), name + " must be less than " + num("exclusiveMaximum") + ", not " + got());
    } else if (what.rfind("Array should contain no fewer than", 0) == 0) {
      add(value_mark(l.ptr), name + " must list at least " + num("minItems") + " item(s)");
    } else if (what.rfind("Elements at indexes", 0) == 0) {
      add(value_mark(l.ptr), name + " lists a value twice");
    } else if (what.rfind("String should be no fewer than", 0) == 0 || what.rfind("Failed to match regex", 0) == 0) {
      add(value_mark(l.ptr), name + " must not be empty");
    } else if (what.rfind("String should be no more than", 0) == 0) {
      add(value_mark(l.ptr), name + " is longer than " + num("maxLength") + " characters (the limit)");
    } else if (what.rfind("Object should have no more than", 0) == 0) {
      add(value_mark(l.ptr), name + " has more than " + num("maxProperties") + " entries (the limit)");
    } else if (what.rfind("Object should have no fewer than", 0) == 0) {
      add(value_mark(l.ptr), name + " needs at least " + num("minProperties") + " entry");
    } else {
      add(value_mark(l.ptr), name + ": " + what);
    }
    return true;
  }

  void add(SourceMark m, std::string msg) { d_.push_back(error_at(m, std::move(msg))); }
  SourceMark at_start() const { return {file_, 1, 1}; }

 private:
  std::vector<std::string> known_keys(const Location& l) const {
    std::vector<std::string> known;
    for (const ordered* s : l.schemas)
      if (s->contains("properties"))
        for (const auto& [k, v] : (*s)["properties"].items())
          if (std::find(known.begin(), known.end(), k) == known.end()) known.push_back(k);
    return known;
  }

  // The types a value may have there: of the typed schemas, the branches of an anyOf, and an
  // if's type (a mapping, say, whose then-branch is the mapping's schema).
  std::vector<std::string> allowed_types(const Location& l) const {
    std::vector<std::string> types;
    auto add_type = [&](const ordered& t) {
      for (const auto& x : t.is_array() ? t : ordered::array({t}))
        if (x.is_string() && std::find(types.begin(), types.end(), type_name(x.get<std::string>())) == types.end())
          types.push_back(type_name(x.get<std::string>()));
    };
    for (const ordered* s : l.schemas) {
      if (s->contains("type")) add_type((*s)["type"]);
      if (s->contains("anyOf"))
        for (const auto& b : (*s)["anyOf"])
          if (const ordered* r = resolve(schema_doc_, &b); r && r->contains("type")) add_type((*r)["type"]);
      if (s->contains("if") && (*s)["if"].is_object() && (*s)["if"].contains("type")) add_type((*s)["if"]["type"]);
    }
    return types;
  }

  // valijson names only the first unknown key of an object; report every one, at the key.
  void unknown_keys(const Location& l, const std::string& in, const std::string& first) {
    const std::vector<std::string> known = known_keys(l);
    const std::string expected = known.empty() ? "" : " (expected " + join(known) + ")";
    bool any = false;
    if (l.value && l.value->is_object())
      for (const auto& [k, v] : l.value->items())
        if (std::find(known.begin(), known.end(), k) == known.end()) {
          add(key_mark(l.ptr + "/" + pointer_token(k)), "unknown key '" + k + "'" + in + expected);
          any = true;
        }
    if (!any) add(value_mark(l.ptr), "unknown key '" + first + "'" + in + expected);
  }

  // Whether `pattern` is one of the patternProperties whose schema is false (no error of its own).
  static bool false_pattern(const Location& l, const std::string& pattern) {
    for (const ordered* s : l.schemas)
      if (s->contains("patternProperties") && (*s)["patternProperties"].contains(pattern))
        return (*s)["patternProperties"][pattern].is_boolean();
    return false;
  }

  // Keys matching a pattern whose schema is false.
  void pattern_keys(const Location& l, const std::string& in, const std::string& pattern) {
    const std::vector<std::string> known = known_keys(l);
    const std::string expected = known.empty() ? "" : " (expected " + join(known) + " or an input)";
    bool any = false;
    try {
      const std::regex r(pattern);
      if (l.value && l.value->is_object())
        for (const auto& [k, v] : l.value->items())
          if (std::regex_search(k, r)) {
            add(key_mark(l.ptr + "/" + pointer_token(k)), "unknown key '" + k + "'" + in + expected);
            any = true;
          }
    } catch (const std::regex_error&) {
    }
    if (!any) add(value_mark(l.ptr), "a key" + in + " is not allowed");
  }

  static std::string join(const std::vector<std::string>& xs) {
    std::string s;
    for (const auto& x : xs) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  SourceMark from(const YAML::Mark& m) const { return source_mark(m, file_); }
  // The root is reported at 1:1 like the parser's own file-level errors (so they merge).
  SourceMark value_mark(const std::string& ptr) const {
    if (ptr.empty()) return at_start();
    auto it = marks_.value.find(ptr);
    return it == marks_.value.end() ? at_start() : from(it->second);
  }
  SourceMark key_mark(const std::string& ptr) const {
    auto it = marks_.key.find(ptr);
    return it == marks_.key.end() ? value_mark(ptr) : from(it->second);
  }

  const std::string& file_;
  const Marks& marks_;
  const ordered& schema_doc_;
  Diagnostics& d_;
};

}  // namespace

void validate_behavior_schema(const std::string& yaml_text, const std::string& file, Diagnostics& diags) {
  const Result<YAML::Node> doc = parse_yaml(yaml_text, file);
  if (!doc.value) return;  // the parser reports syntax errors and the door's, with their position
  validate_behavior_schema(*doc.value, yaml_text, file, diags);
}

void validate_behavior_schema(const YAML::Node& root, const std::string& yaml_text, const std::string& file,
                              Diagnostics& diags) {
  const LoadedSchema& schema = loaded_schema();
  if (!schema.error.empty()) {
    // A warning: the parser still checks the structure, and a robot whose binary was copied
    // without the source tree must still load its behaviours.
    diags.push_back(warning_at({file, 0, 0}, schema.error + " (schema checks skipped)"));
    return;
  }
  Marks marks;
  const json instance = Converter(yaml_text, marks).run(root, "", 0);
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(instance);
  if (validator.validate(schema.schema, target, &results)) return;
  Reporter r(file, marks, schema.text, diags);
  bool reported = false;
  for (const auto& e : results) reported = r.report(e, instance) || reported;
  if (!reported) r.add(r.at_start(), "does not match the behaviour schema");
}

}  // namespace activa
