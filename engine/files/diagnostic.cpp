#include "engine/files/diagnostic.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <tuple>

namespace activa {

std::string Diagnostic::str() const {
  std::string s = where.file;
  if (where.line > 0) s += ":" + std::to_string(where.line) + ":" + std::to_string(std::max(where.col, 1));
  s += is_error() ? ": error: " : ": warning: ";
  s += message;
  return s;
}

bool has_errors(const Diagnostics& d) {
  return std::any_of(d.begin(), d.end(), [](const Diagnostic& x) { return x.is_error(); });
}

void sort_diagnostics(Diagnostics& d) {
  auto key = [](const Diagnostic& x) { return std::tie(x.where.file, x.where.line, x.where.col, x.message); };
  std::stable_sort(d.begin(), d.end(), [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
  d.erase(std::unique(d.begin(), d.end(), [&](const Diagnostic& a, const Diagnostic& b) { return key(a) == key(b); }),
          d.end());
}

std::string to_text(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d) s += x.str() + "\n";
  return s;
}

std::string to_json(const Diagnostics& d) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : d)
    a.push_back({{"file", x.where.file},
                 {"line", x.where.line},
                 {"col", x.where.col},
                 {"severity", x.is_error() ? "error" : "warning"},
                 {"message", x.message}});
  return a.dump(2) + "\n";
}

}  // namespace activa
