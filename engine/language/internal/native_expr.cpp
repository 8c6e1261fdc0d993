// The subset's parser: Lua 5.4's lexical rules and operator priorities (lparser.c's subexpr),
// refusing (null) at the first thing outside the subset, so the expression stays in Lua.
#include "engine/language/internal/native_expr.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iterator>

namespace activa {

namespace {

using Op = NativeExpr::Op;

struct Token {
  enum class Kind : unsigned char { End, Name, Int, Float, String, Symbol } kind = Kind::End;
  std::string_view text;
  std::int64_t i = 0;
  double f = 0;
};

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// A decimal numeral as Lua reads it: an integer unless it has a point or an exponent, or
// overflows (then a float). Hex numerals are left to Lua.
bool numeral(std::string_view s, Token& t) {
  bool is_float = false;
  for (char c : s) {
    if (c == '.' || c == 'e' || c == 'E')
      is_float = true;
    else if (!is_digit(c) && c != '+' && c != '-')
      return false;
  }
  if (!is_float) {
    std::uint64_t v = 0;
    bool overflow = false;
    for (char c : s) {
      const auto d = static_cast<std::uint64_t>(c - '0');
      if (v > (static_cast<std::uint64_t>(INT64_MAX) - d) / 10) overflow = true;
      v = v * 10 + d;
    }
    if (!overflow) {
      t.kind = Token::Kind::Int;
      t.i = static_cast<std::int64_t>(v);
      return true;
    }
  }
  const std::string z(s);
  char* end = nullptr;
  errno = 0;
  t.f = std::strtod(z.c_str(), &end);
  if (end != z.c_str() + z.size()) return false;
  t.kind = Token::Kind::Float;
  return true;
}

class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}

  // False at anything outside the subset's tokens (comments, long strings, escapes, ...).
  bool next(Token& t) {
    while (p_ < s_.size() && is_space(s_[p_])) ++p_;
    t = Token{};
    if (p_ >= s_.size()) return true;
    const std::size_t start = p_;
    const char c = s_[p_];
    if (is_alpha(c)) {
      while (p_ < s_.size() && (is_alpha(s_[p_]) || is_digit(s_[p_]))) ++p_;
      t.kind = Token::Kind::Name;
      t.text = s_.substr(start, p_ - start);
      return true;
    }
    if (is_digit(c) || (c == '.' && p_ + 1 < s_.size() && is_digit(s_[p_ + 1]))) {
      // llex.c read_numeral: digits, points, exponent signs and any alphanumeric.
      while (p_ < s_.size()) {
        const char d = s_[p_];
        if ((d == '+' || d == '-') && (s_[p_ - 1] == 'e' || s_[p_ - 1] == 'E'))
          ++p_;
        else if (is_alpha(d) || is_digit(d) || d == '.')
          ++p_;
        else
          break;
      }
      t.text = s_.substr(start, p_ - start);
      return numeral(t.text, t);
    }
    if (c == '\'' || c == '"') {
      ++p_;
      while (p_ < s_.size() && s_[p_] != c) {
        if (s_[p_] == '\\' || s_[p_] == '\n' || s_[p_] == '\r') return false;
        ++p_;
      }
      if (p_ >= s_.size()) return false;
      t.kind = Token::Kind::String;
      t.text = s_.substr(start + 1, p_ - start - 1);
      ++p_;
      return true;
    }
    for (std::string_view sym : {"//", "==", "~=", "<=", ">=", "+", "-", "*", "/", "%", "^", "<", ">", "(", ")", ",", "."}) {
      if (s_.substr(p_, sym.size()) == sym) {
        if (sym == "-" && s_.substr(p_, 2) == "--") return false;  // a comment
        if (sym == "." && s_.substr(p_, 2) == "..") return false;  // concatenation
        p_ += sym.size();
        t.kind = Token::Kind::Symbol;
        t.text = sym;
        return true;
      }
    }
    return false;
  }

 private:
  std::string_view s_;
  std::size_t p_ = 0;
};

