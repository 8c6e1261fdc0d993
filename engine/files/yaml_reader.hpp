// Small helpers to read YAML config with positions in the errors (yaml-cpp marks are 0-based).
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "engine/files/result.hpp"

namespace activa::platform {

// Collects errors while reading one YAML document; getters return a fallback on error so that
// one pass reports every problem, not just the first.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  std::vector<std::string>& errors() { return errors_; }
  bool failed() const { return !errors_.empty(); }

  void error(const YAML::Node& at, const std::string& msg);
  void error(const YAML::Mark& at, const std::string& msg);

  // Required child that must be a map/sequence; returns an undefined-safe node (Null) on error.
  YAML::Node map(const YAML::Node& parent, const char* key);
  double number(const YAML::Node& parent, const char* key);
  double number(const YAML::Node& parent, const char* key, double fallback);  // optional
  double number(const YAML::Node& node);                                     // the node itself
  int integer(const YAML::Node& parent, const char* key, int fallback);
  bool boolean(const YAML::Node& parent, const char* key, bool fallback);
  std::string string(const YAML::Node& parent, const char* key);
  std::string string(const YAML::Node& parent, const char* key, const std::string& fallback);
  // Reports every key of `map` not in `allowed` (typos), at the key.
  void keys(const YAML::Node& map, std::initializer_list<const char*> allowed);
  // A list of exactly n numbers, e.g. [x, y, z].
  std::vector<double> numbers(const YAML::Node& parent, const char* key, std::size_t n);

 private:
  std::string file_;
  std::vector<std::string> errors_;
};

// Parses a file (or text) into a node; on a syntax error appends a diagnostic and returns Null.
YAML::Node load_yaml_file(const std::string& path, std::vector<std::string>& errors);
YAML::Node load_yaml_text(const std::string& text, const std::string& file, std::vector<std::string>& errors);

}  // namespace activa::platform
