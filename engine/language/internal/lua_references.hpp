// The names a Lua expression reads, found without running it: `Name.field` pairs on globals
// (component outputs, params) and bare globals. Lets the checker catch unknown components and
// outputs, and the engine bind only what each file reads.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace activa {

struct LuaReference {
  std::string name;   // the global: "Head", "params", "state"
  std::string field;  // what follows the dot, or empty
  std::size_t offset;  // of the global in the expression
  std::size_t line;    // lines before it in the expression (0: on the first)
  std::size_t column;  // bytes before it on its line
};

// In the order they appear; linear in the length of the text.
std::vector<LuaReference> lua_references(std::string_view expr);

}  // namespace activa
