// Diagnostics as values: "file:line:col: error|warning: message", 1-based, sortable, and
// printable as text or JSON. Everything that reads user files reports through these.
#pragma once

#include <string>
#include <vector>

namespace activa {

struct SourceMark {
  std::string file;
  int line = 0;  // 1-based; 0 when unknown
  int col = 0;
};

struct Diagnostic {
  enum class Severity { Error, Warning };
  SourceMark where;
  Severity severity = Severity::Error;
  std::string message;

  std::string str() const;
  bool is_error() const { return severity == Severity::Error; }
};

using Diagnostics = std::vector<Diagnostic>;

inline Diagnostic error_at(const SourceMark& m, std::string msg) { return {m, Diagnostic::Severity::Error, std::move(msg)}; }
inline Diagnostic warning_at(const SourceMark& m, std::string msg) {
  return {m, Diagnostic::Severity::Warning, std::move(msg)};
}

bool has_errors(const Diagnostics& d);
// Sorted by file, line, column; duplicates removed.
void sort_diagnostics(Diagnostics& d);
std::string to_text(const Diagnostics& d);
std::string to_json(const Diagnostics& d);

}  // namespace activa
