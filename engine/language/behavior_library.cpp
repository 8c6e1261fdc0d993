#include "engine/language/behavior_library.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>

#include "engine/core/engine.hpp"
#include "engine/language/internal/file_watcher.hpp"
#include "engine/language/fsm_component.hpp"

namespace activa {

namespace fs = std::filesystem;

namespace {
std::vector<std::string> folders_of(const std::vector<std::string>& paths) {
  std::vector<std::string> dirs;
  for (const auto& p : paths) {
    std::error_code ec;
    dirs.push_back(fs::is_directory(p, ec) ? p : fs::path(p).parent_path().string());
  }
  return dirs;
}

// `texts` in place of the files read from disk with the same path (however it is spelled), or
// added after them.
void put_in_place(std::vector<SourceFile>& files, const std::vector<SourceFile>& texts) {
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code ec1, ec2;
    return fs::weakly_canonical(a, ec1) == fs::weakly_canonical(b, ec2) && !ec1 && !ec2;
  };
  for (const auto& t : texts) {
    auto it = std::find_if(files.begin(), files.end(), [&](const SourceFile& f) { return same(f.path, t.path); });
    if (it != files.end())
      it->text = t.text;
    else
      files.push_back(t);
  }
}

// What the behaviour files may activate besides each other: the engine's C++ components.
Catalogue native_components(const Engine& engine) {
  Catalogue c;
  for (const auto& comp : engine.components())
    if (!dynamic_cast<const FsmComponent*>(comp.get())) c.add(Catalogue::describe(*comp));
  return c;
}
}  // namespace

BehaviorLibrary::BehaviorLibrary(Engine& engine, std::vector<std::string> paths, LuaSandbox::Limits lua_limits)
    : engine_(engine),
      paths_(std::move(paths)),
      base_(native_components(engine)),
      lua_limits_(lua_limits),
      files_(std::make_unique<FileWatcher>(folders_of(paths_))) {}

BehaviorLibrary::~BehaviorLibrary() {
  stop_ = true;
  if (watcher_.joinable()) watcher_.join();
}

FsmComponent* BehaviorLibrary::find(const std::string& component) const {
  auto it = components_.find(component);
  return it == components_.end() ? nullptr : it->second;
}

Diagnostics BehaviorLibrary::check_with(const std::vector<SourceFile>& texts) { return stage(false, &texts); }

Diagnostics BehaviorLibrary::stage(bool initial, const std::vector<SourceFile>* texts) {
  std::lock_guard<std::mutex> one_at_a_time(reload_mutex_);
  try {
    return stage_checked(initial, texts);
  } catch (const std::exception& e) {  // a bug, never a file's fault: report it, keep what runs
    const std::string where = paths_.empty() ? std::string("behaviours") : paths_.front();
    return {error_at({where, 0, 0}, std::string("internal error while loading behaviours: ") + e.what())};
  }
}

