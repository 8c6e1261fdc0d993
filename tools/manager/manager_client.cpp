#include "tools/manager/manager_client.hpp"

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "engine/language/behavior_check.hpp"
#include "tools/manager/access.hpp"

namespace activa::manager {

namespace fs = std::filesystem;
using nlohmann::json;

std::optional<Target> parse_target(const std::string& url, const std::string& token, std::string& error) {
  std::string rest = url;
  if (rest.rfind("http://", 0) == 0) {
    rest = rest.substr(7);
  } else if (rest.find("://") != std::string::npos) {
    error = url + ": only http:// is served by the Manager";
    return std::nullopt;
  }
  Target t;
  std::string query;
  if (const auto q = rest.find('?'); q != std::string::npos) {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  if (const auto slash = rest.find('/'); slash != std::string::npos) rest = rest.substr(0, slash);
  const auto colon = rest.rfind(':');
  t.host = colon == std::string::npos ? rest : rest.substr(0, colon);
  if (t.host.size() > 2 && t.host.front() == '[') t.host = t.host.substr(1, t.host.size() - 2);
  try {
    t.port = colon == std::string::npos ? 7070 : std::stoi(rest.substr(colon + 1));
  } catch (const std::exception&) {
    t.port = -1;
  }
  if (t.host.empty() || t.port <= 0 || t.port > 65535) {
    error = url + ": expected http://HOST:PORT";
    return std::nullopt;
  }
  for (std::size_t p = 0; p < query.size();) {
    const auto amp = query.find('&', p);
    const std::string kv = query.substr(p, amp == std::string::npos ? std::string::npos : amp - p);
    if (kv.rfind("token=", 0) == 0) t.token = kv.substr(6);
    if (amp == std::string::npos) break;
    p = amp + 1;
  }
  if (!token.empty()) t.token = token;
  return t;
}

std::optional<Target> command_line_target(const std::string& url, const std::string& token, const std::string& token_file,
                                          std::string& error) {
  std::string t = token;
  if (t.empty() && !token_file.empty()) {
    auto read = read_token_file(token_file);
    if (!read) {
      error = read.message();
      error.pop_back();  // the caller ends the line
      return std::nullopt;
    }
    t = *read;
  }
  auto target = parse_target(url, t, error);
  if (target && target->token.empty())
    if (const char* env = std::getenv("ACTIVA_MANAGER_TOKEN")) target->token = env;
  return target;
}

json Answer::json() const { return nlohmann::json::parse(body, nullptr, false); }

ManagerClient::ManagerClient(Target target, int timeout_ms) : target_(std::move(target)), timeout_ms_(timeout_ms) {}

namespace {
template <class F>
Answer call(const Target& t, int timeout_ms, F&& f) {
  httplib::Client c(t.host, t.port);
  c.set_connection_timeout(0, timeout_ms * 1000);
  c.set_read_timeout(timeout_ms / 1000, (timeout_ms % 1000) * 1000);
  c.set_write_timeout(timeout_ms / 1000, (timeout_ms % 1000) * 1000);
  c.set_tcp_nodelay(true);  // headers and body go in two writes: without it Nagle and a delayed ACK add 40 ms
  c.set_bearer_token_auth(t.token);
  Answer a;
  httplib::Result r = f(c);
  if (!r) {
    a.error = "cannot reach the robot at " + t.host + ":" + std::to_string(t.port) + " (" + httplib::to_string(r.error()) + ")";
    return a;
  }
  a.status = r->status;
  a.body = r->body;
  return a;
}
}  // namespace

Answer ManagerClient::get(const std::string& path) const {
  return call(target_, timeout_ms_, [&](httplib::Client& c) { return c.Get(path); });
}
Answer ManagerClient::post(const std::string& path, const std::string& body, const std::string& type) const {
  return call(target_, timeout_ms_, [&](httplib::Client& c) { return c.Post(path, body, type); });
}
Answer ManagerClient::put(const std::string& path, const std::string& body, const std::string& type) const {
  return call(target_, timeout_ms_, [&](httplib::Client& c) { return c.Put(path, body, type); });
}
Answer ManagerClient::del(const std::string& path) const {
  return call(target_, timeout_ms_, [&](httplib::Client& c) { return c.Delete(path); });
}

namespace {
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}
}  // namespace

int push(const std::vector<std::string>& paths, const Target& target, std::ostream& out, std::ostream& err) {
  // What to send, and the folders whose other files give the local check its context.
  std::vector<std::string> files;
  std::set<std::string> context;
  Diagnostics diags;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      context.insert(p);
      for (const auto& f : read_behavior_files({p}, diags)) files.push_back(f.path);
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
      context.insert(fs::path(p).parent_path().empty() ? "." : fs::path(p).parent_path().string());
    } else {
      diags.push_back(error_at({p, 0, 0}, "no such file or folder"));
    }
  }
  const std::vector<std::string> folders(context.begin(), context.end());
  std::vector<SourceFile> set = read_behavior_files(folders, diags);
  for (const auto& f : files)  // a file given outside its folder's *.yaml (another extension, a dot name)
    if (std::none_of(set.begin(), set.end(), [&](const SourceFile& s) { return same_file(s.path, f); })) {
      auto more = read_behavior_files({f}, diags);
      set.insert(set.end(), more.begin(), more.end());
    }
  const CheckedSet checked = check_behaviors(set);
  diags.insert(diags.end(), checked.diagnostics.begin(), checked.diagnostics.end());
  sort_diagnostics(diags);
  out << to_text(diags);
  if (has_errors(diags)) {
    err << "push: nothing sent: the local check found errors\n";
    return 1;
  }
  if (files.empty()) {
    err << "push: no behaviour files to send\n";
    return 1;
  }

  // One set, checked and saved together on the robot; its diagnostics name the files as the
  // robot knows them (NAME.yaml), shown here with the local paths.
  json up = json::array();
  std::map<std::string, std::string> local;
  for (const auto& f : files) {
    const std::string name = fs::path(f).filename().string();
    const auto text = std::find_if(set.begin(), set.end(), [&](const SourceFile& s) { return same_file(s.path, f); });
    up.push_back({{"name", name}, {"text", text != set.end() ? text->text : std::string()}});
    local[name] = f;
  }
  const ManagerClient client(target);
  const Answer a = client.post("/api/v1/behaviors", json{{"files", up}}.dump());
  if (a.status == 0) {
    err << "push: " << a.error << "\n";
    return 2;
  }
  const json j = a.json();
  if (a.status == 401) {
    err << "push: the robot refused the token (give --token, or the URL with ?token= that activa sim printed)\n";
    return 2;
  }
  if (!j.is_object()) {
    err << "push: the robot answered " << a.status << ": " << a.body << "\n";
    return 2;
  }
  if (j.contains("diagnostics"))
    for (const auto& d : j["diagnostics"]) {
      std::string text = d.value("text", "");
      const std::string file = d.value("file", "");
      if (local.count(file) && text.rfind(file, 0) == 0) text = local[file] + text.substr(file.size());
      out << text << "\n";
    }
  const std::string status = j.value("status", "");
  if (status != "saved") {
    err << "push: the robot rejected the files (" << j.value("error", status) << "); it plays on with what it had\n";
    return 1;
  }
  // Saved and staged: wait (a little) for the robot's loop to swap them in.
  const std::uint64_t before = j.value("generation", std::uint64_t{0});
  bool applied = j["saved"].empty();
  for (int i = 0; i < 40 && !applied; ++i) {
    const Answer g = client.get("/api/v1/behaviors");
    if (g.status == 200 && g.json().value("generation", std::uint64_t{0}) > before) applied = true;
    if (!applied) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  for (const auto& name : j["saved"]) out << "robot: saved " << name.get<std::string>() << "\n";
  if (j["saved"].empty()) out << "robot: every file was the same already\n";
  out << (applied ? "robot: applied, running states kept\n" : "robot: staged; it applies at its next cycle\n");
  return 0;
}

