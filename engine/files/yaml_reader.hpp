// The one YAML reading layer for every user file: the door (user_file.hpp), then yaml-cpp under
// limits (limits.hpp), then helpers that read values the same way in every format:
//  - positions: yaml-cpp's 0-based marks become 1-based SourceMarks here, and only here;
//  - keys: a duplicate key is an error everywhere (yaml-cpp keeps the first silently), a key
//    must be a plain scalar, and check_keys() refuses keys a format does not know;
//  - numbers: YAML 1.2 core, decimal and finite only (0x10, 0o17, .inf and .nan are refused
//    with a clear error, never read as 16 or infinity); booleans: true and false only.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "engine/files/result.hpp"

namespace activa {

// The conversion from a yaml-cpp mark; a null mark (a node made in code) has no position.
SourceMark source_mark(const YAML::Mark& m, const std::string& file);

// Parses one YAML document from `text` (named `file` in diagnostics), after check_user_text.
// Refused without a tree (value empty): the door's errors, syntax errors, anchors and aliases,
// more than limits::kMaxYamlNodes nodes or deeper than limits::kMaxYamlDepth. Reported with the
// tree (value set, ok() false): duplicate keys, keys that are not scalars, a second document.
Result<YAML::Node> parse_yaml(std::string_view text, const std::string& file);

// ---- Scalars, read once, the same way for every format. ----

enum class NumberProblem { None, NotANumber, Radix, NotFinite };
// A finite decimal number ("+1.5", "-2", "3e-2", ".5"); "0x10", ".inf", "nan", "1e999" are not.
NumberProblem read_number(std::string_view s, double& out);
// A decimal integer in the range of int64 ("12", "-3", "+4"; not "0x10", "1.0", "1e3").
NumberProblem read_integer(std::string_view s, std::int64_t& out);
// "" for None and NotANumber, else why the text is not taken, to append to a message:
// " (write numbers in decimal: 0x, 0o and 0b are not read)" or " (not a finite number)".
std::string number_hint(NumberProblem p);
// Only true and false (yaml-cpp would also read yes, no, on, off, True, y...).
std::optional<bool> read_bool(std::string_view s);
// A scalar written without quotes or a tag: only those can be numbers or booleans.
bool is_plain(const YAML::Node& n);

// Collects the diagnostics of reading one file; getters return a fallback on error so that one
// pass reports every problem, not just the first. A getter on a placeholder (the fallback of a
// missing or mistyped map) says nothing: that map's problem was reported once already.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  Diagnostics& diagnostics() { return diags_; }
  bool failed() const { return has_errors(diags_); }

  // parse_yaml into this reader's diagnostics; Undefined if there is no tree to read.
  YAML::Node parse(std::string_view text);
  // The same for a format whose top level is a mapping: Undefined (and `not_a_map` reported)
  // if it is something else.
  YAML::Node parse_map(std::string_view text, const std::string& not_a_map);
  // The value if nothing went wrong, otherwise the diagnostics alone.
  template <class T>
  Result<T> result(T&& value) {
    if (failed()) return Result<T>::failure(std::move(diags_));
    return Result<T>{std::forward<T>(value), std::move(diags_)};
  }

  SourceMark mark(const YAML::Node& n) const { return source_mark(n.Mark(), file_); }
  void error(const YAML::Node& at, std::string msg, std::string code = {});
  void error(const YAML::Mark& at, std::string msg, std::string code = {});

  // Reports every key of `map` not in `allowed`, at the key: "unknown key 'x'[ in what]
  // (expected one of: a, b)". Not a map: nothing (the getter reading it says so).
  void check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed, const std::string& what = {});
  void check_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what = {});

  // Required child that must be a map; a placeholder on error.
  YAML::Node map(const YAML::Node& parent, const char* key);
  double number(const YAML::Node& parent, const char* key);
  double number(const YAML::Node& parent, const char* key, double fallback);  // optional; fallback on error too
  double number(const YAML::Node& node);                                     // the node itself
  int integer(const YAML::Node& parent, const char* key, int fallback);
  bool boolean(const YAML::Node& parent, const char* key, bool fallback);
  std::string string(const YAML::Node& parent, const char* key);
  std::string string(const YAML::Node& parent, const char* key, const std::string& fallback);
  // A list of exactly n numbers, e.g. [x, y, z].
  std::vector<double> numbers(const YAML::Node& parent, const char* key, std::size_t n);
  // The key is there and holds a number. A range check after a getter asks this first, so one
  // bad value is reported once ("expected a number"), not again as out of range.
  static bool has_number(const YAML::Node& parent, const char* key);

 private:
  static bool placeholder(const YAML::Node& n) { return n.Mark().is_null(); }
  static YAML::Node child(const YAML::Node& parent, const char* key);
  void unknown_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what);
  std::string file_;
  Diagnostics diags_;
};

// Each entry of a map once: later duplicates and keys that are not scalars (both reported by
// parse_yaml) are skipped. f(const std::string& key, const YAML::Node& key_node, const YAML::Node& value).
template <class F>
void each_entry(const YAML::Node& map, F&& f) {
  std::set<std::string> seen;
  for (const auto& kv : map)
    if (kv.first.IsScalar() && seen.insert(kv.first.Scalar()).second) f(kv.first.Scalar(), kv.first, kv.second);
}

}  // namespace activa
