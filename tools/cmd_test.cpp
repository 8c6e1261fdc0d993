// `activa test [FILES|DIRS]...`: runs behaviours' unit tests (*.test.yaml beside the behaviours;
// engine/language/behavior_test.hpp). Prints every failure as file:line:col with the expected
// and the actual value, one line per file, and a total; exit 1 if any case failed.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "engine/files/user_file.hpp"
#include "engine/language/behavior_check.hpp"
#include "engine/language/behavior_test.hpp"
#include "engine/language/catalogue.hpp"
#include "tools/command.hpp"

namespace {
namespace fs = std::filesystem;

std::vector<std::string> test_files(const std::vector<std::string>& paths, activa::Diagnostics& d) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> in;
      for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec) && activa::is_behavior_test_file(it->path().string())) in.push_back(it->path().string());
      std::sort(in.begin(), in.end());
      if (in.empty()) d.push_back(activa::error_at({p, 0, 0}, "no *.test.yaml files in this folder (or its subfolders)"));
      out.insert(out.end(), in.begin(), in.end());
    } else {
      out.push_back(p);
    }
  }
  return out;
}

void run_tests(std::vector<std::string> paths) {
  if (paths.empty()) paths.push_back("behaviors");
  activa::Diagnostics d;
  int cases = 0, failed = 0;
  for (const auto& f : test_files(paths, d)) {
    auto text = activa::read_user_file(f, "cannot read the file");
    if (!text) {
      d.insert(d.end(), text.diagnostics.begin(), text.diagnostics.end());
      continue;
    }
    const activa::BehaviorTestReport r = activa::check_behavior_test(*text.value, f, activa::Catalogue::registered(), true);
    std::cout << activa::to_text(r.diagnostics);
    std::printf("%s: %d case%s, %d failed\n", f.c_str(), r.cases, r.cases == 1 ? "" : "s", r.failed);
    std::fflush(stdout);
    cases += r.cases;
    failed += r.failed;
    if (activa::has_errors(r.diagnostics) && r.failed == 0) ++failed;  // an error outside any case
  }
  std::cout << activa::to_text(d);
  std::printf("%d case%s, %d failed\n", cases, cases == 1 ? "" : "s", failed);
  if (failed > 0 || activa::has_errors(d)) activa::tools::exit_code() = 1;
}

const activa::tools::CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("test", "Run behaviours' unit tests (*.test.yaml beside them; default: behaviors/)");
  auto paths = std::make_shared<std::vector<std::string>>();
  sub->add_option("paths", *paths, "test files or folders (every *.test.yaml inside, recursively)");
  sub->callback([paths] { run_tests(*paths); });
});

}  // namespace