std::string status_text(const json& j) {
  std::string o;
  char buf[200];
  std::snprintf(buf, sizeof buf, "t=%.3fs cycle=%llu cycle_overruns=%llu\n", j.value("sim_time", 0.0),
                j.value("cycle", 0ULL), j.value("cycle_overruns", 0ULL));
  o += buf;
  std::map<std::string, const json*> by_name;
  for (const auto& c : j["components"]) by_name[c.value("name", "")] = &c;
  std::vector<std::string> path;
  std::function<void(const std::string&, int)> tree = [&](const std::string& name, int depth) {
    if (std::find(path.begin(), path.end(), name) != path.end() || !by_name.count(name)) return;
    const json& c = *by_name[name];
    o += std::string(static_cast<std::size_t>(depth) * 2, ' ') + name;
    std::snprintf(buf, sizeof buf, " @%gHz", c["rate"].value("set_hz", 0.0));
    o += buf;
    if (c["holders"].size() > 1) o += " (held by " + std::to_string(c["holders"].size()) + ")";
    bool first = true;
    for (const auto& in : c["inputs"]) {
      o += (first ? " [" : ", ") + in.value("name", "") + "=" + (in["value"].is_string() ? in["value"].get<std::string>() : in["value"].dump());
      if (in.value("overridden", false)) o += " (Manager)";
      first = false;
    }
    if (!first) o += "]";
    o += "\n";
    path.push_back(name);
    for (const auto& ch : c["children"]) tree(ch.value("name", ""), depth + 1);
    path.pop_back();
  };
  for (const auto& r : j["root"]) tree(r.get<std::string>(), 0);
  if (!j["manager"].empty()) o += "held by the manager:\n";
  for (const auto& r : j["manager"]) tree(r.get<std::string>(), 1);
  o += "component            active  runs      mean_us   max_us   overruns late  rate_hz\n";
  for (const auto& c : j["components"]) {
    const json& s = c["stats"];
    const std::string name = c.value("name", "");
    std::snprintf(buf, sizeof buf, "%-20.20s %-7s %-9llu %-9.2f %-8.2f %-8llu %-5llu %.1f\n", name.c_str(),
                  c.value("active", false) ? "yes" : "no", s.value("runs", 0ULL), s["cpu_us"].value("mean", 0.0),
                  s["cpu_us"].value("max", 0.0), s.value("overruns", 0ULL), s.value("late", 0ULL),
                  s.value("effective_hz", 0.0));
    o += buf;
  }
  return o;
}

}  // namespace activa::manager
