#include "tools/manager/behavior_store.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "engine/files/user_file.hpp"
#include "engine/language/behavior_check.hpp"

namespace activa::manager {

namespace fs = std::filesystem;

namespace {

bool plain_name(const std::string& n) {
  if (n.size() < 6 || n.size() > 128 || n[0] == '.' || n.compare(n.size() - 5, 5, ".yaml") != 0) return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
  });
}

// Through the door of every user file: a regular file (a FIFO left in the folder cannot hold a
// request up), at most limits::kMaxFileBytes.
std::optional<std::string> slurp(const fs::path& p) {
  auto text = read_user_file(p.string());
  if (!text) return std::nullopt;
  return std::move(*text.value);
}

bool write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  return static_cast<bool>(out);
}

// The number at the end of "name.yaml.N".
long version_number(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext.size() > 1 ? std::strtol(ext.c_str() + 1, nullptr, 10) : 0;
}

}  // namespace

const char* to_string(WriteResult::Status s) {
  switch (s) {
    case WriteResult::Status::Saved: return "saved";
    case WriteResult::Status::Rejected: return "rejected";
    case WriteResult::Status::BadName: return "bad_name";
    case WriteResult::Status::NoVersion: return "no_version";
    case WriteResult::Status::Clean: return "clean";
  }
  return "?";
}

BehaviorStore::BehaviorStore(std::string folder, Catalogue catalogue, std::function<Diagnostics()> reload, Check check)
    : catalogue_(std::move(catalogue)), reload_(std::move(reload)), check_(std::move(check)) {
  std::error_code ec;
  folder_ = fs::canonical(folder, ec);
  if (ec) folder_ = fs::absolute(folder);
}

std::optional<fs::path> BehaviorStore::resolve(const std::string& name, std::string& why) const {
  if (!plain_name(name)) {
    why = "'" + name + "' is not a behaviour file name here: expected NAME.yaml (letters, digits, _ - .) "
          "directly in the behaviours folder, no path";
    return std::nullopt;
  }
  const fs::path p = folder_ / name;
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (fs::exists(st)) {
    if (fs::is_symlink(st)) {
      // A link is followed only if it stays inside the folder.
      const fs::path target = fs::canonical(p, ec);
      if (ec || target.parent_path() != folder_) {
        why = name + " is a link leading out of the behaviours folder";
        return std::nullopt;
      }
    } else if (!fs::is_regular_file(st)) {
      why = name + " is not a regular file";
      return std::nullopt;
    }
  }
  return p;
}

std::vector<BehaviorFileInfo> BehaviorStore::list() const {
  std::vector<BehaviorFileInfo> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder_, ec)) {
    const std::string n = e.path().filename().string();
    std::string why;
    if (!plain_name(n) || !resolve(n, why)) continue;
    if (!e.is_regular_file(ec) || is_behavior_test_file(n)) continue;  // unit tests beside the behaviours
    out.push_back({n, e.file_size(ec), static_cast<int>(version_files(n).size())});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

std::optional<std::string> BehaviorStore::read(const std::string& name, std::string& why) const {
  const auto p = resolve(name, why);
  if (!p) return std::nullopt;
  auto text = slurp(*p);
  if (!text) why = "no behaviour file named " + name;
  return text;
}

std::vector<fs::path> BehaviorStore::version_files(const std::string& name) const {
  std::vector<fs::path> v;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(versions_dir(), ec))
    if (e.path().stem().string() == name && version_number(e.path()) > 0) v.push_back(e.path());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return version_number(a) < version_number(b); });
  return v;
}

std::vector<std::string> BehaviorStore::versions(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& p : version_files(name)) out.push_back(p.filename().string());
  return out;
}

void BehaviorStore::in_folder(Diagnostic& d) const {
  std::error_code ec;
  const fs::path p(d.where.file);
  if (!p.has_parent_path()) return;
  if (fs::weakly_canonical(p.parent_path(), ec) == folder_ && !ec) d.where.file = p.filename().string();
}

WriteResult BehaviorStore::write(const std::vector<FileUpload>& files) {
  std::lock_guard<std::mutex> lock(mutex_);
  return save(files, true);
}

