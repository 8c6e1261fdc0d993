#include "engine/language/internal/lua_references.hpp"

#include <cctype>
#include <set>

namespace activa {

namespace {
bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

const std::set<std::string_view>& keywords() {
  static const std::set<std::string_view> k{"and", "break", "do", "else", "elseif", "end", "false", "for",
                                            "function", "goto", "if", "in", "local", "nil", "not", "or",
                                            "repeat", "return", "then", "true", "until", "while"};
  return k;
}

// Skips a long bracket [[...]] / [==[...]==] starting at i; returns the index after it or i.
std::size_t skip_long_bracket(std::string_view s, std::size_t i) {
  if (s[i] != '[') return i;
  std::size_t j = i + 1, level = 0;
  while (j < s.size() && s[j] == '=') ++j, ++level;
  if (j >= s.size() || s[j] != '[') return i;
  const std::string close = "]" + std::string(level, '=') + "]";
  const auto end = s.find(close, j + 1);
  return end == std::string_view::npos ? s.size() : end + close.size();
}
}  // namespace

std::vector<LuaReference> lua_references(std::string_view s) {
  std::vector<LuaReference> out;
  std::set<std::string> locals;  // names bound by `local x` or function parameters: not globals
  std::size_t i = 0;
  char prev_sig = 0;  // last significant character before the current token
  while (i < s.size()) {
    const char c = s[i];
    if (c == '-' && i + 1 < s.size() && s[i + 1] == '-') {  // comment
      const std::size_t lb = skip_long_bracket(s, i + 2);
      if (lb != i + 2) {
        i = lb;
      } else {
        while (i < s.size() && s[i] != '\n') ++i;
      }
      continue;
    }
    if (c == '"' || c == '\'') {
      ++i;
      while (i < s.size() && s[i] != c) i += s[i] == '\\' ? 2 : 1;
      ++i;
      prev_sig = 's';
      continue;
    }
    if (c == '[') {
      const std::size_t lb = skip_long_bracket(s, i);
      if (lb != i) {
        i = lb;
        prev_sig = 's';
        continue;
      }
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      while (i < s.size() && (ident_char(s[i]) || s[i] == '.')) ++i;
      prev_sig = '0';
      continue;
    }
    if (ident_start(c)) {
      const std::size_t start = i;
      while (i < s.size() && ident_char(s[i])) ++i;
      const std::string word(s.substr(start, i - start));
      const bool is_member = prev_sig == '.' || prev_sig == ':';
      prev_sig = 'a';
      if (keywords().count(word)) {
        if (word == "local" || word == "function" || word == "for") {
          // collect the names it binds: local a, b / function f(a, b) / for k, v in
          std::size_t j = i;
          while (j < s.size()) {
            while (j < s.size() && (s[j] == ' ' || s[j] == ',' || s[j] == '(' || s[j] == '\t')) ++j;
            if (j >= s.size() || !ident_start(s[j])) break;
            const std::size_t ws = j;
            while (j < s.size() && ident_char(s[j])) ++j;
            const std::string w(s.substr(ws, j - ws));
            if (keywords().count(w)) break;
            locals.insert(w);
          }
        }
        continue;
      }
      if (is_member || locals.count(word)) continue;
      LuaReference r{word, "", start, 0, 0};
      std::size_t j = i;
      while (j < s.size() && s[j] == ' ') ++j;
      if (j < s.size() && s[j] == '.' && (j + 1 >= s.size() || s[j + 1] != '.')) {
        std::size_t k = j + 1;
        while (k < s.size() && s[k] == ' ') ++k;
        const std::size_t fs = k;
        while (k < s.size() && ident_char(s[k])) ++k;
        r.field = std::string(s.substr(fs, k - fs));
      }
      out.push_back(std::move(r));
      continue;
    }
    if (!std::isspace(static_cast<unsigned char>(c))) prev_sig = c;
    ++i;
  }
  // Positions in one pass over the text (references come in order): per reference from the
  // start would be quadratic in a long expression.
  std::size_t pos = 0, line = 0, line_start = 0;
  for (auto& r : out) {
    for (; pos < r.offset; ++pos)
      if (s[pos] == '\n') {
        ++line;
        line_start = pos + 1;
      }
    r.line = line;
    r.column = r.offset - line_start;
  }
  return out;
}

}  // namespace activa
