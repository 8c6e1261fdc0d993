// The globals a lua: block's functions assign, found without running it: a helper that writes a
// global keeps memory behind the file's back (the order of evaluation would matter and a
// reload would lose it). Memory is a declared var, set by actions; the checker reports each
// such assignment at its line. Top-level statements (defining helpers and constants, run once
// at load) are not writes of this kind.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace activa {

struct LuaGlobalWrite {
  std::string name;
  std::size_t line;    // lines before it in the text (0: on the first)
  std::size_t column;  // bytes before it on its line
};

// Assignments `x = ...`, `a, x = ...` and `function x()` inside a function body where x is no
// local, parameter or loop variable in scope. Fields (`t.x = ...`) are not globals.
std::vector<LuaGlobalWrite> lua_global_writes(std::string_view chunk);

}  // namespace activa
