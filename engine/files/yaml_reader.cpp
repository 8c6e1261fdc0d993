#include "engine/files/yaml_reader.hpp"

#include <fstream>
#include <set>
#include <sstream>

namespace activa::platform {

void YamlReader::error(const YAML::Mark& at, const std::string& msg) {
  const int line = at.line < 0 ? 1 : at.line + 1;
  const int col = at.column < 0 ? 1 : at.column + 1;
  errors_.push_back(format_error(file_, line, col, msg));
}

void YamlReader::error(const YAML::Node& at, const std::string& msg) { error(at.Mark(), msg); }

YAML::Node YamlReader::map(const YAML::Node& parent, const char* key) {
  const YAML::Node n = parent[key];
  if (!n) {
    error(parent, std::string("missing key '") + key + "'");
    return YAML::Node(YAML::NodeType::Map);
  }
  if (!n.IsMap()) {
    error(n, std::string("'") + key + "' must be a map");
    return YAML::Node(YAML::NodeType::Map);
  }
  return n;
}

double YamlReader::number(const YAML::Node& node) {
  if (!node.IsScalar()) {
    error(node, "expected a number");
    return 0.0;
  }
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    error(node, "expected a number, found '" + node.Scalar() + "'");
    return 0.0;
  }
}

double YamlReader::number(const YAML::Node& parent, const char* key) {
  const YAML::Node n = parent[key];
  if (!n) {
    error(parent, std::string("missing key '") + key + "'");
    return 0.0;
  }
  return number(n);
}

double YamlReader::number(const YAML::Node& parent, const char* key, double fallback) {
  const YAML::Node n = parent[key];
  return n ? number(n) : fallback;
}

int YamlReader::integer(const YAML::Node& parent, const char* key, int fallback) {
  const YAML::Node n = parent[key];
  if (!n) return fallback;
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    error(n, std::string("'") + key + "' must be an integer");
    return fallback;
  }
}

bool YamlReader::boolean(const YAML::Node& parent, const char* key, bool fallback) {
  const YAML::Node n = parent[key];
  if (!n) return fallback;
  // Only true/false: yaml-cpp would also accept on/off/yes/no, which hides typos.
  if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
  error(n, std::string("'") + key + "' must be true or false");
  return fallback;
}

std::string YamlReader::string(const YAML::Node& parent, const char* key) {
  const YAML::Node n = parent[key];
  if (!n) {
    error(parent, std::string("missing key '") + key + "'");
    return {};
  }
  if (!n.IsScalar()) {
    error(n, std::string("'") + key + "' must be a string");
    return {};
  }
  return n.Scalar();
}

std::string YamlReader::string(const YAML::Node& parent, const char* key, const std::string& fallback) {
  return parent[key] ? string(parent, key) : fallback;
}

void YamlReader::keys(const YAML::Node& map, std::initializer_list<const char*> allowed) {
  if (!map.IsMap()) return;
  const std::set<std::string> ok(allowed.begin(), allowed.end());
  for (const auto& kv : map) {
    if (ok.count(kv.first.Scalar())) continue;
    std::string list;
    for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
    error(kv.first, "unknown key '" + kv.first.Scalar() + "' (expected one of: " + list + ")");
  }
}

std::vector<double> YamlReader::numbers(const YAML::Node& parent, const char* key, std::size_t n) {
  const YAML::Node node = parent[key];
  std::vector<double> out(n, 0.0);
  if (!node) {
    error(parent, std::string("missing key '") + key + "'");
    return out;
  }
  if (!node.IsSequence() || node.size() != n) {
    error(node, std::string("'") + key + "' must be a list of " + std::to_string(n) + " numbers");
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = number(node[i]);
  return out;
}

YAML::Node load_yaml_text(const std::string& text, const std::string& file, std::vector<std::string>& errors) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    errors.push_back(format_error(file, e.mark.line + 1, e.mark.column + 1, e.msg));
    return YAML::Node();
  }
}

YAML::Node load_yaml_file(const std::string& path, std::vector<std::string>& errors) {
  std::ifstream in(path);
  if (!in) {
    errors.push_back(format_error(path, 1, 1, "cannot open file"));
    return YAML::Node();
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return load_yaml_text(ss.str(), path, errors);
}

}  // namespace activa::platform