WriteResult BehaviorStore::revert(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  WriteResult r;
  std::string why;
  if (!resolve(name, why)) {
    r.status = WriteResult::Status::BadName;
    r.message = why;
    return r;
  }
  const auto v = version_files(name);
  if (v.empty()) {
    r.status = WriteResult::Status::NoVersion;
    r.message = "no earlier version of " + name + " is kept";
    return r;
  }
  const auto text = slurp(v.back());
  if (!text) {
    r.status = WriteResult::Status::NoVersion;
    r.message = "cannot read " + v.back().string();
    return r;
  }
  r = save({{name, *text}}, false);
  std::error_code ec;
  if (r.status == WriteResult::Status::Saved) fs::remove(v.back(), ec);  // the next revert goes one further back
  return r;
}

WriteResult BehaviorStore::check(const std::vector<FileUpload>& files) const {
  WriteResult r;
  std::vector<fs::path> paths;
  if (checked(files, paths, r)) r.status = WriteResult::Status::Clean;
  return r;
}

bool BehaviorStore::checked(const std::vector<FileUpload>& files, std::vector<fs::path>& paths, WriteResult& r) const {
  for (const auto& f : files) {
    std::string why;
    auto p = resolve(f.name, why);
    if (!p) {
      r.status = WriteResult::Status::BadName;
      r.message = why;
      return false;
    }
    paths.push_back(*p);
  }
  // The folder as the library will read it, with the new texts in place: the reload's own
  // check, through its caches (or, without a library, the set check of `activa check`).
  std::vector<SourceFile> texts;
  for (std::size_t i = 0; i < files.size(); ++i) texts.push_back({paths[i].string(), files[i].text});
  if (check_) {
    r.diagnostics = check_(texts);
  } else {
    std::vector<SourceFile> set = read_behavior_files({folder_.string()}, r.diagnostics);
    for (const auto& t : texts) {
      auto it = std::find_if(set.begin(), set.end(), [&](const SourceFile& s) { return fs::path(s.path) == t.path; });
      if (it != set.end())
        it->text = t.text;
      else
        set.push_back(t);
    }
    const CheckedSet result = check_behaviors(set, catalogue_);
    r.diagnostics.insert(r.diagnostics.end(), result.diagnostics.begin(), result.diagnostics.end());
  }
  for (auto& d : r.diagnostics) in_folder(d);
  sort_diagnostics(r.diagnostics);
  if (has_errors(r.diagnostics)) {
    r.status = WriteResult::Status::Rejected;
    return false;
  }
  return true;
}

WriteResult BehaviorStore::save(const std::vector<FileUpload>& files, bool keep_versions) {
  WriteResult r;
  std::vector<fs::path> paths;
  if (!checked(files, paths, r)) return r;
  std::error_code ec;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto old = slurp(paths[i]);
    if (old && *old == files[i].text) continue;  // unchanged: nothing to save or keep
    if (keep_versions && old) {
      fs::create_directories(versions_dir(), ec);
      auto v = version_files(files[i].name);
      const long next = v.empty() ? 1 : version_number(v.back()) + 1;
      write_file(versions_dir() / (files[i].name + "." + std::to_string(next)), *old);
      for (std::size_t k = 0; k + kVersionsKept < v.size() + 1; ++k) fs::remove(v[k], ec);
    }
    // A temporary name the library and its watcher ignore (dot first), then one rename: a
    // reader sees the old file or the new one, never half of it.
    const fs::path tmp = folder_ / ("." + files[i].name + "." + std::to_string(::getpid()) + ".tmp");
    if (!write_file(tmp, files[i].text)) {
      fs::remove(tmp, ec);
      r.status = WriteResult::Status::Rejected;
      r.diagnostics.push_back(error_at({files[i].name, 0, 0}, "cannot write the file on the robot"));
      return r;
    }
    fs::rename(tmp, paths[i], ec);
    if (ec) {
      fs::remove(tmp, ec);
      r.status = WriteResult::Status::Rejected;
      r.diagnostics.push_back(error_at({files[i].name, 0, 0}, "cannot replace the file: " + ec.message()));
      return r;
    }
    r.saved.push_back(files[i].name);
  }
  r.status = WriteResult::Status::Saved;
  if (reload_) {
    Diagnostics staged = reload_();
    for (auto& d : staged) in_folder(d);
    r.staged = !has_errors(staged);
    // The set was just checked; a reload differing from it means another edit came in between.
    for (auto& d : staged)
      if (d.is_error()) r.diagnostics.push_back(d);
  }
  return r;
}

}  // namespace activa::manager
