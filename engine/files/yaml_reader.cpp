#include "engine/files/yaml_reader.hpp"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>

#include "engine/files/limits.hpp"
#include "engine/files/user_file.hpp"

namespace activa {

SourceMark source_mark(const YAML::Mark& m, const std::string& file) {
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column < 0 ? 1 : m.column + 1};
}

// ---- Scalars ----

namespace {

bool starts_with_nocase(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if ((s[i] | 0x20) != prefix[i]) return false;
  return true;
}

// The sign handled (from_chars takes '-' but not '+'); the radix and infinity spellings found.
NumberProblem classify(std::string_view& s) {
  if (s.empty()) return NumberProblem::NotANumber;
  std::string_view body = s;
  if (body[0] == '+' || body[0] == '-') body.remove_prefix(1);
  if (body.empty() || body[0] == '+' || body[0] == '-') return NumberProblem::NotANumber;
  if (body.size() > 2 && body[0] == '0' && ((body[1] | 0x20) == 'x' || (body[1] | 0x20) == 'o' || (body[1] | 0x20) == 'b'))
    return NumberProblem::Radix;
  for (std::string_view w : {".inf", ".nan", "inf", "nan"})
    if (starts_with_nocase(body, w)) return NumberProblem::NotFinite;
  if (s[0] == '+') s.remove_prefix(1);
  return NumberProblem::None;
}

}  // namespace

NumberProblem read_number(std::string_view s, double& out) {
  if (const NumberProblem p = classify(s); p != NumberProblem::None) return p;
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ptr != s.data() + s.size()) return NumberProblem::NotANumber;
  if (r.ec == std::errc::result_out_of_range) return NumberProblem::NotFinite;
  if (r.ec != std::errc()) return NumberProblem::NotANumber;
  out = v;
  return NumberProblem::None;
}

NumberProblem read_integer(std::string_view s, std::int64_t& out) {
  if (const NumberProblem p = classify(s); p != NumberProblem::None) return p;
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return NumberProblem::NotANumber;
  out = v;
  return NumberProblem::None;
}

std::string number_hint(NumberProblem p) {
  switch (p) {
    case NumberProblem::Radix: return " (write numbers in decimal: 0x, 0o and 0b are not read)";
    case NumberProblem::NotFinite: return " (not a finite number)";
    default: return "";
  }
}

std::optional<bool> read_bool(std::string_view s) {
  if (s == "true") return true;
  if (s == "false") return false;
  return std::nullopt;
}

bool is_plain(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "?"; }

// ---- The document ----

namespace {

// Walks yaml-cpp's events before any tree is built: anchors, aliases and the node and depth
// limits stop it at once (an alias bomb is refused before anything expands); duplicate and
// non-scalar keys are noted and reading goes on.
class Scanner : public YAML::EventHandler {
 public:
  struct Stop {
    YAML::Mark mark;
    std::string message, code;
  };

  Scanner(const std::string& file, Diagnostics& d) : file_(file), d_(d) {}

  YAML::Mark document_start;