// lparser.c's priority table: {left, right}; right < left makes an operator right-associative.
struct Binary {
  Op op;
  int left, right;
};
bool binary(const Token& t, Binary& b) {
  if (t.kind == Token::Kind::Name) {
    if (t.text == "and") b = {Op::And, 2, 2};
    else if (t.text == "or") b = {Op::Or, 1, 1};
    else return false;
    return true;
  }
  if (t.kind != Token::Kind::Symbol) return false;
  static const struct { std::string_view s; Binary b; } table[] = {
      {"+", {Op::Add, 10, 10}}, {"-", {Op::Sub, 10, 10}}, {"*", {Op::Mul, 11, 11}}, {"/", {Op::Div, 11, 11}},
      {"//", {Op::IDiv, 11, 11}}, {"%", {Op::Mod, 11, 11}}, {"^", {Op::Pow, 14, 13}},
      {"==", {Op::Eq, 3, 3}}, {"~=", {Op::Ne, 3, 3}}, {"<", {Op::Lt, 3, 3}}, {"<=", {Op::Le, 3, 3}},
      {">", {Op::Gt, 3, 3}}, {">=", {Op::Ge, 3, 3}},
  };
  for (const auto& e : table)
    if (e.s == t.text) {
      b = e.b;
      return true;
    }
  return false;
}
constexpr int kUnaryPriority = 12;

class Parser {
 public:
  Parser(std::string_view text, const NativeNames& names, NativeExpr& tree) : lex_(text), names_(names), tree_(tree) {}

  bool run() {
    if (!advance()) return false;
    int root = -1;
    if (!subexpr(0, root) || tok_.kind != Token::Kind::End) return false;
    tree_.set_root(root);
    return true;
  }

 private:
  bool advance() { return lex_.next(tok_); }
  bool is_symbol(std::string_view s) const { return tok_.kind == Token::Kind::Symbol && tok_.text == s; }
  bool is_name(std::string_view s) const { return tok_.kind == Token::Kind::Name && tok_.text == s; }

  bool subexpr(int limit, int& out) {
    Op unary = Op::Const;
    if (is_name("not")) unary = Op::Not;
    else if (is_symbol("-")) unary = Op::Neg;
    if (unary != Op::Const) {
      if (!advance()) return false;
      int operand = -1;
      if (!subexpr(kUnaryPriority, operand)) return false;
      NativeExpr::Node n;
      n.op = unary;
      n.a = operand;
      out = folded(tree_.add(n));
    } else if (!simple(out)) {
      return false;
    }
    Binary b{};
    while (binary(tok_, b) && b.left > limit) {
      if (!advance()) return false;
      int rhs = -1;
      if (!subexpr(b.right, rhs)) return false;
      NativeExpr::Node n;
      n.op = b.op;
      n.a = out;
      n.b = rhs;
      // lcode.c codes `e - k`, k an integer constant, as `e + (-k)` (OP_ADDI): the same
      // value, but for a float -0.0 minus 0, which is then 0.0.
      if (const NativeExpr::Node& k = tree_.node(rhs); n.op == Op::Sub && k.op == Op::Const &&
                                                       k.value.kind == NativeValue::Kind::Int && k.value.i >= -127 && k.value.i <= 127) {
        NativeExpr::Node negated = k;
        negated.value.i = -k.value.i;
        n.op = Op::Add;
        n.b = tree_.add(negated);
      }
      out = folded(tree_.add(n));
    }
    return true;
  }

  // lcode.c constfolding: arithmetic on numerals is done at compile time unless it divides by
  // zero or gives NaN or a float zero (whose sign the fold could lose). What it changes: a
  // folded integer is a constant the rule above applies to.
  int folded(int index) {
    const NativeExpr::Node& n = tree_.node(index);
    const bool arithmetic = n.op == Op::Add || n.op == Op::Sub || n.op == Op::Mul || n.op == Op::Div ||
                            n.op == Op::IDiv || n.op == Op::Mod || n.op == Op::Pow || n.op == Op::Neg;
    if (!arithmetic) return index;
    auto numeral = [this](int k) {
      const NativeExpr::Node& c = tree_.node(k);
      return c.op == Op::Const && c.value.is_number();
    };
    if (!numeral(n.a) || (n.op != Op::Neg && !numeral(n.b))) return index;
    if ((n.op == Op::Div || n.op == Op::IDiv || n.op == Op::Mod) && tree_.node(n.b).value.as_double() == 0) return index;
    NativeValue v;
    if (tree_.fold(index, v) != NativeExpr::Status::Value) return index;
    if (v.kind == NativeValue::Kind::Float && (std::isnan(v.f) || v.f == 0)) return index;
    NativeExpr::Node c;
    c.op = Op::Const;
    c.value = v;
    tree_.replace(index, c);
    return index;
  }

  bool constant(NativeValue v, int& out) {
    NativeExpr::Node n;
    n.op = Op::Const;
    n.value = v;
    out = tree_.add(n);
    return advance();
  }

