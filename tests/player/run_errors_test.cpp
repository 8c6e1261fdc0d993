// What `activa sim` prints when a run cannot start: each diagnostic once, in the one format, the
// file being the file (it used to print ": error: file:1:1: error: ..." and a component's name as
// a file).
#include <gtest/gtest.h>

#include "platform/sim/scenario.hpp"
#include "tools/runner/sim_run.hpp"

namespace activa::tools {
namespace {

TEST(RunErrors, APlatformErrorIsPrintedOnceAsItIs) {
  auto s = platform::parse_scenario("robot_config: nowhere.yaml\n", "/tmp/s.yaml");
  ASSERT_TRUE(s.ok()) << s.message();
  const SimRunResult r = run_sim(*s.value, SimRunOptions{});
  EXPECT_FALSE(r.ran);
  ASSERT_EQ(r.diagnostics.size(), 1u) << to_text(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].str(), "/tmp/nowhere.yaml: error: cannot open file");
}

TEST(RunErrors, AMissingRootNamesWhereItWasLookedFor) {
  SimRunOptions o;
  o.root = "NoSuchPlayer";
  const SimRunResult r = run_sim(platform::random_start(1, 1.0), o);
  EXPECT_FALSE(r.ran);
  ASSERT_EQ(r.diagnostics.size(), 1u) << to_text(r.diagnostics);
  EXPECT_EQ(r.diagnostics[0].str(), default_behaviors_dir() + ": error: no component named 'NoSuchPlayer' to run");
}

}  // namespace
}  // namespace activa::tools
