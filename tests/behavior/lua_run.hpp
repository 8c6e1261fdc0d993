// Running one expression in a sandbox the way the engine does, for tests of what Lua allows.
#pragma once

#include <lua.hpp>

#include <string>

#include "engine/language/internal/lua_sandbox.hpp"

namespace activa::test {

// Compiles `expr` as if at line 3 of t.yaml and runs it: "ok:<tostring of the result>",
// "error:<message>" or "compile:<message>".
inline std::string run_expression(LuaSandbox& lua, const std::string& expr) {
  std::string err;
  const int ref = lua.compile_expression(expr, "t.yaml", 3, err);
  if (ref < 0) return "compile:" + err;
  if (!lua.call(ref, err)) return "error:" + err;
  const char* s = luaL_tolstring(lua.state(), -1, nullptr);
  std::string out = std::string("ok:") + (s ? s : "");
  lua_pop(lua.state(), 2);
  return out;
}

}  // namespace activa::test