Diagnostics BehaviorLibrary::stage_checked(bool initial, const std::vector<SourceFile>* texts) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    retired_.clear();  // programs swapped out earlier: their Lua states close here, off the loop
  }
  Diagnostics diags;
  std::vector<SourceFile> files = read_behavior_files(paths_, diags);
  if (texts) put_in_place(files, *texts);
  std::map<std::string, std::size_t> content;
  for (const auto& f : files) content[f.path] = std::hash<std::string>{}(f.text);
  if (!initial && content == content_) return diags;  // saved without a change
  std::vector<const ParsedFile*> parsed;
  for (const auto& f : files) {
    auto it = parsed_.find(f.path);
    if (it == parsed_.end() || it->second.hash != content[f.path]) it = parsed_.insert_or_assign(f.path, parse_file(f)).first;
    parsed.push_back(&it->second);
  }
  for (auto it = parsed_.begin(); it != parsed_.end();) it = content.count(it->first) ? std::next(it) : parsed_.erase(it);
  CheckedSet set = check_parsed(parsed, base_, &compiled_, lua_limits_);
  diags.insert(diags.end(), set.diagnostics.begin(), set.diagnostics.end());
  // A component in the engine cannot be taken out of it: a file deleted (or renamed to define
  // another component) would leave its machine running while the reload said it was gone.
  std::map<std::string, std::string> defined;
  for (const auto& b : set.defs)
    if (!b.component.empty()) defined.emplace(b.component, b.file);
  for (const auto& [component, file] : defined_)
    if (!defined.count(component))
      diags.push_back(error_at({file, 0, 0}, "no file defines the component '" + component +
                                                 "' any more, but it is in the running engine and cannot be "
                                                 "removed from it: restore its file (or restart)"));
  sort_diagnostics(diags);
  if (texts || has_errors(diags)) return diags;  // a dry run, or the running version stays

  auto staged = std::make_unique<Staged>();
  for (auto& p : set.programs) FsmComponent probe(p);  // declaring its ports must not throw at apply
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& p : set.programs)
      if (!components_.count(p->component)) staged->added.push_back(std::make_unique<FsmComponent>(p));
  }
  staged->programs = std::move(set.programs);
  staged->content = content;
  content_ = std::move(content);
  defined_ = std::move(defined);
  std::lock_guard<std::mutex> lock(mutex_);
  staged_ = std::move(staged);
  return diags;
}

bool BehaviorLibrary::apply(Staged& s) {
  for (auto& c : s.added) {
    FsmComponent* raw = c.get();
    engine_.add(std::move(c));
    components_[raw->name()] = raw;
  }
  for (auto& p : s.programs) components_.at(p->component)->adopt_ports(*p);
  Diagnostics link_diags;
  for (auto& p : s.programs)
    if (!p->link(engine_, link_diags)) return false;  // cannot happen for a checked set
  for (auto& p : s.programs) {
    FsmComponent* c = components_.at(p->component);
    if (c->program_ptr() != p) retired_.push_back(c->swap(p));
  }
  generation_++;
  return true;
}

bool BehaviorLibrary::apply_pending() {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !staged_) return false;  // never wait on the control loop
  std::unique_ptr<Staged> s = std::move(staged_);
  return apply(*s);
}

Diagnostics BehaviorLibrary::load() {
  Diagnostics d = stage(true);
  if (!has_errors(d)) apply_pending();
  return d;
}

Diagnostics BehaviorLibrary::reload() { return stage(false); }

std::set<std::string> BehaviorLibrary::wait_for_saves(int timeout_ms, int debounce_ms, int missing_grace_ms) {
  std::set<std::string> changed = files_->wait(timeout_ms, debounce_ms);
  auto missing = [&] {
    std::error_code ec;
    return std::any_of(changed.begin(), changed.end(), [&](const std::string& p) { return !fs::exists(p, ec); });
  };
  const Nanos give_up = monotonic_nanos() + static_cast<Nanos>(missing_grace_ms) * 1000000;
  while (!changed.empty() && missing() && !stop_) {
    const Nanos left = give_up - monotonic_nanos();
    if (left <= 0) break;  // deleted for good: the reload says so
    waiting_for_missing_ = true;
    const std::set<std::string> more = files_->wait(static_cast<int>(std::min<Nanos>(left / 1000000 + 1, 200)), debounce_ms);
    changed.insert(more.begin(), more.end());
  }
  waiting_for_missing_ = false;
  return changed;
}

bool BehaviorLibrary::wait_and_reload(int timeout_ms, Diagnostics* diags, int debounce_ms, int missing_grace_ms) {
  if (wait_for_saves(timeout_ms, debounce_ms, missing_grace_ms).empty()) return false;
  Diagnostics d = reload();
  if (diags) *diags = std::move(d);
  return true;
}

void BehaviorLibrary::watch(std::function<void(const Diagnostics&, bool)> report) {
  watcher_ = std::thread([this, report = std::move(report)] {
    while (!stop_) {
      if (wait_for_saves(200, 100, kMissingFileGraceMs).empty()) continue;
      const Diagnostics d = reload();
      if (report) report(d, !has_errors(d));
    }
  });
}

}  // namespace activa
