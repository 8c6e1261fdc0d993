#include "engine/language/internal/lua_sandbox.hpp"

#include <lua.hpp>

#include <cstdlib>
#include <stdexcept>

#include "engine/language/internal/lua_library.hpp"

namespace activa {

namespace {

// How often (in VM instructions) the hook counts and looks at the clock.
constexpr int kHookPeriod = 1000;

LuaSandbox& sandbox_of(lua_State* L) { return **static_cast<LuaSandbox**>(lua_getextraspace(L)); }

// __newindex of the environment: a new global, unless it is a name the engine binds.
int assign_global(lua_State* L) {
  if (sandbox_of(L).sealed() && lua_type(L, 2) == LUA_TSTRING)
    return luaL_error(L,
                      "cannot assign '%s': guards, outputs and modulations are pure (declare it under vars: and "
                      "set it in an on_enter, on_exit or do: action)",
                      lua_tostring(L, 2));
  if (sandbox_of(L).sealed()) return luaL_error(L, "cannot assign a global: guards, outputs and modulations are pure");
  if (lua_type(L, 2) == LUA_TSTRING) {
    lua_pushvalue(L, 2);
    if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL)
      return luaL_error(L, "cannot assign '%s': the engine sets it", lua_tostring(L, 2));
    lua_pop(L, 1);
  }
  lua_settop(L, 3);
  lua_rawset(L, 1);
  return 0;
}

}  // namespace

