// The behaviour files of a robot, loaded into an engine and kept up to date while it runs.
// A reload reads the folders, checks the whole set (the same checks as `activa check`) and
// compiles it off the control loop; apply_pending() swaps it in at a cycle boundary. An
// invalid edit is reported and never replaces the running version.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "engine/language/behavior_check.hpp"
#include "engine/language/catalogue.hpp"
#include "engine/files/diagnostic.hpp"

namespace activa {

class Engine;
class FsmComponent;
class FileWatcher;

class BehaviorLibrary {
 public:
  // `paths`: folders (every *.yaml inside) or single files. `lua_limits` bound every file's
  // sandbox (tests freeze its clock, so that only the instruction limit stops a runaway).
  BehaviorLibrary(Engine& engine, std::vector<std::string> paths, LuaSandbox::Limits lua_limits = {});
  ~BehaviorLibrary();

  // Reads, checks and adds every file's component to the engine. On errors nothing is added.
  Diagnostics load();

  // Reads the files again. If they changed and the set checks, stages it for apply_pending()
  // and returns the warnings; otherwise returns the diagnostics and keeps what runs. Any thread.
  Diagnostics reload();
  // Checks the files as reload() would, with `texts` in place of what is on disk (or added, for
  // a path not there yet), through the same parse and compile caches -- so a reload of the same
  // texts afterwards is cheap. Stages nothing, changes nothing that runs. Any thread.
  Diagnostics check_with(const std::vector<SourceFile>& texts);

  // On the control loop, between cycles: swaps in a staged set. True if one was applied.
  bool apply_pending();

  // Waits (inotify) up to timeout_ms for saved files, then reloads. True if files changed.
  // A changed file that is missing when the burst of events ends is waited for up to
  // missing_grace_ms more: an editor saving by rename may take that long to write it again.
  bool wait_and_reload(int timeout_ms, Diagnostics* diags = nullptr, int debounce_ms = 100,
                       int missing_grace_ms = kMissingFileGraceMs);
  static constexpr int kMissingFileGraceMs = 2000;
  // True while a wait holds back a reload for a file that went missing.
  bool waiting_for_missing_file() const { return waiting_for_missing_.load(); }

  // Runs wait_and_reload in a thread until destruction; `report` gets each reload's result.
  void watch(std::function<void(const Diagnostics&, bool applied_later)> report);

  std::uint64_t generation() const { return generation_.load(); }
  const std::vector<std::string>& paths() const { return paths_; }
  // The engine's C++ components, as the files are checked against them (fixed at construction,
  // so any thread may read it).
  const Catalogue& native_catalogue() const { return base_; }
  FsmComponent* find(const std::string& component) const;

 private:
  struct Staged {
    std::vector<std::unique_ptr<FsmComponent>> added;  // components new to the engine
    std::vector<std::shared_ptr<FsmProgram>> programs;  // for every file
    std::map<std::string, std::size_t> content;         // path -> hash of what was checked
  };
  Diagnostics stage(bool initial, const std::vector<SourceFile>* texts = nullptr);
  Diagnostics stage_checked(bool initial, const std::vector<SourceFile>* texts);
  bool apply(Staged& s);
  std::set<std::string> wait_for_saves(int timeout_ms, int debounce_ms, int missing_grace_ms);

  Engine& engine_;
  std::vector<std::string> paths_;
  Catalogue base_;  // the engine's C++ components, read once on the loop thread
  LuaSandbox::Limits lua_limits_;
  std::map<std::string, std::size_t> content_;  // what runs (or is staged)
  std::map<std::string, ParsedFile> parsed_;     // by path: reused while the text is the same
  CompileCache compiled_;                         // programs reused while nothing they read changed
  std::map<std::string, std::string> defined_;    // component -> the file of what runs (or is staged)
  std::mutex mutex_;
  std::unique_ptr<Staged> staged_;
  std::vector<std::shared_ptr<FsmProgram>> retired_;  // closed off the loop, by the next reload
  std::map<std::string, FsmComponent*> components_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stop_{false};
  std::atomic<bool> waiting_for_missing_{false};
  std::unique_ptr<FileWatcher> files_;  // watching from construction, so no save is missed
  std::thread watcher_;
  std::mutex reload_mutex_;  // one reload at a time
};

}  // namespace activa
