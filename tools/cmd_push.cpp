// `activa push [FILES|DIRS] --to URL [--token T]`: the match-setup workflow from a laptop.
// Checks the files locally (with their folders' other files), uploads them to the robot's
// Manager as one set, prints the robot's answer, and exits 1 if anything was rejected.
#include <iostream>
#include <memory>

#include "tools/command.hpp"
#include "tools/manager/manager_client.hpp"

namespace activa::tools {
namespace {

struct PushArgs {
  std::vector<std::string> paths;
  std::string to, token, token_file;
};

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("push", "Check behaviour files locally and upload them to a running robot's Manager");
  auto a = std::make_shared<PushArgs>();
  sub->add_option("paths", a->paths, "behaviour files or folders (every *.yaml inside)")->required();
  sub->add_option("--to", a->to, "the robot's Manager: http://HOST:PORT (the URL activa sim prints, token included)")->required();
  sub->add_option("--token", a->token, "the Manager's token (default: from the URL, or ACTIVA_MANAGER_TOKEN)");
  sub->add_option("--token-file", a->token_file, "read the token from this file");
  sub->callback([a] {
    std::string error;
    const auto target = manager::command_line_target(a->to, a->token, a->token_file, error);
    if (!target) {
      std::cerr << error << "\n";
      exit_code() = 2;
      return;
    }
    exit_code() = manager::push(a->paths, *target, std::cout, std::cerr);
  });
});

}  // namespace
}  // namespace activa::tools
