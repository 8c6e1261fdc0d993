// What every loader returns: the value, or the diagnostics a user can act on (never an
// exception or a crash). A value may come with warnings; with an error it is not to be used.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "engine/files/diagnostic.hpp"

namespace activa {

template <class T>
struct Result {
  std::optional<T> value;
  Diagnostics diagnostics;

  bool ok() const { return value.has_value() && !has_errors(diagnostics); }
  explicit operator bool() const { return ok(); }
  // Every diagnostic on a line of its own, for test failure messages and the CLI.
  std::string message() const { return to_text(diagnostics); }
  // The value, as with std::optional (only when there is one).
  T& operator*() { return *value; }
  const T& operator*() const { return *value; }
  T* operator->() { return &*value; }
  const T* operator->() const { return &*value; }

  static Result failure(Diagnostics d) { return Result{std::nullopt, std::move(d)}; }
  static Result failure(Diagnostic d) { return Result{std::nullopt, Diagnostics{std::move(d)}}; }
};

}  // namespace activa
