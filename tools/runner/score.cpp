#include "tools/runner/score.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "platform/robot_config.hpp"
#include "tools/runner/run_statistics.hpp"

namespace activa::tools {

using nlohmann::json;

namespace {

constexpr int kMaxShards = 100000;
constexpr std::size_t kMaxLineBytes = 4096;  // a record is about 200 bytes

bool parse_int(std::string_view s, int& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

Result<Shard> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_int(std::string_view(text).substr(0, slash), s.index) ||
      !parse_int(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 || s.count > kMaxShards ||
      s.index < 1 || s.index > s.count)
    return Result<Shard>::failure(error_at({"--shard", 0, 0},
                                           "expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) + ", got '" +
                                               text + "'",
                                           "score.shard"));
  return {s, {}};
}

std::vector<std::uint64_t> shard_seeds(std::uint64_t first, std::uint64_t starts, Shard shard) {
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < starts; ++i)
    if (shard.holds(i)) seeds.push_back(first + i);
  return seeds;
}

double walk_to_ball_s(const platform::Scenario& start, const platform::WalkLimits& walk) {
  const Eigen::Vector2d to = start.ball - start.robot_pose.head<2>();
  const double turn = std::abs(std::remainder(std::atan2(to.y(), to.x()) - start.robot_pose.z(), 2 * M_PI));
  return turn / walk.max_turn + to.norm() / walk.max_forward;
}

Result<StartResult> run_start(std::uint64_t seed, double limit_s, const SimRunOptions& options) {
  SimRunOptions o = options;
  o.stop_at_first_goal = true;
  const platform::Scenario start = platform::random_start(seed, limit_s);
  const SimRunResult r = run_sim(start, o);
  if (!r.ran) return Result<StartResult>::failure(r.diagnostics);
  StartResult s;
  s.seed = seed;
  s.limit_s = limit_s;
  s.goal_s = r.first_goal_time();
  s.own_goals = r.own_goals();
  s.falls = r.falls;
  s.camera_switches = r.camera_switches;
  const Spread cpu = spread_of(r.cost_per_frame_us);
  s.cpu_median_us = cpu.median;
  s.cpu_max_us = cpu.max;
  s.frames = cpu.n;
  // The run has read the robot's file already; a failure here would have stopped it.
  if (const auto robot = platform::load_robot_config(start.robot_config); robot.ok())
    s.walk_to_ball_s = walk_to_ball_s(start, robot->walk.limits);
  return {s, {}};
}

std::string start_line(const StartResult& r) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "seed %3llu: %s%s  falls %d  camera switches %d",
                static_cast<unsigned long long>(r.seed),
                r.goal_s >= 0 ? ("goal at " + fixed(r.goal_s, 2) + " s").c_str() : "no goal",
                r.own_goals ? "  OWN GOAL" : "", r.falls, r.camera_switches);
  return buf;
}

std::string to_json_line(const StartResult& r) {
  const json j = {{"seed", r.seed},
                  {"limit_s", r.limit_s},
                  {"goal_s", r.goal_s >= 0 ? json(r.goal_s) : json(nullptr)},
                  {"own_goals", r.own_goals},
                  {"falls", r.falls},
                  {"camera_switches", r.camera_switches},
                  {"cpu_us", {{"median", r.cpu_median_us}, {"max", r.cpu_max_us}, {"frames", r.frames}}},
                  {"walk_to_ball_s", r.walk_to_ball_s >= 0 ? json(r.walk_to_ball_s) : json(nullptr)}};
  return j.dump();
}

namespace {

// One record, or why not (the member at fault).
std::optional<StartResult> parse_record(const json& j, std::string& why) {
  auto number = [&](const json& o, const char* key, double& out, bool nullable = false) {
    const auto it = o.find(key);
    if (it == o.end()) return why = std::string("no '") + key + "'", false;
    if (nullable && it->is_null()) return true;
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0)
      return why = std::string("'") + key + "' is not a number >= 0", false;
    out = it->get<double>();
    return true;
  };
  auto count = [&](const json& o, const char* key, auto& out) {
    const auto it = o.find(key);
    if (it == o.end() || !it->is_number_unsigned()) return why = std::string("'") + key + "' is not a count", false;
    const std::uint64_t v = it->get<std::uint64_t>();
    using T = std::remove_reference_t<decltype(out)>;
    if (v > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return why = std::string("'") + key + "' is too large", false;
    out = static_cast<T>(v);
    return true;
  };
  if (!j.is_object()) return why = "not a JSON object", std::nullopt;
  StartResult r;
  const auto cpu = j.find("cpu_us");
  if (!count(j, "seed", r.seed) || !number(j, "limit_s", r.limit_s) || !number(j, "goal_s", r.goal_s, true) ||
      !count(j, "own_goals", r.own_goals) || !count(j, "falls", r.falls) ||
      !count(j, "camera_switches", r.camera_switches))
    return std::nullopt;
  if (cpu == j.end() || !cpu->is_object()) return why = "no 'cpu_us' object", std::nullopt;
  if (!number(*cpu, "median", r.cpu_median_us) || !number(*cpu, "max", r.cpu_max_us) || !count(*cpu, "frames", r.frames))
    return std::nullopt;
  if (j.contains("walk_to_ball_s") && !number(j, "walk_to_ball_s", r.walk_to_ball_s, true)) return std::nullopt;
  return r;
}

}  // namespace

