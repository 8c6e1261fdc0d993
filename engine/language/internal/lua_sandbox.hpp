// A Lua 5.4 state for the guards and expressions of one behaviour file, sandboxed:
// - expressions see only a whitelisted library (lua_library.hpp): no io, os, require, load,
//   debug, pcall, metatables or raw access; library tables are read-only copies;
// - source text only (mode "t"): no precompiled bytecode;
// - every call is bounded: an instruction limit and a wall-time limit re-armed before each
//   call, checked in the instruction hook and on entry to the C library functions the
//   instruction count cannot see; memory is capped by the allocator;
// - every Lua API call that may allocate runs protected (protect()), so running out of memory
//   is an error, never a panic that aborts the process;
// - what the engine binds (component outputs, params, state, state_time) lives in tables the
//   file cannot replace: its names resolve through the environment's metatable to a table the
//   file cannot reach, assigning them is an error, and component and params tables are
//   read-only views.
// One state per compiled file: a file can be compiled off the control loop and swapped in.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>

#include "engine/core/clock.hpp"
#include "engine/language/limits.hpp"

struct lua_State;
struct lua_Debug;

namespace activa {

class LuaSandbox {
 public:
  struct Limits {
    std::size_t memory_bytes = limits::kLuaMemoryBytes;
    int instructions = limits::kInstructionsPerCall;  // per call
    Nanos wall_time = limits::kWallTimePerCall;        // per call, C library functions included
    CostClock clock = &tsc_nanos;                      // what measures it (tests inject their own)
    // Expressions of the native subset (native_expr.hpp) run without entering Lua; false keeps
    // every expression in Lua: the baseline the differential tests and benchmarks compare with.
    bool native_expressions = true;
  };
  explicit LuaSandbox(Limits limits);
  LuaSandbox() : LuaSandbox(Limits{}) {}
  ~LuaSandbox();
  LuaSandbox(const LuaSandbox&) = delete;
  LuaSandbox& operator=(const LuaSandbox&) = delete;

  lua_State* state() const { return L_; }
  const Limits& limits() const { return limits_; }
  int env_ref() const { return env_ref_; }      // the environment: the library and the file's globals
  int bound_ref() const { return bound_ref_; }  // the names the engine binds (see above)
  int params_ref() const { return params_ref_; }  // the table behind the params view
  // Whether `math`, as expressions see it, is still the library's (a file may define its own):
  // what lets math.abs(...) run natively.
  bool math_is_library() const;

  // Runs a chunk of helper definitions (functions shared by a file's expressions) in the
  // sandbox environment. `line` is where the chunk starts in the file, so Lua's messages carry
  // file line numbers. Returns an empty string or the error message "line: message".
  std::string run_chunk(std::string_view code, const std::string& file, int line);

  // Ends the load: the globals the lua: block defined move to the table behind the
  // environment's __index (read as before) and the environment stays empty, so every later
  // assignment to a global reaches __newindex and is refused -- guards, outputs and
  // modulations are pure; memory is a declared var, changed only by actions.
  bool seal(std::string& error);
  bool sealed() const { return sealed_; }

  // Compiles `return expr` as a function of the environment; returns its registry ref or -1
  // with `error` set ("line: message").
  int compile_expression(std::string_view expr, const std::string& file, int line, std::string& error);

  // Calls a compiled expression; on success leaves its one result on the stack and returns
  // true. On failure returns false with `error` set; the stack is left as it was.
  bool call(int ref, std::string& error);

  // Runs fn(L) as a protected call: a Lua error inside it (out of memory included) comes back
  // as false with `error` set. The top `args` values of the stack are moved into fn's frame
  // (at indices 2...; 1 is taken); nothing is left. fn may raise Lua errors, so it must not
  // hold C++ objects with destructors on its frame while it calls Lua (errors unwind with
  // longjmp).
  template <class F>
  bool protect(F&& fn, std::string& error, int args = 0) {
    using Fn = std::remove_reference_t<F>;
    return protect_call(&LuaSandbox::trampoline<Fn>, static_cast<void*>(&fn), args, error);
  }

  // For the library's C functions: raises a Lua error when the running call is out of time.
  static void check_time(lua_State* L);

  void release(int ref);
  std::size_t memory_in_use() const { return used_; }
  // Whether the last failed compile or call ran out of memory.
  bool out_of_memory() const { return out_of_memory_; }

  // Lua's "chunk:line: message" split into the line and the message (line 0 if absent).
  static int split_message(std::string_view lua_message, std::string& message);

 private:
  template <class Fn>
  static int trampoline(lua_State* L);
  bool protect_call(int (*f)(lua_State*), void* fn, int args, std::string& error);
  static void* payload(lua_State* L);  // what protect() passed
  static void* allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize);
  static void hook(lua_State* L, lua_Debug*);
  void arm(Nanos wall_time);
  bool finish(int status, std::string& error);

  lua_State* L_ = nullptr;
  Limits limits_;
  std::size_t used_ = 0;
  int env_ref_ = -1;
  int bound_ref_ = -1;
  int params_ref_ = -1;
  int math_ref_ = -1;  // the library's math view, as it was installed
  bool out_of_memory_ = false;
  bool sealed_ = false;
  // The running call: hook firings left before the instruction limit, and its deadline
  // (started at the first check, so a call that never reaches one costs no clock reading).
  int hooks_left_ = 0;
  int hook_period_ = 1;
  Nanos budget_ = 0;
  Nanos deadline_ = -1;
};

template <class Fn>
int LuaSandbox::trampoline(lua_State* L) {
  (*static_cast<Fn*>(payload(L)))(L);
  return 0;
}

}  // namespace activa
