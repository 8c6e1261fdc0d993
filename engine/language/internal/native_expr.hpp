// Guards at native speed (issue 17): an expression of a small subset of Lua -- numbers, bools,
// nil, enum names (strings), arithmetic, comparisons, and/or/not, math.abs/min/max/floor/ceil/
// rad/deg, params, vars, state, state_time and other components' outputs -- compiled into a
// tree evaluated without entering Lua, with Lua 5.4's semantics (integers and floats, wrapping
// integer arithmetic, `and`/`or` giving operands, exact int/float comparisons).
// Anything outside the subset does not compile (the expression stays in Lua). At run time the
// tree gives a value, or says that Lua raises an error here, or that only Lua can tell (a string
// in arithmetic, which Lua may coerce): in both the engine runs the expression in Lua, so an
// error is reported with exactly Lua's message, and no case outside the subset is guessed.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/port.hpp"

namespace activa {

class Component;

// A Lua value of the subset. A string points into the tree that made it (constants, enum
// choices), so it lives as long as the tree.
struct NativeValue {
  enum class Kind : unsigned char { Nil, Bool, Int, Float, String };
  Kind kind = Kind::Nil;
  std::uint32_t len = 0;  // of a string
  union {
    bool b;
    std::int64_t i;
    double f;
    const char* s;
  };
  NativeValue() : i(0) {}
  static NativeValue boolean(bool v) { NativeValue x; x.kind = Kind::Bool; x.b = v; return x; }
  static NativeValue integer(std::int64_t v) { NativeValue x; x.kind = Kind::Int; x.i = v; return x; }
  static NativeValue number(double v) { NativeValue x; x.kind = Kind::Float; x.f = v; return x; }
  static NativeValue string(std::string_view v) {
    NativeValue x;
    x.kind = Kind::String;
    x.s = v.data();
    x.len = static_cast<std::uint32_t>(v.size());
    return x;
  }
  bool truthy() const { return kind != Kind::Nil && (kind != Kind::Bool || b); }
  bool is_number() const { return kind == Kind::Int || kind == Kind::Float; }
  double as_double() const { return kind == Kind::Int ? static_cast<double>(i) : f; }
  std::string_view str() const { return {s, len}; }
  const char* type_name() const;  // as Lua's type() names it
};

// One output another component publishes, read when the expression runs.
struct NativeSource {
  const Component* component = nullptr;
  int index = -1;
};

// What an expression reads at the moment it runs: the same values the engine binds into Lua
// (ports hold doubles: a bool 0/1, an enum its choice's index).
struct NativeFrame {
  const double* params = nullptr;
  const double* vars = nullptr;
  const NativeSource* outputs = nullptr;  // one per output the file reads (FsmProgram::bindings)
  const std::string* state = nullptr;  // its name; null: no state entered yet, which Lua reads as false
  double state_time = 0;
};

// A name of the file, as the sandbox resolves it: where its value comes from and how a port's
// double becomes the Lua value (push_port's rules).
struct NativeLeaf {
  enum class From : unsigned char { Param, Var, Output, State, StateTime };
  From from = From::Param;
  int slot = 0;  // index into the frame's params, vars or outputs
  PortType type = PortType::Number;
  std::vector<std::string> choices;  // an enum's
};

// How the compiling file's names resolve; each returns false for a name the subset does not
// cover there (a helper function, a table, a library other than math), which keeps the
// expression in Lua.
struct NativeNames {
  std::function<bool(std::string_view name, NativeLeaf& out)> bare;                            // `orbits`, `state`
  std::function<bool(std::string_view name, std::string_view field, NativeLeaf& out)> field;  // `params.x`, `Head.pan_deg`
  bool math = false;  // `math` is the library's own (not redefined by the file)
};

class NativeExpr {
 public:
  enum class Status : unsigned char {
    Value,  // `out` is what Lua would give
    Error,  // Lua raises an error here (arithmetic on nil, comparing a number with a bool...)
    Lua,    // only Lua can tell (a string Lua may coerce, strings ordered by the locale)
  };

  // The tree, or null if `text` is not entirely in the subset.
  static std::shared_ptr<const NativeExpr> compile(std::string_view text, const NativeNames& names);

  Status eval(const NativeFrame& frame, NativeValue& out) const;

  std::size_t size() const { return nodes_.size(); }

  enum class Op : unsigned char {
    Const, Leaf,
    Add, Sub, Mul, Div, IDiv, Mod, Pow, Neg,
    Eq, Ne, Lt, Le, Gt, Ge,
    And, Or, Not,
    Abs, Floor, Ceil, Rad, Deg, Min, Max,
  };
  struct Node {
    Op op = Op::Const;
    int a = -1, b = -1;  // operands (nodes); a call's arguments are args_[a .. a+b)
    NativeValue value;   // a constant's
    int leaf = -1;       // into leaves_
  };

  // For the parser (native_expr.cpp).
  int add(Node n);
  // Evaluates node `n` of constants only (no frame), as Lua's compiler folds it.
  Status fold(int n, NativeValue& out) const { return eval(n, NativeFrame{}, out); }
  const Node& node(int n) const { return nodes_[static_cast<std::size_t>(n)]; }
  void replace(int n, Node with) { nodes_[static_cast<std::size_t>(n)] = with; }
  int add_leaf(NativeLeaf leaf);
  int add_string(std::string_view s);  // a constant kept by the tree
  std::vector<int>& args() { return args_; }
  void set_root(int r) { root_ = r; }

 private:
  Status eval(int node, const NativeFrame& f, NativeValue& out) const;
  // An operand: constants and names without a call, which is most of a guard's nodes.
  Status operand(int node, const NativeFrame& f, NativeValue& out) const {
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    if (n.op == Op::Const) {
      out = n.value;
      return Status::Value;
    }
    if (n.op == Op::Leaf) {
      out = read(leaves_[static_cast<std::size_t>(n.leaf)], f);
      return Status::Value;
    }
    return eval(node, f, out);
  }
  NativeValue read(const NativeLeaf& leaf, const NativeFrame& f) const;

  std::vector<Node> nodes_;
  std::vector<NativeLeaf> leaves_;
  std::vector<int> args_;
  std::vector<std::unique_ptr<std::string>> strings_;  // stable addresses for NativeValue::s
  int root_ = -1;
};

}  // namespace activa
