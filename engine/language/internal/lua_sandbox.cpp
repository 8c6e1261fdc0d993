#include "engine/language/internal/lua_sandbox.hpp"

#include <lua.hpp>

#include <cstdlib>
#include <stdexcept>

namespace activa {

namespace {

void instruction_limit_hook(lua_State* L, lua_Debug*) { luaL_error(L, "instruction limit exceeded (runaway expression?)"); }

// A table whose reads fall through to `source` and whose writes fail: shared library tables
// cannot be modified by an expression.
void push_read_only(lua_State* L, int source_index) {
  source_index = lua_absindex(L, source_index);
  lua_newtable(L);       // proxy
  lua_newtable(L);       // its metatable
  lua_pushvalue(L, source_index);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, [](lua_State* s) -> int { return luaL_error(s, "library tables are read-only"); });
  lua_setfield(L, -2, "__newindex");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);
}

// Copies the named fields of the table at `from` into a new table left on the stack.
void push_subset(lua_State* L, int from, std::initializer_list<const char*> names) {
  from = lua_absindex(L, from);
  lua_newtable(L);
  for (const char* n : names) {
    lua_getfield(L, from, n);
    lua_setfield(L, -2, n);
  }
}

}  // namespace

LuaSandbox::LuaSandbox(Limits limits) : limits_(limits) {
  L_ = lua_newstate(&LuaSandbox::allocate, this);
  if (!L_) throw std::runtime_error("cannot create a Lua state");
  build_environment();
}

LuaSandbox::~LuaSandbox() {
  if (L_) lua_close(L_);
}

void* LuaSandbox::allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
  auto* self = static_cast<LuaSandbox*>(ud);
  const std::size_t old = ptr ? osize : 0;
  if (nsize == 0) {
    self->used_ -= old;
    std::free(ptr);
    return nullptr;
  }
  if (nsize > old && self->used_ - old + nsize > self->limits_.memory_bytes) return nullptr;  // Lua raises "not enough memory"
  void* p = std::realloc(ptr, nsize);
  if (p) self->used_ = self->used_ - old + nsize;
  return p;
}

void LuaSandbox::build_environment() {
  lua_State* L = L_;
  luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
  luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
  luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
  lua_settop(L, 0);

  lua_newtable(L);  // 1: the environment
  lua_pushglobaltable(L);  // 2
  for (const char* f : {"assert", "error", "ipairs", "next", "pairs", "select", "tonumber", "tostring", "type"}) {
    lua_getfield(L, 2, f);
    lua_setfield(L, 1, f);
  }
  lua_getfield(L, 2, LUA_MATHLIBNAME);
  push_read_only(L, -1);
  lua_setfield(L, 1, "math");
  lua_pop(L, 1);

  // Pattern functions are left out: their matcher runs in C, where the instruction limit
  // cannot stop a pathological pattern.
  lua_getfield(L, 2, LUA_STRLIBNAME);
  push_subset(L, -1, {"byte", "char", "format", "len", "lower", "rep", "reverse", "sub", "upper"});
  const int safe_string = lua_gettop(L);
  push_read_only(L, safe_string);
  lua_setfield(L, 1, "string");
  // Method calls on strings ("x"):f() go through the string metatable: point it at the subset.
  lua_pushliteral(L, "");
  lua_getmetatable(L, -1);
  push_read_only(L, safe_string);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 4);  // metatable, "", subset, string lib

  lua_getfield(L, 2, LUA_TABLIBNAME);
  push_subset(L, -1, {"concat", "insert", "remove", "sort", "unpack"});
  push_read_only(L, -1);
  lua_setfield(L, 1, "table");
  lua_pop(L, 2);

  lua_pop(L, 1);  // global table
  env_ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
}

int LuaSandbox::split_message(std::string_view m, std::string& message) {
  // "file.yaml:12: message" -> 12, "message". Chunk names never contain ": ".
  const auto colon = m.find(':');
  if (colon != std::string_view::npos) {
    std::size_t i = colon + 1;
    int line = 0;
    bool digits = false;
    while (i < m.size() && m[i] >= '0' && m[i] <= '9') {
      line = line * 10 + (m[i] - '0');
      ++i;
      digits = true;
    }
    if (digits && i + 1 < m.size() && m[i] == ':' && m[i + 1] == ' ') {
      message.assign(m.substr(i + 2));
      return line;
    }
  }
  message.assign(m);
  return 0;
}

namespace {
// Lua numbers lines from the start of the chunk: pad with newlines so they are file lines.
std::string padded(std::string_view code, int line, std::string_view prefix) {
  std::string s(static_cast<std::size_t>(line > 1 ? line - 1 : 0), '\n');
  s.append(prefix);
  s.append(code);
  return s;
}

bool load(lua_State* L, const std::string& src, const std::string& file, int env_ref, std::string& error) {
  const std::string chunk = "@" + file;
  if (luaL_loadbufferx(L, src.data(), src.size(), chunk.c_str(), "t") != LUA_OK) {
    error = lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot compile";
    lua_pop(L, 1);
    return false;
  }
  lua_rawgeti(L, LUA_REGISTRYINDEX, env_ref);
  lua_setupvalue(L, -2, 1);  // the chunk's only upvalue is _ENV
  return true;
}
}  // namespace

std::string LuaSandbox::run_chunk(std::string_view code, const std::string& file, int line) {
  std::string error;
  if (!load(L_, padded(code, line, ""), file, env_ref_, error)) return error;
  lua_sethook(L_, &instruction_limit_hook, LUA_MASKCOUNT, limits_.instructions);
  if (lua_pcall(L_, 0, 0, 0) != LUA_OK) {
    error = lua_tostring(L_, -1) ? lua_tostring(L_, -1) : "error";
    lua_pop(L_, 1);
  }
  return error;
}

int LuaSandbox::compile_expression(std::string_view expr, const std::string& file, int line, std::string& error) {
  // `return` must be the last statement, so "1; os.exit()" cannot ride along.
  const std::string src = padded(expr, line, "return ");
  if (!load(L_, src, file, env_ref_, error)) return -1;
  return luaL_ref(L_, LUA_REGISTRYINDEX);
}

bool LuaSandbox::call(int ref, std::string& error) {
  lua_rawgeti(L_, LUA_REGISTRYINDEX, ref);
  lua_sethook(L_, &instruction_limit_hook, LUA_MASKCOUNT, limits_.instructions);  // re-armed every call
  if (lua_pcall(L_, 0, 1, 0) != LUA_OK) {
    const char* m = lua_tostring(L_, -1);
    error = m ? m : "error object is not a string";
    lua_pop(L_, 1);
    return false;
  }
  return true;
}

void LuaSandbox::release(int ref) {
  if (ref >= 0) luaL_unref(L_, LUA_REGISTRYINDEX, ref);
}

}  // namespace activa
