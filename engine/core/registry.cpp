#include "engine/core/registry.hpp"

#include "engine/core/component.hpp"

namespace activa {

namespace {
// A function-local static: registrars in other translation units run before main in an
// unspecified order, and this is constructed on first use by whichever comes first.
std::vector<Registration>& table() {
  static std::vector<Registration> t;
  return t;
}
}  // namespace

const std::vector<Registration>& registered_components() { return table(); }

Registrar::Registrar(const char* name, std::function<std::unique_ptr<Component>()> make) {
  table().push_back({name, std::move(make)});
}

std::unique_ptr<Component> Registrar::named(std::unique_ptr<Component> c, const char* name) {
  c->name_ = name;
  return c;
}

}  // namespace activa
