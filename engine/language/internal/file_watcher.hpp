// Watches folders for saved behaviour files with inotify. Watching the folder, not the file,
// follows editors that save by rename (vim) as well as those that truncate and rewrite in
// place (VS Code). Editor temporaries are ignored; bursts of events are debounced.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace activa {

class FileWatcher {
 public:
  explicit FileWatcher(const std::vector<std::string>& dirs, std::string extension = ".yaml");
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  bool ok() const { return fd_ >= 0; }
  // Blocks up to timeout_ms for a relevant change; then collects further events until none
  // came for debounce_ms. Returns the paths that changed (empty on timeout).
  std::set<std::string> wait(int timeout_ms, int debounce_ms);

 private:
  bool read_events(std::set<std::string>& changed);
  int fd_ = -1;
  std::vector<std::pair<int, std::string>> watches_;
  std::string extension_;
};

// Editor temporaries and backups: ".x.swp", "x~", vim's "4913", "#x#", ".goutputstream-...".
bool is_editor_temporary(const std::string& name);

}  // namespace activa
