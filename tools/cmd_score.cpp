// `activa score`: the closed-loop acceptance run. The forward player from N seeded random
// starts (robot anywhere in its half, ball anywhere), each until its first goal or the time
// limit; prints one line per start and the score with the median time to goal. At scale
// (docs/evaluation-at-scale.md): `--shard K/N` runs one shard of the range, `--jsonl FILE`
// writes a JSON line per start, and `--merge FILES...` prints what the whole range would have.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "tools/command.hpp"
#include "tools/runner/score.hpp"

namespace activa::tools {
namespace {

struct ScoreArgs {
  int starts = 20;
  std::uint64_t first_seed = 1;
  double limit = 120;
  std::vector<std::string> behaviors;
  std::string root = "Game";
  std::string shard = "1/1";
  std::string jsonl;
  std::vector<std::string> merge;
};

int merge(const ScoreArgs& a) {
  const auto read = read_start_lines(a.merge);
  if (!read) {
    std::cerr << read.message();
    return 1;
  }
  std::vector<StartResult> starts = *read;
  std::sort(starts.begin(), starts.end(), [](const StartResult& x, const StartResult& y) { return x.seed < y.seed; });
  for (const StartResult& s : starts) std::printf("%s\n", start_line(s).c_str());
  std::printf("%s", score_summary(starts).c_str());
  return 0;
}

int run(const ScoreArgs& a) {
  if (!a.merge.empty()) return merge(a);
  const auto shard = parse_shard(a.shard);
  if (!shard) {
    std::cerr << shard.message();
    return 2;
  }
  std::ofstream jsonl;
  if (!a.jsonl.empty()) {
    jsonl.open(a.jsonl, std::ios::trunc);
    if (!jsonl) {
      std::cerr << a.jsonl << ": error: cannot write file\n";
      return 1;
    }
  }
  SimRunOptions o;
  o.behaviors = a.behaviors;
  o.root = a.root;
  std::vector<StartResult> starts;
  for (const std::uint64_t seed : shard_seeds(a.first_seed, static_cast<std::uint64_t>(a.starts), *shard)) {
    const auto r = run_start(seed, a.limit, o);
    if (!r) {
      std::cerr << r.message();
      return 1;
    }
    starts.push_back(*r);
    std::printf("%s\n", start_line(*r).c_str());
    std::fflush(stdout);
    if (jsonl.is_open()) jsonl << to_json_line(*r) << '\n' << std::flush;  // a shard cut short keeps what it ran
  }
  std::printf("%s", score_summary(starts).c_str());
  return 0;
}

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("score", "Closed-loop acceptance: goals from seeded random starts");
  auto a = std::make_shared<ScoreArgs>();
  sub->add_option("--starts", a->starts, "number of random starts")->capture_default_str()->check(CLI::Range(0, 100000000));
  sub->add_option("--first-seed", a->first_seed, "seed of the first start")->capture_default_str();
  sub->add_option("--limit", a->limit, "simulated seconds per start")->capture_default_str()->check(CLI::Range(0.1, 86400.0));
  sub->add_option("--behaviors", a->behaviors, "behaviour folders or files (default: behaviors/)");
  sub->add_option("--root", a->root, "component the root activates (Game: under the rules; without a GameController it plays)")
      ->capture_default_str();
  sub->add_option("--shard", a->shard, "run only shard K of N of the starts (1-based; start i is in shard i mod N + 1)")
      ->capture_default_str();
  sub->add_option("--jsonl", a->jsonl, "also write one JSON line per start to this file");
  sub->add_option("--merge", a->merge, "print the summary of --jsonl files of shards (runs nothing)")->expected(1, -1);
  sub->callback([a] { exit_code() = run(*a); });
});

}  // namespace
}  // namespace activa::tools
