// Each primitive is registered under its class name and found by name in an engine.
#include <gtest/gtest.h>

#include "engine/core/engine.hpp"
#include "engine/core/registry.hpp"

namespace activa {
namespace {

TEST(Primitives, EachIsRegisteredUnderItsName) {
  SimClock clock;
  Engine engine{clock};
  engine.add_registered();
  for (const char* name : {"Head", "Body", "GoStraight", "Turn", "FixMove"}) {
    const Component* c = engine.find(name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_EQ(c->name(), name);
  }
}

}  // namespace
}  // namespace activa