  bool simple(int& out) {
    switch (tok_.kind) {
      case Token::Kind::Int: return constant(NativeValue::integer(tok_.i), out);
      case Token::Kind::Float: return constant(NativeValue::number(tok_.f), out);
      case Token::Kind::String: {
        out = tree_.add_string(tok_.text);
        return advance();
      }
      case Token::Kind::Name:
        if (tok_.text == "nil") return constant(NativeValue{}, out);
        if (tok_.text == "true") return constant(NativeValue::boolean(true), out);
        if (tok_.text == "false") return constant(NativeValue::boolean(false), out);
        return suffixed(out);
      case Token::Kind::Symbol:
        if (!is_symbol("(")) return false;
        if (!advance() || !subexpr(0, out) || !is_symbol(")")) return false;
        if (!advance()) return false;
        return !suffix_follows();
      case Token::Kind::End: return false;
    }
    return false;
  }

  // Indexing, a method or a call after a value the subset reads whole: left to Lua.
  bool suffix_follows() const {
    return is_symbol(".") || is_symbol("(") || tok_.kind == Token::Kind::String ||
           (tok_.kind == Token::Kind::Symbol && (tok_.text == "[" || tok_.text == ":" || tok_.text == "{"));
  }

  bool suffixed(int& out) {
    static const std::string_view keywords[] = {"and", "break", "do", "else", "elseif", "end", "for", "function", "goto",
                                                "if", "in", "local", "not", "or", "repeat", "return", "then", "until", "while"};
    for (auto k : keywords)
      if (tok_.text == k) return false;
    const std::string_view name = tok_.text;
    if (!advance()) return false;
    NativeLeaf leaf;
    if (!is_symbol(".")) {
      if (suffix_follows() || !names_.bare || !names_.bare(name, leaf)) return false;
      out = tree_.add_leaf(std::move(leaf));
      return true;
    }
    if (!advance() || tok_.kind != Token::Kind::Name) return false;
    const std::string_view field = tok_.text;
    if (!advance()) return false;
    if (name == "math" && names_.math && is_symbol("(")) return call(field, out);
    if (suffix_follows() || !names_.field || !names_.field(name, field, leaf)) return false;
    out = tree_.add_leaf(std::move(leaf));
    return true;
  }

  bool call(std::string_view function, int& out) {
    static const struct { std::string_view name; Op op; bool variadic; } functions[] = {
        {"abs", Op::Abs, false}, {"floor", Op::Floor, false}, {"ceil", Op::Ceil, false}, {"rad", Op::Rad, false},
        {"deg", Op::Deg, false}, {"min", Op::Min, true},      {"max", Op::Max, true},
    };
    const auto* f = std::find_if(std::begin(functions), std::end(functions), [function](const auto& e) { return e.name == function; });
    if (f == std::end(functions) || !advance()) return false;
    std::vector<int> args;
    while (!is_symbol(")")) {
      int a = -1;
      if (!subexpr(0, a)) return false;
      args.push_back(a);
      if (is_symbol(",")) {
        if (!advance()) return false;
      } else if (!is_symbol(")")) {
        return false;
      }
    }
    if (!advance() || suffix_follows()) return false;
    // Another count of arguments (none, extra ones Lua would evaluate and drop) stays in Lua.
    if (args.empty() || (!f->variadic && args.size() != 1)) return false;
    NativeExpr::Node n;
    n.op = f->op;
    n.a = static_cast<int>(tree_.args().size());
    n.b = static_cast<int>(args.size());
    tree_.args().insert(tree_.args().end(), args.begin(), args.end());
    out = tree_.add(n);
    return true;
  }

  Lexer lex_;
  const NativeNames& names_;
  NativeExpr& tree_;
  Token tok_;
};

}  // namespace

int NativeExpr::add(Node n) {
  nodes_.push_back(n);
  return static_cast<int>(nodes_.size()) - 1;
}

int NativeExpr::add_leaf(NativeLeaf leaf) {
  leaves_.push_back(std::move(leaf));
  Node n;
  n.op = Op::Leaf;
  n.leaf = static_cast<int>(leaves_.size()) - 1;
  return add(n);
}

int NativeExpr::add_string(std::string_view s) {
  strings_.push_back(std::make_unique<std::string>(s));
  Node n;
  n.op = Op::Const;
  n.value = NativeValue::string(*strings_.back());
  return add(n);
}

std::shared_ptr<const NativeExpr> NativeExpr::compile(std::string_view text, const NativeNames& names) {
  auto tree = std::make_shared<NativeExpr>();
  if (!Parser(text, names, *tree).run()) return nullptr;
  return tree;
}

}  // namespace activa
