// Valid files check clean: tests/data/good/ with the checker's test components, and every
// shipped file in behaviors/ with the real registered components only.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/checker/check_helpers.hpp"

namespace activa::test {
namespace {

namespace fs = std::filesystem;

TEST(GoodFiles, CheckClean) {
  const Diagnostics d = check_paths({data_file("good")});
  EXPECT_TRUE(d.empty()) << to_text(d);
}

TEST(GoodFiles, CompileToPrograms) {
  Diagnostics d;
  const CheckedSet set = check_behaviors(read_behavior_files({data_file("good")}, d));
  ASSERT_EQ(set.programs.size(), 2u);
  for (const auto& p : set.programs) EXPECT_NE(p, nullptr);
}

// The shipped behaviours may only use components the product registers, not the test ones.
Catalogue product_components() {
  Catalogue c;
  for (const auto& [name, info] : Catalogue::registered().all())
    if (name != "CheckSensor" && name != "CheckMotor") c.add(info);
  return c;
}

TEST(ShippedBehaviors, CheckClean) {
  const fs::path dir = fs::path(ACTIVA_SOURCE_DIR) / "behaviors";
  bool any = false;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) any = any || e.path().extension() == ".yaml";
  if (!any) GTEST_SKIP() << "no *.yaml in " << dir;
  const Diagnostics d = check_paths({dir.string()}, product_components());
  EXPECT_TRUE(d.empty()) << to_text(d);
}

}  // namespace
}  // namespace activa::test
