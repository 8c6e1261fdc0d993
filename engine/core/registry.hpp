// The component registry: one line per component type makes it available to every engine,
// to the YAML behaviours and to the checker.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace activa {

class Component;

struct Registration {
  std::string name;
  std::function<std::unique_ptr<Component>()> make;
};

const std::vector<Registration>& registered_components();

struct Registrar {
  Registrar(const char* name, std::function<std::unique_ptr<Component>()> make);
  // Gives a registered component its type's name.
  static std::unique_ptr<Component> named(std::unique_ptr<Component> c, const char* name);
};

}  // namespace activa

#define ACTIVA_REGISTER_COMPONENT(Type) \
  static const ::activa::Registrar activa_registrar_##Type{                                 \
      #Type, [] { return ::activa::Registrar::named(std::make_unique<Type>(), #Type); }}
