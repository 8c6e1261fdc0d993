// Diagnostics as values: a loader returns either a value or the errors a user can act on,
// each formatted "file:line:col: error: message" (1-based), never an exception or a crash.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace activa::platform {

template <class T>
struct Loaded {
  std::optional<T> value;
  std::vector<std::string> errors;

  bool ok() const { return value.has_value() && errors.empty(); }
  explicit operator bool() const { return ok(); }
  // All errors on one line each; convenient for test failure messages and CLI output.
  std::string message() const {
    std::string out;
    for (const auto& e : errors) out += e + "\n";
    return out;
  }
};

// line and col are 1-based.
inline std::string format_error(const std::string& file, int line, int col, const std::string& msg) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: " + msg;
}

}  // namespace activa::platform
