// A Lua 5.4 state for the guards and expressions of one behaviour file, sandboxed:
// - expressions see only a whitelisted environment: no io, os, require, load, dofile, debug,
//   pcall (which could swallow the limits below), metatables or raw access; math, string and
//   table are read-only copies, and the string metatable only offers the safe functions;
// - source text only (mode "t"): no precompiled bytecode;
// - a runaway guard is stopped by an instruction limit re-armed before every call;
// - a memory bomb is stopped by a capped allocator.
// One state per compiled file: a file can be compiled off the control loop and swapped in.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

struct lua_State;

namespace activa {

class LuaSandbox {
 public:
  struct Limits {
    std::size_t memory_bytes = 4u << 20;
    int instructions = 100000;  // per call
  };
  explicit LuaSandbox(Limits limits);
  LuaSandbox() : LuaSandbox(Limits{}) {}
  ~LuaSandbox();
  LuaSandbox(const LuaSandbox&) = delete;
  LuaSandbox& operator=(const LuaSandbox&) = delete;

  lua_State* state() const { return L_; }
  int env_ref() const { return env_ref_; }  // registry reference of the sandbox environment

  // Runs a chunk of helper definitions (functions shared by a file's expressions) in the
  // sandbox environment. `line` is where the chunk starts in the file, so Lua's messages carry
  // file line numbers. Returns an empty string or the error message "line: message".
  std::string run_chunk(std::string_view code, const std::string& file, int line);

  // Compiles `return expr` as a function of the environment; returns its registry ref or -1
  // with `error` set ("line: message").
  int compile_expression(std::string_view expr, const std::string& file, int line, std::string& error);

  // Calls a compiled expression; on success leaves its one result on the stack and returns
  // true. On failure returns false with `error` set; the stack is left as it was.
  bool call(int ref, std::string& error);

  void release(int ref);
  std::size_t memory_in_use() const { return used_; }

  // Lua's "chunk:line: message" split into the line and the message (line 0 if absent).
  static int split_message(std::string_view lua_message, std::string& message);

 private:
  static void* allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize);
  void build_environment();

  lua_State* L_ = nullptr;
  Limits limits_;
  std::size_t used_ = 0;
  int env_ref_ = -1;
};

}  // namespace activa
