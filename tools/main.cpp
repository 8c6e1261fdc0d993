// build/activa: the command line. Subcommands live in one file each (tools/cmd_*.cpp) and
// register themselves here.
#include <CLI/CLI.hpp>

#include "tools/command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"activa: a behaviour engine for humanoid soccer robots"};
  app.require_subcommand(1);
  for (const auto& c : activa::tools::commands()) c.add(app);
  CLI11_PARSE(app, argc, argv);
  return activa::tools::exit_code();
}
