// The library a behaviour file's Lua sees: a few base functions, math, string and table, as
// read-only copies. Left out: io, os, require, load, dofile, debug, pcall, collectgarbage,
// metatables and raw access (ways out of the sandbox or around its limits), and the pattern
// functions (find, match, gmatch, gsub), whose matcher runs in C where no limit can stop a
// pathological pattern.
// The C functions whose cost grows with their arguments check the call's time limit on entry
// (the instruction count cannot see inside them); string.rep is bounded by the length of its
// result; tostring, string.format and %s never show an address (%p is refused); the random
// generator is seeded with a constant, not with the time and the state's address.
#pragma once

struct lua_State;

namespace activa {

// Fills the table at absolute index `env` with the library.
void open_sandbox_library(lua_State* L, int env);

// Pushes a read-only view of the table at `source`: reads fall through to it, writes raise
// `message`, and the view's metatable is hidden.
void push_read_only(lua_State* L, int source, const char* message);

}  // namespace activa