LuaSandbox::LuaSandbox(Limits limits) : limits_(limits) {
  hook_period_ = limits_.instructions < kHookPeriod ? (limits_.instructions > 0 ? limits_.instructions : 1) : kHookPeriod;
  L_ = lua_newstate(&LuaSandbox::allocate, this);
  if (!L_) throw std::runtime_error("cannot create a Lua state");
  *static_cast<LuaSandbox**>(lua_getextraspace(L_)) = this;
  std::string error;
  const bool ok = protect(
      [this](lua_State* L) {
        luaL_checkstack(L, 32, nullptr);
        lua_newtable(L);  // the environment
        const int env = lua_gettop(L);
        open_sandbox_library(L, env);
        lua_getfield(L, env, "math");
        math_ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
        lua_newtable(L);  // the bound names: params and state from the start, components at compile
        const int bound = lua_gettop(L);
        lua_newtable(L);  // the params, behind a read-only view
        push_read_only(L, -1, "params are read-only");
        lua_setfield(L, bound, "params");
        params_ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
        lua_pushboolean(L, 0);
        lua_setfield(L, bound, "state");
        lua_pushinteger(L, 0);
        lua_setfield(L, bound, "state_time");
        lua_newtable(L);  // the environment's metatable
        lua_pushvalue(L, bound);
        lua_setfield(L, -2, "__index");
        lua_pushvalue(L, bound);
        lua_pushcclosure(L, &assign_global, 1);
        lua_setfield(L, -2, "__newindex");
        lua_pushboolean(L, 0);
        lua_setfield(L, -2, "__metatable");
        lua_setmetatable(L, env);
        bound_ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
        env_ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
      },
      error);
  if (!ok) {
    lua_close(L_);
    throw std::runtime_error("cannot build the Lua sandbox: " + error);
  }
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

void* LuaSandbox::payload(lua_State* L) { return lua_touserdata(L, 1); }

bool LuaSandbox::protect_call(int (*f)(lua_State*), void* fn, int args, std::string& error) {
  lua_pushcfunction(L_, f);  // a light C function and a light userdata: pushing them allocates nothing
  lua_pushlightuserdata(L_, fn);
  lua_rotate(L_, -(args + 2), 2);  // below the arguments
  return finish(lua_pcall(L_, args + 1, 0, 0), error);
}

bool LuaSandbox::finish(int status, std::string& error) {
  out_of_memory_ = status == LUA_ERRMEM;
  if (status == LUA_OK) return true;
  // Only a string is read as text: lua_tostring would convert a number in place (allocating).
  error = lua_type(L_, -1) == LUA_TSTRING ? lua_tostring(L_, -1) : "error object is not a string";
  lua_pop(L_, 1);
  return false;
}

void LuaSandbox::hook(lua_State* L, lua_Debug*) {
  LuaSandbox& s = sandbox_of(L);
  if (--s.hooks_left_ <= 0) luaL_error(L, "instruction limit exceeded (runaway expression?)");
  check_time(L);
}

void LuaSandbox::check_time(lua_State* L) {
  LuaSandbox& s = sandbox_of(L);
  const Nanos now = s.limits_.clock();
  if (s.deadline_ < 0)
    s.deadline_ = now + s.budget_;
  else if (now > s.deadline_)
    luaL_error(L, "time limit exceeded (%d ms a call; a loop in a library function?)", static_cast<int>(s.budget_ / 1000000));
}

void LuaSandbox::arm(Nanos wall_time) {
  hooks_left_ = (limits_.instructions + hook_period_ - 1) / hook_period_;
  budget_ = wall_time;
  deadline_ = -1;
  lua_sethook(L_, &LuaSandbox::hook, LUA_MASKCOUNT, hook_period_);
}

int LuaSandbox::split_message(std::string_view m, std::string& message) {
  // "file.yaml:12: message" -> 12, "message". Chunk names never contain ": ".
  const auto colon = m.find(':');
  if (colon != std::string_view::npos) {
    std::size_t i = colon + 1;
    int line = 0;
    bool digits = false;
    while (i < m.size() && m[i] >= '0' && m[i] <= '9' && line < 100000000) {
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
}  // namespace

std::string LuaSandbox::run_chunk(std::string_view code, const std::string& file, int line) {
  std::string error;
  const std::string src = padded(code, line, "");
  const std::string chunk = "@" + file;
  // Loading is protected inside Lua; setting the chunk's _ENV allocates nothing.
  const int loaded = luaL_loadbufferx(L_, src.data(), src.size(), chunk.c_str(), "t");
  if (loaded != LUA_OK) {
    finish(loaded, error);
    return error;
  }
  lua_rawgeti(L_, LUA_REGISTRYINDEX, env_ref_);
  lua_setupvalue(L_, -2, 1);  // the chunk's only upvalue is _ENV
  arm(limits_.wall_time);
  finish(lua_pcall(L_, 0, 0, 0), error);
  return error;
}

bool LuaSandbox::seal(std::string& error) {
  const bool ok = protect(
      [this](lua_State* L) {
        luaL_checkstack(L, 8, nullptr);
        lua_rawgeti(L, LUA_REGISTRYINDEX, env_ref_);
        const int env = lua_gettop(L);
        lua_rawgeti(L, LUA_REGISTRYINDEX, bound_ref_);
        const int bound = lua_gettop(L);
        for (lua_pushnil(L); lua_next(L, env) != 0;) {  // key, value
          lua_pushvalue(L, -2);
          lua_insert(L, -2);
          lua_rawset(L, bound);  // key stays for next
        }
        for (lua_pushnil(L); lua_next(L, env) != 0;) {  // clearing existing fields while traversing is allowed
          lua_pop(L, 1);
          lua_pushvalue(L, -1);
          lua_pushnil(L);
          lua_rawset(L, env);
        }
        lua_settop(L, env - 1);
      },
      error);
  sealed_ = ok;
  return ok;
}

int LuaSandbox::compile_expression(std::string_view expr, const std::string& file, int line, std::string& error) {
  // `return` must be the last statement, so "1; os.exit()" cannot ride along.
  const std::string src = padded(expr, line, "return ");
  const std::string chunk = "@" + file;
  const int loaded = luaL_loadbufferx(L_, src.data(), src.size(), chunk.c_str(), "t");
  if (loaded != LUA_OK) {
    finish(loaded, error);
    return -1;
  }
  lua_rawgeti(L_, LUA_REGISTRYINDEX, env_ref_);
  lua_setupvalue(L_, -2, 1);
  int ref = -1;
  // luaL_ref may grow the registry: protected.
  if (!protect([&ref](lua_State* L) { ref = luaL_ref(L, LUA_REGISTRYINDEX); }, error, 1)) return -1;
  return ref;
}

bool LuaSandbox::call(int ref, std::string& error) {
  lua_rawgeti(L_, LUA_REGISTRYINDEX, ref);
  arm(limits_.wall_time);  // re-armed every call
  return finish(lua_pcall(L_, 0, 1, 0), error);
}

bool LuaSandbox::math_is_library() const {
  if (math_ref_ < 0) return false;
  const char* name = "math";
  // As an expression looks it up: the environment, then (through its __index) the bound table.
  lua_rawgeti(L_, LUA_REGISTRYINDEX, env_ref_);
  lua_pushstring(L_, name);  // already interned by the library: allocates nothing
  if (lua_rawget(L_, -2) == LUA_TNIL) {
    lua_pop(L_, 1);
    lua_rawgeti(L_, LUA_REGISTRYINDEX, bound_ref_);
    lua_pushstring(L_, name);
    lua_rawget(L_, -2);
    lua_remove(L_, -2);
  }
  lua_rawgeti(L_, LUA_REGISTRYINDEX, math_ref_);
  const bool same = lua_rawequal(L_, -1, -2) != 0;
  lua_pop(L_, 3);
  return same;
}

void LuaSandbox::release(int ref) {
  if (ref >= 0) luaL_unref(L_, LUA_REGISTRYINDEX, ref);
}

}  // namespace activa