Result<std::vector<StartResult>> read_start_lines(const std::vector<std::string>& files) {
  std::vector<StartResult> starts;
  Diagnostics d;
  std::map<std::uint64_t, SourceMark> where;  // of each seed
  std::optional<std::pair<double, SourceMark>> limit;
  for (const std::string& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      d.push_back(error_at({file, 0, 0}, "cannot open file", "file.open"));
      continue;
    }
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const SourceMark at{file, n, 1};
      if (line.empty()) continue;
      if (line.size() > kMaxLineBytes) {
        d.push_back(error_at(at, "line longer than " + std::to_string(kMaxLineBytes) + " bytes: not a start's record",
                             "score.record"));
        continue;
      }
      const json j = json::parse(line, nullptr, false);
      std::string why = "not JSON";
      const auto r = j.is_discarded() ? std::nullopt : parse_record(j, why);
      if (!r) {
        d.push_back(error_at(at, "not a start's record of activa score --jsonl: " + why, "score.record"));
        continue;
      }
      if (const auto [it, fresh] = where.emplace(r->seed, at); !fresh) {
        d.push_back(error_at(at, "seed " + std::to_string(r->seed) + " again (first at " + it->second.file + ":" +
                                     std::to_string(it->second.line) + "): a shard merged twice?",
                             "score.duplicate-seed"));
        continue;
      }
      if (!limit) limit.emplace(r->limit_s, at);
      if (r->limit_s != limit->first)
        d.push_back(error_at(at, "limit " + fixed(r->limit_s, 1) + " s, but " + fixed(limit->first, 1) + " s at " +
                                     limit->second.file + ":" + std::to_string(limit->second.line) +
                                     ": the shards ran different runs",
                             "score.limit"));
      starts.push_back(*r);
    }
  }
  if (has_errors(d)) return Result<std::vector<StartResult>>::failure(std::move(d));
  return {std::move(starts), std::move(d)};
}

std::string score_summary(std::vector<StartResult> starts) {
  std::sort(starts.begin(), starts.end(), [](const StartResult& a, const StartResult& b) { return a.seed < b.seed; });
  int scored = 0, own = 0;
  std::vector<double> times, medians, walks;
  double cpu_max = 0;
  std::uint64_t frames = 0;
  for (const StartResult& s : starts) {
    if (s.goal_s >= 0) {
      ++scored;
      times.push_back(s.goal_s);
    }
    own += s.own_goals;
    if (s.walk_to_ball_s >= 0) walks.push_back(s.walk_to_ball_s);
    if (s.frames > 0) medians.push_back(s.cpu_median_us);
    cpu_max = std::max(cpu_max, s.cpu_max_us);
    frames += s.frames;
  }
  const double limit = starts.empty() ? 0 : starts.front().limit_s;
  std::string out = "scored " + std::to_string(scored) + " of " + std::to_string(starts.size()) + " within " +
                    fixed(limit, 0) + " s, " + std::to_string(own) + " own goals, median time to goal " +
                    fixed(times.empty() ? -1 : spread_of(times).median, 1) + " s\n";
  if (!walks.empty())
    out += "walking to the ball alone (turn to it, then straight, at the walk's limits): median " +
           fixed(spread_of(walks).median, 1) + " s over " + std::to_string(walks.size()) + " starts\n";
  if (!medians.empty())
    out += "sense-think-act CPU per camera cycle: median " + fixed(spread_of(medians).median, 0) +
           " us (of the starts' medians), max " + fixed(cpu_max, 0) + " us over " + std::to_string(frames) +
           " frames\n";
  return out;
}

}  // namespace activa::tools
