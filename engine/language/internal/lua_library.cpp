#include "engine/language/internal/lua_library.hpp"

#include <lua.hpp>

#include <cstring>

#include "engine/language/internal/lua_sandbox.hpp"
#include "engine/language/limits.hpp"

namespace activa {

namespace {

int read_only_error(lua_State* L) { return luaL_error(L, "%s", lua_tostring(L, lua_upvalueindex(1))); }

// A C library function behind a time check; upvalue 1 is the original.
int timed(lua_State* L) {
  LuaSandbox::check_time(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// Tables, functions and the like print as their type name: "table: 0x55d0c1a2b3c0" would hand
// the file an address.
void push_safe_string(lua_State* L, int i) {
  switch (lua_type(L, i)) {
    case LUA_TTABLE:
    case LUA_TFUNCTION:
    case LUA_TUSERDATA:
    case LUA_TLIGHTUSERDATA:
    case LUA_TTHREAD:
      lua_pushstring(L, luaL_typename(L, i));
      break;
    default:
      luaL_tolstring(L, i, nullptr);  // nil, booleans, numbers, strings: no address in them
  }
}

int safe_tostring(lua_State* L) {
  luaL_checkany(L, 1);
  push_safe_string(L, 1);
  return 1;
}

// string.format without %p (the address of its argument, strings included) and with %s of a
// table printing "table". Conversions are found exactly as Lua's str_format finds them.
int safe_format(lua_State* L) {
  LuaSandbox::check_time(L);
  std::size_t n = 0;
  const char* f = luaL_checklstring(L, 1, &n);
  for (std::size_t i = 0; i < n; ++i) {
    if (f[i] != '%') continue;
    if (i + 1 < n && f[i + 1] == '%') {
      ++i;
      continue;
    }
    i += 1 + std::strspn(f + i + 1, "-+ #0123456789.");
    if (i < n && f[i] == 'p') return luaL_error(L, "bad argument to 'format' (%%p is not available)");
  }
  const int top = lua_gettop(L);
  for (int a = 2; a <= top; ++a) {
    if (lua_type(L, a) != LUA_TTABLE && lua_type(L, a) != LUA_TFUNCTION) continue;
    push_safe_string(L, a);
    lua_replace(L, a);
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, top, 1);
  return 1;
}

// string.rep with a bounded result. The original loops n times even when every copy is empty:
// string.rep('', math.maxinteger) would never return.
int safe_rep(lua_State* L) {
  LuaSandbox::check_time(L);
  std::size_t l = 0, lsep = 0;
  luaL_checklstring(L, 1, &l);
  const lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &lsep);
  if (n <= 0 || l + lsep == 0) {
    lua_pushliteral(L, "");
    return 1;
  }
  constexpr std::size_t cap = limits::kMaxStringResultBytes;
  const auto count = static_cast<unsigned long long>(n);
  if (l > cap || lsep > cap || count > cap || l * count + lsep * (count - 1) > cap)
    return luaL_error(L, "bad argument to 'rep' (the result would be longer than %d bytes)", static_cast<int>(cap));
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

// math.randomseed() without a seed would reseed from the time and an address.
int seeded_randomseed(lua_State* L) {
  luaL_checkinteger(L, 1);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 0);
  return 0;
}

// Sets field `name` of the table at -1 to the library function lib[name], wrapped in `wrap`
// (a C closure with the original as its upvalue), or copied as it is if wrap is null.
void copy(lua_State* L, int lib, const char* name, lua_CFunction wrap) {
  lua_getfield(L, lib, name);
  if (wrap) lua_pushcclosure(L, wrap, 1);
  lua_setfield(L, -2, name);
}

}  // namespace

void push_read_only(lua_State* L, int source, const char* message) {
  source = lua_absindex(L, source);
  lua_newtable(L);  // the view
  lua_newtable(L);  // its metatable
  lua_pushvalue(L, source);
  lua_setfield(L, -2, "__index");
  lua_pushstring(L, message);
  lua_pushcclosure(L, &read_only_error, 1);
  lua_setfield(L, -2, "__newindex");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);
}

void open_sandbox_library(lua_State* L, int env) {
  luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
  const int base = lua_gettop(L);
  luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
  const int math = lua_gettop(L);
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
  const int string = lua_gettop(L);
  luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
  const int table = lua_gettop(L);

  for (const char* f : {"assert", "error", "ipairs", "next", "pairs", "select", "tonumber", "type"}) {
    lua_getfield(L, base, f);
    lua_setfield(L, env, f);
  }
  lua_pushcfunction(L, &safe_tostring);
  lua_setfield(L, env, "tostring");

  // A deterministic generator: the same file draws the same numbers on every run.
  lua_getfield(L, math, "randomseed");
  lua_pushinteger(L, 0);
  lua_call(L, 1, 0);
  lua_newtable(L);
  for (lua_pushnil(L); lua_next(L, math) != 0;) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_rawset(L, -4);
  }
  copy(L, math, "randomseed", &seeded_randomseed);
  push_read_only(L, -1, "library tables are read-only");
  lua_setfield(L, env, "math");
  lua_pop(L, 1);

  lua_newtable(L);
  const int safe_string = lua_gettop(L);
  for (const char* f : {"byte", "char", "lower", "reverse", "sub", "upper"}) copy(L, string, f, &timed);
  copy(L, string, "len", nullptr);
  copy(L, string, "format", &safe_format);
  copy(L, string, "rep", &safe_rep);
  push_read_only(L, safe_string, "library tables are read-only");
  lua_setfield(L, env, "string");
  // Method calls on strings ("x"):f() go through the string metatable: point it at the subset.
  lua_pushliteral(L, "");
  lua_getmetatable(L, -1);
  push_read_only(L, safe_string, "library tables are read-only");
  lua_setfield(L, -2, "__index");
  lua_pop(L, 3);  // metatable, "", subset

  lua_newtable(L);
  for (const char* f : {"concat", "insert", "remove", "sort", "unpack"}) copy(L, table, f, &timed);
  push_read_only(L, -1, "library tables are read-only");
  lua_setfield(L, env, "table");
  lua_pop(L, 1);

  lua_settop(L, base - 1);
}

}  // namespace activa
