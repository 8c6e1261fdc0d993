#include "engine/language/internal/lua_writes.hpp"

#include <cctype>
#include <set>

namespace activa {

namespace {

struct Token {
  enum Kind { Name, Keyword, Other, End } kind = End;
  std::string text;
  std::size_t line = 0, column = 0;
};

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool is_keyword(const std::string& w) {
  static const std::set<std::string> k{"and", "break", "do", "else", "elseif", "end", "false", "for",
                                       "function", "goto", "if", "in", "local", "nil", "not", "or",
                                       "repeat", "return", "then", "true", "until", "while"};
  return k.count(w) > 0;
}

// Lua's lexical structure, enough to find names and statement punctuation: comments, strings
// and long brackets are skipped.
class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}

  std::vector<Token> all() {
    std::vector<Token> out;
    for (Token t = next(); t.kind != Token::End; t = next()) out.push_back(std::move(t));
    return out;
  }

 private:
  std::size_t long_bracket(std::size_t i) const {  // index after [[...]] / [==[...]==] at i, or i
    if (i >= s_.size() || s_[i] != '[') return i;
    std::size_t j = i + 1, level = 0;
    while (j < s_.size() && s_[j] == '=') ++j, ++level;
    if (j >= s_.size() || s_[j] != '[') return i;
    const std::string close = "]" + std::string(level, '=') + "]";
    const auto end = s_.find(close, j + 1);
    return end == std::string_view::npos ? s_.size() : end + close.size();
  }
  void advance_to(std::size_t j) {
    for (; i_ < j && i_ < s_.size(); ++i_)
      if (s_[i_] == '\n') {
        ++line_;
        line_start_ = i_ + 1;
      }
  }
  Token next() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (std::isspace(static_cast<unsigned char>(c))) {
        advance_to(i_ + 1);
        continue;
      }
      if (c == '-' && i_ + 1 < s_.size() && s_[i_ + 1] == '-') {
        const std::size_t lb = long_bracket(i_ + 2);
        std::size_t j = lb;
        if (lb == i_ + 2)
          while (j < s_.size() && s_[j] != '\n') ++j;
        advance_to(j);
        continue;
      }
      Token t;
      t.line = line_;
      t.column = i_ - line_start_;
      if (c == '"' || c == '\'') {
        std::size_t j = i_ + 1;
        while (j < s_.size() && s_[j] != c && s_[j] != '\n') j += s_[j] == '\\' ? 2 : 1;
        advance_to(j + 1);
        t.kind = Token::Other;
        t.text = "\"";
        return t;
      }
      if (c == '[' && long_bracket(i_) != i_) {
        advance_to(long_bracket(i_));
        t.kind = Token::Other;
        t.text = "\"";
        return t;
      }
      if (ident_start(c)) {
        std::size_t j = i_;
        while (j < s_.size() && ident_char(s_[j])) ++j;
        t.text = std::string(s_.substr(i_, j - i_));
        t.kind = is_keyword(t.text) ? Token::Keyword : Token::Name;
        advance_to(j);
        return t;
      }
      if (std::isdigit(static_cast<unsigned char>(c))) {
        std::size_t j = i_;
        while (j < s_.size() && (ident_char(s_[j]) || s_[j] == '.')) ++j;
        advance_to(j);
        t.kind = Token::Other;
        t.text = "0";
        return t;
      }
      t.kind = Token::Other;
      for (const char* op : {"...", "..", "==", "~=", "<=", ">=", "::", "//", "<<", ">>"})
        if (s_.substr(i_, std::char_traits<char>::length(op)) == op) {
          t.text = op;
          advance_to(i_ + t.text.size());
          return t;
        }
      t.text = std::string(1, c);
      advance_to(i_ + 1);
      return t;
    }
    return Token{};
  }

  std::string_view s_;
  std::size_t i_ = 0, line_ = 0, line_start_ = 0;
};

// Scopes as a stack: each block has its locals; a function block also remembers it is one.
class Scopes {
 public:
  // `braces`: table constructors open around the block; a name followed by '=' deeper than
  // that is a key of a constructor, not an assignment.
  void open(bool function, int braces) { blocks_.push_back({function, braces, {}}); }
  int braces() const { return blocks_.back().braces; }
  void close() {
    if (blocks_.size() > 1) blocks_.pop_back();
  }
  void declare(const std::string& n) { blocks_.back().locals.insert(n); }
  bool is_local(const std::string& n) const {
    for (const auto& b : blocks_)
      if (b.locals.count(n)) return true;
    return false;
  }
  bool in_function() const {
    for (const auto& b : blocks_)
      if (b.function) return true;
    return false;
  }

