#include "engine/files/diagnostic.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <tuple>

#include "engine/files/utf8.hpp"

namespace activa {

std::string printable(std::string_view s) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = utf8_sequence_length(s, i);
    if (n == 0) {  // not UTF-8: show the byte
      out.append("\\x").push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
      ++i;
      continue;
    }
    const bool c1 = n == 2 && c == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0;  // U+0080..U+009F
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      out.append("\\x").push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    } else if (c1) {
      const auto v = static_cast<unsigned char>(s[i + 1]);
      out.append("\\u00").push_back(hex[v >> 4]);
      out.push_back(hex[v & 15]);
    } else {
      out.append(s.substr(i, n));
    }
    i += n;
  }
  return out;
}

std::string Diagnostic::str() const {
  std::string s = printable(where.file);
  if (where.line > 0) s += ":" + std::to_string(where.line) + ":" + std::to_string(std::max(where.col, 1));
  s += is_error() ? ": error: " : ": warning: ";
  s += printable(message);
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
                 {"code", x.code},
                 {"message", x.message}});
  return a.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace activa
