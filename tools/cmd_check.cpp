// `activa check [FILES|DIRS]... [--format text|json]`: validates behaviour files against the
// schema and the registered C++ components, exactly as the engine does at load and reload.
// Every finding is printed, sorted by file and line; exit 1 if any is an error.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "engine/language/behavior_check.hpp"
#include "tools/command.hpp"

namespace {

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

void run_check(std::vector<std::string> paths, const std::string& format) {
  if (paths.empty()) paths.push_back("behaviors");
  activa::Diagnostics diags;
  // read_behavior_files would call a missing folder "cannot read the file"; say what it is.
  std::vector<std::string> existing;
  for (const auto& p : paths) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec))
      existing.push_back(p);
    else
      diags.push_back(activa::error_at({p, 0, 0}, "no such file or folder"));
  }
  const auto files = activa::read_behavior_files(existing, diags);
  const activa::CheckedSet set = activa::check_behaviors(files);
  diags.insert(diags.end(), set.diagnostics.begin(), set.diagnostics.end());
  activa::sort_diagnostics(diags);

  std::cout << (format == "json" ? activa::to_json(diags) : activa::to_text(diags));
  const auto errors = static_cast<std::size_t>(std::count_if(diags.begin(), diags.end(), [](const auto& d) { return d.is_error(); }));
  std::cerr << plural(errors, "error") << ", " << plural(diags.size() - errors, "warning") << " in "
            << plural(files.size(), "file") << "\n";
  if (errors > 0) activa::tools::exit_code() = 1;
}

const activa::tools::CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("check", "Check behaviour files (default: behaviors/) against the schema and the components");
  auto paths = std::make_shared<std::vector<std::string>>();
  auto format = std::make_shared<std::string>("text");
  sub->add_option("paths", *paths, "behaviour files or folders (every *.yaml inside)");
  sub->add_option("--format", *format, "output format")->check(CLI::IsMember({"text", "json"}));
  sub->callback([paths, format] { run_check(*paths, *format); });
});

}  // namespace
