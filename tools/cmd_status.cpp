// `activa status --to URL [--token T]`: a running robot's activation tree and statistics.
#include <iostream>
#include <memory>

#include "tools/command.hpp"
#include "tools/manager/manager_client.hpp"

namespace activa::tools {
namespace {

struct StatusArgs {
  std::string to, token, token_file;
};

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("status", "Print a running robot's activation tree and statistics");
  auto a = std::make_shared<StatusArgs>();
  sub->add_option("--to", a->to, "the robot's Manager: http://HOST:PORT")->required();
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
    const manager::Answer r = manager::ManagerClient(*target).get("/api/v1/components");
    if (r.status != 200) {
      std::cerr << "status: " << (r.status == 0 ? r.error : r.body) << "\n";
      exit_code() = 2;
      return;
    }
    std::cout << manager::status_text(r.json());
  });
});

}  // namespace
}  // namespace activa::tools
