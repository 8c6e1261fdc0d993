// Checking files the way `activa check` does, for the checker tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/language/behavior_check.hpp"

namespace activa::test {

inline std::string data_file(const std::string& rel) { return std::string(ACTIVA_TEST_DATA) + "/" + rel; }

// Reads and checks `paths` together against the registered components; all findings, sorted.
inline Diagnostics check_paths(const std::vector<std::string>& paths, const Catalogue& base = Catalogue::registered()) {
  Diagnostics d;
  const auto files = read_behavior_files(paths, d);
  const CheckedSet set = check_behaviors(files, base);
  d.insert(d.end(), set.diagnostics.begin(), set.diagnostics.end());
  sort_diagnostics(d);
  return d;
}

// Checks one text as a file named `name`.
inline Diagnostics check_text(const std::string& text, const std::string& name = "inline.yaml") {
  return check_behaviors({{name, text}}).diagnostics;
}

inline std::string file_name(const Diagnostic& d) { return std::filesystem::path(d.where.file).filename().string(); }

}  // namespace activa::test
