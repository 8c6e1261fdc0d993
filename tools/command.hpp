// Registration of command-line subcommands, one file each.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace activa::tools {

struct Command {
  std::function<void(CLI::App&)> add;  // adds the subcommand and its callback
};

std::vector<Command>& commands();
int& exit_code();

struct CommandRegistrar {
  explicit CommandRegistrar(std::function<void(CLI::App&)> add) { commands().push_back({std::move(add)}); }
};

}  // namespace activa::tools
