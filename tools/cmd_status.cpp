// `activa status --to URL [--token T]`: a running robot's activation tree and statistics.
#include <iostream>
#include <memory>

#include "tools/command.hpp"
#include "tools/manager/manager_client.hpp"
#include "tools/manager_target_options.hpp"

namespace activa::tools {
namespace {

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("status", "Print a running robot's activation tree and statistics");
  auto a = std::make_shared<ManagerTargetArgs>();
  a->add_to(*sub, "the robot's Manager: http://HOST:PORT");
  sub->callback([a] {
    const auto target = a->target();
    if (!target) return;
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
