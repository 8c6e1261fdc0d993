// Diagnostics as values: "file:line:col: error|warning: message", 1-based, sortable, and
// printable as text or JSON. Everything that reads user files reports through these.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace activa {

struct SourceMark {
  std::string file;
  int line = 0;  // 1-based; 0 when unknown (a file that cannot be read has no position)
  int col = 0;
};

struct Diagnostic {
  enum class Severity { Error, Warning };
  SourceMark where;
  Severity severity = Severity::Error;
  std::string code;  // the kind of problem for programs ("yaml.duplicate-key"); may be empty
  std::string message;

  // One line: control characters and invalid UTF-8 in the file name or the message are
  // escaped, so a name read from a file can never forge another diagnostic line.
  std::string str() const;
  bool is_error() const { return severity == Severity::Error; }
};

using Diagnostics = std::vector<Diagnostic>;

inline Diagnostic error_at(SourceMark m, std::string msg, std::string code = {}) {
  return {std::move(m), Diagnostic::Severity::Error, std::move(code), std::move(msg)};
}
inline Diagnostic warning_at(SourceMark m, std::string msg, std::string code = {}) {
  return {std::move(m), Diagnostic::Severity::Warning, std::move(code), std::move(msg)};
}

bool has_errors(const Diagnostics& d);
// Sorted by file, line, column; duplicates removed.
void sort_diagnostics(Diagnostics& d);
std::string to_text(const Diagnostics& d);
// Always valid JSON, whatever bytes a name holds (invalid UTF-8 becomes U+FFFD).
std::string to_json(const Diagnostics& d);

// `s` for a terminal: \n, \t, ESC and other control characters (C0, DEL, C1) and bytes that
// are not UTF-8 become \n, \t, \x1b...; valid UTF-8 text is kept.
std::string printable(std::string_view s);

}  // namespace activa
