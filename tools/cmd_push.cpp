// `activa push [FILES|DIRS] --to URL [--token T]`: the match-setup workflow from a laptop.
// Checks the files locally (with their folders' other files), uploads them to the robot's
// Manager as one set, prints the robot's answer, and exits 1 if anything was rejected.
#include <iostream>
#include <memory>

#include "tools/command.hpp"
#include "tools/manager/manager_client.hpp"
#include "tools/manager_target_options.hpp"

namespace activa::tools {
namespace {

struct PushArgs {
  std::vector<std::string> paths;
  ManagerTargetArgs robot;
};

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("push", "Check behaviour files locally and upload them to a running robot's Manager");
  auto a = std::make_shared<PushArgs>();
  sub->add_option("paths", a->paths, "behaviour files or folders (every *.yaml inside)")->required();
  a->robot.add_to(*sub, "the robot's Manager: http://HOST:PORT (the URL activa sim prints, token included)");
  sub->callback([a] {
    const auto target = a->robot.target();
    if (!target) return;
    exit_code() = manager::push(a->paths, *target, std::cout, std::cerr);
  });
});

}  // namespace
}  // namespace activa::tools