 private:
  struct Block {
    bool function;
    int braces;
    std::set<std::string> locals;
  };
  std::vector<Block> blocks_{{false, 0, {}}};
};

}  // namespace

std::vector<LuaGlobalWrite> lua_global_writes(std::string_view chunk) {
  const std::vector<Token> t = Lexer(chunk).all();
  std::vector<LuaGlobalWrite> out;
  Scopes scopes;
  std::vector<std::string> pending;  // for-loop variables and parameters, declared in the block they open
  int braces = 0;
  auto at = [&](std::size_t i) -> const Token& {
    static const Token end;
    return i < t.size() ? t[i] : end;
  };
  auto is = [&](std::size_t i, const char* text) { return at(i).text == text && at(i).kind != Token::Name; };
  auto open_pending = [&](bool function) {
    scopes.open(function, braces);
    for (const auto& n : pending) scopes.declare(n);
    pending.clear();
  };
  auto write = [&](const Token& n) {
    if (scopes.in_function() && braces == scopes.braces() && !scopes.is_local(n.text)) out.push_back({n.text, n.line, n.column});
  };
  // Names of a parameter list starting after '(' at i; returns the index after ')'.
  auto params = [&](std::size_t i) {
    while (i < t.size() && !is(i, ")")) {
      if (at(i).kind == Token::Name) pending.push_back(at(i).text);
      ++i;
    }
    return i + 1;
  };
  for (std::size_t i = 0; i < t.size();) {
    const Token& k = t[i];
    const bool member = i > 0 && (is(i - 1, ".") || is(i - 1, ":"));
    if (k.kind == Token::Keyword) {
      if (k.text == "function") {
        // function name(...) / function a.b:c(...) / function(...) (an expression)
        std::size_t j = i + 1;
        if (at(j).kind == Token::Name) {
          const bool plain = !is(j + 1, ".") && !is(j + 1, ":");
          const bool declared_local = i > 0 && t[i - 1].text == "local" && t[i - 1].kind == Token::Keyword;
          if (declared_local)
            scopes.declare(at(j).text);
          else if (plain)
            write(at(j));
          while (at(j).kind == Token::Name || is(j, ".") || is(j, ":")) ++j;
        }
        if (is(j, "(")) j = params(j + 1);
        open_pending(true);
        i = j;
        continue;
      }
      if (k.text == "local") {
        std::size_t j = i + 1;
        if (at(j).text == "function" && at(j).kind == Token::Keyword) {
          ++i;
          continue;
        }
        // local a <const>, b = ...: the names are locals from here on
        while (at(j).kind == Token::Name) {
          scopes.declare(at(j).text);
          ++j;
          if (is(j, "<")) j += 3;  // an attribute: < name >
          if (!is(j, ",")) break;
          ++j;
        }
        i = j;
        continue;
      }
      if (k.text == "for") {
        std::size_t j = i + 1;
        while (at(j).kind == Token::Name || is(j, ",")) {
          if (at(j).kind == Token::Name) pending.push_back(at(j).text);
          ++j;
        }
        i = j;
        continue;
      }
      if (k.text == "do" || k.text == "repeat") open_pending(false);
      if (k.text == "if") scopes.open(false, braces);
      if (k.text == "end" || k.text == "until") scopes.close();
      ++i;
      continue;
    }
    if (is(i, "{")) ++braces;
    if (is(i, "}") && braces > 0) --braces;
    if (k.kind == Token::Name && !member) {
      // a, b, c = ... : a list of plain names followed by a single '='
      std::size_t j = i;
      std::vector<std::size_t> names;
      while (at(j).kind == Token::Name) {
        names.push_back(j);
        if (!is(j + 1, ",")) break;
        j += 2;
      }
      if (is(j + 1, "=")) {
        for (const std::size_t n : names) write(t[n]);
        i = j + 2;
        continue;
      }
    }
    ++i;
  }
  return out;
}

}  // namespace activa
