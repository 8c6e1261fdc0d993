// The options that name a running robot's Manager (`--to`, `--token`, `--token-file`), shared by
// the commands that talk to it (push, status), and their reading into a manager::Target.
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>

#include "tools/command.hpp"
#include "tools/manager/manager_client.hpp"

namespace activa::tools {

struct ManagerTargetArgs {
  std::string to, token, token_file;

  void add_to(CLI::App& sub, const char* to_help) {
    sub.add_option("--to", to, to_help)->required();
    sub.add_option("--token", token, "the Manager's token (default: from the URL, or ACTIVA_MANAGER_TOKEN)");
    sub.add_option("--token-file", token_file, "read the token from this file");
  }
  // The target, or nullopt after saying why on stderr, with exit code 2 (the robot cannot be reached).
  std::optional<manager::Target> target() const {
    std::string error;
    auto t = manager::command_line_target(to, token, token_file, error);
    if (!t) {
      std::cerr << error << "\n";
      exit_code() = 2;
    }
    return t;
  }
};

}  // namespace activa::tools
