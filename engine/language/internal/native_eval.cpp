// The subset's evaluator, with Lua 5.4's own rules (lvm.c, lobject.c, lmathlib.c): integer
// arithmetic wraps, `/` and `^` are always float, `//` and `%` floor, int/float comparisons are
// exact, `and`/`or` give an operand, math.floor/ceil give an integer when it fits.
#include <cmath>

#include "engine/core/component.hpp"
#include "engine/language/internal/native_expr.hpp"

namespace activa {

namespace {

using Kind = NativeValue::Kind;
using Status = NativeExpr::Status;

std::int64_t wrap(std::uint64_t u) { return static_cast<std::int64_t>(u); }

// lua_numbertointeger: the float's value as an integer, if it is in range.
bool float_to_int(double f, std::int64_t& out) {
  if (f >= -9223372036854775808.0 && f < 9223372036854775808.0) {
    out = static_cast<std::int64_t>(f);
    return true;
  }
  return false;
}

// l_intfitsf: an integer a double holds exactly.
bool fits_float(std::int64_t i) { return static_cast<std::uint64_t>(i) + (1ull << 53) <= (2ull << 53); }

// lvm.c LTintfloat, LEintfloat, LTfloatint, LEfloatint.
bool lt_int_float(std::int64_t i, double f) {
  if (fits_float(i)) return static_cast<double>(i) < f;
  std::int64_t fi;
  if (float_to_int(std::ceil(f), fi)) return i < fi;
  return f > 0;
}
bool le_int_float(std::int64_t i, double f) {
  if (fits_float(i)) return static_cast<double>(i) <= f;
  std::int64_t fi;
  if (float_to_int(std::floor(f), fi)) return i <= fi;
  return f > 0;
}
bool lt_float_int(double f, std::int64_t i) {
  if (fits_float(i)) return f < static_cast<double>(i);
  std::int64_t fi;
  if (float_to_int(std::floor(f), fi)) return fi < i;
  return f < 0;
}
bool le_float_int(double f, std::int64_t i) {
  if (fits_float(i)) return f <= static_cast<double>(i);
  std::int64_t fi;
  if (float_to_int(std::ceil(f), fi)) return fi <= i;
  return f < 0;
}

bool less(const NativeValue& a, const NativeValue& b) {
  if (a.kind == Kind::Int) return b.kind == Kind::Int ? a.i < b.i : lt_int_float(a.i, b.f);
  return b.kind == Kind::Float ? a.f < b.f : lt_float_int(a.f, b.i);
}
bool less_equal(const NativeValue& a, const NativeValue& b) {
  if (a.kind == Kind::Int) return b.kind == Kind::Int ? a.i <= b.i : le_int_float(a.i, b.f);
  return b.kind == Kind::Float ? a.f <= b.f : le_float_int(a.f, b.i);
}

// luaV_equalobj for the subset's values: numbers by value (an integer and a float are equal
// when the float is exactly that integer), strings by content, no coercion between types.
bool equal(const NativeValue& a, const NativeValue& b) {
  if (a.kind != b.kind) {
    if (!a.is_number() || !b.is_number()) return false;
    const NativeValue& in = a.kind == Kind::Int ? a : b;
    const NativeValue& fl = a.kind == Kind::Int ? b : a;
    std::int64_t fi;
    return std::floor(fl.f) == fl.f && float_to_int(fl.f, fi) && fi == in.i;
  }
  switch (a.kind) {
    case Kind::Nil: return true;
    case Kind::Bool: return a.b == b.b;
    case Kind::Int: return a.i == b.i;
    case Kind::Float: return a.f == b.f;
    case Kind::String: return a.str() == b.str();
  }
  return false;
}

// A string in arithmetic: Lua's string library converts it if it is a numeral, so only a
// string that cannot be one (it starts with a letter or '_', as enum names do) is surely an
// error; any other is left to Lua.
Status not_a_number(const NativeValue& v) {
  if (v.kind != Kind::String) return Status::Error;
  const char c = v.len ? v.s[0] : ' ';
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ? Status::Error : Status::Lua;
}

// lvm.c luaV_idiv and luaV_mod, lobject.c luai_nummod: the floor's rounding.
std::int64_t int_floor_div(std::int64_t m, std::int64_t n) {
  if (n == -1) return wrap(0u - static_cast<std::uint64_t>(m));
  std::int64_t q = m / n;
  if ((m ^ n) < 0 && m % n != 0) q -= 1;
  return q;
}
std::int64_t int_mod(std::int64_t m, std::int64_t n) {
  if (n == -1) return 0;
  std::int64_t r = m % n;
  if (r != 0 && (r ^ n) < 0) r += n;
  return r;
}
double float_mod(double a, double b) {
  double m = std::fmod(a, b);
  if (m * b < 0) m += b;  // fmod truncates: a remainder of the other sign than b is floored
  return m;
}

Status arith(NativeExpr::Op op, const NativeValue& a, const NativeValue& b, NativeValue& out) {
  using Op = NativeExpr::Op;
  if (!a.is_number()) return not_a_number(a);
  if (!b.is_number()) return not_a_number(b);
  if (a.kind == Kind::Int && b.kind == Kind::Int && op != Op::Div && op != Op::Pow) {
    const auto x = static_cast<std::uint64_t>(a.i), y = static_cast<std::uint64_t>(b.i);
    switch (op) {
      case Op::Add: out = NativeValue::integer(wrap(x + y)); return Status::Value;
      case Op::Sub: out = NativeValue::integer(wrap(x - y)); return Status::Value;
      case Op::Mul: out = NativeValue::integer(wrap(x * y)); return Status::Value;
      case Op::IDiv:
        if (b.i == 0) return Status::Error;  // "attempt to perform 'n//0'"
        out = NativeValue::integer(int_floor_div(a.i, b.i));
        return Status::Value;
      case Op::Mod:
        if (b.i == 0) return Status::Error;  // "attempt to perform 'n%%0'"
        out = NativeValue::integer(int_mod(a.i, b.i));
        return Status::Value;
      default: break;
    }
  }
  const double x = a.as_double(), y = b.as_double();
  double r = 0;
  switch (op) {
    case Op::Add: r = x + y; break;
    case Op::Sub: r = x - y; break;
    case Op::Mul: r = x * y; break;
    case Op::Div: r = x / y; break;
    case Op::IDiv: r = std::floor(x / y); break;
    case Op::Mod: r = float_mod(x, y); break;
    case Op::Pow: r = y == 2 ? x * x : std::pow(x, y); break;  // luai_numpow
    default: return Status::Error;
  }
  out = NativeValue::number(r);
  return Status::Value;
}

// lmathlib.c pushnumint: an integer when the float's value fits one.
NativeValue num_int(double d) {
  std::int64_t i;
  return float_to_int(d, i) ? NativeValue::integer(i) : NativeValue::number(d);
}

constexpr double kPi = 3.141592653589793238462643383279502884;

}  // namespace

const char* NativeValue::type_name() const {
  switch (kind) {
    case Kind::Nil: return "nil";
    case Kind::Bool: return "boolean";
    case Kind::Int:
    case Kind::Float: return "number";
    case Kind::String: return "string";
  }
  return "?";
}

NativeValue NativeExpr::read(const NativeLeaf& leaf, const NativeFrame& f) const {
  double v = 0;
  switch (leaf.from) {
    case NativeLeaf::From::Param: v = f.params[leaf.slot]; break;
    case NativeLeaf::From::Var: v = f.vars[leaf.slot]; break;
    case NativeLeaf::From::Output: {
      const NativeSource& s = f.outputs[leaf.slot];
      v = s.component->output(s.index);
      break;
    }
    case NativeLeaf::From::State:
      return f.state ? NativeValue::string(*f.state) : NativeValue::boolean(false);
    case NativeLeaf::From::StateTime: return NativeValue::number(f.state_time);
  }
  // push_port's rules: a number is a float, an enum outside its choices is false (never nil).
  switch (leaf.type) {
    case PortType::Number: return NativeValue::number(v);
    case PortType::Bool: return NativeValue::boolean(v != 0.0);
    case PortType::Enum:
      if (v >= 0 && v < static_cast<double>(leaf.choices.size()))
        return NativeValue::string(leaf.choices[static_cast<std::size_t>(v)]);
      return NativeValue::boolean(false);
  }
  return {};
}

NativeExpr::Status NativeExpr::eval(const NativeFrame& frame, NativeValue& out) const {
  return operand(root_, frame, out);
}

NativeExpr::Status NativeExpr::eval(int index, const NativeFrame& f, NativeValue& out) const {
  const Node& n = nodes_[static_cast<std::size_t>(index)];
  NativeValue a, b;
  Status s = Status::Value;
  switch (n.op) {
    case Op::Const: out = n.value; return Status::Value;
    case Op::Leaf: out = read(leaves_[static_cast<std::size_t>(n.leaf)], f); return Status::Value;
    case Op::And:
      if ((s = operand(n.a, f, out)) != Status::Value || !out.truthy()) return s;
      return operand(n.b, f, out);
    case Op::Or:
      if ((s = operand(n.a, f, out)) != Status::Value || out.truthy()) return s;
      return operand(n.b, f, out);
    case Op::Not:
      if ((s = operand(n.a, f, a)) != Status::Value) return s;
      out = NativeValue::boolean(!a.truthy());
      return s;
    case Op::Neg:
      if ((s = operand(n.a, f, a)) != Status::Value) return s;
      if (a.kind == Kind::Int) out = NativeValue::integer(wrap(0u - static_cast<std::uint64_t>(a.i)));
      else if (a.kind == Kind::Float) out = NativeValue::number(-a.f);
      else return not_a_number(a);
      return s;
    case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::IDiv: case Op::Mod: case Op::Pow:
      if ((s = operand(n.a, f, a)) != Status::Value || (s = operand(n.b, f, b)) != Status::Value) return s;
      return arith(n.op, a, b, out);
    case Op::Eq: case Op::Ne:
      if ((s = operand(n.a, f, a)) != Status::Value || (s = operand(n.b, f, b)) != Status::Value) return s;
      out = NativeValue::boolean(equal(a, b) == (n.op == Op::Eq));
      return s;
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: {
      if ((s = operand(n.a, f, a)) != Status::Value || (s = operand(n.b, f, b)) != Status::Value) return s;
      if (a.kind == Kind::Float && b.kind == Kind::Float) {  // ports' numbers: the common case
        out = NativeValue::boolean(n.op == Op::Lt ? a.f < b.f : n.op == Op::Le ? a.f <= b.f : n.op == Op::Gt ? b.f < a.f : b.f <= a.f);
        return s;
      }
      if (!a.is_number() || !b.is_number())  // two strings: ordered by the locale (strcoll)
        return a.kind == Kind::String && b.kind == Kind::String ? Status::Lua : Status::Error;
      // Lua turns a > b into b < a, and a >= b into b <= a.
      const bool r = n.op == Op::Lt ? less(a, b) : n.op == Op::Le ? less_equal(a, b) : n.op == Op::Gt ? less(b, a) : less_equal(b, a);
      out = NativeValue::boolean(r);
      return s;
    }
    case Op::Abs: case Op::Floor: case Op::Ceil: case Op::Rad: case Op::Deg: {
      if ((s = operand(args_[static_cast<std::size_t>(n.a)], f, a)) != Status::Value) return s;
      if (!a.is_number()) return not_a_number(a);  // "bad argument #1 to 'abs' (number expected, got nil)"
      switch (n.op) {
        case Op::Abs:
          out = a.kind == Kind::Int ? NativeValue::integer(a.i < 0 ? wrap(0u - static_cast<std::uint64_t>(a.i)) : a.i)
                                    : NativeValue::number(std::fabs(a.f));
          break;
        case Op::Floor: out = a.kind == Kind::Int ? a : num_int(std::floor(a.f)); break;
        case Op::Ceil: out = a.kind == Kind::Int ? a : num_int(std::ceil(a.f)); break;
        case Op::Rad: out = NativeValue::number(a.as_double() * (kPi / 180.0)); break;
        default: out = NativeValue::number(a.as_double() * (180.0 / kPi)); break;
      }
      return s;
    }
    case Op::Min: case Op::Max: {
      // lmathlib.c math_min/max: one argument comes back as it is, whatever it is; more are
      // ordered with `<` (the first least, or greatest, kept as it is, an integer or a float).
      if ((s = operand(args_[static_cast<std::size_t>(n.a)], f, out)) != Status::Value) return s;
      for (int k = 1; k < n.b; ++k) {
        if ((s = operand(args_[static_cast<std::size_t>(n.a + k)], f, b)) != Status::Value) return s;
        if (!out.is_number() || !b.is_number())
          return out.kind == Kind::String && b.kind == Kind::String ? Status::Lua : Status::Error;
        if (n.op == Op::Min ? less(b, out) : less(out, b)) out = b;
      }
      return s;
    }
  }
  return Status::Error;
}

}  // namespace activa
