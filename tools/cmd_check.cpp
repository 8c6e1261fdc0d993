// `activa check [FILES|DIRS]... [--kind K] [--format text|json]`: validates every kind of user
// file exactly as the engine, the simulator and Perception read it (tools/check/user_files.hpp).
// Every finding is printed, sorted by file and line; exit 1 if any is an error.
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "tools/check/user_files.hpp"
#include "tools/command.hpp"

namespace {

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

void run_check(std::vector<std::string> paths, const std::string& kind, const std::string& format) {
  if (paths.empty()) paths.push_back("behaviors");
  const activa::tools::CheckReport r = activa::tools::check_user_files(paths, *activa::tools::parse_file_kind(kind));
  const activa::Diagnostics& diags = r.diagnostics;
  std::cout << (format == "json" ? activa::to_json(diags) : activa::to_text(diags));
  const auto errors = static_cast<std::size_t>(std::count_if(diags.begin(), diags.end(), [](const auto& d) { return d.is_error(); }));
  std::cerr << plural(errors, "error") << ", " << plural(diags.size() - errors, "warning") << " in "
            << plural(r.files, "file") << "\n";
  if (errors > 0) activa::tools::exit_code() = 1;
}

const activa::tools::CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "check", "Check behaviour, movement, scenario, calibration and config files (default: behaviors/)");
  auto paths = std::make_shared<std::vector<std::string>>();
  auto kind = std::make_shared<std::string>("auto");
  auto format = std::make_shared<std::string>("text");
  sub->add_option("paths", *paths, "files or folders (every *.yaml, *.yml and *.mov inside, recursively)");
  sub->add_option("--kind", *kind, "what the files are (auto: .mov is a movement, YAML by its top-level keys)")
      ->check(CLI::IsMember(activa::tools::file_kind_names()))
      ->capture_default_str();
  sub->add_option("--format", *format, "output format")->check(CLI::IsMember({"text", "json"}));
  sub->callback([paths, kind, format] { run_check(*paths, *kind, *format); });
});

}  // namespace