  void OnDocumentStart(const YAML::Mark& m) override { document_start = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override {
    node(m, a);
    item(m, nullptr, false);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override {
    throw Stop{m, "YAML aliases (*name) are not allowed: write the value out", "yaml.alias"};
  }
  void OnAnchor(const YAML::Mark& m, const std::string&) override { anchor(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string& value) override {
    node(m, a);
    item(m, &value, false);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    open(m, a, false);
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    open(m, a, true);
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Level {
    bool map = false;
    bool key_next = true;
    std::map<std::string, int> keys;  // key -> line (1-based) of its first use
  };

  [[noreturn]] static void anchor(const YAML::Mark& m) {
    throw Stop{m, "YAML anchors (&name) are not allowed: write the value out", "yaml.anchor"};
  }

  void node(const YAML::Mark& m, YAML::anchor_t a) {
    if (a != YAML::NullAnchor) anchor(m);
    if (++nodes_ > limits::kMaxYamlNodes)
      throw Stop{m, "more than " + std::to_string(limits::kMaxYamlNodes) + " YAML nodes (the limit of one file)",
                 "limit.yaml-nodes"};
  }

  void open(const YAML::Mark& m, YAML::anchor_t a, bool map) {
    node(m, a);
    item(m, nullptr, true);
    if (static_cast<int>(stack_.size()) >= limits::kMaxYamlDepth)
      throw Stop{m, "lists and mappings nested deeper than " + std::to_string(limits::kMaxYamlDepth) + " levels",
                 "limit.yaml-depth"};
    stack_.push_back({map, true, {}});
  }

  // A node just began in its parent: in a mapping, keys and values alternate.
  void item(const YAML::Mark& m, const std::string* scalar, bool collection) {
    if (stack_.empty() || !stack_.back().map) return;
    Level& l = stack_.back();
    const bool key = l.key_next;
    l.key_next = !l.key_next;
    if (!key) return;
    const SourceMark at = source_mark(m, file_);
    if (collection) {
      d_.push_back(error_at(at, "a key must be a name, not a list or a mapping", "yaml.complex-key"));
    } else if (!scalar) {
      d_.push_back(error_at(at, "empty key", "yaml.empty-key"));
    } else if (auto [it, fresh] = l.keys.emplace(*scalar, at.line); !fresh) {
      d_.push_back(error_at(at, "duplicate key '" + *scalar + "' (first at line " + std::to_string(it->second) + ")",
                            "yaml.duplicate-key"));
    }
  }

  const std::string& file_;
  Diagnostics& d_;
  std::vector<Level> stack_;
  std::size_t nodes_ = 0;
};

}  // namespace

Result<YAML::Node> parse_yaml(std::string_view text, const std::string& file) {
  Result<YAML::Node> out;
  out.diagnostics = check_user_text(text, file);
  if (!out.diagnostics.empty()) return out;
  const std::string owned(text);
  try {
    std::istringstream in(owned);
    YAML::Parser parser(in);
    Scanner scan(file, out.diagnostics);
    if (parser.HandleNextDocument(scan)) {
      Scanner second(file, out.diagnostics);
      if (parser.HandleNextDocument(second))
        out.diagnostics.push_back(error_at(source_mark(second.document_start, file),
                                           "a second YAML document: a file holds one (remove the '---' line and what follows)",
                                           "yaml.documents"));
    }
  } catch (const Scanner::Stop& s) {
    out.diagnostics.push_back(error_at(source_mark(s.mark, file), s.message, s.code));
    return out;
  } catch (const YAML::Exception& e) {
    out.diagnostics.push_back(error_at(source_mark(e.mark, file), e.msg, "yaml.syntax"));
    return out;
  }
  try {
    out.value = YAML::Load(owned);
  } catch (const YAML::Exception& e) {  // not expected: the same parser accepted it above
    out.diagnostics.push_back(error_at(source_mark(e.mark, file), e.msg, "yaml.syntax"));
  }
  return out;
}

// ---- YamlReader ----

YAML::Node YamlReader::child(const YAML::Node& parent, const char* key) {
  // yaml-cpp throws on a scalar's subscript; a missing child is Undefined.
  return parent.IsMap() ? parent[key] : YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node YamlReader::parse(std::string_view text) {
  Result<YAML::Node> doc = parse_yaml(text, file_);
  diags_.insert(diags_.end(), doc.diagnostics.begin(), doc.diagnostics.end());
  return doc.value ? *doc.value : YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node YamlReader::parse_map(std::string_view text, const std::string& not_a_map) {
  const YAML::Node root = parse(text);
  if (!root || root.IsMap()) return root;
  error(root, not_a_map, "type");
  return YAML::Node(YAML::NodeType::Undefined);
}

void YamlReader::error(const YAML::Mark& at, std::string msg, std::string code) {
  diags_.push_back(error_at(source_mark(at, file_), std::move(msg), std::move(code)));
}

void YamlReader::error(const YAML::Node& at, std::string msg, std::string code) {
  // A missing child (parent["absent"]) has no mark; yaml-cpp would throw asking for it.
  error(at.IsDefined() ? at.Mark() : YAML::Mark::null_mark(), std::move(msg), std::move(code));
}

void YamlReader::unknown_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) {
  if (!map.IsMap()) return;
  std::string expected;
  for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + a;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    error(kv.first, "unknown key '" + key + "'" + (what.empty() ? "" : " in " + what) + " (expected one of: " + expected + ")",
          "key.unknown");
  }
}

void YamlReader::check_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what) {
  unknown_keys(map, {allowed.begin(), allowed.end()}, what);
}

void YamlReader::check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed, const std::string& what) {
  unknown_keys(map, {allowed.begin(), allowed.end()}, what);
}

YAML::Node YamlReader::map(const YAML::Node& parent, const char* key) {
  if (placeholder(parent)) return YAML::Node(YAML::NodeType::Map);
  const YAML::Node n = child(parent, key);
  if (!n) {
    error(parent, std::string("missing key '") + key + "'", "key.missing");
    return YAML::Node(YAML::NodeType::Map);
  }
  if (!n.IsMap()) {
    error(n, std::string("'") + key + "' must be a map", "type");
    return YAML::Node(YAML::NodeType::Map);
  }
  return n;
}

double YamlReader::number(const YAML::Node& node) {
  if (!node.IsScalar()) {
    error(node, "expected a number", "type");
    return 0.0;
  }
  double v = 0;
  const NumberProblem p = is_plain(node) ? read_number(node.Scalar(), v) : NumberProblem::NotANumber;
  if (p == NumberProblem::NotFinite) {
    error(node, "expected a finite number, found '" + node.Scalar() + "'", "number");
    return 0.0;
  }
  if (p != NumberProblem::None) {
    error(node, "expected a number, found '" + node.Scalar() + "'" + number_hint(p), "number");
    return 0.0;
  }
  return v;
}

double YamlReader::number(const YAML::Node& parent, const char* key) {
  if (placeholder(parent)) return 0.0;
  const YAML::Node n = child(parent, key);
  if (!n) {
    error(parent, std::string("missing key '") + key + "'", "key.missing");
    return 0.0;
  }
  return number(n);
}

double YamlReader::number(const YAML::Node& parent, const char* key, double fallback) {
  const YAML::Node n = child(parent, key);
  if (!n) return fallback;
  const double v = number(n);  // reports a bad value
  return has_number(parent, key) ? v : fallback;
}

bool YamlReader::has_number(const YAML::Node& parent, const char* key) {
  const YAML::Node n = child(parent, key);
  double v = 0;
  return n && is_plain(n) && read_number(n.Scalar(), v) == NumberProblem::None;
}

int YamlReader::integer(const YAML::Node& parent, const char* key, int fallback) {
  const YAML::Node n = child(parent, key);
  if (!n) return fallback;
  std::int64_t v = 0;
  const NumberProblem p = is_plain(n) ? read_integer(n.Scalar(), v) : NumberProblem::NotANumber;
  if (p != NumberProblem::None || v < INT32_MIN || v > INT32_MAX) {
    error(n, std::string("'") + key + "' must be an integer" + number_hint(p), "number");
    return fallback;
  }
  return static_cast<int>(v);
}

bool YamlReader::boolean(const YAML::Node& parent, const char* key, bool fallback) {
  const YAML::Node n = child(parent, key);
  if (!n) return fallback;
  if (const auto b = is_plain(n) ? read_bool(n.Scalar()) : std::nullopt) return *b;
  error(n, std::string("'") + key + "' must be true or false", "type");
  return fallback;
}

std::string YamlReader::string(const YAML::Node& parent, const char* key) {
  if (placeholder(parent)) return {};
  const YAML::Node n = child(parent, key);
  if (!n) {
    error(parent, std::string("missing key '") + key + "'", "key.missing");
    return {};
  }
  if (!n.IsScalar()) {
    error(n, std::string("'") + key + "' must be a string", "type");
    return {};
  }
  return n.Scalar();
}

std::string YamlReader::string(const YAML::Node& parent, const char* key, const std::string& fallback) {
  return child(parent, key) ? string(parent, key) : fallback;
}

std::vector<double> YamlReader::numbers(const YAML::Node& parent, const char* key, std::size_t n) {
  std::vector<double> out(n, 0.0);
  if (placeholder(parent)) return out;
  const YAML::Node node = child(parent, key);
  if (!node) {
    error(parent, std::string("missing key '") + key + "'", "key.missing");
    return out;
  }
  if (!node.IsSequence() || node.size() != n) {
    error(node, std::string("'") + key + "' must be a list of " + std::to_string(n) + " numbers", "type");
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = number(node[i]);
  return out;
}

}  // namespace activa
