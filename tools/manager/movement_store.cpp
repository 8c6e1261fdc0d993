#include "tools/manager/movement_store.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "tools/manager/text_diff.hpp"

namespace activa::manager {

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kMaxName = 64;

std::optional<std::string> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

const char* to_string(MovementSave::Status s) {
  switch (s) {
    case MovementSave::Status::Saved: return "saved";
    case MovementSave::Status::Unchanged: return "unchanged";
    case MovementSave::Status::Rejected: return "rejected";
    case MovementSave::Status::Conflict: return "conflict";
    case MovementSave::Status::BadName: return "bad_name";
    case MovementSave::Status::Failed: return "failed";
  }
  return "?";
}

MovementStore::MovementStore(std::string folder, platform::RobotConfig robot) : robot_(std::move(robot)) {
  std::error_code ec;
  folder_ = fs::canonical(folder, ec);
  if (ec) folder_ = fs::absolute(folder);
}

std::string MovementStore::digest(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::optional<std::string> MovementStore::name_of(const std::string& given, std::string& why) const {
  std::string n = given;
  if (n.size() > 4 && n.compare(n.size() - 4, 4, ".mov") == 0) n.resize(n.size() - 4);
  const bool plain = !n.empty() && n.size() <= kMaxName && std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!plain) {
    why = "'" + given.substr(0, kMaxName) + "' is not a movement name: expected NAME or NAME.mov (letters, digits, _ -, "
          "at most 64), directly in the movements folder";
    return std::nullopt;
  }
  return n;
}

std::optional<fs::path> MovementStore::resolve(const std::string& name, std::string& why) const {
  const fs::path p = folder_ / (name + ".mov");
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // No links either: a link could lead a write out of the folder.
    why = name + ".mov is not a regular file";
    return std::nullopt;
  }
  return p;
}

std::vector<MovementInfo> MovementStore::list() const {
  std::vector<MovementInfo> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder_, ec)) {
    if (e.path().extension() != ".mov" || !e.is_regular_file(ec) || e.is_symlink(ec)) continue;
    std::string why;
    if (const auto n = name_of(e.path().filename().string(), why)) out.push_back({*n, e.file_size(ec)});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

std::optional<std::string> MovementStore::read(const std::string& name, std::string& why) const {
  const auto p = resolve(name, why);
  if (!p) return std::nullopt;
  auto text = slurp(*p);
  if (!text) why = "no movement named " + name;
  return text;
}

platform::MovementRead MovementStore::check(const std::string& name, const std::string& text) const {
  platform::MovementRead r = platform::read_movement(text, name + ".mov", robot_.joints);
  if (r.sequence && r.sequence->name != name)
    r.diagnostics.push_back(warning_at({name + ".mov", 1, 1}, "the movement is called '" + r.sequence->name +
                                                                  "' but its file " + name +
                                                                  ".mov: FixMove plays files by their file name"));
  return r;
}

MovementSave MovementStore::save(const std::string& name, const std::string& text, const std::optional<std::string>& base) {
  std::lock_guard<std::mutex> lock(mutex_);
  MovementSave r;
  const auto path = resolve(name, r.message);
  if (!path) {
    r.status = MovementSave::Status::BadName;
    return r;
  }
  platform::MovementRead checked = check(name, text);
  r.diagnostics = std::move(checked.diagnostics);
  const auto disk = slurp(*path);
  r.digest = disk ? digest(*disk) : "";
  if (!checked.ok()) {
    r.status = MovementSave::Status::Rejected;
    return r;
  }
  if (disk && *disk == text) {
    r.status = MovementSave::Status::Unchanged;
    return r;
  }
  r.diff = line_diff(disk.value_or(""), text);
  // Only the version the client saw is overwritten: a first save of an existing file, or a file
  // changed since it was read, gets the diff back to show.
  if (disk ? base != r.digest : base.has_value() && !base->empty()) {
    r.status = MovementSave::Status::Conflict;
    return r;
  }
  // A dot name that the folder's readers ignore, then one rename.
  const fs::path tmp = folder_ / ("." + name + ".mov." + std::to_string(::getpid()) + ".tmp");
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      r.status = MovementSave::Status::Failed;
      r.message = "cannot write " + name + ".mov on the robot";
      return r;
    }
  }
  fs::rename(tmp, *path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    r.status = MovementSave::Status::Failed;
    r.message = "cannot replace " + name + ".mov: " + ec.message();
    return r;
  }
  r.status = MovementSave::Status::Saved;
  r.digest = digest(text);
  return r;
}

}  // namespace activa::manager
